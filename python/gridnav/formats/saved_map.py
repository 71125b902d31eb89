"""One mapped grid saved to a map.npz and read back bit for bit, so that mapping can continue on it
or a planner can use it later; ``load_map`` also reads ROS map_server maps.

API
---
``save_map(path, grid, model, frame) -> Path``
    Writes ``path`` (a .npz, atomically) holding one grid:

    ==================  ===============  ===================================================
    key                 dtype, shape     what
    ==================  ===============  ===================================================
    format_version      int64 ()         1
    log_odds            float32 (H, W)   the grid, indexed [iy, ix]
    resolution          float64 ()       world units per cell
    origin              float64 (2,)     the corner of cell (0, 0), world units
    prior_log_odds      float64 ()       the prior: a cell holding it is unknown
    clamp_min           float64 ()       the grid's clamping bounds
    clamp_max           float64 ()
    l_occ, l_free       float64 ()       the SensorModel's log-odds; both absent for None
    frame               str ()           "image" (y down, compass headings: the canonical
                                         scene) or "metric" (y up, REP 103)
    ==================  ===============  ===================================================

``load_map(path) -> LoadedMap``
    A saved map.npz, or a map_server YAML (``.yaml``/``.yml``, see ``gridnav.formats.ros_map``), as a
    LoadedMap (grid, model, frame, source, and for a YAML its keys: thresholds, mode, yaw).

A file that is not an .npz archive (or is truncated), an archive without ``format_version`` (e.g.
the multi-step map.npz of ``gridnav map``), an unknown format_version, a missing key or a key of the
wrong shape or type raises ValueError naming the file and the key; a missing file FileNotFoundError.
"""

from __future__ import annotations

import os
import zipfile
import zlib
from pathlib import Path

import numpy as np

from gridnav import _core
from gridnav.formats.atomic import atomic_write
from gridnav.formats.loaded_map import MAP_FRAMES, LoadedMap
from gridnav.formats.ros_map import read_ros_map

FORMAT_VERSION = 1
REQUIRED_KEYS = ("format_version", "log_odds", "resolution", "origin", "prior_log_odds", "clamp_min", "clamp_max",
                 "frame")
MODEL_KEYS = ("l_occ", "l_free")
YAML_SUFFIXES = (".yaml", ".yml")


def save_map(path: str | os.PathLike[str], grid: _core.LogOddsGrid, model: _core.SensorModel | None,
             frame: str) -> Path:
    """Write ``grid`` (with ``model``'s l_occ and l_free, when given, and its ``frame``) to the .npz at
    ``path``, atomically; returns the path. Raises TypeError for a grid that is not a LogOddsGrid or a
    model that is not a SensorModel or None, ValueError for a frame other than "image" or "metric"."""
    if not isinstance(grid, _core.LogOddsGrid):
        raise TypeError(f"save_map: grid must be a gridnav.LogOddsGrid, got {type(grid).__name__}")
    if model is not None and not isinstance(model, _core.SensorModel):
        raise TypeError(f"save_map: model must be a gridnav.SensorModel or None, got {type(model).__name__}")
    if frame not in MAP_FRAMES:
        raise ValueError(f"save_map: frame must be one of {MAP_FRAMES}, got {frame!r}")
    g = grid.geometry
    arrays: dict[str, np.ndarray] = {
        "format_version": np.int64(FORMAT_VERSION),
        "log_odds": np.ascontiguousarray(grid.log_odds, dtype=np.float32),
        "resolution": np.float64(g.resolution),
        "origin": np.array(g.origin, dtype=np.float64),
        "prior_log_odds": np.float64(grid.prior_log_odds),
        "clamp_min": np.float64(grid.clamp_min),
        "clamp_max": np.float64(grid.clamp_max),
        "frame": np.str_(frame),
    }
    if model is not None:
        arrays["l_occ"] = np.float64(model.l_occ)
        arrays["l_free"] = np.float64(model.l_free)
    target = Path(path)
    with atomic_write(target) as f:
        np.savez_compressed(f, **arrays)
    return target


def _member(archive, key: str, source: Path) -> np.ndarray:
    """``archive[key]``, with a damaged member's error naming the file and the key."""
    try:
        value = archive[key]
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, ValueError, NotImplementedError) as exc:
        # NotImplementedError: a member compressed by a method zipfile does not know (a foreign zip).
        raise ValueError(f"{source}: key {key!r} cannot be read, the file is truncated or damaged ({exc})") from None
    if not isinstance(value, np.ndarray):  # a member without .npy: np.load returns its raw bytes
        raise ValueError(f"{source}: key {key!r} is not a numpy array: not a map written by gridnav.save_map")
    return value


def _scalar(archive, key: str, source: Path, kinds: str = "fiu") -> float | int:
    value = _member(archive, key, source)
    if value.shape != () or value.dtype.kind not in kinds:
        raise ValueError(f"{source}: key {key!r} must be a single number, got {value.dtype} {value.shape}")
    number = value.item()
    if not np.isfinite(number):
        raise ValueError(f"{source}: key {key!r} must be finite, got {number}")
    return number


def load_saved_map(path: str | os.PathLike[str]) -> LoadedMap:
    """A map.npz written by ``save_map``, read back bit for bit; see the module's docstring."""
    source = Path(path)
    if not source.is_file():
        raise FileNotFoundError(f"{source}: no such map file")
    # Opened here rather than by np.load, which leaves its file open when the archive is unreadable.
    with open(source, "rb") as file:
        arrays = _read_arrays(file, source)
    log_odds, origin, resolution, prior, clamp_min, clamp_max, frame, levels = arrays
    try:
        geometry = _core.GridGeometry(log_odds.shape[1], log_odds.shape[0], resolution, tuple(origin.tolist()))
        grid = _core.LogOddsGrid(geometry, prior, clamp_min, clamp_max)
        model = _core.SensorModel(*levels) if levels else None
    except ValueError as exc:
        raise ValueError(f"{source}: {exc}") from None
    grid.log_odds[...] = log_odds
    return LoadedMap(grid=grid, model=model, frame=frame, source=source)


def _read_arrays(file, source: Path) -> tuple:
    """The checked contents of the open map.npz ``file``: (log_odds, origin, resolution, prior,
    clamp_min, clamp_max, frame, [l_occ, l_free] or [])."""
    try:
        archive = np.load(file, allow_pickle=False)
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError, ValueError) as exc:
        raise ValueError(f"{source}: not a gridnav map.npz (a numpy .npz archive is expected; {exc})") from None
    if not isinstance(archive, np.lib.npyio.NpzFile):
        raise ValueError(f"{source}: a single numpy array, not a gridnav map.npz archive")
    with archive:
        keys = set(archive.files)
        if "format_version" not in keys:
            raise ValueError(f"{source}: missing key 'format_version': not a map written by gridnav.save_map "
                             f"(it holds {', '.join(sorted(keys)) or 'nothing'})")
        version = _scalar(archive, "format_version", source, kinds="iu")
        if version != FORMAT_VERSION:
            raise ValueError(f"{source}: format_version {version} is unknown (this gridnav reads {FORMAT_VERSION})")
        for key in REQUIRED_KEYS:
            if key not in keys:
                raise ValueError(f"{source}: missing key {key!r} (a map.npz of format_version 1 holds "
                                 f"{', '.join(REQUIRED_KEYS)})")
        log_odds = _member(archive, "log_odds", source)
        if log_odds.ndim != 2 or log_odds.dtype != np.float32 or 0 in log_odds.shape:
            raise ValueError(f"{source}: key 'log_odds' must be float32 (height, width), got {log_odds.dtype} "
                             f"{log_odds.shape}")
        origin = _member(archive, "origin", source)
        if origin.shape != (2,) or origin.dtype.kind != "f" or not np.all(np.isfinite(origin)):
            raise ValueError(f"{source}: key 'origin' must be 2 finite numbers, got {origin.dtype} {origin.shape}")
        resolution = _scalar(archive, "resolution", source)
        prior, clamp_min, clamp_max = (_scalar(archive, key, source)
                                       for key in ("prior_log_odds", "clamp_min", "clamp_max"))
        frame = _member(archive, "frame", source)
        if frame.shape != () or frame.dtype.kind != "U" or str(frame) not in MAP_FRAMES:
            raise ValueError(f"{source}: key 'frame' must be one of {MAP_FRAMES}, got {frame!r}")
        present = [k for k in MODEL_KEYS if k in keys]
        if len(present) == 1:
            missing = next(k for k in MODEL_KEYS if k not in keys)
            raise ValueError(f"{source}: missing key {missing!r} (l_occ and l_free come together, or neither)")
        levels = [_scalar(archive, k, source) for k in present]
    return log_odds, origin, resolution, prior, clamp_min, clamp_max, str(frame), levels


def load_map(path: str | os.PathLike[str]) -> LoadedMap:
    """A map from a file: a map_server YAML (by its suffix .yaml or .yml) or a map.npz of save_map."""
    if Path(path).suffix.lower() in YAML_SUFFIXES:
        return read_ros_map(path)
    return load_saved_map(path)


__all__ = ["FORMAT_VERSION", "load_map", "load_saved_map", "save_map"]

"""ROS map_server maps: a YAML file (PyYAML) and the PGM or PNG image it names (Pillow).

API
---
``read_ros_map(yaml_path) -> LoadedMap``
    The map as a LogOddsGrid in the map frame ("metric": y up, REP 103), plus the YAML's keys
    (``LoadedMap.ros``: thresholds, mode, negate, origin with its yaw). Plan on it with
    ``gridnav.plan_on_map(loaded, start, goal)``, or on ``loaded.occupancy(unknown="occupied")``, the
    grid in its own frame.
``write_ros_map(yaml_path, grid, occupied_thresh=0.65, free_thresh=0.196, mode="trinary", yaw=0.0) -> Path``
    Writes the YAML and an image beside it (``<stem>.pgm``; ``<stem>.png`` for mode "scale"), both
    atomically, the image first; returns the image's path.

How pixels read (map_server's rules)
------------------------------------
The image's first row is the map's top: the origin is the corner of the lower-left pixel and y grows
upward, so grid row ``iy`` is image row ``height - 1 - iy``. A pixel's value ``v`` (the mean of its
colour channels; alpha is not a colour) gives ``p = (255 - v) / 255``, or ``v / 255`` with negate 1.

- ``trinary``: occupied if ``p > occupied_thresh``, free if ``p < free_thresh``, unknown otherwise.
  A trinary map carries a class per cell and nothing about how sure it is, so the grid gets one
  log-odds per class: the prior 0 for unknown, and the log-odds of the centre of the class's band
  of probabilities, ``(1 + occupied_thresh) / 2`` for occupied and ``free_thresh / 2`` for free
  (0.825 -> +1.55 and 0.098 -> -2.22 for the usual 0.65 / 0.196). Both lie strictly inside their
  bands, so writing the grid back with the same thresholds gives the same classes, and they are
  moderate enough for further scans to change a cell.
- ``scale``: the outer bands are occupied and free as above, but every known pixel keeps its own
  probability: ``log-odds = logit(p)``, clipped to the grid's clamping bounds (p = 0 or 1 would be
  infinite). A pixel in the middle band with alpha 0 is unknown (map_server's rule).
- ``raw``: ``v`` (after negate) is the occupancy in percent: 0..100 give ``p = v / 100`` (clipped as
  in scale), any other value (255 in practice) is unknown.

A cell whose probability is exactly 0.5 cannot be told from unknown in a grid whose prior is 0 (the
grid's rule: a cell is unknown while it equals the prior); a raw 50 therefore reads as unknown.

Writing is map_saver's: trinary pixels 0 (occupied, ``p > occupied_thresh``), 254 (free,
``p < free_thresh``) and 205 (unknown: never observed, or known but between the thresholds);
``scale`` writes a grey+alpha PNG, ``v = round(255 (1 - p))`` and alpha 0 on unknown cells; ``raw``
writes ``round(100 p)`` and 255 for unknown. ``negate`` is always 0 in a written map.

Errors are one line naming the file, the key and what was expected: ValueError (a ConfigError for the
YAML's keys) for a malformed YAML or image, FileNotFoundError for a missing YAML or image.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from PIL import Image, UnidentifiedImageError

from gridnav import _core
from gridnav.config.planner_settings import validated
from gridnav.config.ros_map import RosMapYaml, ros_map_yaml
from gridnav.formats.atomic import atomic_write
from gridnav.formats.loaded_map import LoadedMap

# map_saver's pixel values of a trinary map.
OCCUPIED_PIXEL = 0
FREE_PIXEL = 254
UNKNOWN_PIXEL = 205
# A raw map's value for an unknown cell (the int8 -1 of an OccupancyGrid message).
RAW_UNKNOWN_VALUE = 255
# The clamping bounds of a grid read from a ROS map (LogOddsGrid's defaults): where p = 0 and 1 go.
DEFAULT_CLAMP = (-20.0, 20.0)

# Pillow's names of the formats map_server reads here: PGM (Pillow's PPM plugin) and PNG.
IMAGE_FORMATS = {"PPM": "PGM", "PNG": "PNG"}
# Pillow modes of 8-bit images, and what they convert to before reading.
_MODES = {"1": "L", "L": "L", "LA": "LA", "RGB": "RGB", "RGBA": "RGBA", "P": "RGBA", "PA": "RGBA"}


def read_ros_map_yaml(yaml_path: str | os.PathLike[str]) -> RosMapYaml:
    """The validated keys of a map_server YAML file.

    Raises FileNotFoundError for a missing file and ValueError naming the file, the line (for
    YAML that does not parse) or the key, the value and what was expected.
    """
    path = Path(yaml_path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FileNotFoundError(f"{path}: no such map YAML file") from None
    except UnicodeDecodeError:
        raise ValueError(f"{path}: not a map_server YAML file (not UTF-8 text)") from None
    try:
        document = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}: " if mark is not None else ""
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ValueError(f"{path}: not valid YAML: {where}{problem}") from None
    return ros_map_yaml(document, str(path))


def image_path(yaml_path: str | os.PathLike[str], spec: RosMapYaml) -> Path:
    """The image a YAML names: relative to the YAML's folder unless absolute."""
    image = Path(spec.image)
    return image if image.is_absolute() else Path(yaml_path).parent / image


def read_image(path: Path, source: str) -> tuple[np.ndarray, np.ndarray]:
    """(value, alpha): float64 (H, W) mean of the colour channels and uint8 (H, W) alpha (255 where
    the image has none), in image order (row 0 at the top). ``source`` names the YAML in messages."""
    if not path.is_file():
        raise FileNotFoundError(f"{source}: image: {path} does not exist (expected a PGM or PNG file)")
    try:
        # Pillow's guard against decompression bombs warns from 89 M pixels (a 600 m map at 5 cm is 144 M):
        # the memory limit, checked from the header before the pixels are read, decides instead. Above
        # 179 M pixels Pillow refuses to open the image at all (DecompressionBombError, below).
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            img = Image.open(path)
        with img:
            kind = img.format
            if kind not in IMAGE_FORMATS:
                raise ValueError(f"{source}: image: {path} is {kind or 'an unknown'} format, expected PGM or PNG")
            if img.mode not in _MODES:
                raise ValueError(f"{source}: image: {path} has pixel mode {img.mode} (more than 8 bits per pixel?), "
                                 f"expected an 8-bit grey or colour image")
            width, height = img.size
            # The pixels (up to 4 bytes), their float64 value and the grid's float32 log-odds, per pixel.
            _core.require_memory(float(width) * height * (4 + 8 + 4), f"the {width} x {height} pixel image {path}",
                                 source)
            img.load()
            pixels = np.asarray(img.convert(_MODES[img.mode]))
    except (UnidentifiedImageError, SyntaxError) as exc:
        raise ValueError(f"{source}: image: {path} is not a readable PGM or PNG image ({exc})") from None
    except Image.DecompressionBombError as exc:
        raise ValueError(f"{source}: image: {path} is too large for Pillow to read ({exc})") from None
    except ValueError as exc:
        if str(exc).startswith(source):
            raise
        raise ValueError(f"{source}: image: {path} is not a readable PGM or PNG image ({exc})") from None
    except OSError as exc:  # Pillow's truncated data
        raise ValueError(f"{source}: image: {path} is truncated or damaged ({exc})") from None
    pixels = pixels.reshape(pixels.shape[0], pixels.shape[1], -1)
    colours = pixels.shape[2] - (1 if pixels.shape[2] in (2, 4) else 0)
    value = pixels[:, :, :colours].mean(axis=2, dtype=np.float64)
    alpha = pixels[:, :, colours] if colours < pixels.shape[2] else np.full(value.shape, 255, np.uint8)
    return value, alpha


def _logit(p: np.ndarray, clamp_min: float, clamp_max: float) -> np.ndarray:
    """log(p / (1 - p)), clipped to the grid's clamping bounds (p = 0 and 1 would be infinite)."""
    with np.errstate(divide="ignore"):
        return np.clip(np.log(p) - np.log1p(-p), clamp_min, clamp_max)


def class_log_odds(spec: RosMapYaml) -> tuple[float, float]:
    """(occupied, free): the log-odds a trinary map's occupied and free cells get, those of the
    centres of their probability bands, (1 + occupied_thresh) / 2 and free_thresh / 2."""
    p_occupied = (1.0 + spec.occupied_thresh) / 2.0
    p_free = spec.free_thresh / 2.0
    occupied, free = _logit(np.array([p_occupied, p_free]), *DEFAULT_CLAMP)
    return float(occupied), float(free)


def pixel_log_odds(value: np.ndarray, alpha: np.ndarray, spec: RosMapYaml, clamp_min: float,
                   clamp_max: float) -> np.ndarray:
    """float32 (H, W) log-odds of each pixel (image order) by ``spec``'s mode; unknown = 0, the prior."""
    value = 255.0 - value if spec.negate else value
    out = np.zeros(value.shape, dtype=np.float64)
    if spec.mode == "raw":
        percent = (value >= 0) & (value <= 100)
        out[percent] = _logit(value[percent] / 100.0, clamp_min, clamp_max)
        return out.astype(np.float32)
    p = (255.0 - value) / 255.0
    occupied = p > spec.occupied_thresh
    free = p < spec.free_thresh
    if spec.mode == "trinary":
        l_occupied, l_free = class_log_odds(spec)
        out[occupied] = l_occupied
        out[free] = l_free
        return out.astype(np.float32)
    known = occupied | free | (alpha > 0)  # scale: a transparent pixel between the thresholds is unknown
    out[known] = _logit(p[known], clamp_min, clamp_max)
    return out.astype(np.float32)


def read_ros_map(yaml_path: str | os.PathLike[str]) -> LoadedMap:
    """A map_server map (YAML + PGM/PNG) as a LoadedMap in the "metric" frame; see the module's
    docstring for how pixels become log-odds. The grid's geometry is (image width, image height,
    resolution, origin[:2]); the yaw stays in ``LoadedMap.ros.origin[2]`` (``LoadedMap.pose``:
    planning carries the query into the grid's frame through it). Raises FileNotFoundError or
    ValueError naming the file and the key."""
    path = Path(yaml_path)
    spec = read_ros_map_yaml(path)
    value, alpha = read_image(image_path(path, spec), str(path))
    height, width = value.shape
    geometry = _core.GridGeometry(width, height, spec.resolution, spec.origin[:2])
    grid = _core.LogOddsGrid(geometry, 0.0, *DEFAULT_CLAMP)
    # Image row 0 is the map's top; grid row 0 is its bottom (the origin's row).
    grid.log_odds[...] = np.flipud(pixel_log_odds(value, alpha, spec, grid.clamp_min, grid.clamp_max))
    return LoadedMap(grid=grid, model=None, frame="metric", source=path, ros=spec)


def ros_map_image(grid: _core.LogOddsGrid, spec: RosMapYaml) -> np.ndarray:
    """uint8 image of ``grid`` by ``spec``'s mode, in image order (row 0 = the map's top):
    (H, W) for trinary and raw, (H, W, 2) grey + alpha for scale."""
    p = grid.probabilities()
    known = grid.known_mask()
    if spec.mode == "trinary":
        image = np.full(p.shape, UNKNOWN_PIXEL, dtype=np.uint8)
        image[known & (p > spec.occupied_thresh)] = OCCUPIED_PIXEL
        image[known & (p < spec.free_thresh)] = FREE_PIXEL
    elif spec.mode == "raw":
        image = np.where(known, np.rint(100.0 * p), RAW_UNKNOWN_VALUE).astype(np.uint8)
    else:
        grey = np.rint(255.0 * (1.0 - p)).astype(np.uint8)
        image = np.stack([grey, np.where(known, 255, 0).astype(np.uint8)], axis=-1)
    return np.flipud(image)


def write_ros_map(yaml_path: str | os.PathLike[str], grid: _core.LogOddsGrid, occupied_thresh: float = 0.65,
                  free_thresh: float = 0.196, mode: str = "trinary", yaw: float = 0.0) -> Path:
    """Write ``grid`` as a map_server map: the YAML at ``yaml_path`` and its image beside it
    (``<stem>.pgm``, or ``<stem>.png`` for mode "scale"), both atomically, the image first so that the
    YAML never names a missing image. Returns the image's path.

    The grid is taken as a "metric" grid (row iy grows with y): its last row becomes the image's
    top. origin is the grid's (x, y) and ``yaw`` (radians); resolution is the grid's. Raises
    TypeError for a grid that is not a LogOddsGrid and ValueError (naming the argument) for
    thresholds outside [0, 1] or out of order, or an unknown mode.
    """
    if not isinstance(grid, _core.LogOddsGrid):
        raise TypeError(f"write_ros_map: grid must be a gridnav.LogOddsGrid, got {type(grid).__name__}")
    path = Path(yaml_path)
    g = grid.geometry
    suffix = ".png" if mode == "scale" else ".pgm"
    document: dict[str, Any] = {
        "image": path.stem + suffix,
        "resolution": float(g.resolution),
        "origin": [float(g.origin[0]), float(g.origin[1]), yaw],
        "negate": 0,
        "occupied_thresh": occupied_thresh,
        "free_thresh": free_thresh,
        "mode": mode,
    }
    spec = validated(RosMapYaml, document, "write_ros_map")
    image = ros_map_image(grid, spec)
    target = path.parent / spec.image
    with atomic_write(target) as f:
        if mode == "scale":
            Image.fromarray(image).save(f, format="PNG")  # (H, W, 2) uint8: grey + alpha
        else:
            Image.fromarray(image).save(f, format="PPM")  # (H, W) uint8: a binary PGM (P5)
    keys = spec.model_dump()
    keys["origin"] = list(keys["origin"])  # YAML's safe dumper writes lists, not tuples
    with atomic_write(path, "w") as f:
        f.write(yaml.safe_dump(keys, sort_keys=False, default_flow_style=None))
    return target


__all__ = ["FREE_PIXEL", "OCCUPIED_PIXEL", "UNKNOWN_PIXEL", "class_log_odds", "image_path", "pixel_log_odds",
           "read_image", "read_ros_map", "read_ros_map_yaml", "ros_map_image", "write_ros_map"]

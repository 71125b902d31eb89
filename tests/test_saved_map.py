"""save_map / load_map: one grid in a versioned map.npz, read back bit for bit; every broken file's
message; mapping continued on a loaded grid equals mapping all the scans into one grid."""

import zipfile

import numpy as np
import pytest

import gridnav
from gridnav.formats.saved_map import FORMAT_VERSION


def odd_grid() -> gridnav.LogOddsGrid:
    """A grid whose every setting differs from the defaults, with values that survive no rounding."""
    geometry = gridnav.GridGeometry(13, 7, 0.25, (-1.5, 2.2500000000000004))
    grid = gridnav.LogOddsGrid(geometry, 0.3, -5.5, 7.25)
    rng = np.random.default_rng(11)
    values = rng.normal(0.0, 3.0, size=(7, 13)).astype(np.float32)
    values[0, :4] = [np.float32(1e-42), -0.0, np.float32(0.3), np.nextafter(np.float32(0.3), np.float32(1))]
    grid.log_odds[...] = values
    return grid


def test_a_saved_map_reads_back_bit_for_bit(tmp_path):
    grid = odd_grid()
    model = gridnav.SensorModel(1.25, -0.4)
    path = gridnav.save_map(tmp_path / "map.npz", grid, model, "image")
    loaded = gridnav.load_map(path)
    assert loaded.grid.log_odds.tobytes() == grid.log_odds.tobytes()
    assert loaded.geometry == grid.geometry and loaded.geometry.origin == (-1.5, 2.2500000000000004)
    assert (loaded.grid.prior_log_odds, loaded.grid.clamp_min, loaded.grid.clamp_max) == \
        (grid.prior_log_odds, grid.clamp_min, grid.clamp_max)
    assert (loaded.model.l_occ, loaded.model.l_free) == (model.l_occ, model.l_free)  # the core's float32 values
    assert loaded.frame == "image" and loaded.ros is None and loaded.source == path
    # Unknown means "at the prior" in the loaded grid too.
    assert np.array_equal(loaded.grid.known_mask(), grid.known_mask()) and not loaded.grid.known_mask()[0, 2]
    with np.load(path, allow_pickle=False) as archive:
        assert sorted(archive.files) == sorted(["format_version", "log_odds", "resolution", "origin", "prior_log_odds",
                                                "clamp_min", "clamp_max", "l_occ", "l_free", "frame"])
        assert archive["format_version"] == FORMAT_VERSION == 1 and archive["format_version"].dtype == np.int64
        assert archive["log_odds"].dtype == np.float32 and archive["log_odds"].shape == (7, 13)
        assert str(archive["frame"]) == "image"


def test_without_a_model_the_model_keys_are_absent(tmp_path):
    path = gridnav.save_map(tmp_path / "m.npz", gridnav.LogOddsGrid(gridnav.GridGeometry(3, 2)), None, "metric")
    with np.load(path) as archive:
        assert "l_occ" not in archive.files and "l_free" not in archive.files
    loaded = gridnav.load_map(path)
    assert loaded.model is None and loaded.frame == "metric"


def test_save_map_checks_its_arguments(tmp_path):
    grid = gridnav.LogOddsGrid(gridnav.GridGeometry(2, 2))
    with pytest.raises(TypeError, match="save_map: grid must be a gridnav.LogOddsGrid, got ndarray"):
        gridnav.save_map(tmp_path / "m.npz", np.zeros((2, 2), np.float32), None, "image")
    with pytest.raises(TypeError, match="save_map: model must be a gridnav.SensorModel or None, got tuple"):
        gridnav.save_map(tmp_path / "m.npz", grid, (0.9, -0.7), "image")
    with pytest.raises(ValueError, match=r"save_map: frame must be one of \('image', 'metric'\), got 'up'"):
        gridnav.save_map(tmp_path / "m.npz", grid, None, "up")
    assert list(tmp_path.iterdir()) == []


def _arrays(**changes):
    grid = gridnav.LogOddsGrid(gridnav.GridGeometry(4, 3))
    arrays = {"format_version": np.int64(1), "log_odds": grid.log_odds.copy(), "resolution": np.float64(1.0),
              "origin": np.zeros(2), "prior_log_odds": np.float64(0.0), "clamp_min": np.float64(-20.0),
              "clamp_max": np.float64(20.0), "l_occ": np.float64(0.9), "l_free": np.float64(-0.7),
              "frame": np.str_("image")}
    arrays.update(changes)
    return {k: v for k, v in arrays.items() if v is not None}


@pytest.mark.parametrize("changes, message", [
    ({"format_version": None}, r"missing key 'format_version': not a map written by gridnav\.save_map"),
    ({"format_version": np.int64(2)}, r"format_version 2 is unknown \(this gridnav reads 1\)"),
    ({"format_version": np.float64(1.0)}, r"key 'format_version' must be a single number, got float64"),
    ({"resolution": None}, r"missing key 'resolution' \(a map\.npz of format_version 1 holds format_version, "),
    ({"frame": None}, r"missing key 'frame'"),
    ({"l_free": None}, r"missing key 'l_free' \(l_occ and l_free come together, or neither\)"),
    ({"log_odds": np.zeros((3, 4))}, r"key 'log_odds' must be float32 \(height, width\), got float64 \(3, 4\)"),
    ({"log_odds": np.zeros((2, 3, 4), np.float32)}, r"key 'log_odds' must be float32 \(height, width\)"),
    ({"resolution": np.float64(np.nan)}, r"key 'resolution' must be finite, got nan"),
    ({"resolution": np.array([1.0, 2.0])}, r"key 'resolution' must be a single number"),
    ({"resolution": np.float64(-1.0)}, r"resolution"),
    ({"origin": np.zeros(3)}, r"key 'origin' must be 2 finite numbers"),
    ({"frame": np.str_("sideways")}, r"key 'frame' must be one of \('image', 'metric'\)"),
    ({"prior_log_odds": np.float64(30.0)}, r"map\.npz: LogOddsGrid: need clamp_min <= prior <= clamp_max, got -20, 30, 20"),
])
def test_broken_npz_files(tmp_path, changes, message):
    path = tmp_path / "map.npz"
    np.savez(path, **_arrays(**changes))
    with pytest.raises(ValueError, match=message) as info:
        gridnav.load_map(path)
    assert str(info.value).startswith(f"{path}: ") and "\n" not in str(info.value)


def test_foreign_truncated_and_damaged_files(tmp_path):
    # The multi-step map.npz of `gridnav map` is not one saved grid.
    steps = tmp_path / "steps.npz"
    np.savez_compressed(steps, log_odds=np.zeros((2, 3, 3), np.float32), poses=np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"steps\.npz: missing key 'format_version'.*it holds log_odds, poses"):
        gridnav.load_map(steps)
    good = gridnav.save_map(tmp_path / "good.npz", odd_grid(), None, "image").read_bytes()
    (tmp_path / "half.npz").write_bytes(good[: len(good) // 2])
    with pytest.raises(ValueError, match=r"half\.npz: not a gridnav map\.npz \(a numpy \.npz archive is expected"):
        gridnav.load_map(tmp_path / "half.npz")
    (tmp_path / "text.npz").write_text("log_odds = 1\n")
    with pytest.raises(ValueError, match=r"text\.npz: not a gridnav map\.npz"):
        gridnav.load_map(tmp_path / "text.npz")
    np.save(tmp_path / "one.npy", np.zeros((2, 2), np.float32))
    with pytest.raises(ValueError, match=r"one\.npy: a single numpy array, not a gridnav map\.npz archive"):
        gridnav.load_map(tmp_path / "one.npy")
    # A damaged member: the archive's directory is intact, the compressed log-odds are not.
    with zipfile.ZipFile(tmp_path / "good.npz") as archive:
        info = archive.getinfo("log_odds.npy")
    damaged = bytearray(good)
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)
    damaged[start + 20: start + 60] = bytes(40)
    (tmp_path / "damaged.npz").write_bytes(bytes(damaged))
    with pytest.raises(ValueError, match=r"damaged\.npz: key 'log_odds' cannot be read, the file is truncated or damaged"):
        gridnav.load_map(tmp_path / "damaged.npz")
    with pytest.raises(FileNotFoundError, match=r"absent\.npz: no such map file"):
        gridnav.load_map(tmp_path / "absent.npz")


def test_mapping_continues_on_a_loaded_grid(tmp_path, canonical):
    """Five scans, saved, loaded, then five more: the same grid, bit for bit, as ten into one grid."""
    world = gridnav.build_world(canonical.world)
    fan = gridnav.BeamFan(13, 15.0, 50.0)
    poses = canonical.mapping.all_poses()
    origins = np.array([(p.x, p.y) for p in poses])
    angles = np.stack([fan.angles_deg(gridnav.compass_to_angle(p.heading)) for p in poses])
    ranges = np.stack([fan.simulate(world, p.x, p.y, gridnav.compass_to_angle(p.heading)) for p in poses])
    model = gridnav.SensorModel(0.9, -0.7)
    geometry = gridnav.GridGeometry(1000, 1000, 1.0, (0.5, 0.5))

    first = gridnav.LogOddsGrid(geometry)
    gridnav.insert_scans(first, model, origins[:5], angles[:5], ranges[:5], fan.max_range)
    loaded = gridnav.load_map(gridnav.save_map(tmp_path / "half.npz", first, model, "image"))
    gridnav.insert_scans(loaded.grid, loaded.model, origins[5:], angles[5:], ranges[5:], fan.max_range)

    whole = gridnav.LogOddsGrid(geometry)
    gridnav.insert_scans(whole, model, origins, angles, ranges, fan.max_range)
    assert len(poses) == 10
    assert loaded.grid.log_odds.tobytes() == whole.log_odds.tobytes()
    assert not np.array_equal(first.log_odds, whole.log_odds)  # the last five scans did change the map

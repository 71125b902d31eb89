"""ROS map_server maps: the Willow Garage map read as map_server reads it, trinary round trips, the
image's rows flipped into the grid, the modes, the yaw (planning on it: test_turned_map.py), and
every broken file's message."""

from pathlib import Path

import numpy as np
import pytest
import yaml
from PIL import Image

import gridnav
from gridnav.cli import main
from gridnav.formats.ros_map import class_log_odds

WILLOW_DIR = Path(__file__).resolve().parent.parent / "data" / "ros_maps" / "willow_garage"
WILLOW = WILLOW_DIR / "willow-2010-02-18-0.10.yaml"
WILLOW_PGM = WILLOW_DIR / "willow-2010-02-18-0.10.pgm"

KEYS = "resolution: 1.0\norigin: [0.0, 0.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"


def write_pgm(path: Path, pixels: np.ndarray) -> Path:
    """A binary PGM written byte by byte (not by Pillow): header, then the rows top first."""
    pixels = np.asarray(pixels, dtype=np.uint8)
    path.write_bytes(f"P5\n{pixels.shape[1]} {pixels.shape[0]}\n255\n".encode() + pixels.tobytes())
    return path


def write_map(tmp_path: Path, pixels: np.ndarray, keys: str = KEYS, name: str = "m") -> Path:
    write_pgm(tmp_path / f"{name}.pgm", pixels)
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"image: {name}.pgm\n" + keys)
    return path


def willow_classes() -> np.ndarray:
    """int8 (H, W) in image order, from the raw image by map_server's rule: 1 occupied, -1 free, 0 unknown."""
    value = np.asarray(Image.open(WILLOW_PGM), dtype=np.float64)
    p = (255.0 - value) / 255.0
    return np.where(p > 0.65, 1, np.where(p < 0.196, -1, 0)).astype(np.int8)


def test_willow_garage_reads_as_map_server_reads_it():
    loaded = gridnav.load_map(WILLOW)
    g = loaded.geometry
    assert (g.width, g.height, g.resolution, g.origin) == (566, 608, 0.1, (0.0, 0.0))
    assert loaded.frame == "metric" and loaded.model is None and loaded.yaw == 0.0
    assert (loaded.ros.mode, loaded.ros.occupied_thresh, loaded.ros.free_thresh, loaded.ros.negate) == \
        ("trinary", 0.65, 0.196, 0)
    lo = loaded.grid.log_odds
    occupied, free = class_log_odds(loaded.ros)
    assert set(np.unique(lo).tolist()) == {np.float32(occupied), 0.0, np.float32(free)}
    assert occupied == pytest.approx(np.log(0.825 / 0.175)) and free == pytest.approx(np.log(0.098 / 0.902))
    # The same classes as the raw image, cell for cell, with the rows flipped (image top = largest y).
    grid_classes = np.sign(lo).astype(np.int8)
    expected = willow_classes()
    assert np.array_equal(grid_classes, np.flipud(expected))
    counts = [int((grid_classes == c).sum()) for c in (1, -1, 0)]
    assert counts == [int((expected == c).sum()) for c in (1, -1, 0)] == [544, 109207, 234377]
    assert not loaded.grid.known_mask()[0, 0]  # the image's lower-left corner is unknown (205)
    # The image's only pixel of value 0 (row 476, column 269) is a wall: cell (269, 607 - 476).
    assert np.asarray(Image.open(WILLOW_PGM))[476, 269] == 0
    assert loaded.grid.probability(269, 131) > 0.65
    world = loaded.occupancy(unknown="occupied")
    assert not world.is_free_point(26.95, 13.15)
    # A point in the open lab of the upper right (the start of docs/real-data.md's query) is free,
    # and so is the goal.
    assert world.is_free_point(41.8, 39.8) and world.is_free_point(30.0, 8.8)
    assert loaded.grid.probability(*g.world_to_cell(41.8, 39.8)) < 0.196


def test_trinary_round_trip_is_exact(tmp_path):
    loaded = gridnav.load_map(WILLOW)
    image = gridnav.write_ros_map(tmp_path / "willow.yaml", loaded.grid)
    assert image == tmp_path / "willow.pgm"
    again = gridnav.read_ros_map(tmp_path / "willow.yaml")
    assert again.geometry == loaded.geometry
    assert again.grid.log_odds.tobytes() == loaded.grid.log_odds.tobytes()
    keys = yaml.safe_load((tmp_path / "willow.yaml").read_text())
    assert keys == {"image": "willow.pgm", "resolution": 0.1, "origin": [0.0, 0.0, 0.0], "negate": 0,
                    "occupied_thresh": 0.65, "free_thresh": 0.196, "mode": "trinary"}
    # The image: map_saver's 0 / 254 / 205; equal to the original wherever that was already trinary.
    original = np.asarray(Image.open(WILLOW_PGM))
    written = np.asarray(Image.open(image))
    expected = np.choose(willow_classes() + 1, [254, 205, 0]).astype(np.uint8)
    assert np.array_equal(written, expected)
    trinary = np.isin(original, (0, 205, 254))
    assert np.array_equal(written[trinary], original[trinary])
    assert int((written != original).sum()) == int((~trinary).sum()) == 30843
    # Written again from the re-read map: the same bytes.
    gridnav.write_ros_map(tmp_path / "again.yaml", again.grid)
    assert (tmp_path / "again.pgm").read_bytes() == image.read_bytes()


def test_origin_and_resolution_are_kept_exactly(tmp_path):
    geometry = gridnav.GridGeometry(7, 5, 0.05, (-12.35, 3.1000000000000005))
    grid = gridnav.LogOddsGrid(geometry)
    rng = np.random.default_rng(4)
    grid.log_odds[...] = rng.choice(np.array([-3.0, 0.0, 2.5], np.float32), size=(5, 7))
    gridnav.write_ros_map(tmp_path / "m.yaml", grid, yaw=0.25)
    back = gridnav.load_map(tmp_path / "m.yaml")
    assert back.geometry == geometry and back.geometry.origin == (-12.35, 3.1000000000000005)
    assert back.ros.origin == (-12.35, 3.1000000000000005, 0.25) and back.yaw == 0.25
    assert np.array_equal(back.grid.known_mask(), grid.known_mask())
    assert np.array_equal(back.grid.log_odds > 0, grid.log_odds > 0)


def test_the_top_row_of_the_image_is_the_last_row_of_the_grid(tmp_path):
    path = write_map(tmp_path, [[0, 0, 0], [254, 205, 254]], KEYS.replace("origin: [0.0, 0.0, 0.0]",
                                                                          "origin: [10.0, -2.0, 0.0]"))
    loaded = gridnav.read_ros_map(path)
    lo = loaded.grid.log_odds
    assert lo.shape == (2, 3)
    assert np.all(lo[1] > 0)  # the image's top row: occupied, the grid's last row (largest y)
    assert lo[0, 0] < 0 and lo[0, 1] == 0 and lo[0, 2] < 0
    assert loaded.geometry.cell_center(0, 1) == (10.5, -0.5)
    world = loaded.occupancy(unknown="free")
    assert not world.is_free_point(10.5, -0.5) and world.is_free_point(11.5, -1.5)


def test_negate_scale_and_raw(tmp_path):
    values = [[0, 100, 200, 255]]  # p = 1, 0.608, 0.216, 0 (v / 255 with negate: the reverse)
    negated = gridnav.read_ros_map(write_map(tmp_path, values, KEYS.replace("negate: 0", "negate: 1"), "n"))
    assert np.sign(negated.grid.log_odds).tolist() == [[-1, 0, 1, 1]]
    scale = gridnav.read_ros_map(write_map(tmp_path, values, KEYS + "mode: scale\n", "s"))
    p = (255.0 - np.array(values[0], dtype=np.float64)) / 255.0
    with np.errstate(divide="ignore"):  # p = 0 and 1: infinite log-odds, clipped to the clamping bounds
        expected = np.clip(np.log(p) - np.log1p(-p), -20, 20).astype(np.float32)
    assert np.array_equal(scale.grid.log_odds[0], expected)
    assert scale.ros.mode == "scale"
    raw = gridnav.read_ros_map(write_map(tmp_path, [[0, 25, 50, 100, 255]], KEYS + "mode: raw\n", "r"))
    assert raw.grid.log_odds[0].tolist() == [-20.0, np.float32(np.log(1 / 3)), 0.0, 20.0, 0.0]
    assert raw.grid.known_mask()[0].tolist() == [True, True, False, True, False]  # 50 % is the prior


def test_scale_png_with_alpha_and_its_round_trip(tmp_path):
    # Grey + alpha: a transparent pixel between the thresholds is unknown, as map_server has it.
    pixels = np.array([[[0, 255], [128, 0], [128, 255], [250, 0]]], dtype=np.uint8)
    Image.fromarray(pixels).save(tmp_path / "a.png")
    (tmp_path / "a.yaml").write_text("image: a.png\n" + KEYS + "mode: scale\n")
    loaded = gridnav.read_ros_map(tmp_path / "a.yaml")
    assert loaded.grid.known_mask()[0].tolist() == [True, False, True, True]
    image = gridnav.write_ros_map(tmp_path / "b.yaml", loaded.grid, mode="scale")
    assert image.suffix == ".png"
    back = gridnav.read_ros_map(tmp_path / "b.yaml")
    assert np.array_equal(back.grid.known_mask(), loaded.grid.known_mask())
    written = np.asarray(Image.open(image))
    assert written[0, :, 0].tolist()[0] == 0 and written[0, :, 1].tolist() == [255, 0, 255, 255]
    np.testing.assert_allclose(back.grid.log_odds, loaded.grid.log_odds, atol=1e-6)


def test_a_yaw_is_kept_in_the_grids_pose(tmp_path):
    path = write_map(tmp_path, np.full((4, 4), 254), KEYS.replace("0.0, 0.0, 0.0", "0.0, 0.0, 0.5"))
    loaded = gridnav.load_map(path)
    assert loaded.yaw == 0.5 and loaded.ros.origin == (0.0, 0.0, 0.5)
    assert (loaded.pose.x, loaded.pose.y, loaded.pose.yaw) == (0.0, 0.0, 0.5) and loaded.pose.turned
    # The grid in its own frame, as stored: the yaw changes where it lies, not its cells.
    assert loaded.occupancy(unknown="occupied").cells.tolist() == [[0] * 4] * 4


def _write(tmp_path, keys, pixels=np.full((2, 2), 254)):
    write_pgm(tmp_path / "m.pgm", pixels)
    (tmp_path / "m.yaml").write_text(keys)
    return tmp_path / "m.yaml"


GOOD = "image: m.pgm\n" + KEYS


@pytest.mark.parametrize("keys, message", [
    (GOOD.replace("resolution", "resolutoin"), r"resolutoin is not a known key \(did you mean resolution\?\)"),
    (GOOD.replace("free_thresh: 0.196", "free_thresh: 0.7"),
     r"free_thresh: must be below occupied_thresh 0\.65, got 0\.7"),
    (GOOD.replace("occupied_thresh: 0.65", "occupied_thresh: 1.5"), r"occupied_thresh must be <= 1, got 1\.5"),
    (GOOD.replace("negate: 0", "negate: 2"), r"negate must be <= 1, got 2"),
    (GOOD.replace("negate: 0", "negate: false"), r"negate must be an integer, got false"),
    (GOOD.replace("resolution: 1.0", "resolution: fine"), r"resolution must be a number, got 'fine'"),
    (GOOD.replace("resolution: 1.0", "resolution: -1"), r"resolution must be > 0, got -1"),
    (GOOD.replace("[0.0, 0.0, 0.0]", "[0.0, 0.0]"), r"origin must be a list of 3 numbers"),
    (GOOD + "mode: fancy\n", r"mode must be one of 'trinary', 'scale' or 'raw', got 'fancy'"),
    (GOOD.replace("free_thresh: 0.196\n", ""), r"missing free_thresh"),
    (GOOD.replace("origin: [0.0, 0.0, 0.0]", "origin: [0.0, 0.0, 0.0"), r"not valid YAML: line \d+"),
    ("- image\n- m.pgm\n", r"expected the keys image, resolution, origin, .*, got list"),
])
def test_bad_yaml_keys(tmp_path, keys, message):
    path = _write(tmp_path, keys)
    with pytest.raises(ValueError, match=message) as info:
        gridnav.read_ros_map(path)
    assert str(info.value).startswith(f"{path}: ") and "\n" not in str(info.value)


def test_bad_images(tmp_path):
    yaml_path = _write(tmp_path, GOOD.replace("m.pgm", "absent.pgm"))
    with pytest.raises(FileNotFoundError, match=r"m\.yaml: image: .*absent\.pgm does not exist"):
        gridnav.read_ros_map(yaml_path)
    Image.fromarray(np.full((3, 3), 254, np.uint8)).save(tmp_path / "m.bmp")
    yaml_path.write_text(GOOD.replace("m.pgm", "m.bmp"))
    with pytest.raises(ValueError, match=r"m\.yaml: image: .*m\.bmp is BMP format, expected PGM or PNG"):
        gridnav.read_ros_map(yaml_path)
    whole = (write_pgm(tmp_path / "w.pgm", np.full((40, 40), 254))).read_bytes()
    (tmp_path / "t.pgm").write_bytes(whole[:-100])
    yaml_path.write_text(GOOD.replace("m.pgm", "t.pgm"))
    with pytest.raises(ValueError, match=r"m\.yaml: image: .*t\.pgm is truncated or damaged"):
        gridnav.read_ros_map(yaml_path)
    (tmp_path / "h.pgm").write_bytes(whole[:6])
    yaml_path.write_text(GOOD.replace("m.pgm", "h.pgm"))
    with pytest.raises(ValueError, match=r"m\.yaml: image: .*h\.pgm is not a readable PGM or PNG image"):
        gridnav.read_ros_map(yaml_path)
    (tmp_path / "d.pgm").write_bytes(b"P5\n2 2\n65535\n" + bytes(8))  # 16 bits per pixel
    yaml_path.write_text(GOOD.replace("m.pgm", "d.pgm"))
    with pytest.raises(ValueError, match=r"d\.pgm has pixel mode I .*expected an 8-bit grey or colour image"):
        gridnav.read_ros_map(yaml_path)
    with pytest.raises(FileNotFoundError, match=r"nothing\.yaml: no such map YAML file"):
        gridnav.read_ros_map(tmp_path / "nothing.yaml")


def test_a_broken_map_on_the_command_line_is_one_line_and_exit_2(tmp_path, capsys):
    path = _write(tmp_path, GOOD.replace("free_thresh: 0.196", "free_thresh: 0.9"))
    assert main(["plan", "--map", str(path), "--start", "0.5,0.5", "--goal", "1.5,1.5", "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"gridnav plan: error: {path}: free_thresh: must be below occupied_thresh 0.65, got 0.9"]


def test_write_ros_map_checks_its_arguments(tmp_path):
    grid = gridnav.LogOddsGrid(gridnav.GridGeometry(2, 2))
    with pytest.raises(TypeError, match="write_ros_map: grid must be a gridnav.LogOddsGrid, got OccupancyGrid"):
        gridnav.write_ros_map(tmp_path / "m.yaml", gridnav.OccupancyGrid(gridnav.GridGeometry(2, 2)))
    with pytest.raises(ValueError, match="write_ros_map: free_thresh: must be below occupied_thresh 0.2, got 0.3"):
        gridnav.write_ros_map(tmp_path / "m.yaml", grid, occupied_thresh=0.2, free_thresh=0.3)
    with pytest.raises(ValueError, match="write_ros_map: mode must be one of"):
        gridnav.write_ros_map(tmp_path / "m.yaml", grid, mode="colour")
    assert list(tmp_path.iterdir()) == []  # nothing written before the arguments are checked

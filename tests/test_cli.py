"""The command line: files, shapes, and one-line errors with exit code 2."""

import subprocess
import sys

import numpy as np
import pytest
from importlib import resources

import gridnav
from gridnav.cli import main
from gridnav.sources.sensor import sensor_model


@pytest.fixture(scope="module")
def map_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("map")
    assert main(["map", "--out", str(out)]) == 0
    return out


def test_map_writes_every_file(map_dir):
    for i in range(1, 11):
        png = map_dir / f"map_step_{i:02d}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (map_dir / "steps.png").stat().st_size > 10_000
    assert not list(map_dir.glob(".*.tmp"))


def test_map_npz_shapes(map_dir):
    with np.load(map_dir / "map.npz") as data:
        assert data["log_odds"].shape == (10, 1000, 1000)
        assert data["log_odds"].dtype == np.float32
        assert data["poses"].shape == (10, 3)
        np.testing.assert_array_equal(data["poses"][-1], [540, 540, 315])
        assert data["log_odds"][0, 299, 249] == np.float32(0.9)


def test_extra_pose_and_mode(tmp_path):
    assert main(["map", "--out", str(tmp_path), "--extra-pose", "600,700,45", "--mode", "per-beam"]) == 0
    with np.load(tmp_path / "map.npz") as data:
        np.testing.assert_array_equal(data["poses"][-1], [600, 700, 45])
        # per-beam: the robot's own cell is freed once per beam
        assert data["log_odds"][9, 699, 599] < 12 * np.float32(-0.7)


@pytest.mark.parametrize(
    "pose, message",
    [
        ("300,300,0", "occupied"),
        ("1200,5,0", "outside"),
        ("nan,5,0", "finite"),
        ("1,2", "X,Y,HEADING"),
        ("a,b,c", "numbers"),
    ],
)
def test_bad_extra_pose(tmp_path, capsys, pose, message):
    out = tmp_path / "out"
    assert main(["map", "--out", str(out), "--extra-pose", pose]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("gridnav map: error:") and message in err[0]
    assert not out.exists()


def test_bad_scenario_files(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[world]\nwidth = 10\nheight = 10\nresolution = -1\n")
    assert main(["map", "--scenario", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "bad.toml" in capsys.readouterr().err
    bad.write_text("not toml [")
    assert main(["map", "--scenario", str(bad), "--out", str(tmp_path / "o")]) == 2
    assert "TOML" in capsys.readouterr().err
    assert main(["map", "--scenario", str(tmp_path / "missing.toml"), "--out", str(tmp_path / "o")]) == 2
    assert not (tmp_path / "o").exists()


def test_scenario_with_probability_model(tmp_path):
    text = resources.files("gridnav").joinpath("data", "canonical.toml").read_text()
    text = text.replace("l_occ = 0.9\nl_free = -0.7", "p_hit_given_occupied = 0.8\np_hit_given_free = 0.3")
    path = tmp_path / "prob.toml"
    path.write_text(text)
    model = sensor_model(gridnav.load_scenario(path).sensor_model)
    assert model.l_occ == pytest.approx(np.log(0.8 / 0.3), rel=1e-6)
    assert model.l_free == pytest.approx(-np.log(0.7 / 0.2), rel=1e-6)
    path.write_text(text.replace("[210, 300, 90]", "[300, 300, 90]"))
    with pytest.raises(ValueError, match=r"mapping.poses\[0\].*occupied"):
        gridnav.check_scenario(gridnav.load_scenario(path))


def test_python_dash_m(tmp_path):
    r = subprocess.run([sys.executable, "-m", "gridnav", "map", "--out", str(tmp_path), "--extra-pose", "5000,1,1"],
                       capture_output=True, text=True)
    assert r.returncode == 2
    assert r.stderr.strip().startswith("gridnav map: error:")

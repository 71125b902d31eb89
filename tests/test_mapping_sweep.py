"""gridnav sweep: CARMEN logs x resolutions x modes, in this process and on a real local dask cluster
of two workers (the same grids, bit for bit), the files of each run, and one-line errors."""

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from gridnav.cli import main
from gridnav.config import CarmenMappingConfig
from gridnav.formats.saved_map import load_saved_map
from gridnav.pipelines.carmen_mapping import map_carmen_log

DATA = Path(__file__).resolve().parent.parent / "data" / "carmen"
LOGS = [DATA / "intel-corrected.log.gz", DATA / "aces-corrected.log.gz"]
ARGS = ["--resolutions", "0.2,0.4", "--modes", "per-scan,per-beam"]
NAMES = [f"{log}_{r}m_{m}" for log in ("intel-corrected", "aces-corrected") for r in ("0.2", "0.4")
         for m in ("per-scan", "per-beam")]


def sweep(out: Path, *where: str) -> int:
    return main(["sweep", *map(str, LOGS), "--out", str(out), *ARGS, *where])


@pytest.fixture(scope="module")
def serial(tmp_path_factory):
    out = tmp_path_factory.mktemp("serial") / "out"
    assert sweep(out, "--serial") == 0
    return out


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    out = tmp_path_factory.mktemp("cluster") / "out"
    assert sweep(out, "--workers", "2") == 0
    return out


def rows(out: Path) -> list[dict]:
    with (out / "runs.csv").open() as f:
        return [{k: v for k, v in r.items() if k != "elapsed_s"} for r in csv.DictReader(f)]


def test_every_log_resolution_and_mode_is_a_map_of_gridnav_carmen(serial):
    assert [f"{Path(r['log']).name.removesuffix('.log.gz')}_{r['resolution']}m_{r['mode']}" for r in rows(serial)] == NAMES
    for name in NAMES:
        assert sorted(p.name for p in (serial / name).iterdir()) == ["map.npz", "map.pgm", "map.png", "map.yaml"]
    # One run against gridnav carmen's own pipeline: the same grid, bit for bit.
    direct = map_carmen_log(LOGS[0], CarmenMappingConfig(resolution=0.4, mode="per-beam"))
    swept = load_saved_map(serial / "intel-corrected_0.4m_per-beam" / "map.npz")
    np.testing.assert_array_equal(swept.grid.log_odds, direct.grid.log_odds)
    assert swept.geometry.origin == direct.grid.geometry.origin
    row = next(r for r in rows(serial) if r["resolution"] == "0.4" and r["mode"] == "per-beam"
               and r["log"].startswith("intel"))
    known = direct.grid.known_mask()
    assert int(row["occupied_cells"]) == np.count_nonzero(known & (direct.grid.log_odds > 0))
    assert int(row["unknown_cells"]) == known.size - np.count_nonzero(known)


def test_a_local_cluster_maps_the_same_grids(serial, cluster):
    assert rows(cluster) == rows(serial)
    for name in NAMES:
        a, b = load_saved_map(serial / name / "map.npz"), load_saved_map(cluster / name / "map.npz")
        np.testing.assert_array_equal(a.grid.log_odds, b.grid.log_odds)
    manifest = json.loads((cluster / "sweep.json").read_text())
    assert manifest["where"] == "on a local cluster of 2 workers" and manifest["done"] == len(NAMES)


def test_a_second_run_resumes_every_map_from_the_journal(serial, capfd):
    capfd.readouterr()
    assert sweep(serial, "--serial") == 0
    manifest = json.loads((serial / "sweep.json").read_text())
    assert sorted(manifest["resumed"]) == sorted(NAMES)


@pytest.mark.parametrize("args, message", [
    (["--modes", "per-scan,per-scna"], "--modes: unknown mode 'per-scna' (did you mean per-scan?)"),
    (["--resolutions", "0.1,x"], "--resolutions: expected numbers"),
    (["--resolutions", "0.1,0.1"], "--resolutions"),
    (["--resolutions", "0"], "--resolutions"),
    (["--max-range", "-1"], "--max-range"),
    (["--workers", "0"], "--workers: must be at least 1, got 0"),
])
def test_a_bad_option_is_one_line_and_exit_2_before_any_work(tmp_path, capfd, args, message):
    out = tmp_path / "out"
    assert main(["sweep", str(LOGS[0]), "--out", str(out), *args]) == 2
    err = capfd.readouterr().err
    assert err.count("\n") == 1 and err.startswith("gridnav sweep: error: ") and message in err, err
    assert not out.exists()


def test_a_missing_log_is_one_line(tmp_path, capfd):
    assert main(["sweep", str(tmp_path / "none.log"), "--out", str(tmp_path / "out")]) == 2
    err = capfd.readouterr().err
    assert err.count("\n") == 1 and err.startswith("gridnav sweep: error: ") and "none.log: no such log file" in err

"""gridnav movingai in this process (--serial): the files, what they say about the runs, the choice
of queries, and the one-line errors that come before any work."""

import csv
import json
import math
import statistics
from pathlib import Path

import numpy as np
import pytest

from gridnav import _core
from gridnav.cli import main
from gridnav.pipelines.movingai_runs import chosen_queries

DATA = Path(__file__).resolve().parent.parent / "data" / "movingai"
PLANNERS = ["rrt", "rrt-connect", "rrt-star"]


@pytest.fixture(scope="module")
def den_sweep(tmp_path_factory):
    out = tmp_path_factory.mktemp("den")
    code = main(["movingai", str(DATA / "den312d.map"), str(DATA / "den312d.map.scen"), "--out", str(out),
                 "--serial", "--planners", ",".join(PLANNERS), "--seeds", "2", "--max-iterations", "4000"])
    assert code == 0
    with (out / "runs.csv").open() as f:
        rows = list(csv.DictReader(f))
    return out, rows


def test_every_query_planner_and_seed_is_a_row(den_sweep):
    out, rows = den_sweep
    assert [(r["query"], r["planner"], r["seed"]) for r in rows] == [
        (str(q), p, str(s)) for q in (0, 1) for p in PLANNERS for s in (1, 2)]
    scen = _core.read_movingai_scenario(DATA / "den312d.map.scen")
    for r in rows:
        q = scen[int(r["query"])]
        assert r["map"] == "den312d.map" and int(r["bucket"]) == q.bucket
        assert float(r["octile_optimum"]) == q.octile_length
        assert r["success"] == "True"


def test_no_planner_beats_the_any_angle_optimum_but_it_may_beat_the_octile_one(den_sweep):
    _, rows = den_sweep
    grid = _core.read_movingai_map(DATA / "den312d.map")
    scen = _core.read_movingai_scenario(DATA / "den312d.map.scen")
    for r in rows:
        q = scen[int(r["query"])]
        optimum = _core.any_angle_optimum(grid, q.start, q.goal).length
        assert float(r["any_angle_optimum"]) == pytest.approx(optimum, rel=1e-12)
        assert optimum < q.octile_length  # den312d's corridors are not all at multiples of 45 degrees
        length = float(r["path_length"])
        assert length >= optimum * (1 - 1e-9)
        assert float(r["length_over_any_angle"]) == pytest.approx(length / optimum)
        assert float(r["length_over_octile"]) == pytest.approx(length / q.octile_length)
    assert min(float(r["length_over_octile"]) for r in rows if r["planner"] == "rrt-star") < 1


def test_paths_join_start_and_goal_and_have_the_reported_length(den_sweep):
    out, rows = den_sweep
    paths = json.loads((out / "paths.json").read_text())
    assert [(p["query"], p["planner"], p["seed"]) for p in paths] == [
        (int(r["query"]), r["planner"], int(r["seed"])) for r in rows]
    for p, r in zip(paths, rows):
        path = np.array(p["path"])
        np.testing.assert_array_equal(path[0], p["start"])
        np.testing.assert_array_equal(path[-1], p["goal"])
        assert np.sum(np.hypot(*np.diff(path, axis=0).T)) == pytest.approx(float(r["path_length"]), rel=1e-9)


def test_the_summary_is_the_medians_of_the_rows(den_sweep):
    out, rows = den_sweep
    summary = json.loads((out / "summary.json").read_text())
    assert [s["planner"] for s in summary] == PLANNERS
    for s in summary:
        mine = [r for r in rows if r["planner"] == s["planner"]]
        assert s["runs"] == len(mine) == 4 and s["success_rate"] == 1.0
        for key, column in (("median_length_over_octile", "length_over_octile"),
                            ("median_length_over_any_angle", "length_over_any_angle"),
                            ("median_time_to_first_solution_s", "time_to_first_solution_s"),
                            ("median_final_time_s", "final_time_s")):
            assert s[key] == pytest.approx(statistics.median(float(r[column]) for r in mine), rel=1e-12)
    table = (out / "summary.md").read_text()
    assert "| RRT* | 4 | 100 % |" in table


def test_the_sweep_file_and_the_picture(den_sweep):
    out, _ = den_sweep
    sweep = json.loads((out / "sweep.json").read_text())
    assert (sweep["tasks"], sweep["done"], sweep["runs"]) == (2 + 12, 14, 12)
    assert sweep["where"] == "in this process" and sweep["resumed"] == [] and sweep["retried"] == {}
    assert (out / "plan.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (out.parent / f"{out.name}.journal" / "optimum_den312d.map_q0.json").is_file()
    assert sorted(p.name for p in (out / "ompl").iterdir()) == ["den312d_q0.log", "den312d_q1.log"]


class Line:
    def __init__(self, bucket):
        self.bucket = bucket


def test_queries_are_spread_over_the_buckets():
    lines = [Line(b) for b in (3, 0, 1, 4, 2, 0, 4)]  # sorted by bucket: 1, 5, 2, 4, 0, 3, 6
    assert chosen_queries(lines, None) == list(range(7))
    assert chosen_queries(lines, 1) == [1]
    assert chosen_queries(lines, 2) == [1, 6]
    assert chosen_queries(lines, 3) == [1, 4, 6]
    assert chosen_queries(lines, 7) == list(range(7))
    with pytest.raises(ValueError, match="queries: 8 asked for, the scenario has 7"):
        chosen_queries(lines, 8)


@pytest.mark.parametrize("args, message", [
    (["--queries", "x"], "--queries: expected a count or 'all', got 'x'"),
    (["--queries", "3"], "queries: 3 asked for, the scenario has 2"),
    (["--queries", "0"], "--queries"),
    (["--planners", "rrt,rtt"], "--planners: unknown planner 'rtt' (did you mean rrt?)"),
    (["--planners", "rrt,rrt"], "--planners"),
    (["--seeds", "0"], "--seeds"),
    (["--time-limit", "-1"], "--time-limit"),
    (["--step", "0"], "--step"),
    (["--workers", "0"], "--workers: must be at least 1, got 0"),
])
def test_a_bad_option_is_one_line_and_exit_2_before_any_work(tmp_path, capfd, args, message):
    out = tmp_path / "out"
    code = main(["movingai", str(DATA / "arena.map"), str(DATA / "arena.map.scen"), "--out", str(out), *args])
    err = capfd.readouterr().err
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("gridnav movingai: error: ") and message in err
    assert not out.exists()


def test_bad_files_are_one_line_and_exit_2(tmp_path, capfd):
    cases = [
        ([str(tmp_path / "none.map"), str(DATA / "arena.map.scen")], "none.map"),
        ([str(DATA / "den312d.map"), str(DATA / "arena.map.scen")], "query 0 is for a 49 x 49 map"),
    ]
    for args, message in cases:
        if "--out" not in args:
            args = [*args, "--out", str(tmp_path / "out")]
        assert main(["movingai", *args]) == 2
        err = capfd.readouterr().err
        assert err.count("\n") == 1 and err.startswith("gridnav movingai: error: ") and message in err, err
    assert not (tmp_path / "out").exists()
    (tmp_path / "file").write_text("x")  # gridnav's main refuses it, as for every command
    assert main(["movingai", str(DATA / "arena.map"), str(DATA / "arena.map.scen"), "--out", str(tmp_path / "file")]) == 2
    err = capfd.readouterr().err
    assert err.count("\n") == 1 and "--out" in err and "is a file" in err


def test_serial_and_a_cluster_are_exclusive(tmp_path, capfd):
    code = main(["movingai", str(DATA / "arena.map"), str(DATA / "arena.map.scen"), "--out", str(tmp_path),
                 "--serial", "--workers", "2"])
    err = capfd.readouterr().err
    assert code == 2 and err.count("\n") == 1 and "not allowed with argument" in err


def test_unsolved_runs_are_rows_without_a_length(tmp_path):
    code = main(["movingai", str(DATA / "den312d.map"), str(DATA / "den312d.map.scen"), "--out", str(tmp_path),
                 "--serial", "--queries", "1", "--planners", "rrt", "--seeds", "1", "--max-iterations", "5"])
    assert code == 0
    with (tmp_path / "runs.csv").open() as f:
        (row,) = list(csv.DictReader(f))
    assert row["success"] == "False" and row["path_length"] == "" and row["stop_reason"] == "iteration_budget"
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary[0]["success_rate"] == 0.0 and summary[0]["median_length_over_octile"] is None
    assert math.isfinite(summary[0]["median_final_time_s"])

"""Threads and processes: mapping and planning in parallel threads give the serial results bit for
bit, two threads updating one LogOddsGrid are refused, the same seed writes the same plan files in
two processes, and every planner ends within its time budget."""

import json
import math
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import gridnav
from gridnav import _core
from gridnav.config import POINT_PLANNERS as PLANNERS  # the pose planners: tests/test_pose_planning.py

START = (70.0, 422.0)
GOAL = (658.0, 435.0)
ORIGIN = (0.5, 0.5)
MAX_RANGE = 30.0
BUSY = "LogOddsGrid is being updated by another thread"


def in_threads(jobs):
    """Run every job (a callable) in its own thread, all released together by a barrier so that their
    C++ calls overlap; returns their results in order and re-raises the first exception."""
    barrier = threading.Barrier(len(jobs))
    results, errors = [None] * len(jobs), []

    def work(i):
        barrier.wait()
        try:
            results[i] = jobs[i]()
        except BaseException as exc:  # noqa: BLE001 - handed to the main thread
            errors.append(exc)

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(jobs))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if errors:
        raise errors[0]
    return results


def random_scans(world, rng, scans, beams=90):
    """Simulated scans from free points of `world` (origins (S, 2), angles (S, B), ranges (S, B))."""
    g = world.geometry
    fan = _core.BeamFan(beams, 360.0 / beams, MAX_RANGE)
    poses = []
    while len(poses) < scans:
        x, y = g.origin[0] + rng.uniform(0, g.width), g.origin[1] + rng.uniform(0, g.height)
        if world.is_free_point(x, y):
            poses.append((x, y, rng.uniform(0, 360)))
    poses = np.array(poses)
    angles = np.stack([fan.angles_deg(h) for h in poses[:, 2]])
    return poses[:, :2].copy(), angles, fan.simulate_many(world, poses)


def insert_until_accepted(grid, model, batch):
    """insert_scans, retried while the grid is refused: the other thread's brief call may hold it
    when this one starts (a refused call writes nothing)."""
    while True:
        try:
            return _core.insert_scans(grid, model, *batch, MAX_RANGE)
        except RuntimeError:
            pass


@pytest.fixture(scope="module")
def world(canonical):
    return gridnav.build_world(canonical.world)


# --- the long calls release the GIL ---


SWITCH_S = 0.25


def releases_the_gil(call, scales=range(10)):
    """Whether a Python thread runs while ``call(k)`` (a C++ call whose work grows with 2**k) runs.

    A counter thread increments a number every half millisecond, sleeping (GIL released) between.
    With the interpreter's switch interval raised to SWITCH_S, a call that holds the GIL for less
    than that cannot be interrupted, so the counter advances during it only if the call released the
    GIL. The size doubles until the counter moves (a call too short for the other thread to be woken,
    on a loaded machine) or a call lasts SWITCH_S / 2 without it moving (held: larger calls could be
    interrupted by the switch interval itself)."""
    counter, stop = [0], threading.Event()

    def count():
        while not stop.is_set():
            counter[0] += 1
            time.sleep(0.0005)

    old_switch = sys.getswitchinterval()
    sys.setswitchinterval(SWITCH_S)
    thread = threading.Thread(target=count)
    thread.start()
    try:
        for k in scales:
            time.sleep(0.002)  # let the counter take the GIL and give it back: a forced switch is SWITCH_S away
            before, started = counter[0], time.perf_counter()
            call(k)
            if counter[0] != before:
                return True
            if time.perf_counter() - started > SWITCH_S / 2:
                return False
        return False
    finally:
        stop.set()
        thread.join()
        sys.setswitchinterval(old_switch)


def movingai_map(tmp_path, side):
    path = tmp_path / f"open_{side}.map"
    rows = "\n".join(("." * (side - 1) + "@") for _ in range(side))
    path.write_text(f"type octile\nheight {side}\nwidth {side}\nmap\n{rows}\n")
    return path


def test_every_long_call_releases_the_gil(world, tmp_path):
    rng = np.random.default_rng(8)
    origins, angles, ranges = random_scans(world, rng, scans=100)
    fan = _core.BeamFan(angles.shape[1], 360.0 / angles.shape[1], MAX_RANGE)
    poses = np.column_stack([origins, rng.uniform(0, 360, len(origins))])
    mapped = _core.LogOddsGrid(world.geometry)
    _core.insert_scans(mapped, _core.SensorModel(), origins, angles, ranges, MAX_RANGE)
    big_map = movingai_map(tmp_path, 512)
    tiled = lambda k, a: np.tile(a, (2**k, 1))  # noqa: E731
    calls = {
        "insert_scans": lambda k: _core.insert_scans(_core.LogOddsGrid(world.geometry), _core.SensorModel(),
                                                     tiled(k, origins), tiled(k, angles), tiled(k, ranges), MAX_RANGE),
        "ScanInserter.insert_scans": lambda k: _core.ScanInserter(_core.SensorModel()).insert_scans(
            _core.LogOddsGrid(world.geometry), tiled(k, origins), tiled(k, angles), tiled(k, ranges), MAX_RANGE),
        "BeamFan.simulate_many": lambda k: fan.simulate_many(world, tiled(k, poses)),
        "Planner.plan": lambda k: gridnav.Planner(world, planner="rrt-star", seed=1, max_iterations=500 * 2**k,
                                                        time_limit=math.inf).plan(START, GOAL),
        "any_angle_optimum": lambda k: [_core.any_angle_optimum(world, START, GOAL) for _ in range(2**k)][-1],
        "distance_transform": lambda k: [_core.distance_transform(world) for _ in range(2**k)][-1],
        "inflate_obstacles": lambda k: _core.inflate_obstacles(world, 0.5 * 2**k),
        "OccupancyGrid.from_log_odds": lambda k: [_core.OccupancyGrid.from_log_odds(mapped) for _ in range(2**k)][-1],
        "LogOddsGrid.probabilities": lambda k: [mapped.probabilities() for _ in range(2**k)][-1],
        "read_movingai_map": lambda k: [_core.read_movingai_map(big_map) for _ in range(2**k)][-1],
    }
    held = [name for name, call in calls.items() if not releases_the_gil(call)]
    assert held == []


def test_a_call_that_holds_the_gil_is_detected(world):
    """The check above can fail: segment_is_free holds the GIL (it is short), and the counter never
    moves during it, at any size up to SWITCH_S / 2."""
    assert not releases_the_gil(lambda k: [_core.segment_is_free(world, START, GOAL) for _ in range(2**k)])


# --- separate grids and planners in threads: the serial results ---


def test_mapping_in_threads_gives_the_serial_maps(canonical, world):
    rng = np.random.default_rng(11)
    batches = [random_scans(world, rng, scans=150) for _ in range(4)]

    def insert(batch):
        grid = _core.LogOddsGrid(world.geometry)
        _core.ScanInserter(_core.SensorModel(), "per-scan").insert_scans(grid, *batch, MAX_RANGE)
        return grid.log_odds.copy()

    serial = [insert(b) for b in batches]
    parallel = in_threads([lambda b=b: insert(b) for b in batches])
    for s, p in zip(serial, parallel):
        assert s.tobytes() == p.tobytes()
        assert np.count_nonzero(s) > 1000  # the scans did map something
    # The whole pipeline too: the canonical scenario mapped in two threads at once.
    reference = gridnav.run_mapping(canonical, snapshot_every=0).log_odds[-1]
    for run in in_threads([lambda: gridnav.run_mapping(canonical, snapshot_every=0)] * 2):
        assert run.log_odds[-1].tobytes() == reference.tobytes()


def test_planning_in_threads_gives_the_serial_paths_and_trees(world):
    queries = [(planner, seed) for planner in PLANNERS for seed in (1, 2)]

    def plan(planner, seed):
        r = gridnav.Planner(world, planner=planner, seed=seed, max_iterations=1500,
                               time_limit=math.inf).plan(START, GOAL)
        trees = [t for t in (r.tree, r.goal_tree) if t is not None]
        return [r.status, r.iterations, r.path.tobytes()] + [getattr(t, a).tobytes() for t in trees
                                                             for a in ("nodes", "parents", "costs")]

    serial = [plan(*q) for q in queries]
    parallel = in_threads([lambda q=q: plan(*q) for q in queries])
    assert parallel == serial
    assert all(s[0] == "solved" for s in serial)


# --- one grid, two threads: refused, never raced ---


def test_a_second_insertion_into_a_grid_being_updated_raises_and_writes_nothing(world):
    """Thread A inserts a long batch into the grid; the main thread meanwhile keeps inserting an empty
    batch (which would change nothing) into the same grid until A ends. At least one of those must
    be refused while A holds the grid (A itself retries should a probe hold the grid as it starts).
    Should A end before the main thread ever ran (a starved machine), the batch is doubled and the
    round repeated, so the test cannot flake on timing."""
    rng = np.random.default_rng(3)
    origins, angles, ranges = random_scans(world, rng, scans=200)
    empty = (np.zeros((0, 2)), np.zeros((0, angles.shape[1])), np.zeros((0, angles.shape[1])))
    model = _core.SensorModel()
    for repeat in range(6):
        batch = tuple(np.tile(a, (2**repeat, 1)) for a in (origins, angles, ranges))
        reference = _core.LogOddsGrid(world.geometry)
        _core.insert_scans(reference, model, *batch, MAX_RANGE)
        grid = _core.LogOddsGrid(world.geometry)
        thread = threading.Thread(target=insert_until_accepted, args=(grid, model, batch))
        refusals = []
        thread.start()
        while thread.is_alive():
            try:
                _core.insert_scans(grid, model, *empty, MAX_RANGE)
            except RuntimeError as exc:
                refusals.append(str(exc))
        thread.join()
        # A's insertion is whole, and nothing else wrote: the grid is the serial result exactly.
        assert grid.log_odds.tobytes() == reference.log_odds.tobytes()
        if refusals:
            break
    assert refusals and set(refusals) == {BUSY}


def test_reads_during_an_update_raise_and_reads_share_a_grid(world):
    rng = np.random.default_rng(4)
    origins, angles, ranges = random_scans(world, rng, scans=200)
    model = _core.SensorModel()
    refusals = []
    for repeat in range(6):
        batch = tuple(np.tile(a, (2**repeat, 1)) for a in (origins, angles, ranges))
        grid = _core.LogOddsGrid(world.geometry)
        thread = threading.Thread(target=insert_until_accepted, args=(grid, model, batch))
        thread.start()
        while thread.is_alive():
            try:
                grid.probabilities()
            except RuntimeError as exc:
                refusals.append(str(exc))
        thread.join()
        if refusals:
            break
    assert refusals and set(refusals) == {BUSY}
    # Any number of reads at once: none refuses another, and each sees the same grid.
    expected = grid.probabilities().tobytes()
    reads = in_threads([lambda: [grid.probabilities().tobytes() for _ in range(20)]] * 4)
    assert all(r == expected for thread_reads in reads for r in thread_reads)
    # Once the update is over the grid takes updates again.
    grid.set_log_odds(0, 0, 1.5)
    assert grid.get_log_odds(0, 0) == 1.5


# --- the same seed, the same files, in two processes ---

# The keys of plan.json that are wall-clock times (see gridnav.io.planning_files.plan_summary); the
# improvements' "time_s" likewise. Every other key, and plan.png, must be the same bytes.
TIMING_KEYS = {"time_to_first_solution_s", "elapsed_s", "setup_s", "shortcut_time_s"}


def plan_lines(path):
    """plan.json's lines (one top-level key a line) without the timings, each as written."""
    lines = {}
    for line in path.read_text().splitlines()[1:-1]:
        key = json.loads("{" + line.rstrip(",") + "}")
        (name, value), = key.items()
        if name in TIMING_KEYS:
            continue
        if name == "improvements":
            line = json.dumps([{k: v for k, v in i.items() if k != "time_s"} for i in value])
        lines[name] = line
    return lines


@pytest.mark.parametrize("options", [
    ["--planner", "rrt-connect", "--seed", "5"],
    ["--planner", "informed-rrt-star", "--seed", "9", "--shortcut", "--on", "map"],
], ids=["rrt-connect-world", "informed-rrt-star-map-shortcut"])
def test_the_same_seed_writes_the_same_plan_in_two_processes(tmp_path, options):
    runs = []
    for hash_seed in ("1", "2"):  # different string hashing, in case anything ordered by it
        out = tmp_path / f"run{hash_seed}"
        env = dict(os.environ, PYTHONHASHSEED=hash_seed)
        subprocess.run([sys.executable, "-m", "gridnav", "plan", "--out", str(out), *options,
                        "--max-iterations", "2000", "--time-limit", "inf"],
                       check=True, env=env, capture_output=True, cwd=tmp_path)
        runs.append(out)
    a, b = (plan_lines(r / "plan.json") for r in runs)
    assert a == b
    assert {"path", "tree_size", "iterations", "improvements"} <= set(a)
    assert json.loads(a["path"].split(":", 1)[1].rstrip(","))  # a path was found
    assert (runs[0] / "plan.png").read_bytes() == (runs[1] / "plan.png").read_bytes()


# --- every planner ends within its time budget ---

TIME_LIMIT = 0.3
# A bound on the deadline, not a speed test: generous, so that a shared or instrumented (make
# sanitize) machine cannot make it flake; a planner ignoring its budget would run for minutes.
MARGIN = 5.0


def enclosed_goal(world):
    grid = _core.OccupancyGrid.from_array(world.cells, 1.0, ORIGIN)
    for box in ((640, 420, 680, 420), (640, 450, 680, 450), (640, 420, 640, 450), (680, 420, 680, 450)):
        grid.add_rectangle(*box)
    return grid


@pytest.mark.parametrize("planner", PLANNERS)
@pytest.mark.parametrize("reachable", [True, False], ids=["path", "goal-enclosed"])
def test_every_planner_ends_within_its_time_budget(world, planner, reachable):
    grid = world if reachable else enclosed_goal(world)
    p = gridnav.Planner(grid, planner=planner, seed=1, max_iterations=10**12, time_limit=TIME_LIMIT,
                           keep_running=planner != "any-angle")
    started = time.perf_counter()
    r = p.plan(START, GOAL)
    wall = time.perf_counter() - started
    assert wall <= TIME_LIMIT + MARGIN
    assert r.elapsed_s <= wall
    assert r.solved == reachable
    if planner != "any-angle":  # the exact optimum has no budget: its search is complete
        assert r.stop_reason == "time_limit"
        assert r.iterations < 10**12

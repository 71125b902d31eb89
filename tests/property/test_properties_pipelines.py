"""The package's front doors over generated input: scenario files (parsed, checked, mapped and
planned), the planner settings, maps read back and planned on, map_server files written and read,
the length through unknown cells, CARMEN grid sizing and ROS bags built from generated messages."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from hypothesis import event, given, settings
from hypothesis import strategies as st

import gridnav
from counting import INPUT_ERRORS, tried
from independent_geometry import path_is_collision_free
from strategies import any_float, finite_float, geometries, not_a_number
from test_properties_mapping import check_invariants

READ_ERRORS = (*INPUT_ERRORS, OSError)


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return {math.inf: "inf", -math.inf: "-inf"}.get(v, "nan" if math.isnan(v) else repr(v))
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    return str(v)


def toml_text(tables: dict) -> str:
    lines = []
    for name, table in tables.items():
        lines.append(f"[{name}]")
        lines += [f"{k} = {toml_value(v)}" for k, v in table.items() if not isinstance(v, list) or k != "obstacles"]
        for box in table.get("obstacles", []) if name == "world" else []:
            lines.append("[[world.obstacles]]")
            lines += [f"{k} = {toml_value(v)}" for k, v in box.items()]
    return "\n".join(lines) + "\n"


size = st.one_of(st.integers(1, 40), st.integers(-3, 0), st.integers(2**31 - 2, 2**33), st.sampled_from([10**6]))
number = st.one_of(st.floats(-5, 60), any_float)


@st.composite
def scenario_tables(draw):
    valid = draw(st.booleans())

    def choose(good, bad):  # a strategy: only good values for a valid scenario
        return good if valid else st.one_of(good, bad)

    def pick(good, bad):
        return draw(choose(good, bad))
    w = pick(st.integers(4, 40), size)
    h = pick(st.integers(4, 40), size)
    res = pick(st.sampled_from([0.5, 1.0, 2.0]), number)
    side = min(abs(w) if isinstance(w, int) else 40, 40) * (res if isinstance(res, float) and math.isfinite(res) and res > 0 else 1)
    coordinate = st.floats(0.0, max(side - 0.01, 0.0))
    pose = st.tuples(choose(coordinate, number), choose(coordinate, number), choose(st.floats(-360, 360), number))
    world = {"width": w, "height": h, "resolution": res, "origin": [0.0, 0.0],
             "obstacles": [{"x_min": a, "y_min": b, "x_max": a + pick(st.floats(0, 10), number),
                            "y_max": b + pick(st.floats(0, 10), number)}
                           for a, b in draw(st.lists(st.tuples(coordinate, coordinate), max_size=3))]}
    sensor = {"beams": pick(st.integers(1, 15), st.integers(-2, 2**40)), "step_deg": pick(st.floats(-30, 30), number),
              "max_range": pick(st.floats(0.5, 30), number)}
    model = {"l_occ": pick(st.floats(0.1, 3), number), "l_free": pick(st.floats(-3, -0.1), number)}
    mapping = {"mode": pick(st.sampled_from(["per-scan", "per-beam"]), st.text(max_size=6)),
               "poses": draw(st.lists(pose, min_size=0 if not valid else 1, max_size=4)),
               "snapshot_every": pick(st.integers(0, 3), st.integers(-3, 10**12))}
    planning = {"start": list(draw(pose)[:2]), "goal": list(draw(pose)[:2]),
                "planner": pick(st.sampled_from(["rrt", "rrt-connect", "any-angle"]), st.text(max_size=6)),
                "max_iterations": pick(st.integers(1, 500), st.integers(-2, 2**70)), "step": pick(st.floats(0.5, 5), number),
                "goal_radius": pick(st.floats(0, 3), number), "time_limit": 5.0}
    return valid, {"world": world, "sensor": sensor, "sensor_model": model, "mapping": mapping, "planning": planning}


@settings(max_examples=250)
@given(tables=scenario_tables(), limit=st.sampled_from([None, 10**5]))
def test_scenarios_map_and_plan_within_their_invariants_or_are_refused(tables, limit):
    tried()
    _, data = tables
    gridnav.set_memory_limit(limit)
    try:
        scenario = gridnav.parse_scenario(toml_text(data), "generated.toml")
        run = gridnav.run_mapping(scenario)
    except INPUT_ERRORS as exc:
        assert str(exc), "an error without a message"
        event("refused")
        return
    event("mapped")
    poses = run.poses
    assert len(run.steps) == len(run.log_odds) and run.steps[-1] == len(poses)
    check_invariants(run.grid, poses[:, :2], scenario.sensor.max_range)
    try:
        planned = gridnav.run_planning(scenario)
    except INPUT_ERRORS as exc:
        assert any(k in str(exc) for k in ("start", "goal", "of memory; the limit is")), str(exc)
        return
    r = planned.result
    if r.solved:
        g = planned.geometry
        assert path_is_collision_free(r.path, planned.inflated, g.origin, g.resolution)


@settings(max_examples=300)
@given(options=st.dictionaries(
    st.sampled_from(["planner", "nearest", "step", "goal_bias", "goal_radius", "max_iterations", "time_limit",
                     "keep_running", "gamma", "robot_radius", "seed", "shortcut", "stepp"]),
    st.one_of(any_float, st.integers(-(2**70), 2**70), not_a_number, st.booleans(),
              st.sampled_from(["rrt", "rrt-star", "linear", "1.5", "inf"])), max_size=4))
def test_planner_settings_are_validated_by_name(options):
    tried()
    try:
        settings_ = gridnav.PlannerSettings(**options)
    except INPUT_ERRORS as exc:
        assert any(k in str(exc) for k in options), str(exc)
        return
    core = settings_.core_options()
    assert core["step"] > 0 and 0 <= core["goal_bias"] <= 1 and core["max_iterations"] >= 1


@settings(max_examples=150)
@given(g=geometries(16), data=st.data())
def test_the_length_through_unknown_cells_is_between_zero_and_the_path_length(g, data):
    tried()
    grid = gridnav.LogOddsGrid(g)
    known = np.array(data.draw(st.lists(st.booleans(), min_size=g.width * g.height, max_size=g.width * g.height)))
    grid.log_odds[...] = np.where(known.reshape(g.shape), np.float32(-1.0), np.float32(0.0))
    span = st.floats(-1.0, 1.0)
    points = [(g.origin[0] + (0.5 + 0.6 * data.draw(span)) * g.width * g.resolution,
               g.origin[1] + (0.5 + 0.6 * data.draw(span)) * g.height * g.resolution)
              for _ in range(data.draw(st.integers(0, 5)))]
    path = np.array(points, dtype=np.float64).reshape(-1, 2)
    length = float(np.hypot(*np.diff(path, axis=0).T).sum()) if len(path) > 1 else 0.0
    try:
        unknown = gridnav.unknown_length(grid, path)
    except INPUT_ERRORS as exc:
        assert "unknown_length: path[" in str(exc)
        assert not all(g.contains_point(x, y) for x, y in points)
        return
    assert -1e-9 <= unknown <= length * (1 + 1e-9) + 1e-9
    if known.all():
        assert unknown == 0.0


@settings(max_examples=150)
@given(g=geometries(12), occupied=any_float, free=any_float, mode=st.one_of(st.sampled_from(["trinary", "scale", "raw"]),
                                                                           st.text(max_size=5)),
       yaw=st.one_of(st.just(0.0), any_float), data=st.data())
def test_written_ros_maps_read_back_or_the_arguments_are_refused(g, occupied, free, mode, yaw, data, tmp_path_factory):
    tried()
    grid = gridnav.LogOddsGrid(g)
    values = data.draw(st.lists(st.floats(-10, 10, width=32), min_size=g.width * g.height, max_size=g.width * g.height))
    grid.log_odds[...] = np.array(values, dtype=np.float32).reshape(g.shape)
    path = tmp_path_factory.getbasetemp() / "written" / "map.yaml"
    path.parent.mkdir(exist_ok=True)
    try:
        gridnav.write_ros_map(path, grid, occupied, free, mode, yaw)
    except INPUT_ERRORS as exc:
        assert any(k in str(exc) for k in ("occupied_thresh", "free_thresh", "mode", "yaw", "origin")), str(exc)
        return
    loaded = gridnav.read_ros_map(path)
    assert loaded.grid.geometry.shape == g.shape and loaded.yaw == yaw
    p = loaded.grid.probabilities()
    assert np.all((p >= 0) & (p <= 1))
    if mode == "trinary":  # the classes survive: occupied above the threshold, free below
        mine = grid.probabilities()
        back = loaded.grid.probabilities()
        assert np.all(back[mine > occupied] > occupied)
        assert np.all(back[mine < free] < free)


@settings(max_examples=150)
@given(g=geometries(16), data=st.data())
def test_loaded_maps_plan_free_paths_or_refuse_the_query(g, data, tmp_path_factory):
    tried()
    grid = gridnav.LogOddsGrid(g)
    values = data.draw(st.lists(st.sampled_from([-2.0, -2.0, -2.0, 0.0, 3.0]), min_size=g.width * g.height,
                                max_size=g.width * g.height))
    grid.log_odds[...] = np.array(values, dtype=np.float32).reshape(g.shape)
    path = gridnav.save_map(tmp_path_factory.getbasetemp() / "plan_on.npz", grid, None, "metric")
    loaded = gridnav.load_map(path)
    point = st.tuples(st.floats(g.origin[0] - 1, g.origin[0] + g.width * g.resolution + 1),
                      st.floats(g.origin[1] - 1, g.origin[1] + g.height * g.resolution + 1))
    start, goal = data.draw(point), data.draw(st.one_of(point, st.tuples(any_float, any_float)))
    options = data.draw(st.fixed_dictionaries({}, optional={
        "planner": st.sampled_from(["rrt", "rrt-connect", "any-angle", "bogus"]),
        "unknown": st.sampled_from(["free", "occupied", "maybe"]),
        "occupied_above": st.one_of(st.floats(0.01, 0.99), any_float),
        "max_iterations": st.integers(-1, 400), "seed": st.integers(0, 5)}))
    try:
        run = gridnav.plan_on_map(loaded, start, goal, **options)
    except INPUT_ERRORS as exc:
        assert str(path) in str(exc) or any(k in str(exc) for k in ("start", "goal", *options)), str(exc)
        return
    r = run.result
    assert r.status in ("solved", "no_path")
    if r.solved:
        assert path_is_collision_free(r.path, run.inflated, g.origin, g.resolution)
        assert 0.0 <= run.unknown_length <= r.path_length * (1 + 1e-9)


@settings(max_examples=150)
@given(resolution=st.one_of(st.floats(1e-4, 2), any_float), max_range=st.one_of(st.floats(0.1, 80), any_float),
       margin=st.one_of(st.floats(0, 5), any_float), limit=st.sampled_from([None, 10**6]))
def test_carmen_grid_sizing_is_within_the_memory_limit_or_refused(resolution, max_range, margin, limit):
    tried()
    from gridnav.sources.carmen_scans import log_grid_geometry, survey_carmen_log

    gridnav.set_memory_limit(limit)
    survey = _intel_survey(survey_carmen_log)
    try:
        g = log_grid_geometry(survey, resolution, max_range, margin)
    except INPUT_ERRORS as exc:
        assert any(k in str(exc) for k in ("resolution", "max_range", "margin", "memory")), str(exc)
        return
    assert g.width * g.height * 4 <= gridnav.memory_limit()
    reach = max_range + margin
    assert g.origin[0] <= survey.pose_min[0] - reach + 1e-9 * abs(reach)
    assert g.origin[0] + g.width * g.resolution >= survey.pose_max[0] + reach - 1e-6


_SURVEY = []


def _intel_survey(survey_carmen_log):
    if not _SURVEY:
        _SURVEY.append(survey_carmen_log(Path(__file__).resolve().parents[2] / "data" / "carmen" / "intel-corrected.log.gz"))
    return _SURVEY[0]


# ---- ROS bags ----------------------------------------------------------------------------------

bag_float = st.one_of(st.floats(-10, 10, width=32), st.sampled_from([math.inf, -math.inf, math.nan, 0.0]))


@settings(max_examples=80)
@given(data=st.data())
def test_bags_of_generated_messages_map_or_are_refused_naming_the_bag(data, tmp_path_factory):
    tried()
    from test_ros_bag import LASER_SCAN, ODOMETRY, BagWriter

    folder = tmp_path_factory.mktemp("bag")
    path = folder / "generated.bag"
    scans = data.draw(st.integers(0, 4))
    beams = data.draw(st.integers(0, 12))
    with BagWriter(path, "ros1") as bag:
        bag.connect("/scan", LASER_SCAN)
        for k in range(scans):
            t = 10**9 * (10 + k)
            ranges = data.draw(st.lists(bag_float, min_size=beams, max_size=beams))
            bag.write("/scan", LASER_SCAN, t, bag.laser_scan(
                ranges, t, angle_min=data.draw(bag_float), angle_increment=data.draw(bag_float),
                range_min=data.draw(st.one_of(st.just(0.1), bag_float)),
                range_max=data.draw(st.one_of(st.just(30.0), bag_float))))
            if data.draw(st.integers(0, 4)) > 0:
                pose = (data.draw(st.one_of(st.floats(-5, 5), bag_float)), data.draw(st.floats(-5, 5)),
                        data.draw(st.one_of(st.floats(-4, 4), st.just(math.nan))))  # the writer needs a finite or nan yaw
                bag.write("/odom", ODOMETRY, t, bag.odometry(pose, t))
    if data.draw(st.booleans()):
        content = bytearray(path.read_bytes())
        cut = data.draw(st.integers(0, len(content)))
        path.write_bytes(bytes(content[:cut]) if data.draw(st.booleans()) else
                         bytes(content[:cut]) + data.draw(st.binary(min_size=1, max_size=8)) + bytes(content[cut + 8:]))
    config = gridnav.BagMappingConfig(resolution=0.25, max_range=data.draw(st.floats(0.5, 20)), margin=0.5)
    try:
        result = gridnav.map_ros_bag(path, config)
    except READ_ERRORS as exc:
        assert str(path) in str(exc) or "map_scans" in str(exc), str(exc)
        event("refused")
        return
    event("mapped")
    check_invariants(result.grid, result.poses[:, :2], config.max_range)


@settings(max_examples=100)
@given(data=st.data())
def test_generated_carmen_logs_map_or_are_refused_naming_the_file(data, tmp_path_factory):
    tried()
    lines = []
    for k in range(data.draw(st.integers(0, 5))):
        n = data.draw(st.sampled_from([180, 181, 360, 361]))
        ranges = data.draw(st.lists(st.one_of(st.floats(0, 60), st.sampled_from([81.83, 0.0, 1e300])), min_size=n,
                                    max_size=n))
        pose = (data.draw(st.one_of(st.floats(-20, 20), st.floats(-1e12, 1e12))), data.draw(st.floats(-20, 20)),
                data.draw(st.floats(-7, 7)))
        lines.append(" ".join(str(v) for v in ["FLASER", n, *ranges, *pose, *pose, 1.0 + k, "host", 1.0 + k]))
    path = tmp_path_factory.getbasetemp() / "generated_mapping.log"
    path.write_text("\n".join(lines) + "\n")
    config = gridnav.CarmenMappingConfig(resolution=data.draw(st.sampled_from([0.1, 0.25, 1.0])),
                                         max_range=data.draw(st.floats(0.5, 40)), margin=0.5,
                                         mode=data.draw(st.sampled_from(["per-scan", "per-beam"])))
    gridnav.set_memory_limit(data.draw(st.sampled_from([None, 10**7])))
    try:
        result = gridnav.map_carmen_log(path, config)
    except INPUT_ERRORS as exc:
        assert str(path) in str(exc) or "map_scans" in str(exc), str(exc)
        return
    check_invariants(result.grid, result.poses[:, :2], config.max_range)

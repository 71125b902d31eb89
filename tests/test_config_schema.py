"""The strict schema: every mistake in a scenario file is an error of one line naming the file, the
``table.key``, the value and what was expected; one set of defaults for the API, the CLI and files."""

import ast
import json
import re
from importlib import resources
from pathlib import Path

import pytest

import gridnav
from gridnav import _core
from gridnav.cli import build_parser, main
from gridnav.config import INSERT_MODES, NEAREST_NEIGHBORS, PLANNERS, PlannerSettings, PlanningConfig

CANONICAL = resources.files("gridnav").joinpath("data", "canonical.toml").read_text()


def edited(tmp_path: Path, old: str, new: str) -> Path:
    assert old in CANONICAL, old
    path = tmp_path / "edited.toml"
    path.write_text(CANONICAL.replace(old, new, 1))
    return path


MISTAKES = [
    # a misspelt table, and a misspelt key in each table
    ("[planning]", "[planing]", r"\[planing\] is not a table of this file \(did you mean planning\?\)"),
    ("width = 1000", "widht = 1000", r"world\.widht is not a known key \(did you mean width\?\)"),
    ("x_min = 250", "x_mn = 250", r"world\.obstacles\[0\]\.x_mn is not a known key \(did you mean x_min\?\)"),
    ("beams = 13", "beam = 13", r"sensor\.beam is not a known key \(did you mean beams\?\)"),
    ("clamp_min = -20.0", "clamp_mn = -20.0", r"sensor_model\.clamp_mn is not a known key \(did you mean clamp_min\?\)"),
    ('mode = "per-scan"', 'mdoe = "per-scan"', r"mapping\.mdoe is not a known key \(did you mean mode\?\)"),
    ("goal_bias = 0.05", "goal_bais = 0.05", r"planning\.goal_bais is not a known key \(did you mean goal_bias\?\)"),
    # booleans are never numbers
    ("origin = [0.5, 0.5]", "origin = [true, 0.5]", r"world\.origin\[0\] must be a number, got true"),
    ("step = 25.0", "step = true", r"planning\.step must be a number, got true"),
    ("beams = 13", "beams = false", r"sensor\.beams must be an integer, got false"),
    # non-finite numbers where they make no sense
    ("max_range = 50.0", "max_range = nan", r"sensor\.max_range must be a finite number, got nan"),
    ("step = 25.0", "step = inf", r"planning\.step must be a finite number, got inf"),
    ("[210, 300, 90]", "[210, nan, 90]", r"mapping\.poses\[0\]\[1\] must be a finite number, got nan"),
    # choices are literal sets, ranges are checked, types are not coerced
    ('planner = "rrt" ', 'planner = "prm" ',  # (an alias such as "rrt*" is a name: tests/test_planner_registry.py)
     r"planning\.planner must be one of 'rrt', 'rrt-star', 'rrt-connect', 'informed-rrt-star', 'any-angle' or "
     r"'hybrid-a-star', got 'prm'"),
    ('mode = "per-scan"', 'mode = "per_scan"', r"mapping\.mode must be one of 'per-scan' or 'per-beam', got 'per_scan'"),
    ("goal_bias = 0.05", "goal_bias = 1.5", r"planning\.goal_bias must be <= 1, got 1\.5"),
    ("width = 1000", "width = 1000.0", r"world\.width must be an integer, got 1000\.0"),
    ("step = 25.0", 'step = "25"', r"planning\.step must be a number, got '25'"),
    ("seed = 1", "seed = -1", r"planning\.seed must be >= 0, got -1"),
    ("l_occ = 0.9", "l_occ = 0.9\np_hit_given_free = 0.3", r"sensor_model: give either l_occ and l_free"),
]


@pytest.mark.parametrize("old, new, message", MISTAKES)
def test_each_mistake_is_one_line_naming_file_key_and_value(tmp_path, capsys, old, new, message):
    path = edited(tmp_path, old, new)
    with pytest.raises(gridnav.ConfigError, match=message):
        gridnav.load_scenario(path)
    out = tmp_path / "out"
    assert main(["run", "--scenario", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"gridnav run: error: {path}: "), err
    assert re.search(message, err[0]), err[0]
    assert not out.exists()


def test_a_misspelt_table_no_longer_skips_planning(tmp_path):
    # It used to be swallowed: `gridnav run` mapped, skipped planning and exited 0.
    assert main(["run", "--scenario", str(edited(tmp_path, "[planning]", "[planing]")),
                 "--out", str(tmp_path / "o")]) == 2


def test_command_line_values_are_checked_by_the_same_schema(tmp_path, capsys):
    assert main(["plan", "--out", str(tmp_path / "o"), "--time-limit", "nan"]) == 2
    assert "gridnav plan: error: command line: --time-limit must be > 0, got nan" in capsys.readouterr().err
    assert main(["map", "--out", str(tmp_path / "o"), "--snapshot-every", "-1"]) == 2
    assert "--snapshot-every must be >= 0, got -1" in capsys.readouterr().err
    assert main(["plan", "--out", str(tmp_path / "o"), "--planner", "prm"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "invalid choice: 'prm'" in err[0]


def test_python_keywords_are_checked_by_the_same_schema():
    world = gridnav.build_world(gridnav.load_scenario().world)
    with pytest.raises(TypeError, match=r"unknown option 'stpe' \(did you mean step\?\)"):
        gridnav.plan(world, (70, 422), (658, 435), stpe=3)
    with pytest.raises(ValueError, match=r"plan: step must be > 0, got -1"):
        gridnav.plan(world, (70, 422), (658, 435), step=-1)
    with pytest.raises(ValueError, match=r"Planner: seed must be an integer, got true"):
        gridnav.Planner(world, seed=True)


def test_one_set_of_defaults(tmp_path):
    defaults = PlannerSettings()
    # The Python API: a planner built without options has the schema's defaults.
    world = gridnav.build_world(gridnav.load_scenario().world)
    planner = gridnav.Planner(world)
    for name in ("planner", "nearest", "step", "goal_bias", "goal_radius", "max_iterations", "time_limit",
                 "robot_radius", "seed"):
        assert getattr(planner, name) == getattr(defaults, name), name
    # A scenario file: a [planning] table with only the query takes the same defaults.
    text = CANONICAL[: CANONICAL.index("[planning]")] + "[planning]\nstart = [70, 422]\ngoal = [658, 435]\n"
    path = tmp_path / "query_only.toml"
    path.write_text(text)
    spec = gridnav.load_scenario(path).planning
    assert spec.settings() == defaults
    # The CLI: no option means "the scenario's", so `gridnav plan` on that file plans with them.
    assert main(["plan", "--scenario", str(path), "--out", str(tmp_path / "o"), "--max-iterations", "200"]) in (0, 1)
    doc = json.loads((tmp_path / "o" / "plan.json").read_text())
    assert (doc["planner"], doc["step"], doc["goal_bias"], doc["goal_radius"], doc["seed"], doc["nearest"]) == (
        defaults.planner, defaults.step, defaults.goal_bias, defaults.goal_radius, defaults.seed, defaults.nearest)
    assert doc["time_limit_s"] == defaults.time_limit and doc["max_iterations"] == 200


def _subcommand(name: str):
    parser = build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sub.choices[name]


def test_the_cli_derives_its_options_from_the_schema():
    plan = _subcommand("plan")
    dests = {a.dest for a in plan._actions} - {"help", "scenario", "out", "map"}
    # The planning table's fields, and the robot's (the [robot] table; --robot picks its kind).
    assert dests == set(PlanningConfig.model_fields) | set(gridnav.Robot.model_fields) | {"robot"}
    choices = {a.dest: a.choices for a in plan._actions if a.choices}
    assert tuple(choices["planner"]) == PLANNERS and tuple(choices["nearest"]) == NEAREST_NEIGHBORS
    assert tuple({a.dest: a.choices for a in _subcommand("map")._actions if a.choices}["mode"]) == INSERT_MODES
    for action in plan._actions:
        if action.dest in PlanningConfig.model_fields:
            assert action.default is None  # None: the scenario's value, whose default is the schema's


def test_the_schema_names_are_the_cores():
    assert PLANNERS == tuple(_core.PLANNERS)
    assert NEAREST_NEIGHBORS == tuple(_core.NEAREST_NEIGHBORS)
    assert INSERT_MODES == tuple(_core.INSERT_MODES)


def test_the_configuration_layer_reads_only_the_planner_registry_of_the_core():
    folder = Path(gridnav.config.__file__).parent
    for source in folder.glob("*.py"):
        if source.name == "planners.py":  # the registry and the defaults, from _core
            continue
        for node in ast.walk(ast.parse(source.read_text())):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                names = [node.module or ""] + [f"{node.module}.{a.name}" for a in node.names]
            for name in names:
                assert not (name.startswith("gridnav") and not name.startswith("gridnav.config")), (source, name)
    assert "from gridnav import _core" in (folder / "planners.py").read_text()

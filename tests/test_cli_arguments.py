"""The command line as typed: points and poses with negative coordinates (`--start -3.5,-26.9`) for
every option that takes one, old option names kept as deprecated aliases that warn in one line,
`gridnav` alone printing its help, and `gridnav --version` with the core's libraries."""

import argparse
import json
import re
import shutil
import warnings
from pathlib import Path

import numpy as np
import pytest

import gridnav
from gridnav import _core
from gridnav.cli import build_parser, main

WILLOW = Path(__file__).resolve().parent.parent / "data" / "ros_maps" / "willow_garage"
POINT_FORMS = {"X,Y": "-3.5,-26.9", "X,Y,HEADING": "-0.75,-2.9,-90", "X,Y[,YAW]": "-3.5,-26.9,-1.5"}


def commands() -> dict[str, argparse.ArgumentParser]:
    sub = next(a for a in build_parser()._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


def required_arguments(parser: argparse.ArgumentParser) -> list[str]:
    """Placeholder values for what ``parser`` requires, so that one option can be parsed on its own."""
    args = []
    for action in parser._actions:
        if not action.option_strings:
            args += ["placeholder"]
        elif action.required:
            args += [action.option_strings[0], "placeholder"]
    return args


def point_options() -> list[tuple[str, str, str]]:
    """(command, option, form) for every option of every command that takes a point or a pose."""
    found = []
    for name, parser in commands().items():
        for action in parser._actions:
            if action.metavar in POINT_FORMS and action.help != argparse.SUPPRESS:
                found.append((name, action.option_strings[0], action.metavar))
    return found


def test_the_point_options_are_found():
    options = {(c, o) for c, o, _ in point_options()}
    assert {("plan", "--start"), ("plan", "--goal"), ("map", "--extra-pose"), ("run", "--extra-pose")} <= options


@pytest.mark.parametrize("command, option, form", point_options())
def test_every_point_option_takes_negative_coordinates_as_typed(command, option, form):
    parser = build_parser()
    text = POINT_FORMS[form]
    sub = commands()[command]
    args = parser.parse_args([command, *required_arguments(sub), option, text])
    dest = next(a.dest for a in sub._actions if option in a.option_strings)
    assert getattr(args, dest) == [float(v) for v in text.split(",")]


@pytest.mark.parametrize("typed", [["--start", "-3.5,-26.9"], ["--start=-3.5,-26.9"], ["--sta", "-3.5,-26.9"],
                                   ["--start", "-.5,-26"]])
def test_a_negative_point_in_each_spelling(typed):
    args = build_parser().parse_args(["plan", "--out", "o", *typed])
    assert args.start == [float(v) for v in typed[-1].split("=")[-1].split(",")]


def test_a_bad_negative_point_is_the_options_one_line_error(capsys):
    assert main(["plan", "--out", "o", "--start", "-3.5,-26.9,7,1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["gridnav plan: error: argument --start: must be 2 numbers X,Y, got '-3.5,-26.9,7,1'"]
    # A heading where the robot is a point: the command line says which form it wants.
    assert main(["plan", "--out", "o", "--start", "-3.5,-26.9,7"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--start has a heading, but the robot is a point" in err[0]


def test_an_option_without_a_value_still_says_so(capsys):
    assert main(["plan", "--out", "o", "--start"]) == 2
    assert capsys.readouterr().err.strip() == "gridnav plan: error: argument --start: expected one argument"


def test_plan_on_a_map_whose_coordinates_are_negative(tmp_path):
    """The Willow Garage map moved so that its origin is at (-50, -50) m: the query of the map tests,
    typed in its new coordinates, as a user types them."""
    shutil.copy(WILLOW / "willow-2010-02-18-0.10.pgm", tmp_path)
    text = (WILLOW / "willow-2010-02-18-0.10.yaml").read_text()
    moved = tmp_path / "moved.yaml"
    moved.write_text(text.replace("origin: [0.000000, 0.000000, 0.000000]", "origin: [-50.0, -50.0, 0.0]"))
    out = tmp_path / "out"
    assert main(["plan", "--map", str(moved), "--start", "-8.2,-10.2", "--goal", "-20,-41.2", "--out", str(out)]) == 0
    doc = json.loads((out / "plan.json").read_text())
    path = np.array(doc["path"])
    assert doc["status"] == "solved"
    assert tuple(path[0]) == pytest.approx((-8.2, -10.2)) and tuple(path[-1]) == pytest.approx((-20.0, -41.2))


def test_the_old_name_of_max_iterations_sets_it_with_a_warning_on_every_command():
    with_it = [name for name, p in commands().items() if any("--max-iterations" in a.option_strings for a in p._actions)]
    assert sorted(with_it) == ["movingai", "plan"]
    for name in with_it:
        sub = commands()[name]
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            args = build_parser().parse_args([name, *required_arguments(sub), "--iterations", "321"])
        assert args.max_iterations == 321
        assert [str(w.message) for w in caught] == [
            "--iterations is deprecated, the old name of --max-iterations: use --max-iterations"]
        assert "--iterations" not in sub.format_help()  # the old name is not advertised


def test_the_old_name_warns_in_one_line_and_plans_with_it(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["plan", "--iterations", "40", "--keep-running", "--out", str(out)]) in (0, 1)
    assert json.loads((out / "plan.json").read_text())["iterations"] == 40
    err = capsys.readouterr().err.splitlines()
    assert [line for line in err if "warning" in line] == [
        "gridnav: warning: --iterations is deprecated, the old name of --max-iterations: use --max-iterations"]


def test_a_bad_value_of_the_old_name_is_an_error_of_that_option(capsys):
    assert main(["plan", "--out", "o", "--iterations", "many"]) == 2
    assert capsys.readouterr().err.strip() == "gridnav plan: error: argument --iterations: invalid int value: 'many'"


def test_gridnav_alone_prints_its_help(capsys):
    assert main([]) == 0
    captured = capsys.readouterr()
    assert captured.err == ""
    assert captured.out.startswith("usage: gridnav ")
    for name in commands():
        assert re.search(rf"^\s+{name}\s", captured.out, flags=re.M), name


def test_the_version_names_the_core_libraries(capsys):
    assert main(["--version"]) == 0
    line = capsys.readouterr().out.strip()
    versions = _core.library_versions()
    assert set(versions) == {"Eigen", "OMPL", "OctoMap", "pybind11"}  # make's apt list installs all three
    assert all(re.fullmatch(r"\d+\.\d+\.\d+", v) for v in versions.values()), versions
    assert versions["Eigen"].startswith("3.") and versions["OMPL"].startswith("1.")
    assert line == (f"gridnav {gridnav.__version__} (core built with Eigen {versions['Eigen']}, OMPL "
                    f"{versions['OMPL']}, pybind11 {versions['pybind11']}; OctoMap {versions['OctoMap']} found at "
                    f"build time, the C++ tests' reference)")

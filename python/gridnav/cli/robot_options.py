"""The command line's robot: ``--robot point|car|diff-drive`` and the options of ``gridnav.Robot``
(``--footprint``, ``--reference-offset``, ``--turning-radius``, ``--motion``, the cost factors and the
check's tolerance), over a scenario's ``[robot]`` table when it has one."""

from __future__ import annotations

import argparse

from gridnav.cli.common import option_name
from gridnav.config import MOTIONS, Robot
from gridnav.config.planner_settings import validated

ROBOT_KINDS = ("point", "car", "diff-drive")
ROBOT_FIELDS = ("footprint", "reference_offset", "turning_radius", "motion", "reverse_cost", "gear_change_cost",
                "rotation_cost", "check_tolerance")
# The headings' unit and direction, as --help states them.
YAW_HELP = ("with a robot (--robot car or diff-drive, or the scenario's [robot]) --start and --goal are poses "
            "X,Y,YAW: on the canonical scene and scenario files YAW is a compass heading in degrees (0 toward "
            "smaller y, clockwise; 90 faces east, +x); with --map, radians counter-clockwise from +x (REP 103)")


def footprint_values(text: str) -> list[float] | list[list[float]]:
    """'R' (a circle), 'L,W' (a rectangle) or 'X1,Y1;X2,Y2;...' (a convex polygon)."""
    try:
        if ";" in text:
            return [[float(v) for v in vertex.split(",")] for vertex in text.split(";")]
        return [float(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"must be R, L,W or X1,Y1;X2,Y2;..., got {text!r}") from None


footprint_values.__name__ = "footprint"


def add_robot_options(parser: argparse.ArgumentParser) -> None:
    g = parser.add_argument_group("a robot with a heading (docs/robots.md)", YAW_HELP)
    g.add_argument("--robot", choices=ROBOT_KINDS, default=None,
                   help="point: no heading (--robot-radius inflates the obstacles); car: a footprint and a turning "
                        "radius, --motion reeds-shepp (forward and reverse, the default) or dubins (forward only); "
                        "diff-drive: straight pieces and turns in place (--motion point-turn). Default: the "
                        "scenario's [robot], else point")
    g.add_argument("--footprint", type=footprint_values, default=None, metavar="R|L,W|X,Y;X,Y;...",
                   help="the robot's shape around its reference point, x forward, y left: a circle of radius R, a "
                        "rectangle of length L and width W, or a convex polygon")
    g.add_argument("--reference-offset", type=float, default=None, metavar="D",
                   help="a rectangle's reference point (e.g. the rear axle) at D from its rear edge (default: its middle)")
    g.add_argument("--turning-radius", type=float, default=None, metavar="R", help="the smallest turning radius of a car")
    g.add_argument("--motion", choices=MOTIONS, default=None, help="the motion model")
    g.add_argument("--reverse-cost", type=float, default=None, metavar="F",
                   help="reeds-shepp: the cost of a unit driven in reverse (>= 1; default 1)")
    g.add_argument("--gear-change-cost", type=float, default=None, metavar="C",
                   help="reeds-shepp: the cost of each change of direction, in world units (default 0)")
    g.add_argument("--rotation-cost", type=float, default=None, metavar="C",
                   help="point-turn: the cost of a radian turned in place, in world units (default 0)")
    g.add_argument("--check-tolerance", type=float, default=None, metavar="T",
                   help="how far beyond the footprint's sweep the certified check of an arc may look (world units; "
                        "default a twentieth of a cell)")


def robot_from(args: argparse.Namespace, base: Robot | None) -> Robot | None:
    """The robot the command line asks for, over ``base`` (a scenario's [robot]); None for a point."""
    given = {name: getattr(args, name) for name in ROBOT_FIELDS if getattr(args, name, None) is not None}
    kind = getattr(args, "robot", None)
    if kind == "point":
        if given:
            raise ValueError(f"command line: {option_name((next(iter(given)),))} needs a robot with a heading "
                             f"(--robot car or diff-drive), not --robot point")
        return None
    if kind is None and not given:
        return base
    if kind is None and base is None:
        raise ValueError(f"command line: {option_name((next(iter(given)),))} needs --robot car or diff-drive "
                         f"(or a scenario with a [robot] table)")
    data = base.model_dump(exclude_none=True) if base is not None else {}
    if kind == "diff-drive":
        if given.get("motion", "point-turn") != "point-turn":
            raise ValueError(f"command line: --robot diff-drive turns in place: its --motion is point-turn, "
                             f"not {given['motion']}")
        data["motion"] = "point-turn"
        for name in ("turning_radius", "reverse_cost", "gear_change_cost"):
            data.pop(name, None)
    if kind == "car":
        if given.get("motion") == "point-turn":
            raise ValueError("command line: --robot car cannot turn in place: --motion reeds-shepp or dubins "
                             "(--robot diff-drive turns in place)")
        if data.get("motion") == "point-turn":
            data.pop("motion")
            data.pop("rotation_cost", None)
    data.update(given)
    if "footprint" not in data:
        raise ValueError("command line: --footprint is required with --robot (R, L,W or a polygon X,Y;X,Y;...)")
    return validated(Robot, data, "command line", option_name)


__all__ = ["ROBOT_FIELDS", "ROBOT_KINDS", "YAW_HELP", "add_robot_options", "footprint_values", "robot_from"]

"""The names a user may choose from: planners, nearest-neighbour structures, update modes and the
policies of planning on a map. Each is a literal type (for the schema) and the tuple of its values
(for the CLI's choice lists and for messages).

The C++ core has its own tables of these names, the ones it parses; the tests check that both agree.
"""

from __future__ import annotations

from typing import Literal, get_args

PlannerName = Literal["rrt", "rrt-star", "rrt-connect", "informed-rrt-star", "any-angle"]
NearestNeighborsName = Literal["gnat", "sqrt-approx", "linear"]
InsertModeName = Literal["per-scan", "per-beam"]
PlanOn = Literal["world", "map"]
UnknownPolicy = Literal["free", "occupied"]

PLANNERS: tuple[str, ...] = get_args(PlannerName)
NEAREST_NEIGHBORS: tuple[str, ...] = get_args(NearestNeighborsName)
INSERT_MODES: tuple[str, ...] = get_args(InsertModeName)
PLAN_ON: tuple[str, ...] = get_args(PlanOn)
UNKNOWN_POLICIES: tuple[str, ...] = get_args(UnknownPolicy)

PLANNER_TITLES = {"rrt": "RRT", "rrt-star": "RRT*", "rrt-connect": "RRT-Connect",
                  "informed-rrt-star": "Informed RRT*", "any-angle": "any-angle optimum"}

"""The names a user may choose from: planners, nearest-neighbour structures, update modes and the
policies of planning on a map. Each is a literal type (for the schema) and the tuple of its values
(for the CLI's choice lists and for messages).

The planners' names are the core's registry's (planners.py); the C++ core parses the other names with
tables of its own, and the tests check that both agree.
"""

from __future__ import annotations

from typing import Literal, get_args

from gridnav.config.planners import PLANNER_TITLES, PLANNERS

PlannerName = Literal[PLANNERS]  # type: ignore[valid-type]  # the registry's names
NearestNeighborsName = Literal["gnat", "sqrt-approx", "linear"]
InsertModeName = Literal["per-scan", "per-beam"]
PlanOn = Literal["world", "map"]
UnknownPolicy = Literal["free", "occupied"]

NEAREST_NEIGHBORS: tuple[str, ...] = get_args(NearestNeighborsName)
INSERT_MODES: tuple[str, ...] = get_args(InsertModeName)
PLAN_ON: tuple[str, ...] = get_args(PlanOn)
UNKNOWN_POLICIES: tuple[str, ...] = get_args(UnknownPolicy)

__all__ = ["INSERT_MODES", "NEAREST_NEIGHBORS", "PLANNERS", "PLANNER_TITLES", "PLAN_ON", "UNKNOWN_POLICIES",
           "InsertModeName", "NearestNeighborsName", "PlanOn", "PlannerName", "UnknownPolicy"]

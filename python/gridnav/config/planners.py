"""The core's planner registry as the Python package reads it: each planner's name, title, kind, the
options it reads and whether it is anytime, from ``_core.planner_registry()``; and the one set of
planner defaults, ``_core.planner_defaults()``. The choice lists, the traits the files and pictures
ask about, the CLI's options and help and the schema's defaults all come from here, so that no
module keeps a list of planners of its own or compares a planner's name as a string."""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from gridnav import _core


@dataclass(frozen=True)
class PlannerInfo:
    """One planner of the registry.

    kind: "single-tree" (a tree from the start, reaching the goal within goal_radius), "two-trees"
    (a tree from the start and one from the goal, joined exactly), "exact-search" (no samples, no
    budget, no tree) or "lattice-search" (no samples: a deterministic search of the robot's motions,
    under the budgets). point, poses: whether it plans for a point robot, and for a robot with a
    heading (gridnav.Robot). anytime: it improves its path while it runs (keep_running's default).
    options: the settings it reads (the others are ignored)."""

    name: str
    aliases: tuple[str, ...]
    title: str
    kind: str
    point: bool
    poses: bool
    anytime: bool
    options: tuple[str, ...]
    summary: str

    def uses(self, option: str) -> bool:
        """Whether the planner reads the setting ``option`` (Python's spelling: ``goal_radius``)."""
        return option in self.options

    @property
    def samples(self) -> bool:
        """A sampling planner: it has a tree, a convergence record, a seed and iteration/time budgets."""
        return self.kind in ("single-tree", "two-trees")

    @property
    def two_trees(self) -> bool:
        """It also grows a tree from the goal (the result's ``goal_tree``)."""
        return self.kind == "two-trees"


REGISTRY: MappingProxyType[str, PlannerInfo] = MappingProxyType(
    {entry["name"]: PlannerInfo(**entry) for entry in _core.planner_registry()})
PLANNERS: tuple[str, ...] = tuple(REGISTRY)
PLANNER_TITLES: MappingProxyType[str, str] = MappingProxyType({name: p.title for name, p in REGISTRY.items()})
SAMPLING_PLANNERS: tuple[str, ...] = tuple(name for name, p in REGISTRY.items() if p.samples)
# The planners for a point robot, and those for a robot with a heading.
POINT_PLANNERS: tuple[str, ...] = tuple(name for name, p in REGISTRY.items() if p.point)
POSE_PLANNERS: tuple[str, ...] = tuple(name for name, p in REGISTRY.items() if p.poses)
PLANNER_ALIASES: MappingProxyType[str, str] = MappingProxyType(
    {alias: name for name, p in REGISTRY.items() for alias in p.aliases})
PLANNER_DEFAULTS: MappingProxyType[str, Any] = MappingProxyType(dict(_core.planner_defaults()))


def planner_info(name: str) -> PlannerInfo:
    """The registry's entry of the planner ``name`` (a canonical name, as the schema has checked it)."""
    return REGISTRY[name]

"""How much work the report does: the full budgets of ``gridnav report`` and the reduced ones of
``--quick`` (seconds, for the tests). Every measurement takes its sizes from here, so that the two
runs differ in effort and never in method."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Budgets:
    quick: bool
    timing_repeats: int          # best of this many timed calls
    direction_step_deg: float    # beam directions 0..90 in steps of this
    direction_beams: int         # beams per direction timed
    direction_grid_side: int     # cells per side of the grid the directions are timed on
    scaling_points: int          # points per sweep of the complexity plots
    scaling_beams: int           # rays per timed call in the range sweep
    planning_seeds: int          # seeds per planner for success and length
    sweep_seeds: int             # seeds per setting of the goal-bias / steer sweep
    anytime_iterations: int      # samples of the RRT* / Informed RRT* figures
    anytime_time_limit: float    # seconds per anytime run over seeds
    nearest_iterations: int      # RRT* samples per nearest-neighbour structure
    carmen_scans: int            # scans of the Intel log for the data-structure table (0: all)
    query_cells: int             # random cells looked up per query timing


FULL = Budgets(quick=False, timing_repeats=5, direction_step_deg=5.0, direction_beams=20_000,
               direction_grid_side=4000, scaling_points=7, scaling_beams=4000, planning_seeds=30, sweep_seeds=15,
               anytime_iterations=50_000, anytime_time_limit=1.0, nearest_iterations=20_000, carmen_scans=0,
               query_cells=1_000_000)
QUICK = Budgets(quick=True, timing_repeats=2, direction_step_deg=15.0, direction_beams=4000,
                direction_grid_side=2000, scaling_points=4, scaling_beams=1000, planning_seeds=10, sweep_seeds=4,
                anytime_iterations=3000, anytime_time_limit=0.1, nearest_iterations=2000, carmen_scans=120,
                query_cells=100_000)


def budgets(quick: bool) -> Budgets:
    return QUICK if quick else FULL

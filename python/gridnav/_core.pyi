"""
gridnav's C++ core: log-odds grids, exact ray casting, scan insertion, planning, motion models and map files.
"""
from __future__ import annotations
import numpy
import numpy.typing
import os
import typing
__all__: list[str] = ['AnyAngleOptimum', 'BeamFan', 'Curve', 'Footprint', 'FootprintChecker', 'GridGeometry', 'INSERT_MODES', 'InsertStats', 'LogOddsGrid', 'MotionModel', 'MovingAIQuery', 'NEAREST_NEIGHBORS', 'OccupancyGrid', 'PLANNERS', 'Planner', 'PlannerResult', 'PosePath', 'PosePlanner', 'ScanInserter', 'SearchTree', 'SensorModel', 'ShortcutReport', 'any_angle_optimum', 'candidate_curves', 'cast_ray', 'curve_costs', 'default_rrt_star_gamma', 'direction_from_degrees', 'distance_transform', 'inflate_obstacles', 'insert_endpoint_scans', 'insert_scan', 'insert_scan_endpoints', 'insert_scans', 'library_versions', 'log_odds_to_probability', 'memory_limit', 'physical_memory', 'planner_defaults', 'planner_registry', 'probability_to_log_odds', 'read_movingai_map', 'read_movingai_scenario', 'require_memory', 'segment_is_free', 'set_memory_limit', 'shortest_curve', 'tree_curve_points']
class GridGeometry:
    """
    Size, resolution and placement of a grid. Cell (ix, iy) covers
    [ox + ix*res, ox + (ix+1)*res) x [oy + iy*res, oy + (iy+1)*res).
    """
    __hash__: typing.ClassVar[None] = None
    def __eq__(self, other: GridGeometry) -> bool:
        """
        Same size, resolution and origin.
        """
    def __init__(self, width: typing.Any, height: typing.Any, resolution: typing.Any = 1.0, origin: typing.Any = (0.0, 0.0)) -> None:
        """
        width, height in cells; resolution in world units per cell; origin = world (x, y) of the
        corner of cell (0, 0). Raises TypeError for a size that is not an integer, ValueError for sizes
        outside [1, 2^31 - 1], resolution <= 0 and non-finite values.
        """
    def __repr__(self) -> str:
        """
        GridGeometry(width=..., height=..., resolution=..., origin=(...)).
        """
    def cell_center(self, ix: typing.SupportsInt | typing.SupportsIndex, iy: typing.SupportsInt | typing.SupportsIndex) -> tuple[float, float]:
        """
        World (x, y) of the centre of cell (ix, iy).
        """
    def cells_in_box(self, x_min: typing.SupportsFloat | typing.SupportsIndex, y_min: typing.SupportsFloat | typing.SupportsIndex, x_max: typing.SupportsFloat | typing.SupportsIndex, y_max: typing.SupportsFloat | typing.SupportsIndex) -> tuple[int, int, int, int] | None:
        """
        (ix0, iy0, ix1, iy1), inclusive: the cells whose centres lie in the closed box
        [x_min, x_max] x [y_min, y_max] (world units), clipped to the grid; None when there is none.
        The cells OccupancyGrid.add_rectangle occupies. Raises ValueError for non-finite bounds or
        x_min > x_max or y_min > y_max.
        """
    def contains_point(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        True when the point lies in the grid's half-open extent (False for non-finite values).
        """
    def covered_box(self, x_min: typing.SupportsFloat | typing.SupportsIndex, y_min: typing.SupportsFloat | typing.SupportsIndex, x_max: typing.SupportsFloat | typing.SupportsIndex, y_max: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float, float, float] | None:
        """
        (x0, y0, x1, y1): the world rectangle covered by the cells of cells_in_box (their union,
        [x0, x1) x [y0, y1)); None when there is none. Raises ValueError like cells_in_box.
        """
    def world_to_cell(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> tuple[int, int]:
        """
        (ix, iy) of the cell containing the point; may lie outside the grid.
        """
    def world_to_cells(self, points: typing.Any) -> numpy.typing.NDArray[numpy.int64]:
        """
        points (N, 2) float -> cells (N, 2) int64 as (ix, iy); may lie outside the grid.
        """
    @property
    def height(self) -> int:
        """
        Height in cells.
        """
    @property
    def origin(self) -> tuple[float, float]:
        """
        World (x, y) of the corner of cell (0, 0) with the smallest coordinates.
        """
    @property
    def resolution(self) -> float:
        """
        World units per cell.
        """
    @property
    def shape(self) -> tuple[int, int]:
        """
        (height, width): the shape of the grid's arrays, indexed [iy, ix].
        """
    @property
    def width(self) -> int:
        """
        Width in cells.
        """
class LogOddsGrid:
    """
    Dense 2D log-odds occupancy map (float32, row-major, indexed [iy, ix]).
    A cell is unknown while it equals the prior exactly.
    Threads: any number of calls may read a grid at once, but an update (an insertion,
    set_log_odds, set_clamping, reset) overlaps no other call on the same grid: the later
    call raises RuntimeError instead of waiting. The log_odds view is not guarded.
    """
    def __init__(self, geometry: GridGeometry, prior_log_odds: typing.SupportsFloat | typing.SupportsIndex = 0.0, clamp_min: typing.SupportsFloat | typing.SupportsIndex = -20.0, clamp_max: typing.SupportsFloat | typing.SupportsIndex = 20.0) -> None:
        """
        Every cell starts at prior_log_odds; updates are clamped to [clamp_min, clamp_max].
        Raises ValueError unless clamp_min <= prior_log_odds <= clamp_max.
        """
    def get_log_odds(self, ix: typing.Any, iy: typing.Any) -> float:
        """
        Raises IndexError outside the grid.
        """
    def known_mask(self) -> numpy.typing.NDArray[numpy.bool]:
        """
        A new bool array (height, width): True where a cell is known, i.e. differs from the prior.
        """
    def probabilities(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        A new float64 array (height, width) of occupancy probabilities.
        """
    def probability(self, ix: typing.Any, iy: typing.Any) -> float:
        """
        Raises IndexError outside the grid.
        """
    def reset(self) -> None:
        """
        Every cell back to the prior.
        """
    def set_clamping(self, clamp_min: typing.SupportsFloat | typing.SupportsIndex, clamp_max: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        New clamping bounds for later updates; existing values are kept. Raises ValueError unless
        clamp_min <= prior_log_odds <= clamp_max.
        """
    def set_log_odds(self, ix: typing.Any, iy: typing.Any, value: typing.Any) -> None:
        """
        Raises IndexError outside the grid.
        """
    @property
    def clamp_max(self) -> float:
        """
        Upper clamping bound of every update.
        """
    @property
    def clamp_min(self) -> float:
        """
        Lower clamping bound of every update.
        """
    @property
    def geometry(self) -> GridGeometry:
        """
        The grid's GridGeometry.
        """
    @property
    def log_odds(self) -> numpy.ndarray:
        """
        Writable zero-copy float32 view (height, width) of the log-odds, indexed [iy, ix];
        it keeps the grid alive.
        """
    @property
    def memory_bytes(self) -> int:
        """
        Bytes of the dense storage.
        """
    @property
    def prior_log_odds(self) -> float:
        """
        The value every cell starts at; a cell is unknown while it holds it.
        """
class OccupancyGrid:
    """
    Binary grid (uint8, 1 = occupied): the ground-truth world and the map a planner uses.
    """
    @staticmethod
    def from_array(occupied: typing.Any, resolution: typing.SupportsFloat | typing.SupportsIndex = 1.0, origin: typing.Any = (0.0, 0.0)) -> OccupancyGrid:
        """
        From an array (height, width), indexed [iy, ix], non-zero = occupied.
        """
    @staticmethod
    def from_log_odds(grid: LogOddsGrid, occupied_above: typing.SupportsFloat | typing.SupportsIndex = 0.5, unknown: str = 'occupied') -> OccupancyGrid:
        """
        Threshold a mapped grid: occupied where p > occupied_above; cells still at the prior
        follow `unknown` ('free' or 'occupied').
        """
    def __init__(self, geometry: GridGeometry) -> None:
        """
        All cells free.
        """
    def add_rectangle(self, x_min: typing.SupportsFloat | typing.SupportsIndex, y_min: typing.SupportsFloat | typing.SupportsIndex, x_max: typing.SupportsFloat | typing.SupportsIndex, y_max: typing.SupportsFloat | typing.SupportsIndex) -> int:
        """
        Occupy every cell whose centre lies in the closed box (world units), the cells of
        GridGeometry.cells_in_box; returns their count.
        """
    def is_free_point(self, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex) -> bool:
        """
        True for a point inside the grid on a free cell.
        """
    def occupied(self, ix: typing.Any, iy: typing.Any) -> bool:
        """
        Raises IndexError outside the grid.
        """
    def set_occupied(self, ix: typing.Any, iy: typing.Any, value: bool) -> None:
        """
        Raises IndexError outside the grid.
        """
    @property
    def cells(self) -> numpy.ndarray:
        """
        Writable zero-copy uint8 view (height, width), 1 = occupied, indexed [iy, ix].
        """
    @property
    def geometry(self) -> GridGeometry:
        """
        The grid's GridGeometry.
        """
    @property
    def occupied_count(self) -> int:
        """
        Number of occupied cells.
        """
class SensorModel:
    """
    Inverse sensor model in log-odds: l_occ is added to a cell measured occupied,
    l_free to a cell measured free.
    """
    @staticmethod
    def from_probabilities(p_hit_given_occupied: typing.SupportsFloat | typing.SupportsIndex, p_hit_given_free: typing.SupportsFloat | typing.SupportsIndex) -> SensorModel:
        """
        l_occ = log(p(z=1|m=1) / p(z=1|m=0)), l_free = -log(p(z=0|m=0) / p(z=0|m=1)).
        Raises ValueError unless both lie in (0, 1) and p_hit_given_occupied > p_hit_given_free.
        """
    def __init__(self, l_occ: typing.SupportsFloat | typing.SupportsIndex = 0.9, l_free: typing.SupportsFloat | typing.SupportsIndex = -0.7) -> None:
        """
        The constant model (the assignment's +0.9 / -0.7). Raises ValueError unless l_occ > 0 > l_free.
        """
    def __repr__(self) -> str:
        """
        SensorModel(l_occ=..., l_free=...).
        """
    @property
    def l_free(self) -> float:
        """
        Log-odds added to a cell measured free (< 0).
        """
    @property
    def l_occ(self) -> float:
        """
        Log-odds added to a cell measured occupied (> 0).
        """
class InsertStats:
    """
    How many cell updates one insertion made.
    """
    def __repr__(self) -> str:
        """
        InsertStats(free_updates=..., occupied_updates=...).
        """
    @property
    def free_updates(self) -> int:
        """
        Cell updates with l_free.
        """
    @property
    def occupied_updates(self) -> int:
        """
        Cell updates with l_occ.
        """
class BeamFan:
    """
    A fan of beams centred on a heading. Angles in degrees, measured from +x toward +y.
    """
    def __init__(self, beam_count: typing.Any, step_deg: typing.SupportsFloat | typing.SupportsIndex, max_range: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        beam_count beams step_deg apart, centred on the heading, each measuring up to max_range.
        Raises ValueError for beam_count < 1, a non-finite step or max_range <= 0.
        """
    def angles_deg(self, heading_deg: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        Beam angles (beam_count,) in degrees.
        """
    def simulate(self, world: OccupancyGrid, x: typing.SupportsFloat | typing.SupportsIndex, y: typing.SupportsFloat | typing.SupportsIndex, heading_deg: typing.SupportsFloat | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
        """
        Ranges (beam_count,): distance at which each beam enters the first occupied cell within
        max_range, +inf for a miss. Raises ValueError for a non-finite pose or one outside the world.
        """
    def simulate_many(self, world: OccupancyGrid, poses: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        poses (S, 3) as x, y, heading_deg -> ranges (S, beam_count), each row what simulate returns.
        Raises ValueError naming the first bad pose before simulating any.
        """
    @property
    def beam_count(self) -> int:
        """
        Number of beams.
        """
    @property
    def max_range(self) -> float:
        """
        The longest range measured, world units.
        """
    @property
    def step_deg(self) -> float:
        """
        Degrees between neighbouring beams.
        """
class ScanInserter:
    """
    Inserts scans into LogOddsGrids with one sensor model and mode, keeping its working memory
    between calls (what the module functions of the same names do with a fresh one). Every call
    validates all of its input before the first update, releases the GIL, and returns InsertStats.
    One inserter serves one call at a time; calls from several threads take turns. Two calls into
    the same grid at once are refused instead (RuntimeError, see LogOddsGrid).
    """
    def __init__(self, model: SensorModel, mode: str = 'per-scan') -> None:
        """
        Raises ValueError for an unknown mode.
        mode 'per-scan' (each cell once per scan, occupied wins; OctoMap's insertPointCloud) or
        'per-beam' (each beam in turn; insertRay); 'per_scan' and 'per_beam' are accepted too.
        """
    def insert_endpoint_scans(self, grid: LogOddsGrid, origins: typing.Any, endpoints: typing.Any, offsets: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex) -> InsertStats:
        """
        Insert S scans given as endpoints in one call: origins (S, 2), endpoints (N, 2) and integer
        offsets (S + 1,): scan i's beams are endpoints[offsets[i]:offsets[i + 1]]. offsets starts at
        0, never decreases and ends at N. The same as S insert_scan_endpoints calls, validated
        before the first update.
        """
    def insert_scan(self, grid: LogOddsGrid, origin: typing.Any, angles_deg: typing.Any, ranges: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex) -> InsertStats:
        """
        Insert one scan: beam angles (B,) in degrees and ranges (B,), +inf or > max_range a miss.
        Raises ValueError for a bad origin, negative or NaN ranges, non-finite angles, wrong shapes
        or max_range <= 0; nothing is written then.
        """
    def insert_scan_endpoints(self, grid: LogOddsGrid, origin: typing.Any, endpoints: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex) -> InsertStats:
        """
        Insert one scan given as beam endpoints (B, 2): a beam no longer than max_range is a hit
        and ends in the cell it enters at its endpoint (on a cell boundary, the cell beyond it).
        Raises ValueError like insert_scan.
        """
    def insert_scans(self, grid: LogOddsGrid, origins: typing.Any, angles_deg: typing.Any, ranges: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex) -> InsertStats:
        """
        Insert S scans in one call: origins (S, 2), angles_deg (S, B), ranges (S, B); the same as S
        insert_scan calls. Everything is validated before the first update, so a bad scan leaves
        the grid untouched; the error names the scan.
        """
    @property
    def mode(self) -> str:
        """
        The canonical name of the mode, one of INSERT_MODES.
        """
    @property
    def model(self) -> SensorModel:
        """
        The sensor model (a copy).
        """
    @property
    def scratch_bytes(self) -> int:
        """
        Bytes of working memory kept between calls.
        """
class SearchTree:
    """
    A search tree as arrays (fresh copies on every access); row 0 is the root.
    """
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def costs(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        float64 (N,): the length of the tree path between the root and each vertex.
        """
    @property
    def nodes(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        float64 (N, D): the vertices' states (D = 2 for a point: x, y).
        """
    @property
    def parents(self) -> numpy.typing.NDArray[numpy.int64]:
        """
        int64 (N,): each vertex's parent index, -1 for the root.
        """
    @property
    def size(self) -> int:
        """
        N, the number of vertices.
        """
class ShortcutReport:
    """
    The path as the planner found it, before the shortcut replaced it.
    """
    @property
    def length_before(self) -> float:
        """
        Its length.
        """
    @property
    def path_before(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        float64 (K, 2): the planner's own path.
        """
    @property
    def time_s(self) -> float:
        """
        Seconds the shortcut took; included in elapsed_s.
        """
class PosePath:
    """
    The path of a robot with a heading as it drives it (fresh copies on every access). The
    segments rebuild it exactly from `start`: a kind ('left', 'straight', 'right',
    'turn-in-place'), a signed length (< 0: in reverse; the signed angle in radians for a
    turn in place) and the turning radius (0 unless an arc), as se2_curve.hpp defines them.
    """
    def __repr__(self) -> str:
        ...
    @property
    def direction_changes(self) -> int:
        """
        Changes between forward and reverse.
        """
    @property
    def directions(self) -> numpy.typing.NDArray[numpy.int8]:
        """
        int8 (N,): the direction driven at each pose: 1 forward, -1 in reverse, 0 turning in place.
        """
    @property
    def kinds(self) -> tuple:
        """
        tuple of str (K,): each segment's kind.
        """
    @property
    def lengths(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        float64 (K,): each segment's signed length (radians for a turn in place).
        """
    @property
    def poses(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        float64 (N, 3): poses along the path, at most `spacing` apart, every segment's end
        included; the first is the start and the last exactly the goal.
        """
    @property
    def radii(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        float64 (K,): each segment's turning radius (0 unless an arc).
        """
    @property
    def spacing(self) -> float:
        """
        The poses' spacing at most (world units; radians in a turn in place).
        """
    @property
    def start(self) -> tuple[float, float, float]:
        """
        (x, y, yaw) the path starts at.
        """
    @property
    def travelled(self) -> float:
        """
        The distance the reference point drives.
        """
class PlannerResult:
    """
    What one planning call found: a core every planner fills, and the parts that apply
    to its planner only (None elsewhere). Arrays are fresh copies on every access.
    """
    def __repr__(self) -> str:
        ...
    @property
    def convergence(self) -> numpy.typing.NDArray[numpy.float64] | None:
        """
        float64 (M, 3): (iteration, time_s, best length) at every decrease of the best path length, the
        first solution first (lengths strictly decrease); the sampling planners; None for an exact search.
        """
    @property
    def elapsed_s(self) -> float:
        """
        Seconds the whole call took, the shortcut included.
        """
    @property
    def expanded(self) -> numpy.typing.NDArray[numpy.float64] | None:
        """
        float64 (N, 3): the poses Hybrid A* expanded, in order; None for the other planners.
        """
    @property
    def first_solution_iteration(self) -> int:
        """
        Samples drawn when the first solution appeared; -1 without one.
        """
    @property
    def gamma(self) -> float | None:
        """
        The RRT* radius constant used last (RRT*, Informed RRT*: the informed set's); None otherwise.
        """
    @property
    def goal_tree(self) -> SearchTree | None:
        """
        SearchTree grown from the goal, costs to the goal (the two-tree planners); None otherwise.
        """
    @property
    def iterations(self) -> int:
        """
        Samples drawn (0 for an exact search).
        """
    @property
    def path(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        float64 (K, 2): the path from the start point to exactly the goal point;
        (0, 2) unless solved.
        """
    @property
    def path_length(self) -> float:
        """
        Sum of the path's segment lengths (world units); nan unless solved.
        """
    @property
    def poses(self) -> PosePath | None:
        """
        PosePath (the path as the robot drives it: exact segments and sampled poses) for a robot
        with a heading (PosePlanner) when solved; None otherwise.
        """
    @property
    def setup_s(self) -> float:
        """
        Seconds the planner's construction took (inflation, free cells); not in elapsed_s. The
        time to a first solution including the set-up is setup_s + time_to_first_solution_s.
        """
    @property
    def shortcut(self) -> ShortcutReport | None:
        """
        ShortcutReport (the planner's own path) when the shortcut ran; None otherwise.
        """
    @property
    def solved(self) -> bool:
        """
        True when status is 'solved'.
        """
    @property
    def status(self) -> str:
        """
        'solved' or 'no_path' (the budget ran out first, or an exact search proved none).
        """
    @property
    def stop_reason(self) -> str:
        """
        'first_solution', 'iteration_budget', 'time_limit', or 'search_complete' (an exact search).
        """
    @property
    def time_to_first_solution_s(self) -> float:
        """
        Seconds from the call to the first solution; nan without one.
        """
    @property
    def tree(self) -> SearchTree | None:
        """
        SearchTree grown from the start (the sampling planners); None for an exact search.
        """
class Planner:
    """
    A planner of the registry (RRT, RRT*, RRT-Connect, Informed RRT*, the exact any-angle
    optimum) for a point robot on an OccupancyGrid: straight motions checked by the exact
    traversal, OMPL's nearest-neighbour structures.
    """
    def __init__(self, grid: OccupancyGrid, *, planner: str, nearest: str, step: typing.SupportsFloat | typing.SupportsIndex, goal_bias: typing.SupportsFloat | typing.SupportsIndex, goal_radius: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.Any, time_limit: typing.SupportsFloat | typing.SupportsIndex, keep_running: bool | None, gamma: typing.SupportsFloat | typing.SupportsIndex | None, robot_radius: typing.SupportsFloat | typing.SupportsIndex, seed: typing.Any, shortcut: bool) -> None:
        """
        Every option is a required keyword argument.
        planner: 'rrt', 'rrt-star', 'rrt-connect', 'informed-rrt-star' or 'any-angle' (PLANNERS).
        nearest: OMPL's nearest-neighbour structure, 'gnat' (exact), 'sqrt-approx' (approximate) or 'linear'
        (exact brute force) (NEAREST_NEIGHBORS). step: maximum edge length (world units, > 0).
        goal_bias: probability in [0, 1] that a sample is the goal point.
        goal_radius: a vertex this close to the goal (world units, >= 0) connects to it; the path ends exactly
        at the goal point. max_iterations (>= 1, or None: no iteration budget, then time_limit must be
        finite), time_limit (seconds, > 0, inf allowed): the budgets; the first one reached ends the run.
        keep_running: keep sampling after the first solution to shorten it;
        None: True for 'rrt-star' and 'informed-rrt-star', False for the others. gamma: RRT* radius constant
        (> 0); None: 1.1 x Karaman & Frazzoli's bound sqrt(6 mu / pi) from the free area mu (Informed RRT*:
        from the informed set's area once it prunes). robot_radius: obstacles are inflated by it first (world
        units, >= 0). seed: the generator's seed (an integer in [0, 2^64)); the same seed gives the same tree
        and path bit for bit when the iteration budget ends the run. shortcut: shorten the path afterwards by
        straight segments the exact check accepts (result.shortcut keeps the planner's own path).
        Which planner reads which option: planner_registry()'s 'options'.
        With robot_radius 0 the planner reads the grid passed in (it keeps it alive): do not change that grid
        while the planner is in use.
        Raises ValueError naming the option for a bad value, TypeError for a missing option.
        """
    def near_radius(self, n: typing.SupportsInt | typing.SupportsIndex) -> float:
        """
        The RRT* neighbourhood radius with n vertices: min(gamma sqrt(log n / n), step).
        """
    def plan(self, start: typing.Any, goal: typing.Any) -> PlannerResult:
        """
        Plan from start to goal, each (x, y) in world units. Raises ValueError for a start or goal that
        is non-finite, outside the map or on an occupied (or inflated) cell.
        """
    @property
    def free_area(self) -> float:
        """
        Area of the free cells (world units^2).
        """
    @property
    def gamma(self) -> float:
        """
        The RRT* radius constant a run starts with.
        """
    @property
    def goal_bias(self) -> float:
        """
        Probability that a sample is the goal point.
        """
    @property
    def goal_radius(self) -> float:
        """
        A vertex this close to the goal connects to it.
        """
    @property
    def keep_running(self) -> bool:
        """
        Whether sampling goes on after the first solution (None resolved to the planner's choice).
        """
    @property
    def max_iterations(self) -> int | None:
        """
        The iteration budget: samples drawn at most; None: none (the time limit ends a run).
        """
    @property
    def nearest(self) -> str:
        """
        The nearest-neighbour structure's canonical name.
        """
    @property
    def planner(self) -> str:
        """
        The planner's canonical name (one of PLANNERS).
        """
    @property
    def planning_grid(self) -> OccupancyGrid:
        """
        A copy of the grid planned on: the input, with inflated obstacles.
        """
    @property
    def robot_radius(self) -> float:
        """
        The radius the obstacles were inflated by.
        """
    @property
    def seed(self) -> int:
        """
        The generator's seed.
        """
    @property
    def setup_s(self) -> float:
        """
        Seconds the construction took: the inflation (robot_radius > 0), the free cells.
        """
    @property
    def shortcut(self) -> bool:
        """
        Whether the path is shortcut after planning.
        """
    @property
    def step(self) -> float:
        """
        Maximum edge length.
        """
    @property
    def time_limit(self) -> float:
        """
        The wall-clock budget in seconds.
        """
class PosePlanner:
    """
    A planner of the registry for a robot with a heading: its footprint (Footprint) and motion model
    (MotionModel) on an OccupancyGrid. RRT, RRT*, Informed RRT* and RRT-Connect on the poses, steering
    along the model's exact cheapest curves, and Hybrid A*; every motion certified collision-free for
    the footprint by FootprintChecker (check_tolerance: its bound along arcs, world units, > 0).
    """
    def __init__(self, grid: OccupancyGrid, footprint: ..., motion: ..., *, planner: str, nearest: str, step: typing.SupportsFloat | typing.SupportsIndex, goal_bias: typing.SupportsFloat | typing.SupportsIndex, goal_radius: typing.SupportsFloat | typing.SupportsIndex, max_iterations: typing.Any, time_limit: typing.SupportsFloat | typing.SupportsIndex, keep_running: bool | None, gamma: typing.SupportsFloat | typing.SupportsIndex | None, seed: typing.Any, shortcut: bool, check_tolerance: typing.SupportsFloat | typing.SupportsIndex) -> None:
        """
        The options are the point planner's (Planner) but robot_radius; the distance and the step are the
        cost of the model's curves (their length without cost factors). shortcut: drop the path's
        waypoints where the cheapest curve between two non-adjacent ones is cheaper and certified free.
        """
    def plan(self, start: typing.Any, goal: typing.Any) -> PlannerResult:
        """
        Plan from start to goal, each (x, y, yaw): yaw in radians, counter-clockwise in the grid's
        coordinates. Raises ValueError for a pose that is non-finite, outside the map, or where the
        footprint overlaps an occupied cell.
        """
    @property
    def check_tolerance(self) -> float:
        """
        The footprint check's bound along arcs (world units).
        """
    @property
    def keep_running(self) -> bool:
        """
        Whether sampling goes on after the first solution (None resolved to the planner's choice).
        """
    @property
    def planner(self) -> str:
        """
        The planner's canonical name.
        """
    @property
    def seed(self) -> int:
        """
        The generator's seed.
        """
    @property
    def setup_s(self) -> float:
        """
        Seconds the construction took.
        """
class AnyAngleOptimum:
    """
    The shortest path of straight segments that segment_is_free accepts, from
    any_angle_optimum: what RRT* converges to on the grid.
    """
    def __repr__(self) -> str:
        ...
    @property
    def corners(self) -> int:
        """
        The convex corners of the blocked cells: the graph's vertices besides start and goal.
        """
    @property
    def length(self) -> float:
        """
        The path's length (world units); inf when unreachable.
        """
    @property
    def path(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        float64 (K, 2): the start, the corners bent at, the goal; (0, 2) when unreachable.
        """
    @property
    def segment_checks(self) -> int:
        """
        The exact segment checks A* needed.
        """
class Footprint:
    """
    A robot's shape in its own frame (x forward, y left, the reference point at the origin): a
    convex polygon. A circle is its circumscribed regular polygon.
    """
    @staticmethod
    def circle(radius: typing.Any, sides: typing.Any = 32) -> Footprint:
        """
        A disc of radius (world units, > 0) about the reference point, as the regular polygon of `sides`
        (3..1024) sides circumscribed about it: it reaches at most radius * (1 / cos(pi / sides) - 1)
        beyond the disc (0.48 % of the radius at the default 32). Raises ValueError for a bad value.
        """
    @staticmethod
    def polygon(vertices: typing.Any) -> Footprint:
        """
        A convex polygon from its vertices (K, 2) in order, counter-clockwise or clockwise (stored
        counter-clockwise). Raises ValueError, saying why, for fewer than 3 vertices, a non-finite value,
        repeated or collinear consecutive vertices, or a polygon that is not convex or not simple.
        """
    @staticmethod
    def rectangle(length: typing.Any, width: typing.Any, rear_overhang: typing.Any = None) -> Footprint:
        """
        A rectangle `length` along x and `width` along y (world units, > 0), centred on the x axis, its rear
        edge `rear_overhang` (0..length) behind the reference point; None: length / 2, the reference point
        at its centre. Raises ValueError for a bad value.
        """
    def __repr__(self) -> str:
        """
        Footprint.rectangle(...), ...
        """
    def placed(self, poses: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
        """
        The outline at each pose: poses (N, 3) finite (x, y, yaw; yaw in radians from +x toward +y) ->
        float64 (N, K, 2), pose i's K vertices counter-clockwise in world units, rotated by the yaw and
        moved to (x, y) as the collision check places them. Raises ValueError for a bad pose or more
        points than the memory limit. Releases the GIL.
        """
    @property
    def circle_margin(self) -> float:
        """
        How far a circle's polygon reaches beyond the circle at most; 0 for the other shapes.
        """
    @property
    def circle_radius(self) -> float:
        """
        A circle's radius; 0 for the other shapes.
        """
    @property
    def reach(self) -> float:
        """
        The largest distance of a point of the footprint (of its polygon) from the reference point.
        """
    @property
    def vertices(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        A new float64 array (K, 2): the vertices, counter-clockwise, in the robot's frame.
        """
class FootprintChecker:
    """
    The certified collision check of a footprint on an OccupancyGrid: never optimistic. A pose and a
    straight motion are tested exactly; an arc or a turn in place on pieces that contain its swept area and
    reach at most sqrt(2) * tolerance beyond the hull of each piece's two end copies (docs/footprint-check.md).
    Closed sets: touching an occupied cell or the map's border is a collision; outside the map is occupied.
    The grid is read once, at construction. Any number of threads may use one checker at once.
    """
    def __init__(self, grid: OccupancyGrid, footprint: Footprint, tolerance: typing.Any) -> None:
        """
        grid: an OccupancyGrid (read now; later changes are not seen). tolerance: how far (world units, > 0)
        the region tested for a piece of an arc or a turn in place may bulge beyond the hull of the footprint
        at the piece's ends. Raises ValueError for a bad tolerance or a grid beyond the memory limit.
        """
    def curve_check(self, start: typing.Any, kinds: typing.Any, lengths: typing.Any, radii: typing.Any) -> dict:
        """
        curve_free and what it cost: {'free': bool, 'polygons': convex polygons tested, 'rows': cell rows
        looked up}. start: (x, y, yaw), yaw in radians from +x toward +y. kinds: a sequence of K names ('left', 'straight',
        'right', 'turn-in-place'); lengths (K,): signed distances (angles for 'turn-in-place'); radii (K,): the
        turning radius of each arc (> 0), unused for the other kinds. The segments follow each other from start.
        Raises ValueError naming the argument and index for a bad value, TypeError for a kind that is not a string.
        """
    def curve_free(self, start: typing.Any, kinds: typing.Any, lengths: typing.Any, radii: typing.Any) -> bool:
        """
        True when the footprint driven along the whole curve meets no occupied cell (stops at the
        first collision); a curve of no segment is its start pose. Releases the GIL.
        start: (x, y, yaw), yaw in radians from +x toward +y. kinds: a sequence of K names ('left', 'straight',
        'right', 'turn-in-place'); lengths (K,): signed distances (angles for 'turn-in-place'); radii (K,): the
        turning radius of each arc (> 0), unused for the other kinds. The segments follow each other from start.
        Raises ValueError naming the argument and index for a bad value, TypeError for a kind that is not a string.
        """
    def pieces(self, kind: typing.Any, length: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> dict:
        """
        How an arc or a turn in place is checked: {'pieces': n, 'piece_turn': rad, 'growth': world units
        <= tolerance}; one piece of growth 0 for a straight segment. kind: 'left', 'straight', 'right' or 'turn-in-place'. length: the signed distance the reference point
        travels (> 0 forward, < 0 in reverse), or for 'turn-in-place' the signed angle turned (rad, + = counter-
        clockwise). radius: the turning radius of 'left' and 'right' (> 0), unused otherwise.
        """
    def pose_free(self, pose: typing.Any) -> bool:
        """
        pose: (x, y, yaw), yaw in radians from +x toward +y. Exact: True when the footprint placed there
        meets no occupied cell (touching counts) and stays inside the map. Raises ValueError for a non-finite pose.
        """
    def poses_free(self, poses: typing.Any) -> numpy.typing.NDArray[numpy.bool]:
        """
        poses (N, 3) float (x, y, yaw) -> (N,) bool: pose_free of each. Releases the GIL.
        """
    def segment_free(self, start: typing.Any, kind: typing.Any, length: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> bool:
        """
        True when the footprint driven along one segment from start, (x, y, yaw), meets no occupied
        cell. kind: 'left', 'straight', 'right' or 'turn-in-place'. length: the signed distance the reference point
        travels (> 0 forward, < 0 in reverse), or for 'turn-in-place' the signed angle turned (rad, + = counter-
        clockwise). radius: the turning radius of 'left' and 'right' (> 0), unused otherwise.
        """
    def segment_polygons(self, start: typing.Any, kind: typing.Any, length: typing.SupportsFloat | typing.SupportsIndex, radius: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> list:
        """
        The convex polygons segment_free tests, in order: a list of float64 arrays (M, 2), counter-
        clockwise, world units. kind: 'left', 'straight', 'right' or 'turn-in-place'. length: the signed distance the reference point
        travels (> 0 forward, < 0 in reverse), or for 'turn-in-place' the signed angle turned (rad, + = counter-
        clockwise). radius: the turning radius of 'left' and 'right' (> 0), unused otherwise.
        """
    @property
    def footprint(self) -> Footprint:
        """
        The Footprint checked.
        """
    @property
    def geometry(self) -> GridGeometry:
        """
        The GridGeometry of the grid read.
        """
    @property
    def tolerance(self) -> float:
        """
        The tolerance of arcs and turns (world units).
        """
class MotionModel:
    """
    How a robot moves between two poses (x, y, yaw; yaw in radians, counter-clockwise in the
    grid's coordinates) and what that costs. kind: 'dubins' (forward only, arcs of at least
    turning_radius), 'reeds-shepp' (forward and reverse) or 'point-turn' (a differential drive:
    turn in place, straight, turn in place). turning_radius (world units, finite, > 0): required
    for 'dubins' and 'reeds-shepp', refused for 'point-turn'. reverse_cost (>= 1, per unit length
    driven in reverse) and gear_change_cost (>= 0, world units per change of direction): only
    'reeds-shepp'. rotation_cost (>= 0, world units per radian turned in place): only 'point-turn'.
    A factor another kind does not read must keep its default. Raises ValueError naming the
    argument, TypeError for a value that is not a number.
    """
    def __init__(self, kind: str, turning_radius: typing.Any = None, reverse_cost: typing.Any = 1.0, gear_change_cost: typing.Any = 0.0, rotation_cost: typing.Any = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def gear_change_cost(self) -> float:
        """
        Cost of each change between forward and reverse (world units).
        """
    @property
    def kind(self) -> str:
        """
        'dubins', 'reeds-shepp' or 'point-turn'.
        """
    @property
    def reverse_cost(self) -> float:
        """
        Cost per unit length driven in reverse (1 unless 'reeds-shepp' sets it).
        """
    @property
    def rotation_cost(self) -> float:
        """
        Cost per radian turned in place (world units / rad).
        """
    @property
    def symmetric(self) -> bool:
        """
        Whether the cost from a to b always equals the cost from b to a: never for 'dubins', for
        'reeds-shepp' when reverse_cost is 1, for 'point-turn' when rotation_cost is 0.
        """
    @property
    def turning_radius(self) -> typing.Any:
        """
        The turning radius (world units); None for 'point-turn'.
        """
class Curve:
    """
    A path of the plane as segments from a start pose, exact: every pose is rebuilt in closed form.
    Curve(start, segments): start (x, y, yaw); segments an iterable of (kind, length, radius), as the
    `segments` property gives them. `segments` is a numpy structured array of shape (K,) with the
    fields kind (str: 'left', 'straight', 'right' or 'turn-in-place'), length (float64) and radius (float64): length is the signed distance driven (< 0 in
    reverse) or, for 'turn-in-place', the signed angle turned (rad, > 0 counter-clockwise); radius
    is the arc's radius, 0 for the other kinds. 'left' turns counter-clockwise (yaw grows).
    """
    def __init__(self, start: typing.Any, segments: typing.Any) -> None:
        ...
    def __len__(self) -> int:
        """
        The number of segments.
        """
    def __repr__(self) -> str:
        ...
    def cost(self, model: MotionModel) -> float:
        """
        The cost under `model`: forward length + reverse length x reverse_cost + gear changes x
        gear_change_cost + radians turned in place x rotation_cost. ValueError when the model cannot drive
        a segment of the curve (reverse or a turn in place for 'dubins', ...).
        """
    def sample(self, spacing: typing.Any) -> tuple:
        """
        Poses along the curve at most `spacing` apart (world units of travel, radians along a turn in
        place), the start, the end and every segment's end included: (poses (N, 3) float64 of x, y, yaw
        with yaw continuous, directions (N,) int8: +1 forward, -1 reverse, 0 turning in place, the
        direction of the segment a pose lies on or ends; the start's is the first segment's). ValueError
        for spacing not > 0 or more than 10^7 poses.
        """
    def truncated(self, model: MotionModel, cost: typing.Any) -> Curve:
        """
        The prefix of cost `cost` (>= 0) under `model`: the whole curve when cost >= its cost; a prefix
        never ends inside a gear change (it stops at the cusp, below the cost asked).
        """
    @property
    def direction_changes(self) -> int:
        """
        The number of switches between forward and reverse (turns in place do not count).
        """
    @property
    def end(self) -> tuple:
        """
        The end pose (x, y, yaw); yaw is the start's plus the heading changes, not wrapped.
        """
    @property
    def length(self) -> float:
        """
        The distance the reference point drives (world units; turns in place add nothing).
        """
    @property
    def segments(self) -> numpy.ndarray:
        """
        A fresh structured array (K,): kind (str: 'left', 'straight', 'right' or 'turn-in-place'), length (float64) and radius (float64).
        """
    @property
    def start(self) -> tuple:
        """
        The start pose (x, y, yaw).
        """
class MovingAIQuery:
    """
    One query (line) of a MovingAI .scen file.
    """
    def __repr__(self) -> str:
        ...
    @property
    def bucket(self) -> int:
        """
        The scenario's difficulty bucket.
        """
    @property
    def goal(self) -> tuple:
        """
        (x, y): the goal cell, as start.
        """
    @property
    def map(self) -> str:
        """
        The map's name as the scenario gives it, e.g. 'maps/dao/arena.map' (bytes that are
        not UTF-8 read as U+FFFD).
        """
    @property
    def map_height(self) -> int:
        """
        The map's height in cells.
        """
    @property
    def map_width(self) -> int:
        """
        The map's width in cells.
        """
    @property
    def octile_length(self) -> float:
        """
        The shortest 8-connected path (diagonal steps sqrt 2, no corner cutting); an any-angle
        path may only undercut it.
        """
    @property
    def start(self) -> tuple:
        """
        (x, y): the start cell, which is also the start point in read_movingai_map's frame.
        """
def any_angle_optimum(grid: OccupancyGrid, start: typing.Any, goal: typing.Any) -> AnyAngleOptimum:
    """
    The shortest path from start to goal ((x, y), world units) made of straight segments that
    segment_is_free accepts in the direction travelled: A* on the visibility graph of the blocked
    cells' convex corners (cells outside the grid count as blocked), each nudged 1e-6 cells into
    the free cell that sees it. The optimum that RRT* converges to. Raises ValueError for a start
    or goal that is non-finite, outside the grid or on an occupied cell.
    """
def candidate_curves(model: MotionModel, start: typing.Any, goal: typing.Any) -> list[Curve]:
    """
    Every admissible word's curve from `start` to `goal`, cheapest first (at most 6 for 'dubins', 44 for
    'reeds-shepp', which cover its 48 words, 1 for 'point-turn'; the same curve may come from two words).
    """
def cast_ray(geometry: GridGeometry, origin: typing.Any, direction: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex, stop_at: OccupancyGrid = None) -> tuple[numpy.typing.NDArray[numpy.int64], numpy.typing.NDArray[numpy.float64], bool]:
    """
    Exact traversal: (cells (N, 2) int64 as (ix, iy), entry distances (N,), hit) for every cell
    entered at a distance <= max_range; with stop_at (an OccupancyGrid of the same geometry) it
    ends at the first occupied cell and hit tells whether it did. Exact corner crossings step in
    y first.
    """
def curve_costs(model: MotionModel, starts: typing.Any, goals: typing.Any) -> numpy.typing.NDArray[numpy.float64]:
    """
    The cost of the shortest curve from each start to its goal: starts and goals (N, 3) arrays of finite
    (x, y, yaw); returns (N,) float64. Releases the GIL.
    """
def default_rrt_star_gamma(free_area: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    1.1 * sqrt(6 free_area / pi): Karaman & Frazzoli's RRT* radius bound for the plane, with margin.
    """
def direction_from_degrees(angle_deg: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float]:
    """
    (cos a, sin a), exact at multiples of 90 degrees and symmetric at 45.
    """
def distance_transform(grid: OccupancyGrid) -> numpy.typing.NDArray[numpy.float64]:
    """
    float64 (height, width): Euclidean distance (world units) from each cell's centre to the centre
    of the nearest occupied cell; 0 on occupied cells, inf when none is occupied. Exact.
    """
def inflate_obstacles(grid: OccupancyGrid, radius: typing.SupportsFloat | typing.SupportsIndex) -> OccupancyGrid:
    """
    A copy whose occupied cells are the occupied cells of grid plus every cell with a point closer
    than radius (world units) to a point of an occupied cell. Raises ValueError for radius < 0.
    """
def insert_endpoint_scans(grid: LogOddsGrid, model: SensorModel, origins: typing.Any, endpoints: typing.Any, offsets: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex, mode: str = 'per_scan') -> InsertStats:
    """
    Insert S scans given as endpoints in one call: origins (S, 2), endpoints (N, 2) and integer
    offsets (S + 1,): scan i's beams are endpoints[offsets[i]:offsets[i + 1]]. offsets starts at
    0, never decreases and ends at N. The same as S insert_scan_endpoints calls, validated
    before the first update.
    mode 'per-scan' (each cell once per scan, occupied wins; OctoMap's insertPointCloud) or
    'per-beam' (each beam in turn; insertRay); 'per_scan' and 'per_beam' are accepted too.
    """
def insert_scan(grid: LogOddsGrid, model: SensorModel, origin: typing.Any, angles_deg: typing.Any, ranges: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex, mode: str = 'per_scan') -> InsertStats:
    """
    Insert one scan: beam angles (B,) in degrees and ranges (B,), +inf or > max_range a miss.
    Raises ValueError for a bad origin, negative or NaN ranges, non-finite angles, wrong shapes
    or max_range <= 0; nothing is written then.
    mode 'per-scan' (each cell once per scan, occupied wins; OctoMap's insertPointCloud) or
    'per-beam' (each beam in turn; insertRay); 'per_scan' and 'per_beam' are accepted too.
    """
def insert_scan_endpoints(grid: LogOddsGrid, model: SensorModel, origin: typing.Any, endpoints: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex, mode: str = 'per_scan') -> InsertStats:
    """
    Insert one scan given as beam endpoints (B, 2): a beam no longer than max_range is a hit
    and ends in the cell it enters at its endpoint (on a cell boundary, the cell beyond it).
    Raises ValueError like insert_scan.
    mode 'per-scan' (each cell once per scan, occupied wins; OctoMap's insertPointCloud) or
    'per-beam' (each beam in turn; insertRay); 'per_scan' and 'per_beam' are accepted too.
    """
def insert_scans(grid: LogOddsGrid, model: SensorModel, origins: typing.Any, angles_deg: typing.Any, ranges: typing.Any, max_range: typing.SupportsFloat | typing.SupportsIndex, mode: str = 'per_scan') -> InsertStats:
    """
    Insert S scans in one call: origins (S, 2), angles_deg (S, B), ranges (S, B); the same as S
    insert_scan calls. Everything is validated before the first update, so a bad scan leaves
    the grid untouched; the error names the scan.
    mode 'per-scan' (each cell once per scan, occupied wins; OctoMap's insertPointCloud) or
    'per-beam' (each beam in turn; insertRay); 'per_scan' and 'per_beam' are accepted too.
    """
def library_versions() -> dict[str, str]:
    """
    The libraries this module was compiled against, name -> version ('3.4.0'): Eigen and OMPL from
    their headers, OctoMap (the C++ tests' reference, not linked) from the CMake package found at
    build time when one was, and pybind11.
    """
def log_odds_to_probability(log_odds: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    p = 1 / (1 + exp(-l)).
    """
def memory_limit() -> int:
    """
    The most bytes one grid, scratch buffer, output array or planner tree may take; a request
    beyond it raises ValueError before anything is allocated. It starts as GRIDNAV_MEMORY_LIMIT
    (e.g. '8GB') when that is set, otherwise half of the machine's physical memory.
    """
def physical_memory() -> int:
    """
    Bytes of physical memory of the machine; 0 when unknown.
    """
def planner_defaults() -> dict:
    """
    The default of every planner option (PlannerOptions' initial values), as the keyword arguments of
    Planner take them; keep_running None: the planner's own choice (its 'anytime').
    """
def planner_registry() -> tuple:
    """
    The planners, in order: one dict each with name, aliases, title, kind ('single-tree', 'two-trees',
    'exact-search' or 'lattice-search'), point and poses (whether it plans for a point robot, and for a
    robot with a heading), anytime (improves its path while it runs: keep_running's default), options (the
    options it reads) and summary (one line). The one table the Python package derives its planner
    choices, traits and help from.
    """
def probability_to_log_odds(probability: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Raises ValueError unless 0 < probability < 1.
    """
def read_movingai_map(path: os.PathLike | str | bytes) -> OccupancyGrid:
    """
    The OccupancyGrid of a MovingAI .map file: geometry (W, H, resolution 1, origin (-0.5, -0.5)), so
    that map column x, row y (row 0 at the top) is cell (x, y) with its centre at the point (x, y).
    '.', 'G' and 'S' are free, every other character occupied. Raises OSError (FileNotFoundError,
    ...) for a file that cannot be opened, ValueError naming the file, the line and what was
    expected for a malformed one.
    """
def read_movingai_scenario(path: os.PathLike | str | bytes) -> list[MovingAIQuery]:
    """
    Every query of a MovingAI .scen file, in order: list[MovingAIQuery]. Raises OSError for a file
    that cannot be opened, ValueError naming the file and the line for a line without the nine
    fields, a field that is not a number, or a start or goal outside the query's map.
    """
def require_memory(bytes: typing.SupportsFloat | typing.SupportsIndex, what: str, caller: str) -> None:
    """
    Raise ValueError '<caller>: <what> needs N of memory; the limit is M (...)' when bytes exceeds
    memory_limit(): the check the core makes, for the Python package's own large arrays.
    """
def segment_is_free(grid: OccupancyGrid, start: typing.Any, end: typing.Any) -> bool:
    """
    True when the straight segment crosses no occupied cell (the exact traversal from start, exact
    corner crossings stepping in y first) and both ends lie inside the grid.
    """
def set_memory_limit(limit: typing.Any) -> None:
    """
    Set the memory limit for this process: a number of bytes (int), a text with a decimal unit
    ('512MB', '8GB', '1.5e9'), or None for the default (GRIDNAV_MEMORY_LIMIT, else half of the
    physical memory). Raises TypeError or ValueError for anything else.
    """
def shortest_curve(model: MotionModel, start: typing.Any, goal: typing.Any) -> Curve:
    """
    The minimum-cost curve of `model` from `start` to `goal` (each (x, y, yaw), finite). Exact for
    'dubins', for 'reeds-shepp' at unit costs (with other factors, the cheapest Reeds-Shepp word) and for
    'point-turn'; coincident poses give the empty curve.
    """
def tree_curve_points(model: MotionModel, nodes: typing.Any, parents: typing.Any, spacing: typing.Any, child_to_parent: bool = False) -> numpy.typing.NDArray[numpy.float64]:
    """
    The edges of a search tree as `model` drives them, for a picture: nodes (N, 3) finite (x, y, yaw),
    parents (N,) integers (-1 for a root, else another vertex's index). For each vertex with a parent,
    in order, the positions along the model's cheapest curve from its parent to it (child_to_parent:
    from it to its parent, as RRT-Connect's goal tree drives them), at most `spacing` (> 0) apart as
    Curve.sample gives them, a row of NaN between two edges: float64 (M, 2), one polyline whose NaN
    rows split it into the edges; (0, 2) when no vertex has a parent. Raises ValueError naming the
    argument (a bad parent index, spacing, or more points than the memory limit). Releases the GIL.
    """
INSERT_MODES: tuple = ('per-scan', 'per-beam')
NEAREST_NEIGHBORS: tuple = ('gnat', 'sqrt-approx', 'linear')
PLANNERS: tuple = ('rrt', 'rrt-star', 'rrt-connect', 'informed-rrt-star', 'any-angle', 'hybrid-a-star')

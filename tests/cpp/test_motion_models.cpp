// The motion models' exact steering (motion_model.hpp) against OMPL's independent Dubins and
// Reeds-Shepp state spaces on thousands of seeded random pose pairs: every curve ends at its goal, the
// optimum's length is OMPL's distance, and its poses are OMPL's interpolated states (where the optimum
// is not unique, those of one of the optima; such ties are counted). Then the cost factors, truncation by cost, sampling, degenerate poses, the
// curve-free cost of the cheapest curve (bit for bit the cheapest curve's cost) and the validation of
// models.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include "gridnav/free_cell_sampler.hpp"
#include "gridnav/grid_geometry.hpp"
#include "gridnav/motion_model.hpp"
#include "gridnav/occupancy_grid.hpp"
#include "gridnav/se2_curve.hpp"
#include "gridnav/se2_space.hpp"

using namespace gridnav;
namespace ob = ompl::base;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTolerance = 1e-9;  // relative to the scale: max(turning radius, coordinates)
const double kRadii[] = {0.25, 1.0, 3.7, 40.0};

MotionModel dubins(double r) { return MotionModel{MotionKind::Dubins, r, 1.0, 0.0, 0.0}; }
MotionModel reeds_shepp(double r, double reverse = 1.0, double gear = 0.0) {
    return MotionModel{MotionKind::ReedsShepp, r, reverse, gear, 0.0};
}
MotionModel point_turn(double rotation = 0.0) { return MotionModel{MotionKind::PointTurn, 1.0, 1.0, 0.0, rotation}; }

// Pose pairs within `extent` turning radii of each other (a mix of near ones, where the CCC and
// four- and five-segment words win, and far ones), headings anywhere, some beyond [-pi, pi).
struct PosePair {
    Pose2 from;
    Pose2 to;
};
std::vector<PosePair> random_pairs(std::uint64_t seed, int n, double r) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    const double extents[] = {0.5, 2.0, 4.0, 12.0};
    std::vector<PosePair> pairs;
    for (int i = 0; i < n; ++i) {
        const double extent = extents[i % 4] * r;
        const Pose2 from{50.0 * r * unit(rng), 50.0 * r * unit(rng), 4.0 * kPi * unit(rng)};
        const Pose2 to{from.x + extent * unit(rng), from.y + extent * unit(rng), 4.0 * kPi * unit(rng)};
        pairs.push_back({from, to});
    }
    return pairs;
}

// Goals where words meet their limits, around a start `o` at turning radius r: aligned ahead and
// behind, within 1e-14 of aligned, within 1e-9 and 1e-6 of the start, half turns, on the start's
// circles, concentric circles, circles 4 r apart (where C C C words begin) and just inside.
std::vector<Pose2> degenerate_goals(const Pose2& o, double r) {
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    auto at = [&](double ahead, double left, double turn) {
        return Pose2{o.x + r * (ahead * c - left * s), o.y + r * (ahead * s + left * c), o.yaw + turn};
    };
    return {
        at(5.0, 0.0, 0.0),           at(5.0, 1e-14, 1e-15),  at(5.0, -1e-14, -1e-15), at(1e-9, 0.0, 0.0),
        at(-5.0, 0.0, 0.0),          at(-1e-6, 0.0, 0.0),    at(0.0, 2.0, kPi),       at(0.0, -2.0, kPi),
        at(0.0, 0.0, kPi),           at(0.0, 0.0, 1e-13),    at(0.0, 0.0, -1e-13),    at(1.0, 1.0, 0.5 * kPi),
        at(0.0, 4.0, 0.0),           at(0.0, 4.0 - 1e-13, 0.0), at(2.0, 0.0, kPi),    at(4.0, 0.0, 0.0),
        at(std::sin(1.0), 1.0 - std::cos(1.0), 1.0),  // on the start's left circle
    };
}

double scale_of(const Pose2& a, const Pose2& b, double r) {
    return std::max({r, std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)});
}

// Position within tol * scale, heading within tol (mod 2 pi).
bool poses_agree(const Pose2& a, const Pose2& b, double scale, double tol = kTolerance) {
    return std::hypot(a.x - b.x, a.y - b.y) <= tol * scale && std::abs(wrap_angle(a.yaw - b.yaw)) <= tol;
}

// The pose `s` of travelled length along a curve driven at unit cost (truncation is the tool).
Pose2 pose_at_length(const Curve& c, double s) {
    return truncate_by_cost(reeds_shepp(1.0), c, s).end();
}

// An OMPL SE(2) state of a space, freed with it.
struct OmplState {
    const ob::StateSpace& space;
    ob::State* state;
    OmplState(const ob::StateSpace& sp, const Pose2& p) : space(sp), state(sp.allocState()) {
        auto* se2 = state->as<ob::SE2StateSpace::StateType>();
        se2->setXY(p.x, p.y);
        se2->setYaw(wrap_angle(p.yaw));
    }
    ~OmplState() { space.freeState(state); }
    OmplState(const OmplState&) = delete;
    OmplState& operator=(const OmplState&) = delete;
};

Pose2 pose_of(const ob::State* s) {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return {se2->getX(), se2->getY(), se2->getYaw()};
}

// The candidates as long as the optimum (to the tolerance of the length comparison): the optimum first, then those of
// another shape. More than one: the optimum is not unique (Reeds-Shepp's C|C|C words come in pairs of
// equal length), and OMPL may have picked any of them.
std::vector<const Curve*> optima(const std::vector<Curve>& candidates, double scale) {
    std::vector<const Curve*> out{&candidates.front()};
    for (std::size_t i = 1; i < candidates.size(); ++i) {
        const Curve& other = candidates[i];
        if (other.length() - candidates.front().length() > kTolerance * scale) break;
        bool new_shape = true;
        for (const Curve* seen : out) {
            bool same = true;
            for (double f = 0.05; f < 1.0 && same; f += 0.05) {
                same = poses_agree(pose_at_length(*seen, f * seen->length()), pose_at_length(other, f * other.length()), scale);
            }
            if (same) new_shape = false;
        }
        if (new_shape) out.push_back(&other);
    }
    return out;
}

struct CrossCheck {
    int pairs = 0;
    int ties = 0;          // pairs whose optimum is not unique
    int interpolated = 0;  // pairs compared with OMPL's interpolated states
    double worst_length = 0.0;  // |length - OMPL's distance| / r
    double worst_pose = 0.0;    // |pose - OMPL's interpolated state| / scale
};

void cross_check(const MotionModel& model, const ob::StateSpace& space, std::uint64_t seed, int n, CrossCheck& out) {
    const double r = model.turning_radius;
    const double fractions[] = {0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0};
    for (const PosePair& p : random_pairs(seed, n, r)) {
        const double scale = scale_of(p.from, p.to, r);
        const std::vector<Curve> candidates = candidate_curves(model, p.from, p.to);
        REQUIRE(!candidates.empty());
        for (const Curve& c : candidates) {  // every word's curve, not only the optimum, reaches the goal
            REQUIRE(poses_agree(c.start, p.from, 0.0, 0.0));
            REQUIRE(poses_agree(c.end(), p.to, scale));
        }
        const Curve& best = candidates.front();
        const Curve shortest = shortest_curve(model, p.from, p.to);
        REQUIRE(shortest.segments.size() == best.segments.size());
        for (const CurveSegment& s : best.segments) REQUIRE(std::abs(s.length) > 0.0);

        OmplState a(space, p.from), b(space, p.to);
        const double ompl_length = space.distance(a.state, b.state);
        const double length_error = std::abs(best.length() - ompl_length) / r;
        out.worst_length = std::max(out.worst_length, length_error);
        INFO("from (" << p.from.x << ", " << p.from.y << ", " << p.from.yaw << ") to (" << p.to.x << ", " << p.to.y
                      << ", " << p.to.yaw << "), r " << r << ": gridnav " << best.length() << ", OMPL " << ompl_length);
        REQUIRE(length_error <= kTolerance);
        ++out.pairs;

        // OMPL's curve, at several fractions of its length, must be the optimum; where the optimum is
        // not unique, one of the optima (counted apart).
        const std::vector<const Curve*> tied = optima(candidates, scale);
        if (tied.size() > 1) ++out.ties;
        ob::State* mid = space.allocState();
        std::vector<Pose2> theirs;
        for (const double f : fractions) {
            space.interpolate(a.state, b.state, f, mid);
            theirs.push_back(pose_of(mid));
        }
        double closest = std::numeric_limits<double>::infinity();
        for (const Curve* c : tied) {
            double worst = 0.0;
            for (std::size_t k = 0; k < theirs.size(); ++k) {
                const Pose2 ours = pose_at_length(*c, fractions[k] * c->length());
                worst = std::max({worst, std::hypot(ours.x - theirs[k].x, ours.y - theirs[k].y) / scale,
                                  std::abs(wrap_angle(ours.yaw - theirs[k].yaw))});
            }
            closest = std::min(closest, worst);
        }
        out.worst_pose = std::max(out.worst_pose, closest);
        CHECK(closest <= kTolerance);
        ++out.interpolated;
        space.freeState(mid);
    }
}

}  // namespace

TEST_CASE("Dubins curves: every word ends at the goal, the optimum is OMPL's DubinsStateSpace") {
    CrossCheck total;
    std::uint64_t seed = 1957;
    for (const double r : kRadii) {
        const ob::DubinsStateSpace space(r);
        cross_check(dubins(r), space, seed++, 1500, total);
    }
    MESSAGE("Dubins: " << total.pairs << " pairs compared with OMPL's distance and interpolate, " << total.ties
                       << " of them ties (OMPL's curve one of the optima); worst length error " << total.worst_length
                       << " r, worst pose error " << total.worst_pose);
    CHECK(total.interpolated == 6000);
    CHECK(total.ties * 100 < total.pairs);  // ties of Dubins words are rare
}

TEST_CASE("Reeds-Shepp curves: every word ends at the goal, the optimum is OMPL's ReedsSheppStateSpace") {
    CrossCheck total;
    std::uint64_t seed = 1990;
    for (const double r : kRadii) {
        const ob::ReedsSheppStateSpace space(r);
        cross_check(reeds_shepp(r), space, seed++, 1500, total);
    }
    MESSAGE("Reeds-Shepp: " << total.pairs << " pairs compared with OMPL's distance and interpolate, " << total.ties
                            << " of them ties (OMPL's curve one of the optima); worst length error "
                            << total.worst_length << " r, worst pose error " << total.worst_pose);
    CHECK(total.interpolated == 6000);
    CHECK(total.ties < total.pairs);  // most optima are unique
}

TEST_CASE("Reeds-Shepp words: up to 44 candidates (48 words); optima of 3, 4 and 5 segments and with cusps all occur") {
    // Which shapes win: a family that never wins would not be tested by the comparison above.
    int by_segments[6] = {0, 0, 0, 0, 0, 0};
    int with_cusp = 0;
    for (const PosePair& p : random_pairs(48, 2000, 1.0)) {
        const std::vector<Curve> candidates = candidate_curves(reeds_shepp(1.0), p.from, p.to);
        REQUIRE(candidates.size() <= 44);
        const Curve& best = candidates.front();
        REQUIRE(best.segments.size() <= 5);
        ++by_segments[best.segments.size()];
        if (direction_changes(best) > 0) ++with_cusp;
    }
    MESSAGE("optimal Reeds-Shepp curves by segment count 1..5: " << by_segments[1] << ", " << by_segments[2] << ", "
                                                                << by_segments[3] << ", " << by_segments[4] << ", "
                                                                << by_segments[5] << "; with a cusp " << with_cusp);
    CHECK(by_segments[3] > 0);
    CHECK(by_segments[4] > 0);
    CHECK(by_segments[5] > 0);
    CHECK(with_cusp > 0);
}

TEST_CASE("degenerate poses: coincident, aligned, nearly aligned, behind, half turns, concentric circles") {
    for (const double r : kRadii) {
        const MotionModel d = dubins(r), rs = reeds_shepp(r);
        const ob::DubinsStateSpace dubins_space(r);
        const ob::ReedsSheppStateSpace rs_space(r);
        const Pose2 o{3.0 * r, -2.0 * r, 0.4};
        const double c = std::cos(o.yaw), s = std::sin(o.yaw);
        auto at = [&](double ahead, double left, double turn) {
            return Pose2{o.x + r * (ahead * c - left * s), o.y + r * (ahead * s + left * c), o.yaw + turn};
        };
        for (const Pose2& g : degenerate_goals(o, r)) {
            const double scale = scale_of(o, g, r);
            INFO("r " << r << ", goal (" << g.x << ", " << g.y << ", " << g.yaw << ")");
            for (const MotionModel& m : {d, rs}) {
                const Curve curve = shortest_curve(m, o, g);
                CHECK(poses_agree(curve.end(), g, scale));
                for (const CurveSegment& seg : curve.segments) CHECK(std::abs(seg.length) > 1e-12 * r);
                const ob::StateSpace& space = m.kind == MotionKind::Dubins ? static_cast<const ob::StateSpace&>(dubins_space)
                                                                            : rs_space;
                OmplState a(space, o), b(space, g);
                const double ompl = space.distance(a.state, b.state);
                // OMPL's Dubins treats a goal within 1e-6 r of the start with nearly its heading as
                // the straight to it, even behind the start: gridnav drives the loop that needs.
                const bool ompl_shortcut = m.kind == MotionKind::Dubins && std::hypot(g.x - o.x, g.y - o.y) < 1e-6 * r &&
                                           std::abs(wrap_angle(g.yaw - o.yaw)) < 1e-6;
                if (!ompl_shortcut) CHECK(std::abs(curve.length() - ompl) <= kTolerance * r);
            }
        }
        // Coincident poses, also with the heading a full turn apart: the empty curve, of cost 0.
        for (const MotionModel& m : {d, rs, point_turn(0.3)}) {
            for (const Pose2& same : {o, Pose2{o.x, o.y, o.yaw + 2.0 * kPi}, Pose2{o.x, o.y, o.yaw - 6.0 * kPi}}) {
                const Curve curve = shortest_curve(m, o, same);
                CHECK(curve.segments.empty());
                CHECK(curve_cost(m, curve) == 0.0);
            }
        }
        // Straight ahead, straight behind: one segment, exactly the distance.
        const Curve ahead = shortest_curve(d, o, at(5.0, 0.0, 0.0));
        REQUIRE(ahead.segments.size() == 1);
        CHECK(ahead.segments[0].kind == SegmentKind::Straight);
        CHECK(ahead.segments[0].length == doctest::Approx(5.0 * r).epsilon(1e-12));
        const Curve behind = shortest_curve(rs, o, at(-5.0, 0.0, 0.0));
        REQUIRE(behind.segments.size() == 1);
        CHECK(behind.segments[0].length == doctest::Approx(-5.0 * r).epsilon(1e-12));
        // A goal just behind a Dubins car costs a loop: 2 pi r and a bit, never the straight back.
        CHECK(shortest_curve(d, o, at(-1e-6, 0.0, 0.0)).length() > 2.0 * kPi * r);
        // A half turn on the spot: Reeds-Shepp's is pi r (three arcs with cusps), as OMPL's.
        CHECK(shortest_curve(rs, o, at(0.0, 0.0, kPi)).length() == doctest::Approx(kPi * r).epsilon(1e-12));
    }
}

TEST_CASE("curves are deterministic: the same call gives the same segments bit for bit") {
    for (const PosePair& p : random_pairs(7, 200, 2.0)) {
        for (const MotionModel& m : {dubins(2.0), reeds_shepp(2.0, 1.5, 0.7), point_turn(0.4)}) {
            const Curve a = shortest_curve(m, p.from, p.to), b = shortest_curve(m, p.from, p.to);
            REQUIRE(a.segments.size() == b.segments.size());
            for (std::size_t i = 0; i < a.segments.size(); ++i) {
                CHECK(a.segments[i].kind == b.segments[i].kind);
                CHECK(a.segments[i].length == b.segments[i].length);
                CHECK(a.segments[i].radius == b.segments[i].radius);
            }
        }
    }
}

namespace {

bool same_bits(double a, double b) {
    std::uint64_t x = 0, y = 0;
    std::memcpy(&x, &a, sizeof a);
    std::memcpy(&y, &b, sizeof b);
    return x == y;
}

// Every model and cost factor the fast cost is compared under.
std::vector<MotionModel> cost_models() {
    return {dubins(0.25),          dubins(1.0),           dubins(40.0),
            reeds_shepp(1.0),      reeds_shepp(3.7, 2.0), reeds_shepp(0.25, 1.0, 0.125),
            reeds_shepp(40.0, 3.0, 40.0), reeds_shepp(1.0, 1.0, 5.0), point_turn(0.0),
            point_turn(0.5),       point_turn(3.0)};
}

std::string label_of(const MotionModel& m) {
    std::ostringstream out;
    out << motion_kind_name(m.kind);
    if (m.kind == MotionKind::PointTurn) out << " (rotation " << m.rotation_cost << ")";
    else out << " (r " << m.turning_radius << ", reverse " << m.reverse_cost << ", gear " << m.gear_change_cost << ")";
    return out.str();
}

// Nanoseconds per call of `cost` over `pairs`, the fastest of three rounds; `sink` keeps the calls.
template <class Cost>
double ns_per_call(const std::vector<PosePair>& pairs, Cost&& cost, double& sink) {
    double best = std::numeric_limits<double>::infinity();
    for (int round = 0; round < 3; ++round) {
        const auto t0 = std::chrono::steady_clock::now();
        for (const PosePair& p : pairs) sink += cost(p.from, p.to);
        const auto t1 = std::chrono::steady_clock::now();
        best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(pairs.size()));
    }
    return best;
}

}  // namespace

TEST_CASE("shortest_curve_cost is curve_cost of shortest_curve, bit for bit, on random and degenerate pairs") {
    int compared = 0, zero = 0;
    std::uint64_t seed = 2718;
    for (const MotionModel& m : cost_models()) {
        const double r = m.kind == MotionKind::PointTurn ? 1.0 : m.turning_radius;
        std::vector<PosePair> pairs = random_pairs(seed++, 5000, r);
        const int random_count = static_cast<int>(pairs.size());
        // Degenerate pairs around a few starts, among them far from the origin (coordinates 1e6 turning
        // radii) and with headings many turns away (wrapped through fmod).
        for (const Pose2& o : {Pose2{3.0 * r, -2.0 * r, 0.4}, Pose2{0.0, 0.0, 0.0}, Pose2{-1e6 * r, 2e6 * r, -kPi},
                               Pose2{r, r, 1e3}, Pose2{-7.0 * r, 0.5 * r, 0.5 * kPi}}) {
            for (const Pose2& g : degenerate_goals(o, r)) pairs.push_back({o, g});
            pairs.push_back({o, o});                                      // coincident
            pairs.push_back({o, Pose2{o.x, o.y, o.yaw + 2.0 * kPi}});     // a full turn apart
            pairs.push_back({o, Pose2{o.x + 1e-13 * r, o.y, o.yaw}});     // within the coincidence tolerance
            pairs.push_back({o, Pose2{o.x, o.y, o.yaw + kPi}});           // a half turn on the spot
            pairs.push_back({o, Pose2{o.x + 1e-3 * r, o.y - 1e-3 * r, o.yaw - 1e-3}});
        }
        INFO(label_of(m));
        for (const PosePair& p : pairs) {
            const double slow = curve_cost(m, shortest_curve(m, p.from, p.to));
            const double fast = shortest_curve_cost(m, p.from, p.to);
            INFO("from (" << p.from.x << ", " << p.from.y << ", " << p.from.yaw << ") to (" << p.to.x << ", " << p.to.y
                          << ", " << p.to.yaw << "): curve " << slow << ", fast " << fast);
            REQUIRE(same_bits(fast, slow));
            ++compared;
            if (fast == 0.0) ++zero;
        }
        CHECK(random_count == 5000);
    }
    MESSAGE("shortest_curve_cost: " << compared << " pairs over " << cost_models().size()
                                    << " models, bit for bit; " << zero << " of them coincident (cost 0)");
    CHECK(zero >= 3 * 5 * static_cast<int>(cost_models().size()));  // the coincident pairs were among them
    // It validates as shortest_curve does.
    CHECK_THROWS_AS(shortest_curve_cost(dubins(0.0), Pose2{}, Pose2{1, 1, 1}), std::invalid_argument);
    CHECK_THROWS_AS(shortest_curve_cost(reeds_shepp(1.0, 0.5), Pose2{}, Pose2{1, 1, 1}), std::invalid_argument);
    CHECK_THROWS_AS(shortest_curve_cost(point_turn(-1.0), Pose2{}, Pose2{1, 1, 1}), std::invalid_argument);
    CHECK_THROWS_AS(shortest_curve_cost(dubins(1.0), Pose2{std::nan(""), 0, 0}, Pose2{}), std::invalid_argument);
    CHECK_THROWS_AS(shortest_curve_cost(reeds_shepp(1.0), Pose2{}, Pose2{0, 0, std::numeric_limits<double>::infinity()}),
                    std::invalid_argument);
}

TEST_CASE("Se2Space::distance is the cost of its curve, bit for bit") {
    OccupancyGrid grid(GridGeometry(8, 8, 1.0, 0.0, 0.0));
    const FreeCellSampler free_cells(grid);
    for (const MotionModel& m : cost_models()) {
        const Se2Space space(free_cells, m);
        for (const PosePair& p : random_pairs(77, 300, 1.0)) {
            REQUIRE(same_bits(space.distance(p.from, p.to), curve_cost(m, space.curve(p.from, p.to))));
        }
    }
}

TEST_CASE("shortest_curve_cost's time per call beside curve_cost of shortest_curve (printed, not asserted)") {
    const std::vector<PosePair> pairs = random_pairs(31415, 5000, 1.0);
    double sink = 0.0;
    for (const MotionModel& m : {dubins(1.0), reeds_shepp(1.0), reeds_shepp(1.0, 2.0, 1.0), point_turn(0.5)}) {
        const double curve_ns = ns_per_call(pairs, [&](const Pose2& a, const Pose2& b) { return curve_cost(m, shortest_curve(m, a, b)); }, sink);
        const double fast_ns = ns_per_call(pairs, [&](const Pose2& a, const Pose2& b) { return shortest_curve_cost(m, a, b); }, sink);
        MESSAGE(label_of(m) << ": curve_cost(shortest_curve) " << curve_ns << " ns, shortest_curve_cost " << fast_ns
                            << " ns per call");
    }
    CHECK(std::isfinite(sink));
}

TEST_CASE("Reeds-Shepp with cost factors: between the unit-cost length and the unit-cost optimum's weighted cost") {
    int cheaper = 0, pairs = 0;
    for (const double r : {1.0, 5.0}) {
        for (const auto& factors : {std::pair<double, double>{2.0, 0.0}, {1.0, 0.5}, {3.0, 1.0}}) {
            const MotionModel weighted = reeds_shepp(r, factors.first, factors.second * r), unit = reeds_shepp(r);
            for (const PosePair& p : random_pairs(11, 500, r)) {
                const double scale = scale_of(p.from, p.to, r);
                const Curve best = shortest_curve(weighted, p.from, p.to);
                const Curve shortest = shortest_curve(unit, p.from, p.to);
                REQUIRE(poses_agree(best.end(), p.to, scale));
                const double cost = curve_cost(weighted, best);
                CHECK(cost <= curve_cost(weighted, shortest) + 1e-12 * scale);
                CHECK(cost >= shortest.length() - 1e-12 * scale);
                CHECK(best.length() >= shortest.length() - 1e-12 * scale);
                // The cost is its definition: forward length, reverse length x factor, gear changes.
                double forward = 0.0, reverse = 0.0;
                for (const CurveSegment& s : best.segments) (s.length > 0.0 ? forward : reverse) += std::abs(s.length);
                CHECK(cost == doctest::Approx(forward + factors.first * reverse +
                                              factors.second * r * direction_changes(best)).epsilon(1e-12));
                if (cost < curve_cost(weighted, shortest) - 1e-9 * scale) ++cheaper;
                ++pairs;
            }
        }
    }
    MESSAGE("weighted Reeds-Shepp: " << cheaper << " of " << pairs << " pairs found a curve cheaper than the shortest");
    CHECK(cheaper > 0);  // the factors change the choice, not only the price
}

TEST_CASE("symmetry: Reeds-Shepp at unit costs and PointTurn without rotation cost, never Dubins") {
    CHECK_FALSE(symmetric(dubins(1.0)));
    CHECK(symmetric(reeds_shepp(1.0)));
    CHECK(symmetric(reeds_shepp(1.0, 1.0, 2.0)));
    CHECK_FALSE(symmetric(reeds_shepp(1.0, 2.0)));
    CHECK(symmetric(point_turn(0.0)));
    CHECK_FALSE(symmetric(point_turn(0.5)));
    int dubins_asymmetric = 0, rs_asymmetric = 0, turn_asymmetric = 0;
    for (const PosePair& p : random_pairs(3, 500, 1.0)) {
        const double scale = scale_of(p.from, p.to, 1.0);
        for (const MotionModel& m : {reeds_shepp(1.0), reeds_shepp(1.0, 1.0, 0.8), point_turn(0.0)}) {
            CHECK(curve_cost(m, shortest_curve(m, p.from, p.to)) ==
                  doctest::Approx(curve_cost(m, shortest_curve(m, p.to, p.from))).epsilon(1e-12).scale(scale));
        }
        auto asymmetric = [&](const MotionModel& m) {
            return std::abs(curve_cost(m, shortest_curve(m, p.from, p.to)) -
                            curve_cost(m, shortest_curve(m, p.to, p.from))) > 1e-6;
        };
        dubins_asymmetric += asymmetric(dubins(1.0));
        rs_asymmetric += asymmetric(reeds_shepp(1.0, 2.0));
        turn_asymmetric += asymmetric(point_turn(0.5));
    }
    CHECK(dubins_asymmetric > 0);
    CHECK(rs_asymmetric > 0);
    CHECK(turn_asymmetric > 0);
}

TEST_CASE("PointTurn: turn to face the goal, straight, turn to its heading; one turn on the spot") {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int i = 0; i < 2000; ++i) {
        const Pose2 from{100.0 * unit(rng), 100.0 * unit(rng), 10.0 * unit(rng)};
        const Pose2 to{from.x + 20.0 * unit(rng), from.y + 20.0 * unit(rng), 10.0 * unit(rng)};
        const double rotation = 0.25 * (i % 5);
        const MotionModel m = point_turn(rotation);
        const Curve curve = shortest_curve(m, from, to);
        const double scale = scale_of(from, to, 0.0);
        REQUIRE(poses_agree(curve.end(), to, scale));
        REQUIRE(curve.segments.size() == 3);
        CHECK(curve.segments[0].kind == SegmentKind::TurnInPlace);
        CHECK(curve.segments[1].kind == SegmentKind::Straight);
        CHECK(curve.segments[2].kind == SegmentKind::TurnInPlace);
        // Independently: the bearing of the goal, each turn the shorter way.
        const double distance = std::hypot(to.x - from.x, to.y - from.y);
        const double bearing = std::atan2(to.y - from.y, to.x - from.x);
        const double first = std::remainder(bearing - from.yaw, 2.0 * kPi);
        const double second = std::remainder(to.yaw - bearing, 2.0 * kPi);
        CHECK(std::abs(curve.segments[0].length) <= kPi);
        CHECK(std::abs(curve.segments[2].length) <= kPi);
        CHECK(curve.length() == doctest::Approx(distance).epsilon(1e-14));
        CHECK(curve_cost(m, curve) ==
              doctest::Approx(distance + rotation * (std::abs(first) + std::abs(second))).epsilon(1e-12));
        CHECK(direction_changes(curve) == 0);
        // On the spot: one turn.
        const Curve spot = shortest_curve(m, from, Pose2{from.x, from.y, to.yaw});
        REQUIRE(spot.segments.size() == 1);
        CHECK(spot.segments[0].kind == SegmentKind::TurnInPlace);
        CHECK(std::abs(spot.segments[0].length) == doctest::Approx(std::abs(std::remainder(to.yaw - from.yaw, 2.0 * kPi))));
    }
    // Facing the goal already: the straight alone; a half turn goes clockwise.
    const Curve straight = shortest_curve(point_turn(1.0), Pose2{0, 0, 0}, Pose2{3, 0, 0});
    REQUIRE(straight.segments.size() == 1);
    CHECK(straight.segments[0].length == 3.0);
    const Curve half = shortest_curve(point_turn(1.0), Pose2{0, 0, 0}, Pose2{0, 0, kPi});
    REQUIRE(half.segments.size() == 1);
    CHECK(half.segments[0].length == doctest::Approx(-kPi));
}

TEST_CASE("truncate_by_cost: the prefix lies on the curve and has the cost asked") {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> fraction(0.0, 1.0);
    int at_cusp = 0, tried = 0;
    for (const MotionModel& m : {dubins(2.0), reeds_shepp(2.0), reeds_shepp(2.0, 2.5, 1.5), point_turn(0.0), point_turn(3.0)}) {
        for (const PosePair& p : random_pairs(23, 400, 2.0)) {
            const Curve curve = shortest_curve(m, p.from, p.to);
            const double total = curve_cost(m, curve);
            const double cost = fraction(rng) * total;
            const Curve prefix = truncate_by_cost(m, curve, cost);
            ++tried;
            // On the curve: the curve's own segments, then a part of the next of the same kind and way.
            REQUIRE(prefix.segments.size() <= curve.segments.size());
            CHECK(poses_agree(prefix.start, curve.start, 0.0, 0.0));
            for (std::size_t i = 0; i + 1 < prefix.segments.size(); ++i) {
                CHECK(prefix.segments[i].length == curve.segments[i].length);
            }
            if (!prefix.segments.empty()) {
                const std::size_t k = prefix.segments.size() - 1;
                const CurveSegment& part = prefix.segments[k];
                CHECK(part.kind == curve.segments[k].kind);
                CHECK(part.radius == curve.segments[k].radius);
                CHECK(std::signbit(part.length) == std::signbit(curve.segments[k].length));
                CHECK(std::abs(part.length) <= std::abs(curve.segments[k].length));
            }
            const double got = curve_cost(m, prefix);
            if (std::abs(got - cost) > 1e-12 * std::max(1.0, total)) {
                // Only inside a gear change: the prefix ends at the cusp, below the cost asked by less
                // than one gear change, and the curve turns back right after it.
                ++at_cusp;
                CHECK(got < cost);
                CHECK(cost - got <= m.gear_change_cost * (1.0 + 1e-12));
                REQUIRE(prefix.segments.size() < curve.segments.size());
                CHECK(std::signbit(prefix.segments.back().length) != std::signbit(curve.segments[prefix.segments.size()].length));
            }
        }
        const PosePair p = random_pairs(29, 1, 2.0).front();
        const Curve curve = shortest_curve(m, p.from, p.to);
        CHECK(truncate_by_cost(m, curve, 0.0).segments.empty());
        CHECK(truncate_by_cost(m, curve, curve_cost(m, curve) + 1.0).segments.size() == curve.segments.size());
        CHECK_THROWS_AS(truncate_by_cost(m, curve, -1e-300), std::invalid_argument);
        CHECK_THROWS_AS(truncate_by_cost(m, curve, std::nan("")), std::invalid_argument);
    }
    MESSAGE("truncations: " << tried << ", of which " << at_cusp << " fell inside a gear change");
    CHECK(at_cusp < tried);
}

TEST_CASE("sample_curve: the start, the end, every segment end, at most `spacing` apart, the direction of each") {
    for (const MotionModel& m : {reeds_shepp(1.5), point_turn(0.2)}) {
        for (const PosePair& p : random_pairs(31, 300, 1.5)) {
            const Curve curve = shortest_curve(m, p.from, p.to);
            const double spacing = 0.3;
            const std::vector<CurvePoint> points = sample_curve(curve, spacing);
            REQUIRE(!points.empty());
            CHECK(poses_agree(points.front().pose, curve.start, 0.0, 0.0));
            const std::vector<Pose2> ends = curve.segment_ends();
            CHECK(poses_agree(points.back().pose, curve.end(), 1.0, 0.0));
            std::size_t next_end = 0;
            for (std::size_t i = 0; i < points.size(); ++i) {
                if (next_end < ends.size() && poses_agree(points[i].pose, ends[next_end], 1.0, 0.0)) {
                    const CurveSegment& s = curve.segments[next_end];
                    CHECK(points[i].direction == (s.kind == SegmentKind::TurnInPlace ? 0 : s.length > 0.0 ? 1 : -1));
                    ++next_end;
                }
                if (i == 0) continue;
                CHECK(std::hypot(points[i].pose.x - points[i - 1].pose.x, points[i].pose.y - points[i - 1].pose.y) <=
                      spacing * (1.0 + 1e-12));
                CHECK(std::abs(points[i].pose.yaw - points[i - 1].pose.yaw) <=
                      std::max(spacing, spacing / m.turning_radius) * (1.0 + 1e-12));
            }
            CHECK(next_end == ends.size());  // every segment's end, bit for bit, in order
        }
    }
    const Curve empty{Pose2{1, 2, 3}, {}};
    const std::vector<CurvePoint> one = sample_curve(empty, 0.5);
    REQUIRE(one.size() == 1);
    CHECK(one[0].direction == 0);
    const Curve line{Pose2{0, 0, 0}, {{SegmentKind::Straight, 10.0, 0.0}}};
    CHECK(sample_curve(line, 1.0).size() == 11);
    CHECK(sample_curve(line, std::numeric_limits<double>::infinity()).size() == 2);
    CHECK_THROWS_AS(sample_curve(line, 0.0), std::invalid_argument);
    CHECK_THROWS_AS(sample_curve(line, std::nan("")), std::invalid_argument);
    CHECK_THROWS_AS(sample_curve(line, 1e-7), std::invalid_argument);  // 10^8 poses
}

TEST_CASE("direction_changes counts forward-reverse switches, not turns in place") {
    const Curve c{Pose2{}, {{SegmentKind::Left, 1.0, 1.0},
                            {SegmentKind::Right, -0.5, 1.0},
                            {SegmentKind::Straight, -1.0, 0.0},
                            {SegmentKind::Left, 0.2, 1.0}}};
    CHECK(direction_changes(c) == 2);
    const Curve turns{Pose2{}, {{SegmentKind::Straight, 1.0, 0.0},
                                {SegmentKind::TurnInPlace, -2.0, 0.0},
                                {SegmentKind::Straight, 1.0, 0.0}}};
    CHECK(direction_changes(turns) == 0);
    CHECK(curve_cost(reeds_shepp(1.0, 2.0, 0.25), c) == doctest::Approx(1.0 + 2.0 * 1.5 + 0.2 + 2 * 0.25));
    CHECK_THROWS_AS(curve_cost(dubins(1.0), c), std::invalid_argument);       // reverse
    CHECK_THROWS_AS(curve_cost(reeds_shepp(1.0), turns), std::invalid_argument);  // a turn in place
    CHECK_THROWS_AS(curve_cost(point_turn(), c), std::invalid_argument);       // arcs
}

TEST_CASE("bad models and poses throw std::invalid_argument naming the field and the value") {
    auto message_of = [](const MotionModel& m) {
        try {
            validate(m);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("no exception");
    };
    const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
    struct Bad {
        MotionModel model;
        const char* field;
        const char* value;
    };
    const Bad bad[] = {
        {dubins(0.0), "turning_radius", "0"},
        {dubins(-1.0), "turning_radius", "-1"},
        {dubins(nan), "turning_radius", "nan"},
        {reeds_shepp(inf), "turning_radius", "inf"},
        {reeds_shepp(1.0, 0.5), "reverse_cost", "0.5"},
        {reeds_shepp(1.0, nan), "reverse_cost", "nan"},
        {reeds_shepp(1.0, 1.0, -1.0), "gear_change_cost", "-1"},
        {reeds_shepp(1.0, 1.0, inf), "gear_change_cost", "inf"},
        {point_turn(-0.1), "rotation_cost", "-0.1"},
        {point_turn(nan), "rotation_cost", "nan"},
        {MotionModel{MotionKind::Dubins, 1.0, 2.0, 0.0, 0.0}, "reverse_cost", "2"},
        {MotionModel{MotionKind::Dubins, 1.0, 1.0, 0.5, 0.0}, "gear_change_cost", "0.5"},
        {MotionModel{MotionKind::ReedsShepp, 1.0, 1.0, 0.0, 0.5}, "rotation_cost", "0.5"},
        {MotionModel{MotionKind::PointTurn, 0.5, 1.0, 0.0, 0.0}, "turning_radius", "0.5"},
    };
    for (const Bad& b : bad) {
        const std::string message = message_of(b.model);
        INFO(message);
        CHECK(message.find(b.field) != std::string::npos);
        CHECK(message.find(std::string("got ") + b.value) != std::string::npos);
        CHECK_THROWS_AS(shortest_curve(b.model, Pose2{}, Pose2{1, 1, 1}), std::invalid_argument);
    }
    CHECK(message_of(dubins(1e-300)) == "no exception");
    CHECK(message_of(reeds_shepp(2.0, 1.0, 0.0)) == "no exception");
    CHECK_THROWS_AS(shortest_curve(dubins(1.0), Pose2{nan, 0, 0}, Pose2{}), std::invalid_argument);
    CHECK_THROWS_AS(shortest_curve(reeds_shepp(1.0), Pose2{}, Pose2{0, 0, inf}), std::invalid_argument);
    CHECK(motion_kind_from_name("reeds-shepp") == MotionKind::ReedsShepp);
    CHECK_THROWS_AS(motion_kind_from_name("reeds_shepp"), std::invalid_argument);
}

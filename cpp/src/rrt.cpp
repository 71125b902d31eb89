#include "gridnav/rrt.hpp"

#include "gridnav/pose_planner.hpp"

#include "goal_connections.hpp"
#include "search_tree.hpp"

namespace gridnav {

namespace {

template <class Problem>
class RrtSearch {
public:
    using Space = typename Problem::SpaceType;
    using State = typename Problem::State;

    RrtSearch(const Problem& p, std::mt19937_64& rng, PlannerResult& r)
        : p_(p), rng_(rng), r_(r), tree_(p.space, p.options.nearest), goal_(p) {
        tree_.add(p.start, -1, 0.0);
        goal_.offer(tree_, 0);
        goal_.update(tree_, 0, r_);
    }

    bool solved() const { return goal_.best() >= 0; }

    void iterate(long long it) {
        State x_rand;
        if (!detail::goal_biased_sample(p_, rng_, x_rand, [this](State& out) { return p_.space.sample_free(rng_, out); })) {
            return;
        }
        const std::size_t i_near = tree_.nearest(x_rand);
        const State x_near = tree_.point(i_near);
        const double d = p_.space.distance(x_near, x_rand);
        if (d == 0.0) return;  // already a vertex
        const State x_new = p_.space.steer(x_near, x_rand, d, p_.options.step);
        if (!p_.validity.motion_valid(x_near, x_new)) return;
        const std::size_t i_new =
            tree_.add(x_new, static_cast<long long>(i_near), tree_.cost(i_near) + p_.space.distance(x_near, x_new));
        goal_.offer(tree_, i_new);
        goal_.update(tree_, it, r_);
    }

    void finish() { goal_.finish(tree_, r_); }

private:
    const Problem& p_;
    std::mt19937_64& rng_;
    PlannerResult& r_;
    detail::Tree<Space> tree_;
    detail::GoalConnections<Problem> goal_;
};

}  // namespace

template <class Problem>
void rrt(const Problem& problem, std::mt19937_64& rng, PlannerResult& result) {
    RrtSearch<Problem> search(problem, rng, result);
    run_iterations(problem.budget, problem.options.keep_running, search, result);
    search.finish();
}

template void rrt<PointProblem>(const PointProblem&, std::mt19937_64&, PlannerResult&);
template void rrt<PoseProblem>(const PoseProblem&, std::mt19937_64&, PlannerResult&);

}  // namespace gridnav

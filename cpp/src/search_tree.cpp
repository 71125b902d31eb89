#include "search_tree.hpp"

#include <algorithm>
#include <string>

// OMPL 1.5.2's GNAT header uses std::cout without including <iostream>.
#include <iostream>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/datastructures/NearestNeighborsSqrtApprox.h>

#include "gridnav/memory_budget.hpp"
#include "gridnav/point_space.hpp"
#include "gridnav/se2_space.hpp"

namespace gridnav::detail {

template <class Space>
Tree<Space>::Tree(const Space& space, NearestNeighborsType type) : space_(&space), type_(type) {
    switch (type) {
        case NearestNeighborsType::Gnat:
            nn_ = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<std::size_t>>();
            break;
        case NearestNeighborsType::SqrtApprox:
            nn_ = std::make_unique<ompl::NearestNeighborsSqrtApprox<std::size_t>>();
            break;
        case NearestNeighborsType::Linear:
            nn_ = std::make_unique<ompl::NearestNeighborsLinear<std::size_t>>();
            break;
    }
    nn_->setDistanceFunction([this](const std::size_t& a, const std::size_t& b) { return distance(at(a), at(b)); });
}

template <class Space>
std::size_t Tree<Space>::add(const State& p, long long parent, double cost) {
    const std::size_t i = points_.size();
    if (i == points_.capacity()) {  // the vectors are about to grow: by doubling, as std::vector does
        const double next = std::max(16.0, 2.0 * static_cast<double>(i));
        require_memory(next * kVertexBytes<State>, "growing a tree of " + std::to_string(i) + " vertices", "Planner.plan");
    }
    points_.push_back(p);
    parents_.push_back(parent);
    costs_.push_back(cost);
    children_.emplace_back();
    if (parent >= 0) children_[static_cast<std::size_t>(parent)].push_back(i);
    index_new_vertices();
    return i;
}

template <class Space>
void Tree<Space>::index_new_vertices() {
    if (!indexed()) return;
    if (in_nn_ + 1 == points_.size()) {
        nn_->add(in_nn_++);
        return;
    }
    std::vector<std::size_t> fresh(points_.size() - in_nn_);
    for (std::size_t k = 0; k < fresh.size(); ++k) fresh[k] = in_nn_ + k;
    nn_->add(fresh);  // GNAT builds its tree from the batch
    in_nn_ = points_.size();
}

// One query decides: the two nearest show whether there is a tie at all, and only then (rarely) are
// all equally near vertices gathered.
template <class Space>
std::size_t Tree<Space>::nearest(const State& q) {
    query_ = q;
    if (!indexed()) {  // strict <: the oldest of equally near vertices wins, as below
        std::size_t best = 0;
        double d = distance(points_[0], q);
        for (std::size_t i = 1; i < points_.size(); ++i) {
            const double di = distance(points_[i], q);
            if (di < d) {
                d = di;
                best = i;
            }
        }
        return best;
    }
    if (type_ != NearestNeighborsType::Gnat) return nn_->nearest(kQuery);
    nn_->nearestK(kQuery, 2, scratch_);
    std::size_t best = scratch_[0];
    const double d = distance(points_[best], q);
    if (scratch_.size() == 2 && distance(points_[scratch_[1]], q) == d) {
        nn_->nearestR(kQuery, d, scratch_);
        for (const std::size_t i : scratch_) {
            if (i < best && distance(points_[i], q) == d) best = i;
        }
    }
    return best;
}

// The structures sort by distance, with ties in their internal order: index order is the one order
// that every structure gives alike.
template <class Space>
void Tree<Space>::near(const State& q, double radius, std::vector<std::size_t>& out) {
    query_ = q;
    if (!indexed()) {  // within the radius, ends included, as OMPL's structures count them
        out.clear();
        for (std::size_t i = 0; i < points_.size(); ++i) {
            if (distance(points_[i], q) <= radius) out.push_back(i);
        }
        return;
    }
    nn_->nearestR(kQuery, radius, out);
    std::sort(out.begin(), out.end());
}

// Costs along a tree path only grow (each is its parent's plus a length >= 0, in floating point too),
// and a rewire needs cost(parent) + length < cost(i); so the parent is never below i: no cycles.
template <class Space>
void Tree<Space>::reparent(std::size_t i, std::size_t parent, double cost) {
    std::vector<std::size_t>& old = children_[static_cast<std::size_t>(parents_[i])];
    old.erase(std::find(old.begin(), old.end(), i));
    parents_[i] = static_cast<long long>(parent);
    children_[parent].push_back(i);
    costs_[i] = cost;
    stack_.assign(1, i);
    while (!stack_.empty()) {
        const std::size_t u = stack_.back();
        stack_.pop_back();
        for (const std::size_t c : children_[u]) {
            costs_[c] = costs_[u] + distance(points_[u], points_[c]);
            stack_.push_back(c);
        }
    }
}

template <class Space>
std::vector<long long> Tree<Space>::keep_only(const std::vector<char>& keep) {
    const std::size_t n = points_.size();
    std::vector<long long> index(n, -1);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (keep[i]) index[i] = static_cast<long long>(kept++);
    }
    for (std::size_t i = 0; i < n; ++i) {
        const long long j = index[i];
        if (j < 0) continue;
        const std::size_t u = static_cast<std::size_t>(j);
        points_[u] = points_[i];
        costs_[u] = costs_[i];
        parents_[u] = parents_[i] < 0 ? -1 : index[static_cast<std::size_t>(parents_[i])];
    }
    points_.resize(kept);
    costs_.resize(kept);
    parents_.resize(kept);
    // Children in the order of their new indices; the order within a list only decides the order in
    // which reparent() visits a subtree, never a value.
    children_.assign(kept, {});
    for (std::size_t u = 0; u < kept; ++u) {
        if (parents_[u] >= 0) children_[static_cast<std::size_t>(parents_[u])].push_back(u);
    }
    nn_->clear();
    in_nn_ = 0;
    index_new_vertices();
    return index;
}

template <class Space>
std::vector<typename Space::State> Tree<Space>::path_to_root(std::size_t i) const {
    std::vector<State> out;
    for (long long v = static_cast<long long>(i); v >= 0; v = parents_[static_cast<std::size_t>(v)]) {
        out.push_back(points_[static_cast<std::size_t>(v)]);
    }
    return out;
}

template <class Space>
TreeArrays Tree<Space>::arrays() const {
    TreeArrays out;
    out.nodes.resize(static_cast<Eigen::Index>(points_.size()), Space::kDimension);
    for (std::size_t i = 0; i < points_.size(); ++i) Space::write(points_[i], out.nodes.row(static_cast<Eigen::Index>(i)).data());
    out.parents = parents_;
    out.costs = costs_;
    return out;
}

template class Tree<PointSpace>;
template class Tree<Se2Space>;

}  // namespace gridnav::detail

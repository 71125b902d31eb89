#pragma once
// The search tree the sampling planners grow in a state space: vertices, parents, costs from the root,
// children, and OMPL's nearest-neighbour structure over vertex indices under the space's distance. A
// private header of the core (it names OMPL's types, which no public header of gridnav does); defined
// in search_tree.cpp for each state space.
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/datastructures/NearestNeighbors.h>

#include "gridnav/planner_registry.hpp"
#include "gridnav/planner_result.hpp"

namespace gridnav::detail {

// Bytes one vertex of a tree of `State`s costs at most: its state, parent, cost and child list, its
// entry in its parent's list and in the nearest-neighbour structure, twice over for the growth of
// vectors by doubling; and its row of the exported result (TreeArrays).
template <class State>
inline constexpr double kVertexBytes =
    2.0 * (sizeof(State) + sizeof(long long) + sizeof(double) + sizeof(std::vector<std::size_t>) +
           2 * sizeof(std::size_t)) +
    sizeof(State) + sizeof(long long) + sizeof(double);

// The structure's distance function reads the vertex array; the index kQuery stands for the point
// being queried. Not copyable: the structure's distance function holds `this`.
//
// With GNAT, a small tree is searched by a plain scan of the vertex array instead, and GNAT is built
// only when the tree outgrows kScanUpTo vertices: a GNAT node scans up to 50 points anyway, through
// a std::function per distance, and most first solutions need a tree of tens to hundreds of
// vertices. The answers are the same either way (exact, the oldest among equally near ones).
template <class Space>
class Tree {
public:
    using State = typename Space::State;

    static constexpr std::size_t kQuery = std::numeric_limits<std::size_t>::max();
    static constexpr std::size_t kScanUpTo = 128;

    Tree(const Space& space, NearestNeighborsType type);
    Tree(const Tree&) = delete;
    Tree& operator=(const Tree&) = delete;

    std::size_t size() const { return points_.size(); }
    const State& point(std::size_t i) const { return points_[i]; }
    double cost(std::size_t i) const { return costs_[i]; }
    long long parent(std::size_t i) const { return parents_[i]; }
    const std::vector<std::size_t>& children(std::size_t i) const { return children_[i]; }

    // Adds a vertex (parent -1 for the root) and returns its index: the vertices are numbered in the
    // order they were added.
    std::size_t add(const State& p, long long parent, double cost);

    // The nearest vertex; among equally near ones the oldest, so that GNAT (whose internal order is
    // random) answers exactly as the linear scan does. SqrtApprox is approximate by design and keeps
    // its own (deterministic) answer.
    std::size_t nearest(const State& q);

    // Every vertex within `radius` of q, in index order.
    void near(const State& q, double radius, std::vector<std::size_t>& out);

    // Makes `parent` the parent of i, with i's new cost, and updates the costs below i. The caller
    // guarantees cost(parent) + |parent - i| = cost < cost(i), so that the parent is not below i.
    void reparent(std::size_t i, std::size_t parent, double cost);

    // Keeps the vertices with keep[i] != 0 and drops the others; every kept vertex's parent must be
    // kept too. The kept vertices keep their order (so the oldest stays the oldest) and are renumbered
    // from 0; the nearest-neighbour structure is rebuilt. Returns the new index of every old vertex,
    // -1 for a dropped one.
    std::vector<long long> keep_only(const std::vector<char>& keep);

    // The vertices from i up to the root: i first, the root last.
    std::vector<State> path_to_root(std::size_t i) const;

    // The tree as arrays: (N, D) vertices, (N,) parents (-1 for the root), (N,) costs.
    TreeArrays arrays() const;

private:
    double distance(const State& a, const State& b) const { return space_->distance(a, b); }
    const State& at(std::size_t i) const { return i == kQuery ? query_ : points_[i]; }
    // Whether the queries go to nn_ (otherwise: the scan of the vertex array).
    bool indexed() const { return type_ != NearestNeighborsType::Gnat || points_.size() > kScanUpTo; }
    // Adds the vertices nn_ does not hold yet, once the tree is past kScanUpTo (GNAT only).
    void index_new_vertices();

    const Space* space_;
    NearestNeighborsType type_;
    std::size_t in_nn_ = 0;  // vertices 0 .. in_nn_ - 1 are in nn_
    std::unique_ptr<ompl::NearestNeighbors<std::size_t>> nn_;
    std::vector<State> points_;
    std::vector<long long> parents_;
    std::vector<double> costs_;
    std::vector<std::vector<std::size_t>> children_;
    std::vector<std::size_t> scratch_;
    std::vector<std::size_t> stack_;
    State query_{};
};

}  // namespace gridnav::detail

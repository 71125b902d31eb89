#pragma once
// One z-plane of an octomap::OcTree of resolution 1, configured and addressed so that it is directly
// comparable with gridnav's canonical grid (docs/conventions.md: cells centred on integers, so OctoMap
// keys, whose cells start at multiples of the resolution, are taken at the point + 0.5).
#include <octomap/OcTree.h>

#include <vector>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "gridnav/sensor_model.hpp"
#include "gridnav/types.hpp"

namespace gridnav::test {

// OctoMap stores log-odds as float; these probabilities make one hit store exactly 0.9f and one miss
// exactly -0.7f, the canonical model.
constexpr double kOctomapProbHit = 0.71094950262500389;
constexpr double kOctomapProbMiss = 0.33181222783183389;

class OctomapPlane {
public:
    OctomapPlane() : tree_(1.0) {
        tree_.setProbHit(kOctomapProbHit);
        tree_.setProbMiss(kOctomapProbMiss);
        // Canonical point (1, 1) is the centre of array cell (0, 0).
        cell_zero_ = tree_.coordToKey(to_octomap(Vector2(1.0, 1.0)));
    }

    octomap::OcTree& tree() { return tree_; }
    const octomap::OcTree& tree() const { return tree_; }

    // gridnav's canonical cells are centred on integers, OctoMap's key boundaries lie on integers:
    // the same cell is reached by adding half a cell. Callers pass points whose shifted coordinates
    // are exact in float, so that both libraries see the same numbers.
    static octomap::point3d to_octomap(const Vector2& p) {
        return octomap::point3d(static_cast<float>(p.x() + 0.5), static_cast<float>(p.y() + 0.5), kPlaneZ);
    }
    static bool exact_in_float(const Vector2& p) {
        const octomap::point3d q = to_octomap(p);
        return static_cast<double>(q.x()) == p.x() + 0.5 && static_cast<double>(q.y()) == p.y() + 0.5;
    }

    bool in_plane(const octomap::OcTreeKey& k) const { return k[2] == cell_zero_[2]; }
    Cell cell_of(const octomap::OcTreeKey& k) const {
        return Cell{static_cast<int>(k[0]) - static_cast<int>(cell_zero_[0]),
                    static_cast<int>(k[1]) - static_cast<int>(cell_zero_[1])};
    }

    // The cells of OcTree::computeRayKeys (origin's cell first, end cell excluded).
    std::vector<Cell> ray_cells(const Vector2& origin, const Vector2& end) const {
        tree_.computeRayKeys(to_octomap(origin), to_octomap(end), ray_);
        std::vector<Cell> out;
        out.reserve(ray_.size());
        for (const octomap::OcTreeKey& k : ray_) out.push_back(cell_of(k));
        return out;
    }

    // A gridnav grid clamped at exactly OctoMap's stored thresholds, and the model OctoMap applies.
    LogOddsGrid matching_grid(const GridGeometry& g) const {
        return LogOddsGrid(g, 0.0f, tree_.getClampingThresMinLog(), tree_.getClampingThresMaxLog());
    }
    SensorModel matching_model() const {
        return SensorModel::constant(tree_.getProbHitLog(), tree_.getProbMissLog());
    }

private:
    static constexpr float kPlaneZ = 0.5f;  // the middle of one layer of keys
    octomap::OcTree tree_;
    octomap::OcTreeKey cell_zero_;
    mutable octomap::KeyRay ray_;
};

}  // namespace gridnav::test

#include "mapping_variants.hpp"

#include <octomap/OcTree.h>

#include <stdexcept>

#include "gridnav/log_odds_grid.hpp"
#include "gridnav/scan_insertion.hpp"
#include "gridnav/sensor_model.hpp"
#include "measurement.hpp"
#include "traversal_floor.hpp"

namespace gridnav::bench {

namespace {

struct NamedVariant {
    Variant v;
    const char* name;
};
constexpr NamedVariant kVariants[] = {{Variant::Setup, "setup"},          {Variant::Floor, "floor"},
                                      {Variant::PerScan, "per_scan"},     {Variant::PerBeam, "per_beam"},
                                      {Variant::OctomapCloud, "octomap_cloud"}, {Variant::OctomapRay, "octomap_ray"}};

// The probabilities whose float log-odds are the canonical +0.9 / -0.7 (docs/conventions.md, "What
// one scan updates"), so that OctoMap does the same arithmetic.
void configure(octomap::OcTree& tree) {
    tree.setProbHit(0.71094950262500389);
    tree.setProbMiss(0.33181222783183389);
}

VariantResult run_gridnav(InsertMode mode, const MappingWorkload& w) {
    LogOddsGrid grid(w.geometry);
    ScanInserter inserter(SensorModel{}, mode);
    InsertStats total;
    const Stopwatch clock;
    for (int s = 0; s < w.spec.scans; ++s) {
        const InsertStats st = inserter.insert_polar(grid, w.origins.row(s).transpose(), w.scan_angles(s),
                                                     w.scan_ranges(s), w.spec.beams, w.spec.max_range);
        total.free_updates += st.free_updates;
        total.occupied_updates += st.occupied_updates;
    }
    VariantResult r;
    r.seconds = clock.seconds();
    r.cell_updates = total.free_updates + total.occupied_updates;
    r.map_bytes = static_cast<long long>(grid.memory_bytes());
    r.scratch_bytes = static_cast<long long>(inserter.scratch().memory_bytes());
    return r;
}

VariantResult run_floor(const MappingWorkload& w) {
    TraversalCount count;
    const Stopwatch clock;
    for (int s = 0; s < w.spec.scans; ++s) {
        visit_scan(w.geometry, w.origins.row(s).transpose(), w.scan_angles(s), w.scan_ranges(s), w.spec.beams,
                   w.spec.max_range, count);
    }
    VariantResult r;
    r.seconds = clock.seconds();
    r.cell_updates = count.cells;
    r.checksum = static_cast<long long>(count.checksum);
    return r;
}

long long octomap_cloud_updates(octomap::OcTree& tree, const OctomapScans& o, double max_range) {
    long long n = 0;
    for (std::size_t s = 0; s < o.clouds.size(); ++s) {
        octomap::KeySet free_cells, occupied_cells;
        tree.computeUpdate(o.clouds[s], o.origins[s], free_cells, occupied_cells, max_range);
        n += static_cast<long long>(free_cells.size() + occupied_cells.size());
    }
    return n;
}

// What insertRay updates: the crossed cells of the (possibly cut) ray, then a hit's end cell.
long long octomap_ray_updates(const octomap::OcTree& tree, const OctomapScans& o, double max_range) {
    long long n = 0;
    octomap::KeyRay ray;
    for (std::size_t s = 0; s < o.clouds.size(); ++s) {
        const octomap::point3d& origin = o.origins[s];
        for (const octomap::point3d& p : o.clouds[s]) {
            if ((p - origin).norm() > max_range) {
                const octomap::point3d cut = origin + (p - origin).normalized() * static_cast<float>(max_range);
                tree.computeRayKeys(origin, cut, ray);
                n += static_cast<long long>(ray.size());
            } else {
                tree.computeRayKeys(origin, p, ray);
                n += static_cast<long long>(ray.size()) + 1;
            }
        }
    }
    return n;
}

VariantResult run_octomap(bool per_ray, const MappingWorkload& w, const OctomapScans& o, bool count) {
    octomap::OcTree tree(1.0);
    configure(tree);
    const double max_range = w.spec.max_range;
    const Stopwatch clock;
    for (std::size_t s = 0; s < o.clouds.size(); ++s) {
        if (per_ray) {
            for (const octomap::point3d& p : o.clouds[s]) tree.insertRay(o.origins[s], p, max_range);
        } else {
            tree.insertPointCloud(o.clouds[s], o.origins[s], max_range);
        }
    }
    VariantResult r;
    r.seconds = clock.seconds();
    r.map_bytes = static_cast<long long>(tree.memoryUsage());
    if (count) r.cell_updates = per_ray ? octomap_ray_updates(tree, o, max_range) : octomap_cloud_updates(tree, o, max_range);
    return r;
}

}  // namespace

Variant parse_variant(const std::string& name) {
    for (const NamedVariant& n : kVariants) {
        if (name == n.name) return n.v;
    }
    throw std::invalid_argument("unknown variant '" + name + "'");
}

const char* variant_name(Variant v) {
    for (const NamedVariant& n : kVariants) {
        if (v == n.v) return n.name;
    }
    return "?";
}

VariantResult run_variant(Variant v, const MappingWorkload& w, const OctomapScans& octomap, bool count_octomap_updates) {
    VariantResult r;
    switch (v) {
        case Variant::Setup: break;
        case Variant::Floor: r = run_floor(w); break;
        case Variant::PerScan: r = run_gridnav(InsertMode::PerScan, w); break;
        case Variant::PerBeam: r = run_gridnav(InsertMode::PerBeam, w); break;
        case Variant::OctomapCloud: r = run_octomap(false, w, octomap, count_octomap_updates); break;
        case Variant::OctomapRay: r = run_octomap(true, w, octomap, count_octomap_updates); break;
    }
    r.rays = static_cast<long long>(w.spec.scans) * w.spec.beams;
    return r;
}

}  // namespace gridnav::bench

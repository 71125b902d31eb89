#include "real_scans.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "gridnav/log_odds_grid.hpp"
#include "gridnav/scan_insertion.hpp"
#include "gridnav/sensor_model.hpp"
#include "measurement.hpp"

namespace gridnav::bench {

namespace {

struct NamedRealVariant {
    RealVariant v;
    const char* name;
};
constexpr NamedRealVariant kRealVariants[] = {{RealVariant::Setup, "setup"},
                                              {RealVariant::PerScan, "per_scan"},
                                              {RealVariant::PerBeam, "per_beam"},
                                              {RealVariant::OctomapCloud, "octomap_cloud"},
                                              {RealVariant::OctomapRay, "octomap_ray"}};

constexpr float kPlaneZ = 0.025f;  // inside one layer of keys at 5 cm: the scans are planar

octomap::point3d to_octomap(double x, double y) {
    return octomap::point3d(static_cast<float>(x), static_cast<float>(y), kPlaneZ);
}

double median_of(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// OctoMap's view of the scans, built before the clock starts.
struct OctomapInput {
    std::vector<octomap::point3d> origins;
    std::vector<octomap::Pointcloud> clouds;
};

OctomapInput octomap_input(const test::RealScans& s, long long scans) {
    OctomapInput in;
    in.clouds.resize(static_cast<std::size_t>(scans));
    for (long long i = 0; i < scans; ++i) {
        in.origins.push_back(to_octomap(s.origins(i, 0), s.origins(i, 1)));
        for (long long b = s.first_beam(i); b < s.offsets[i + 1]; ++b) in.clouds[i].push_back(to_octomap(s.ends(b, 0), s.ends(b, 1)));
    }
    return in;
}

}  // namespace

RealVariant parse_real_variant(const std::string& name) {
    for (const NamedRealVariant& n : kRealVariants) {
        if (name == n.name) return n.v;
    }
    throw std::invalid_argument("unknown variant '" + name + "'");
}

const char* real_variant_name(RealVariant v) {
    for (const NamedRealVariant& n : kRealVariants) {
        if (v == n.v) return n.name;
    }
    return "?";
}

RealRunResult run_real_scans(RealVariant v, const test::RealScans& s, const RealRunSpec& spec) {
    const long long scans = spec.scans > 0 ? std::min(spec.scans, s.scan_count()) : s.scan_count();
    RealRunResult r;
    r.scans = scans;
    r.rays = s.offsets[scans];
    for (long long i = 0; i < scans; ++i) {
        for (long long b = s.first_beam(i); b < s.offsets[i + 1]; ++b) {
            r.hits += (s.ends.row(b) - s.origins.row(i)).norm() <= spec.max_range;
        }
    }
    const GridGeometry g = test::covering_grid(s, spec.max_range, spec.resolution);
    r.cells = g.cell_count();
    // A default-constructed tree holds OctoMap's default model: the one both libraries use.
    const octomap::OcTree defaults(spec.resolution);
    const SensorModel model = SensorModel::constant(defaults.getProbHitLog(), defaults.getProbMissLog());
    const float clamp_min = defaults.getClampingThresMinLog(), clamp_max = defaults.getClampingThresMaxLog();

    std::vector<double> times;
    switch (v) {
        case RealVariant::Setup: break;
        case RealVariant::PerScan:
        case RealVariant::PerBeam: {
            ScanInserter inserter(model, v == RealVariant::PerScan ? InsertMode::PerScan : InsertMode::PerBeam);
            for (int rep = 0; rep < spec.repeat; ++rep) {
                LogOddsGrid grid(g, 0.0f, clamp_min, clamp_max);
                InsertStats total;
                const Stopwatch clock;
                for (long long i = 0; i < scans; ++i) {
                    const InsertStats st = inserter.insert_endpoints(grid, s.origins.row(i).transpose(),
                                                                     s.ends.middleRows(s.first_beam(i), s.beams_of(i)),
                                                                     spec.max_range);
                    total.free_updates += st.free_updates;
                    total.occupied_updates += st.occupied_updates;
                }
                times.push_back(clock.seconds());
                r.cell_updates = total.free_updates + total.occupied_updates;
                r.map_bytes = static_cast<long long>(grid.memory_bytes());
                r.scratch_bytes = static_cast<long long>(inserter.scratch().memory_bytes());
            }
            break;
        }
        case RealVariant::OctomapCloud:
        case RealVariant::OctomapRay: {
            const OctomapInput in = octomap_input(s, scans);
            for (int rep = 0; rep < spec.repeat; ++rep) {
                octomap::OcTree tree(spec.resolution);
                const Stopwatch clock;
                for (long long i = 0; i < scans; ++i) {
                    if (v == RealVariant::OctomapCloud) {
                        tree.insertPointCloud(in.clouds[i], in.origins[i], spec.max_range);
                    } else {
                        for (const octomap::point3d& p : in.clouds[i]) tree.insertRay(in.origins[i], p, spec.max_range);
                    }
                }
                times.push_back(clock.seconds());
                r.map_bytes = static_cast<long long>(tree.memoryUsage());
            }
            break;
        }
    }
    r.seconds = times.empty() ? 0.0 : median_of(times);
    return r;
}

}  // namespace gridnav::bench

// gridnav_bench: the C++ side of `make bench` (benchmarks/run_all.py drives it). Each command prints
// one JSON object per line; `gridnav_bench COMMAND --help` lists its options and their defaults.
//
//   gridnav_bench machine
//   gridnav_bench mapping --variant NAME [WORKLOAD] [--count]
//   gridnav_bench dump-scans --out DIR [WORKLOAD]
//   gridnav_bench scaling --axis beams|range|map --values V1,V2,... [WORKLOAD] [--repetitions K]
//   gridnav_bench real-scans --file FILE --variant NAME [--resolution M] [--max-range M] [--scans N] [--repeat K]
//
// WORKLOAD: [--range R] [--scans N] [--beams B] [--map M] [--seed S] [--empty]; --empty is a world
// without obstacles (every beam a miss of the full range). real-scans inserts a real log's scans,
// written as endpoints by tests/make_real_scan_fixture.py --all (benchmarks/real_log_section.py).
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/grid_geometry.hpp"
#include "gridnav/log_odds_grid.hpp"
#include "../command_line.hpp"
#include "../json_lines.hpp"
#include "mapping_variants.hpp"
#include "mapping_workload.hpp"
#include "measurement.hpp"
#include "real_scans.hpp"
#include "scaling_sweep.hpp"

using namespace gridnav;
using namespace gridnav::bench;

namespace {

using bench_io::JsonLine;
using bench_io::print_json_line;

struct MappingOptions {
    WorkloadSpec spec;
    std::string variant;
    bool count_octomap_updates = false;
};

struct DumpScansOptions {
    WorkloadSpec spec;
    std::string out_dir;
};

struct ScalingOptions {
    WorkloadSpec spec;
    std::string axis;
    std::vector<double> values;
    int repetitions = 3;
};

struct RealScansOptions {
    std::string file;
    std::string variant;
    RealRunSpec spec;
};

// The options that describe a workload; their defaults are `spec`'s values when this is called.
void add_workload_options(CLI::App& command, WorkloadSpec& spec) {
    command.add_option("--range", spec.max_range, "maximum range of a beam, cells")->check(bench_cli::kPositive);
    command.add_option("--scans", spec.scans, "scans inserted")->check(bench_cli::kPositive);
    command.add_option("--beams", spec.beams, "beams per scan, over the full circle")->check(bench_cli::kPositive);
    command.add_option("--map", spec.map_cells, "the map is MAP x MAP cells")->check(bench_cli::kPositive);
    command.add_option("--seed", spec.seed, "seed of the world and the poses")->check(bench_cli::kNonNegative);
    command.add_flag_callback("--empty", [&spec] { spec.obstacles = false; },
                              "a world without obstacles: every beam a miss of the full range");
}

void write_doubles(const std::string& path, const double* data, std::size_t n) {
    std::ofstream f(path, std::ios::binary);
    f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n * sizeof(double)));
    if (!f) throw std::runtime_error("cannot write " + path);
}

int machine() {
    const GridGeometry canonical(1000, 1000, 1.0, 0.5, 0.5);
    print_json_line(JsonLine{
        {"compiler", "g++ " __VERSION__},
        {"canonical_grid_bytes", static_cast<long long>(LogOddsGrid(canonical).memory_bytes())},
    });
    return 0;
}

int mapping(const MappingOptions& o) {
    const Variant v = parse_variant(o.variant);
    const WorkloadSpec& spec = o.spec;
    const MappingWorkload w = make_mapping_workload(spec);
    const bool octomap = v == Variant::OctomapCloud || v == Variant::OctomapRay;
    const OctomapScans clouds = octomap ? make_octomap_scans(w) : OctomapScans{};
    const VariantResult r = run_variant(v, w, clouds, o.count_octomap_updates);
    print_json_line(JsonLine{
        {"variant", variant_name(v)},
        {"map_cells", spec.map_cells},
        {"scans", spec.scans},
        {"beams", spec.beams},
        {"range", spec.max_range},
        {"hits", w.hits},
        {"rays", r.rays},
        {"seconds", r.seconds},
        {"cell_updates", r.cell_updates},
        {"map_bytes", r.map_bytes},
        {"scratch_bytes", r.scratch_bytes},
        {"checksum", r.checksum},
        {"peak_rss_bytes", peak_rss_bytes()},
    });
    return 0;
}

// The same scans for the Python batch measurement: raw float64 files origins (S, 2), angles (S, B)
// and ranges (S, B), row-major.
int dump_scans(const DumpScansOptions& o) {
    const WorkloadSpec& spec = o.spec;
    const MappingWorkload w = make_mapping_workload(spec);
    write_doubles(o.out_dir + "/origins.f64", w.origins.data(), static_cast<std::size_t>(w.origins.size()));
    write_doubles(o.out_dir + "/angles.f64", w.angles.data(), w.angles.size());
    write_doubles(o.out_dir + "/ranges.f64", w.ranges.data(), w.ranges.size());
    print_json_line(JsonLine{
        {"scans", spec.scans},
        {"beams", spec.beams},
        {"range", spec.max_range},
        {"map_cells", spec.map_cells},
        {"hits", w.hits},
    });
    return 0;
}

int scaling(const ScalingOptions& o) {
    for (const ScalingPoint& p : run_scaling(parse_axis(o.axis), o.values, o.spec, o.repetitions)) {
        print_json_line(JsonLine{
            {"axis", o.axis},
            {"value", p.value},
            {"rays", p.rays},
            {"cells_visited", p.cells_visited},
            {"per_scan_updates", p.per_scan_updates},
            {"per_beam_updates", p.per_beam_updates},
            {"floor_seconds", p.floor_seconds},
            {"per_scan_seconds", p.per_scan_seconds},
            {"per_beam_seconds", p.per_beam_seconds},
        });
    }
    return 0;
}

int real_scans(const RealScansOptions& o) {
    const RealVariant v = parse_real_variant(o.variant);
    const test::RealScans scans = test::read_real_scans(o.file);
    const RealRunResult r = run_real_scans(v, scans, o.spec);
    print_json_line(JsonLine{
        {"variant", real_variant_name(v)},
        {"resolution", o.spec.resolution},
        {"max_range", o.spec.max_range},
        {"scans", r.scans},
        {"rays", r.rays},
        {"hits", r.hits},
        {"repeat", o.spec.repeat},
        {"seconds", r.seconds},
        {"cell_updates", r.cell_updates},
        {"cells", r.cells},
        {"map_bytes", r.map_bytes},
        {"scratch_bytes", r.scratch_bytes},
        {"peak_rss_bytes", peak_rss_bytes()},
    });
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"The mapping benchmarks of `make bench`: gridnav beside OctoMap and the traversal floor.",
                 "gridnav_bench"};
    bench_cli::configure(app);

    CLI::App* machine_command = app.add_subcommand("machine", "the compiler and the canonical grid's memory");

    MappingOptions mapping_options;
    CLI::App* mapping_command = app.add_subcommand("mapping", "insert a workload's scans in one way, timed");
    mapping_command->add_option("--variant", mapping_options.variant, "setup, floor, per_scan, per_beam, "
                                "octomap_cloud or octomap_ray")
        ->required()
        ->check(bench_cli::accepted_by(parse_variant, "VARIANT"));
    add_workload_options(*mapping_command, mapping_options.spec);
    mapping_command->add_flag("--count", mapping_options.count_octomap_updates,
                              "count OctoMap's cell updates after the timed loop (untimed)");

    DumpScansOptions dump_options;
    CLI::App* dump_command = app.add_subcommand("dump-scans", "write a workload's scans for python_batch.py");
    dump_command->add_option("--out", dump_options.out_dir, "directory for origins.f64, angles.f64, ranges.f64")
        ->required()
        ->check(CLI::ExistingDirectory);
    add_workload_options(*dump_command, dump_options.spec);

    ScalingOptions scaling_options;
    scaling_options.spec.scans = 200;  // a sweep runs many points, each of them repeated
    CLI::App* scaling_command = app.add_subcommand("scaling", "floor, per-scan and per-beam time along one axis");
    scaling_command->add_option("--axis", scaling_options.axis, "the parameter varied: beams, range or map")
        ->required()
        ->check(bench_cli::accepted_by(parse_axis, "AXIS"));
    bench_cli::add_positive_list(*scaling_command, "--values", scaling_options.values,
                                 "the axis's values, comma-separated");
    add_workload_options(*scaling_command, scaling_options.spec);
    scaling_command->add_option("--repetitions", scaling_options.repetitions, "interleaved repetitions (medians)")
        ->check(bench_cli::kPositive);

    RealScansOptions real_options;
    CLI::App* real_command = app.add_subcommand("real-scans", "insert a real log's scans (endpoints) in one way, timed");
    real_command->add_option("--file", real_options.file, "the scans, from tests/make_real_scan_fixture.py")
        ->required()
        ->check(CLI::ExistingFile);
    real_command->add_option("--variant", real_options.variant, "setup, per_scan, per_beam, octomap_cloud or octomap_ray")
        ->required()
        ->check(bench_cli::accepted_by(parse_real_variant, "VARIANT"));
    real_command->add_option("--resolution", real_options.spec.resolution, "metres per cell")->check(bench_cli::kPositive);
    real_command->add_option("--max-range", real_options.spec.max_range, "metres; longer beams are misses")
        ->check(bench_cli::kPositive);
    real_command->add_option("--scans", real_options.spec.scans, "the first N scans of the file (0: all)")
        ->check(bench_cli::kNonNegative);
    real_command->add_option("--repeat", real_options.spec.repeat, "runs on fresh maps in this process (median)")
        ->check(bench_cli::kPositive);

    return bench_cli::parse_and_run(app, argc, argv, [&] {
        if (mapping_command->parsed()) return mapping(mapping_options);
        if (dump_command->parsed()) return dump_scans(dump_options);
        if (scaling_command->parsed()) return scaling(scaling_options);
        if (real_command->parsed()) return real_scans(real_options);
        if (machine_command->parsed()) return machine();
        throw std::logic_error("no command");  // require_subcommand(1) rules this out
    });
}

"""`make bench`: run gridnav's benchmarks and write docs/performance.md, docs/performance.json and the
figures (docs/performance_*.png).

Each section is a function `section(ctx: Context) -> Section` (section_protocol.py) listed in SECTIONS.
Its markdown goes into performance.md in order; its nested `data` is merged into performance.json, so
that a section adds or replaces its own keys and leaves everyone else's (from an earlier run) in place.

Usage: python benchmarks/run_all.py [--bench-exe build/bench/gridnav_bench] [--python PY]
                                    [--out-dir docs] [--repetitions 3] [--quick]
"""

from __future__ import annotations

import argparse
import datetime
import json
import sys
import time
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_commands import run_bench  # noqa: E402
from machine import machine_description  # noqa: E402
from mapping_section import mapping_throughput  # noqa: E402
from planning_bench import planning  # noqa: E402
from report_format import markdown_table  # noqa: E402
from scaling_section import scaling  # noqa: E402
from section_protocol import Context, SectionFunction, TargetCheck  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent

# In the order of performance.md.
SECTIONS: list[SectionFunction] = [mapping_throughput, scaling, planning]


def deep_merge(into: dict[str, Any], new: dict[str, Any]) -> dict[str, Any]:
    """Merge nested dicts: keys of `new` replace or extend those of `into`, others stay."""
    for key, value in new.items():
        if isinstance(value, dict) and isinstance(into.get(key), dict):
            deep_merge(into[key], value)
        else:
            into[key] = value
    return into


def _targets_markdown(targets: list[TargetCheck]) -> str:
    rows = [[t.target, t.measured, "met" if t.met else "**missed**", t.note] for t in targets]
    return ("## Targets\n\nThe project's performance targets, each measured in this run.\n\n"
            + markdown_table(["target", "measured", "", "note"], rows) + "\n")


def main() -> int:
    parser = argparse.ArgumentParser(description="Run gridnav's benchmarks and write the performance report.")
    parser.add_argument("--bench-exe", type=Path, default=ROOT / "build" / "bench" / "gridnav_bench")
    parser.add_argument("--plan-bench-exe", type=Path, default=ROOT / "build" / "bench" / "gridnav_plan_bench")
    parser.add_argument("--python", type=Path, default=Path(sys.executable),
                        help="interpreter with gridnav installed, for the Python batch measurement")
    parser.add_argument("--out-dir", type=Path, default=ROOT / "docs")
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="a small smoke run (not for the report)")
    args = parser.parse_args()
    for exe in (args.bench_exe, args.plan_bench_exe):
        if not exe.exists():
            print(f"run_all.py: {exe} not found (build with -DGRIDNAV_BUILD_BENCHMARKS=ON)", file=sys.stderr)
            return 2
    args.out_dir.mkdir(parents=True, exist_ok=True)
    ctx = Context(bench_exe=args.bench_exe, plan_bench_exe=args.plan_bench_exe, python=args.python, out_dir=args.out_dir,
                  repetitions=1 if args.quick else args.repetitions, quick=args.quick,
                  log=lambda message: print(message, flush=True))

    started = time.monotonic()
    compiler = run_bench(ctx.bench_exe, "machine")[0]["compiler"]
    machine = machine_description(compiler)
    date = datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds")
    sections = [section(ctx) for section in SECTIONS]
    elapsed = time.monotonic() - started

    json_path = args.out_dir / "performance.json"
    report: dict[str, Any] = json.loads(json_path.read_text()) if json_path.exists() else {}
    for s in sections:
        deep_merge(report, s.data)
    report["machine"] = machine
    report["date"] = date
    json_path.write_text(json.dumps(report, indent=2, sort_keys=True) + "\n")

    header = (
        "# Performance\n\n"
        f"Written by `make bench` (`benchmarks/run_all.py`, {elapsed:.0f} s) on {date}{' (quick run)' if ctx.quick else ''}.\n\n"
        f"Machine: {machine}.\n\n"
        "Every comparison runs both sides in the same process or in interleaved processes, repeated (each "
        "section says how often); times are medians. Read the ratios: absolute times depend on the machine, "
        "which is shared and noisy, and are context only.\n\n"
        "`performance.json` holds the headline figures as nested objects: `mapping.range_50.per_scan_vs_octomap` "
        "is `report[\"mapping\"][\"range_50\"][\"per_scan_vs_octomap\"]`. `a_vs_b` is how many times faster a "
        "is than b (larger is better); `floor_vs_x` is the traversal floor's time over x's (at most 1); "
        "`python_vs_cpp` is the C++ call's time over the Python batch call's.\n\n"
    )
    targets = [t for s in sections for t in s.targets]
    body = _targets_markdown(targets) + "\n" + "\n".join(s.markdown for s in sections)
    (args.out_dir / "performance.md").write_text(header + body)
    print(f"wrote {args.out_dir / 'performance.md'} and {json_path} in {elapsed:.0f} s")
    for t in targets:
        print(f"  {'met   ' if t.met else 'MISSED'} {t.target}: {t.measured}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

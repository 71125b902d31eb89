"""`make bench`: run gridnav's benchmarks and write docs/performance.md, docs/performance.json and the
figures (docs/performance_*.png).

Each section is a function `section(ctx: Context) -> Section` (section_protocol.py) listed in SECTIONS.
Its markdown goes into performance.md in order; its nested `data` is merged into performance.json, so
that a section adds or replaces its own keys and leaves everyone else's (from an earlier run) in place.

`--sections real-log,...` runs only the sections named (SECTIONS' keys) and splices them into the
existing performance.md: their `## ` blocks and their rows of the targets table are replaced (or
added), every other section and row stays as the last run wrote it, and the header gains a line
saying when each section was rewritten. performance.json's top-level machine and date stay those of
the last full run; a filtered run records its own under `section_runs`.

Usage: python benchmarks/run_all.py [--bench-exe build/bench/gridnav_bench] [--python PY]
                                    [--out-dir docs] [--repetitions 3] [--quick] [--sections A,B]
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
from movingai_sweep_section import movingai_sweep  # noqa: E402
from planning_bench import RETIRED_TARGETS, planning  # noqa: E402
from real_log_section import real_log  # noqa: E402
from report_format import markdown_table  # noqa: E402
from scaling_section import scaling  # noqa: E402
from section_protocol import Context, Section, SectionFunction, TargetCheck  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent

# In the order of performance.md, by the names --sections takes.
SECTIONS: dict[str, SectionFunction] = {"mapping": mapping_throughput, "scaling": scaling, "planning": planning,
                                        "real-log": real_log, "movingai-sweep": movingai_sweep}
TARGETS_HEADING = "## Targets"
# Top-level keys of performance.json that their section rewrites whole rather than merges into, so that
# figures of a design it has replaced do not linger beside the new ones.
REPLACED_KEYS: dict[str, tuple[str, ...]] = {"planning": ("planning",)}


def deep_merge(into: dict[str, Any], new: dict[str, Any]) -> dict[str, Any]:
    """Merge nested dicts: keys of `new` replace or extend those of `into`, others stay."""
    for key, value in new.items():
        if isinstance(value, dict) and isinstance(into.get(key), dict):
            deep_merge(into[key], value)
        else:
            into[key] = value
    return into


def _target_row(t: TargetCheck) -> list[str]:
    return [t.target, t.measured, "met" if t.met else "**missed**", t.note]


def _targets_markdown(rows: list[list[str]]) -> str:
    return (f"{TARGETS_HEADING}\n\nThe project's performance targets, each measured by the run that wrote its "
            "section.\n\n" + markdown_table(["target", "measured", "", "note"], rows) + "\n")


def _blocks(markdown: str) -> tuple[str, list[tuple[str, str]]]:
    """The text before the first `## ` heading, and each `## ` block as (heading line, its text)."""
    head: list[str] = []
    blocks: list[tuple[str, list[str]]] = []
    for line in markdown.splitlines(keepends=True):
        if line.startswith("## "):
            blocks.append((line.rstrip("\n"), [line]))
        elif blocks:
            blocks[-1][1].append(line)
        else:
            head.append(line)
    return "".join(head), [(heading, "".join(lines)) for heading, lines in blocks]


def _table_rows(block: str) -> list[list[str]]:
    """The body rows of the first markdown table in a block, as cells."""
    lines = [line for line in block.splitlines() if line.startswith("|")]
    return [[cell.strip() for cell in line.strip().strip("|").split(" | ")] for line in lines[2:]]


def _spliced_report(old: str, sections: dict[str, Section], note: str) -> str:
    """performance.md with the given sections' blocks and target rows replaced or added, the rest as
    it was; `note` becomes a line of the header (replacing an earlier note of the same sections)."""
    head, blocks = _blocks(old)
    new_blocks = {s.markdown.splitlines()[0].rstrip(): s.markdown + "\n" for s in sections.values()}
    targets = {t.target: _target_row(t) for s in sections.values() for t in s.targets}
    out, seen = [], set()
    for heading, text in blocks:
        if heading == TARGETS_HEADING:
            rows = [targets.get(row[0], row) for row in _table_rows(text) if row[0] not in RETIRED_TARGETS]
            rows += [row for name, row in targets.items() if name not in {r[0] for r in rows}]
            text = _targets_markdown(rows) + "\n"
        elif heading in new_blocks:
            text = new_blocks[heading]
            seen.add(heading)
        out.append(text)
    added = [text for heading, text in new_blocks.items() if heading not in seen]
    if added and out and not out[-1].endswith("\n\n"):
        out[-1] += "\n"  # the last block of a full run ends without the blank line between blocks
    out += added
    prefix = note.split(" rewritten")[0]
    lines = [line for line in head.splitlines(keepends=True) if not line.startswith(prefix)]
    # The note is a paragraph of its own right after the "Written by" line.
    at = next((i + 1 for i, line in enumerate(lines) if line.startswith("Written by")), 0)
    lines[at:at] = ["\n", note + "\n", "\n"]
    text = "".join(lines)
    while "\n\n\n" in text:
        text = text.replace("\n\n\n", "\n\n")
    return (text + "".join(out)).rstrip("\n") + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description="Run gridnav's benchmarks and write the performance report.")
    parser.add_argument("--bench-exe", type=Path, default=ROOT / "build" / "bench" / "gridnav_bench")
    parser.add_argument("--plan-bench-exe", type=Path, default=ROOT / "build" / "bench" / "gridnav_plan_bench")
    parser.add_argument("--python", type=Path, default=Path(sys.executable),
                        help="interpreter with gridnav installed, for the Python batch measurement")
    parser.add_argument("--out-dir", type=Path, default=ROOT / "docs")
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="a small smoke run (not for the report)")
    parser.add_argument("--sections", help=f"comma-separated, of {', '.join(SECTIONS)}: run only these and splice "
                                           "them into the existing performance.md (default: all)")
    args = parser.parse_args()
    names = list(SECTIONS) if args.sections is None else [n.strip() for n in args.sections.split(",")]
    unknown = [n for n in names if n not in SECTIONS]
    if unknown or not names:
        print(f"run_all.py: unknown section {', '.join(unknown) or '(none)'}; the sections are {', '.join(SECTIONS)}",
              file=sys.stderr)
        return 2
    filtered = args.sections is not None
    needed = [args.bench_exe] + ([args.plan_bench_exe] if "planning" in names else [])
    for exe in needed:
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
    ran = {name: SECTIONS[name](ctx) for name in SECTIONS if name in names}
    sections = list(ran.values())
    elapsed = time.monotonic() - started

    json_path = args.out_dir / "performance.json"
    md_path = args.out_dir / "performance.md"
    report: dict[str, Any] = json.loads(json_path.read_text()) if json_path.exists() else {}
    for name in ran:
        for key in REPLACED_KEYS.get(name, ()):
            report.pop(key, None)
    for s in sections:
        deep_merge(report, s.data)
    targets = [t for s in sections for t in s.targets]
    if filtered and md_path.exists():
        for name in ran:
            report.setdefault("section_runs", {})[name] = {"machine": machine, "date": date, "seconds": round(elapsed),
                                                           "quick": ctx.quick}
        json_path.write_text(json.dumps(report, indent=2, sort_keys=True) + "\n")
        listed = ", ".join(f"`{n}`" for n in ran)
        note = (f"Section{'s' if len(ran) > 1 else ''} {listed} rewritten by `benchmarks/run_all.py --sections "
                f"{','.join(ran)}` ({elapsed:.0f} s) on {date}{' (quick run)' if ctx.quick else ''}, machine: {machine}.")
        md_path.write_text(_spliced_report(md_path.read_text(), ran, note))
        print(f"spliced {', '.join(ran)} into {md_path} and {json_path} in {elapsed:.0f} s")
        for t in targets:
            print(f"  {'met   ' if t.met else 'MISSED'} {t.target}: {t.measured}")
        return 0
    report["machine"] = machine
    report["date"] = date
    report.pop("section_runs", None)  # a full run rewrites every section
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
    body = _targets_markdown([_target_row(t) for t in targets]) + "\n" + "\n".join(s.markdown for s in sections)
    md_path.write_text(header + body)
    print(f"wrote {args.out_dir / 'performance.md'} and {json_path} in {elapsed:.0f} s")
    for t in targets:
        print(f"  {'met   ' if t.met else 'MISSED'} {t.target}: {t.measured}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

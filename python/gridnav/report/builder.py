"""Builds the report: each section measured in turn (a progress bar per section), its template
rendered with what it measured, the whole written as DIR/report.md and DIR/report.html beside the
figures."""

from __future__ import annotations

import datetime
import os
import platform
import time
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

import matplotlib
from jinja2 import Environment, PackageLoader, StrictUndefined

from gridnav.formats.atomic import atomic_write
from gridnav.report import (beyond, planning_section, task1_data_structure, task2_ray_casting, task3_tenth_measurement,
                            task4_complexity)
from gridnav.report.benchmark_record import BenchmarkRecord
from gridnav.report.budgets import budgets
from gridnav.report.context import ReportContext
from gridnav.report.html_page import anchor, write_html
from gridnav.report.shipped_inputs import BENCHMARK, CARMEN_LOG, shipped
from gridnav.report.tables import number

# The sections in the assignment's order; each module has TITLE, TEMPLATE, STEPS and build(ctx).
SECTIONS: tuple[ModuleType, ...] = (task1_data_structure, task2_ray_casting, task3_tenth_measurement, task4_complexity,
                                     planning_section, beyond)
REPORT_TITLE = "gridnav: the robot-navigation assignment, answered from gridnav's own runs"


@dataclass(frozen=True)
class BuiltReport:
    markdown: Path
    html: Path
    figures: list[Path]
    seconds: float


def template_environment() -> Environment:
    env = Environment(loader=PackageLoader("gridnav.report", "templates"), undefined=StrictUndefined,
                      trim_blocks=True, lstrip_blocks=True, keep_trailing_newline=True, autoescape=False)
    env.filters["n"] = number
    env.filters["anchor"] = anchor
    env.filters["pct"] = lambda v, digits=3: number(100.0 * v, digits)
    return env


def machine_description() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next((line.split(":", 1)[1].strip() for line in f if line.startswith("model name")), cpu)
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, {platform.system()} {platform.release()}, Python {platform.python_version()}"


def build_report(out_dir: Path, quick: bool = False, benchmark: Path | None = None,
                 carmen_log: Path | None = None) -> BuiltReport:
    """Measure every section and write DIR/report.md, DIR/report.html and the figures (PNG). The
    benchmark's record and the Intel log default to the copies shipped with gridnav."""
    matplotlib.use("Agg")
    t0 = time.perf_counter()
    out_dir.mkdir(parents=True, exist_ok=True)
    benchmark = shipped(BENCHMARK) if benchmark is None else benchmark
    ctx = ReportContext(out_dir=out_dir, budgets=budgets(quick), benchmark=BenchmarkRecord.read(benchmark),
                        carmen_log=shipped(CARMEN_LOG) if carmen_log is None else carmen_log)
    env = template_environment()
    rendered = []
    for section in SECTIONS:
        with ctx.stage(section.TITLE, section.STEPS):
            data = section.build(ctx)
        rendered.append({"title": section.TITLE, "body": env.get_template(section.TEMPLATE).render(
            d=data, title=section.TITLE, quick=quick, benchmark=ctx.benchmark)})
    seconds = time.perf_counter() - t0
    markdown = env.get_template("report.md.j2").render(
        title=REPORT_TITLE, sections=rendered, quick=quick, seconds=seconds, machine=machine_description(),
        date=datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        benchmark=ctx.benchmark)
    md_path, html_path = out_dir / "report.md", out_dir / "report.html"
    with atomic_write(md_path, "w") as f:
        f.write(markdown)
    with atomic_write(html_path, "w") as f:
        f.write(write_html(markdown, out_dir, env, REPORT_TITLE))
    return BuiltReport(md_path, html_path, list(ctx.figures), time.perf_counter() - t0)

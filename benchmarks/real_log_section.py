"""Real logs: the Intel Research Lab log (data/carmen/intel-corrected.log.gz, 910 scans of 180 beams)
mapped at 5 cm with a 30 m max range.

- End to end: `gridnav carmen` (interpreter, imports, read, parse, insert, write) beside the insertion
  alone of the same scans, pre-parsed, with the same batch calls (benchmarks/real_log_pipeline.py,
  which also times each other part). The two run back to back in each round; the target's ratio is
  the median over the rounds.
- Memory: the command's peak RSS on the log and on the log repeated 10 times (one temporary gzip):
  the grid and one batch, whatever the log's length.
- Against OctoMap: the log's scans as endpoints (tests/make_real_scan_fixture.py --all, gridnav's own
  reader) into gridnav and into an OcTree at 5 cm (gridnav_bench real-scans): per-scan beside
  insertPointCloud, per-beam beside insertRay, each run its own process, interleaved round by round.
"""

from __future__ import annotations

import gzip
import json
import subprocess
import tempfile
import time
from pathlib import Path
from typing import Any

from bench_commands import run_bench, run_json_lines
from bench_statistics import median
from report_format import format_bytes, format_rate, markdown_table
from section_protocol import Context, Section, TargetCheck

ROOT = Path(__file__).resolve().parent.parent
LOG = ROOT / "data" / "carmen" / "intel-corrected.log.gz"
GENERATOR = ROOT / "tests" / "make_real_scan_fixture.py"
HERE = Path(__file__).resolve().parent
RESOLUTION = 0.05
MAX_RANGE = 30.0
MODE = "per-scan"
REPEATS = 10  # the long log is the log this many times
END_TO_END_ROUNDS = 5
MEMORY_ROUNDS = 3
OCTOMAP_ROUNDS = 5
GRIDNAV_REPEAT = 5  # gridnav's insertion takes a tenth of a second: the median of this many per process
QUICK_SCANS = 100  # the quick run's OctoMap comparison: the first scans only
REST_TARGET = 0.5
MEMORY_TARGET = 0.10
OCTOMAP_TARGET = 20.0

CPP_VARIANTS = ("per_scan", "octomap_cloud", "per_beam", "octomap_ray")
CPP_LABELS = {
    "per_scan": "gridnav per-scan (`insert_endpoints`)",
    "per_beam": "gridnav per-beam",
    "octomap_cloud": "OctoMap `insertPointCloud`",
    "octomap_ray": "OctoMap `insertRay`",
}
CPP_PEER = {"per_scan": "octomap_cloud", "per_beam": "octomap_ray"}


def _count(n: int, thing: str) -> str:
    """'1 round', '5 rounds'."""
    return f"{n} {thing}{'' if n == 1 else 's'}"


def _carmen_options(out: Path) -> list[str]:
    return ["--resolution", str(RESOLUTION), "--max-range", str(MAX_RANGE), "--mode", MODE, "--out", str(out)]


def _run_cli(ctx: Context, log: Path, out: Path) -> dict[str, Any]:
    """`gridnav carmen LOG` in a process of its own: wall time (interpreter start included) and its
    own peak RSS (benchmarks/real_log_cli.py)."""
    cmd = [str(ctx.python), str(HERE / "real_log_cli.py"), "carmen", str(log), *_carmen_options(out)]
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr.strip()}")
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    result["wall_seconds"] = wall
    return result


def _repeated_log(log: Path, times: int, out: Path) -> Path:
    """The log's text `times` times over, gzipped: the same poses (so the same grid), `times` the scans."""
    text = gzip.decompress(log.read_bytes())
    with gzip.open(out, "wb", compresslevel=1) as f:
        for _ in range(times):
            f.write(text)
    return out


def _end_to_end(ctx: Context, tmp: Path) -> dict[str, Any]:
    rounds = 1 if ctx.quick else max(ctx.repetitions, END_TO_END_ROUNDS)
    cli, parts = [], []
    for rep in range(rounds):
        cli.append(_run_cli(ctx, LOG, tmp / "cli"))
        parts.append(run_json_lines([str(ctx.python), str(HERE / "real_log_pipeline.py"), "--log", str(LOG), "--out",
                                     str(tmp / "parts"), "--resolution", str(RESOLUTION), "--max-range", str(MAX_RANGE),
                                     "--mode", MODE, "--insert-repeat", "1" if ctx.quick else str(GRIDNAV_REPEAT)])[0])
        ctx.log(f"  real log, end to end: round {rep + 1}/{rounds} done")
    rest = median([(c["wall_seconds"] - p["insert_seconds"]) / p["insert_seconds"] for c, p in zip(cli, parts)])
    files = list(parts[0]["write_seconds"])
    return {
        "rounds": rounds,
        "scans": parts[0]["scans"],
        "rays": parts[0]["rays"],
        "cells": parts[0]["cells"],
        "cli_seconds": median(c["wall_seconds"] for c in cli),
        "command_seconds": median(c["command_seconds"] for c in cli),
        "insert_seconds": median(p["insert_seconds"] for p in parts),
        "import_seconds": median(p["import_seconds"] for p in parts),
        "survey_seconds": median(p["survey_seconds"] for p in parts),
        "parse_seconds": median(p["parse_seconds"] for p in parts),
        "write_seconds": {name: median(p["write_seconds"][name] for p in parts) for name in files},
        "rest_vs_insert": rest,
    }


def _memory(ctx: Context, tmp: Path) -> dict[str, Any]:
    long_log = _repeated_log(LOG, REPEATS, tmp / f"intel-x{REPEATS}.log.gz")
    rounds = 1 if ctx.quick else max(ctx.repetitions, MEMORY_ROUNDS)
    peaks: dict[str, list[int]] = {"1x": [], f"{REPEATS}x": []}
    walls: dict[str, list[float]] = {"1x": [], f"{REPEATS}x": []}
    for rep in range(rounds):
        for key, log in (("1x", LOG), (f"{REPEATS}x", long_log)):
            r = _run_cli(ctx, log, tmp / f"memory_{key}")
            peaks[key].append(r["peak_rss_bytes"])
            walls[key].append(r["wall_seconds"])
        ctx.log(f"  real log, memory: round {rep + 1}/{rounds} done")
    one, many = int(median(peaks["1x"])), int(median(peaks[f"{REPEATS}x"]))
    return {"rounds": rounds, "peak_rss_bytes_1x": one, f"peak_rss_bytes_{REPEATS}x": many, "growth": many / one - 1.0,
            "seconds_1x": median(walls["1x"]), f"seconds_{REPEATS}x": median(walls[f"{REPEATS}x"])}


def _against_octomap(ctx: Context, tmp: Path) -> dict[str, Any]:
    scans_file = tmp / "intel_all.txt"
    subprocess.run([str(ctx.python), str(GENERATOR), "--all", "--log", str(LOG), "--out", str(scans_file)], check=True,
                   capture_output=True)
    rounds = 1 if ctx.quick else max(ctx.repetitions, OCTOMAP_ROUNDS)
    scans = QUICK_SCANS if ctx.quick else 0
    runs: dict[str, list[dict[str, Any]]] = {v: [] for v in CPP_VARIANTS}
    for rep in range(rounds):
        for v in CPP_VARIANTS:
            repeat = 1 if ctx.quick or v.startswith("octomap") else GRIDNAV_REPEAT
            runs[v].append(run_bench(ctx.bench_exe, "real-scans", file=scans_file, variant=v, resolution=RESOLUTION,
                                     max_range=MAX_RANGE, scans=scans, repeat=repeat)[0])
        ctx.log(f"  real log, against OctoMap: round {rep + 1}/{rounds} done")
    setup = run_bench(ctx.bench_exe, "real-scans", file=scans_file, variant="setup", resolution=RESOLUTION,
                      max_range=MAX_RANGE, scans=scans)[0]
    first = runs["per_scan"][0]
    out: dict[str, Any] = {"rounds": rounds, "scans": first["scans"], "rays": first["rays"], "hits": first["hits"],
                           "cells": first["cells"], "setup_rss_bytes": setup["peak_rss_bytes"]}
    for v in CPP_VARIANTS:
        out[v] = {"seconds": median(r["seconds"] for r in runs[v]), "map_bytes": runs[v][-1]["map_bytes"],
                  "scratch_bytes": runs[v][-1]["scratch_bytes"],
                  "peak_rss_bytes": max(r["peak_rss_bytes"] for r in runs[v]), "cell_updates": runs[v][-1]["cell_updates"]}
    # Each round's OctoMap run follows its gridnav run: the median of the rounds' ratios.
    for mine, peer in CPP_PEER.items():
        out[f"{mine}_vs_{peer}"] = median(p["seconds"] / m["seconds"] for m, p in zip(runs[mine], runs[peer]))
    return out


def real_log(ctx: Context) -> Section:
    ctx.log("real log")
    if not LOG.exists():
        raise FileNotFoundError(f"{LOG} is missing: the real-log section maps it")
    with tempfile.TemporaryDirectory() as tmp_name:
        tmp = Path(tmp_name)
        e2e = _end_to_end(ctx, tmp)
        memory = _memory(ctx, tmp)
        octo = _against_octomap(ctx, tmp)
    rest_met = e2e["rest_vs_insert"] <= REST_TARGET
    in_process = (e2e["survey_seconds"] + e2e["parse_seconds"] + sum(e2e["write_seconds"].values())) / e2e["insert_seconds"]

    parts = [
        "## Real logs\n",
        f"The Intel Research Lab log (`data/carmen/intel-corrected.log.gz`: {e2e['scans']} scans of 180 beams, "
        f"{e2e['rays']:,} beams) mapped at "
        f"{RESOLUTION * 100:g} cm with a {MAX_RANGE:g} m max range, {MODE}, into a grid of {e2e['cells']:,} cells "
        "sized from the log's poses.\n",
        "\n### End to end: `gridnav carmen` against the insertion alone\n\n",
        f"`gridnav carmen LOG --resolution {RESOLUTION:g} --max-range {MAX_RANGE:g} --mode {MODE} --out DIR` in a "
        "process of its own (wall time: the interpreter, the imports, the survey pass, parsing, inserting and "
        "writing `map.png`, `map.npz`, `map.yaml` + `map.pgm`), and right after it, in another process, the "
        "parts one by one (`benchmarks/real_log_pipeline.py`): the insertion of the same scans pre-parsed, with the "
        f"same batch calls (`map_scans` through one `ScanInserter`; the median of "
        f"{_count(1 if ctx.quick else GRIDNAV_REPEAT, 'run')} on fresh grids), and each other part. "
        f"{_count(e2e['rounds'], 'round')}; medians.\n\n",
    ]
    insert = e2e["insert_seconds"]
    breakdown = [("interpreter start (the wall time minus the command's own)", e2e["cli_seconds"] - e2e["command_seconds"]),
                 ("importing the command's modules (numpy, matplotlib, pydantic, gridnav)", e2e["import_seconds"]),
                 ("survey pass (the poses' bounding box, to size the grid)", e2e["survey_seconds"]),
                 ("parsing the log into batches", e2e["parse_seconds"]),
                 ("**insertion** (pre-parsed batches)", insert)]
    breakdown += [(f"writing {name}", seconds) for name, seconds in e2e["write_seconds"].items()]
    breakdown.append(("the rest (the process's exit, options, grid allocation: the wall time minus the parts above)",
                      e2e["cli_seconds"] - sum(seconds for _, seconds in breakdown)))
    rows = [["`gridnav carmen`, wall", f"{e2e['cli_seconds']:.3f}", f"{e2e['cli_seconds'] / insert:.1f}"]]
    rows += [[f"- {what}", f"{seconds:.3f}", f"{seconds / insert:.2f}"] for what, seconds in breakdown]
    parts.append(markdown_table(["", "seconds", "x insertion"], rows) + "\n\n")
    parts.append(
        f"(end to end - insertion) / insertion = **{e2e['rest_vs_insert']:.1f}** (median of the rounds' ratios; "
        f"target <= {REST_TARGET:g}). In one process, without the interpreter and the imports, the rest (survey, "
        f"parse, files) is {in_process:.1f}x the insertion; the survey and the parse alone are "
        f"{(e2e['survey_seconds'] + e2e['parse_seconds']) / e2e['insert_seconds']:.2f}x.\n"
    )
    parts.append(
        "\n### Memory: the grid and one batch, whatever the log's length\n\n"
        f"`gridnav carmen` on the log and on the log repeated {REPEATS} times (one gzip of {REPEATS} copies: the same "
        f"poses, so the same grid, and {REPEATS}x the scans); each process reports its own peak RSS (VmHWM, "
        f"`benchmarks/real_log_cli.py`). {_count(memory['rounds'], 'round')}; medians.\n\n"
    )
    parts.append(markdown_table(["log", "scans", "wall seconds", "peak RSS"], [
        ["Intel", f"{e2e['scans']}", f"{memory['seconds_1x']:.2f}", format_bytes(memory["peak_rss_bytes_1x"])],
        [f"Intel x {REPEATS}", f"{e2e['scans'] * REPEATS}", f"{memory[f'seconds_{REPEATS}x']:.2f}",
         format_bytes(memory[f"peak_rss_bytes_{REPEATS}x"])],
    ]) + "\n\n")
    parts.append(f"Growth: **{memory['growth'] * 100:+.1f} %** (target < {MEMORY_TARGET * 100:g} %). The grid itself is "
                 f"{format_bytes(e2e['cells'] * 4)}.\n")
    parts.append(
        "\n### Against OctoMap on the same real scans\n\n"
        f"The {'first ' + str(octo['scans']) if ctx.quick else 'log' + chr(39) + 's ' + str(octo['scans'])} scans as "
        "beam endpoints (written by `tests/make_real_scan_fixture.py --all` with gridnav's CARMEN reader, the format "
        "of the cross-validation's fixture) into gridnav's grid and into an `OcTree` of the same resolution in one "
        "z-plane, both with OctoMap's default sensor model and clamping (as `gridnav carmen`); OctoMap gets the same "
        "endpoints as float points. `gridnav_bench real-scans`: only the insertion is timed, scan by scan; each run "
        f"is its own process (gridnav's the median of {_count(1 if ctx.quick else GRIDNAV_REPEAT, 'run')} on fresh "
        f"grids), interleaved round by round, {_count(octo['rounds'], 'round')}; the ratios are the medians of the "
        "rounds' ratios. "
        f"{octo['hits'] / octo['rays'] * 100:.1f} % of the beams are returns within {MAX_RANGE:g} m (hits), the others "
        "the laser's no-return readings (misses). A process holding only the inputs peaks at "
        f"{format_bytes(octo['setup_rss_bytes'])} RSS.\n\n"
    )
    rows = []
    for v in CPP_VARIANTS:
        r = octo[v]
        ratio = f"{octo[f'{v}_vs_{CPP_PEER[v]}']:.1f}x" if v in CPP_PEER else "(the peer)"
        updates = format_rate(r["cell_updates"] / r["seconds"]) if r["cell_updates"] >= 0 else "n/a"
        structure = (f"{format_bytes(r['map_bytes'])} (grid) + {format_bytes(r['scratch_bytes'])} (scratch)" if v in CPP_PEER
                     else f"{format_bytes(r['map_bytes'])} (tree)")
        rows.append([CPP_LABELS[v], f"{r['seconds'] * 1e3:.1f}", format_rate(octo["rays"] / r["seconds"]), updates,
                     ratio, structure, format_bytes(r["peak_rss_bytes"])])
    parts.append(markdown_table(["", "ms", "rays/s", "cell updates/s", "x OctoMap", "map structure", "peak RSS"], rows)
                 + "\n")

    data = {"real_log": {"intel": {
        "end_to_end": e2e,
        "memory": memory,
        "octomap": octo,
    }}}
    targets = [
        TargetCheck(f"real log end to end: (gridnav carmen - insertion) / insertion <= {REST_TARGET:g}, Intel at 5 cm",
                    f"{e2e['rest_vs_insert']:.1f} ({e2e['cli_seconds']:.2f} s vs {e2e['insert_seconds']:.3f} s)", rest_met,
                    f"in one process without start-up and imports: {in_process:.1f}"),
        TargetCheck(f"real log peak RSS grows < {MEMORY_TARGET * 100:g} % from the log to the log x {REPEATS}",
                    f"{memory['growth'] * 100:+.1f} % ({format_bytes(memory['peak_rss_bytes_1x'])} -> "
                    f"{format_bytes(memory[f'peak_rss_bytes_{REPEATS}x'])})", memory["growth"] < MEMORY_TARGET),
        TargetCheck(f"real log per-scan >= {OCTOMAP_TARGET:g}x OctoMap insertPointCloud, Intel at 5 cm",
                    f"{octo['per_scan_vs_octomap_cloud']:.1f}x", octo["per_scan_vs_octomap_cloud"] >= OCTOMAP_TARGET,
                    f"per-beam vs insertRay: {octo['per_beam_vs_octomap_ray']:.1f}x"),
    ]
    return Section(markdown="".join(parts), data=data, targets=targets)

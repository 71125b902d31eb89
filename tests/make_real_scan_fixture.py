"""Write real laser scans as beam endpoints, for the C++ side: the OctoMap cross-validation on real
scans (tests/cpp/test_octomap_real_scans.cpp reads tests/data/intel_scans_200_279.txt) and the
real-log benchmark (benchmarks/real_log_section.py writes the whole log to a temporary file).

The scans are what gridnav's own CARMEN reader yields (gridnav.sources.carmen_scans): the C++ test
binary must not parse CARMEN itself, so that the reader's rules (beam angles, the no-return value)
live in one place. tests/test_real_scan_fixture.py regenerates the committed file in memory and
checks that it is unchanged, so the fixture cannot drift from the reader.

Usage: python tests/make_real_scan_fixture.py [--log LOG] [--first 200 --count 80 | --all] [--out FILE]
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from pathlib import Path

import numpy as np

from gridnav.config import CarmenMappingConfig
from gridnav.sources.carmen_scans import carmen_scans

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_LOG = ROOT / "data" / "carmen" / "intel-corrected.log.gz"
# The committed fixture: 80 consecutive scans in which the robot turns and drives through rooms and
# doorways, with 1,234 no-return readings among its 14,400 beams; under 600 KB of text.
FIXTURE_FIRST = 200
FIXTURE_COUNT = 80
FIXTURE = ROOT / "tests" / "data" / "intel_scans_200_279.txt"

FORMAT_VERSION = 1
HEADER = """\
# gridnav real-scan file, format {version}: laser scans as beam endpoints (metres, the log's frame).
# Written by tests/make_real_scan_fixture.py from {log} with gridnav's CARMEN reader
# (gridnav.sources.carmen_scans); do not edit: tests/test_real_scan_fixture.py checks that it
# equals what the script writes. Scans {which} of the log (0-based, in file order).
# Source: the Intel Research Lab log (Seattle), from Radish, the Robotics Data Set Repository
# (radish.sourceforge.net), as redistributed in the GitHub repository acschaefer/ple (GPL-3.0).
#
# Layout: lines starting with '#' are comments. Then:
#   scans S
# and S times:
#   scan INDEX B OX OY          the scan's index in the log, its beam count, the laser's position
#   EX EY M                     B lines: a beam's endpoint; M = 1 for a no-return reading, else 0
# Numbers are float64, written in the shortest form that reads back to the same value (Python's
# repr). A return's endpoint is origin + range * (cos a, sin a) with a the beam's angle from +x
# (counter-clockwise); a no-return reading (at or above the reader's no-return value, {no_return:g} m)
# has no range, and its endpoint is written at {no_return:g} m along its beam: beyond any max range a
# reader of this file may use below that, which then cuts it.
"""


def real_scans(log: Path, first: int = 0, count: int | None = None) -> Iterator[tuple[int, np.ndarray, np.ndarray, np.ndarray]]:
    """(index, origin (2,), endpoints (B, 2), no_return (B,) bool) of scans first .. first + count - 1
    of the log (all from ``first`` when count is None), as gridnav's reader yields them."""
    no_return = CarmenMappingConfig().no_return
    # max_range = no_return: every reading below the no-return value stays a range; the reader of
    # the file applies its own max range.
    stop = None if count is None else first + count
    for batch in carmen_scans(log, max_range=no_return, no_return=no_return):
        for k in range(len(batch)):
            index = batch.first + k
            if index < first:
                continue
            if stop is not None and index >= stop:
                return
            origin = batch.origins[k]
            ranges = batch.ranges[k]
            angles = np.radians(batch.angles_deg[k])
            miss = ~np.isfinite(ranges)
            length = np.where(miss, no_return, ranges)
            ends = origin + length[:, None] * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
            yield index, origin, ends, miss


def _log_name(log: Path) -> str:
    """The log as the file's header names it: its path in the repository, else its file name (never
    a machine's path)."""
    try:
        return log.resolve().relative_to(ROOT).as_posix()
    except ValueError:
        return log.name


def fixture_text(log: Path, first: int = FIXTURE_FIRST, count: int | None = FIXTURE_COUNT) -> str:
    """The file's whole text: scans first .. first + count - 1 of the log (all from ``first`` when
    count is None). Raises ValueError when the log has fewer."""
    body = []
    n = 0
    last = first - 1
    for index, origin, ends, miss in real_scans(log, first, count):
        body.append(f"scan {index} {len(ends)} {float(origin[0])!r} {float(origin[1])!r}\n")
        body.extend(f"{x!r} {y!r} {int(m)}\n" for (x, y), m in zip(ends.tolist(), miss.tolist()))
        n += 1
        last = index
    if n == 0 or (count is not None and n != count):
        raise ValueError(f"{log}: asked for {count} scans from scan {first}, the log has {n} there")
    header = HEADER.format(version=FORMAT_VERSION, log=_log_name(log), which=f"{first} to {last}",
                           no_return=CarmenMappingConfig().no_return)
    return header + f"scans {n}\n" + "".join(body)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log", type=Path, default=DEFAULT_LOG)
    parser.add_argument("--first", type=int, default=FIXTURE_FIRST)
    parser.add_argument("--count", type=int, default=FIXTURE_COUNT)
    parser.add_argument("--all", action="store_true", help="every scan of the log (ignores --first, --count)")
    parser.add_argument("--out", type=Path, default=FIXTURE)
    args = parser.parse_args(argv)
    first, count = (0, None) if args.all else (args.first, args.count)
    text = fixture_text(args.log, first, count)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(f"wrote {args.out} ({len(text.encode()):,} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

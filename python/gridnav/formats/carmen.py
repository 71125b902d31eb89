"""CARMEN robot logs: a streaming reader of their laser lines.

A CARMEN log is text (often gzipped), one message a line. Two kinds of line carry a laser scan:

``FLASER n r_1 .. r_n x y theta odom_x odom_y odom_theta ipc_timestamp hostname logger_timestamp``
    ``n`` ranges in metres, then the laser's pose (metres, radians counter-clockwise from +x) and the
    odometry's (corrected logs repeat the corrected pose in both slots). Beam ``i`` points at
    ``-pi/2 + i*pi/n`` from the heading for n = 180 or 360, ``-pi/2 + i*pi/(n-1)`` for n = 181 or
    361 (a 180-degree field of view with or without its last beam); another n has no known rule.
``ROBOTLASER1 laser_type start_angle field_of_view angular_resolution maximum_range accuracy
remission_mode n r_1 .. r_n m rem_1 .. rem_m laser_x laser_y laser_theta robot_x robot_y robot_theta
tv rv forward_safety side_safety turn_axis timestamp host logger_timestamp``
    Beam ``i`` points at ``start_angle + i*angular_resolution`` from the laser's heading; the pose is
    the laser's.

Every other line (ODOM, NEFF, PARAM, RLASER, ...) and every comment (``#``) or blank line is skipped
and counted by type in a ``CarmenReport``. Ranges are returned as logged: what a reading means (a
sensor's "no return" value, a reading beyond the range mapped) is the sources' business.

A laser line that cannot be read is never skipped silently: it raises ValueError naming the file,
the line number and what was expected (a truncated line, a field that is not a finite number, a
beam count that does not match the line, a beam count without a known angle rule), unless
``skip_bad_lines`` is set, in which case it is counted in the report and the next line read.

The file is read line by line, never whole: a log of any length costs one line of memory.
"""

from __future__ import annotations

import gzip
import math
import os
import zlib
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

import numpy as np

LASER_MESSAGES: tuple[str, ...] = ("FLASER", "ROBOTLASER1")
GZIP_MAGIC = b"\x1f\x8b"
# FLASER: the fields after the ranges (the laser's pose, the odometry's, ipc_timestamp, hostname,
# logger_timestamp); all but the hostname are numbers.
FLASER_TAIL = ("x", "y", "theta", "odom_x", "odom_y", "odom_theta", "ipc_timestamp", "hostname", "logger_timestamp")
# ROBOTLASER1: the fields before the ranges, and those after the remissions.
ROBOTLASER_HEAD = ("laser_type", "start_angle", "field_of_view", "angular_resolution", "maximum_range", "accuracy",
                   "remission_mode")
ROBOTLASER_TAIL = ("laser_x", "laser_y", "laser_theta", "robot_x", "robot_y", "robot_theta", "tv", "rv",
                   "forward_safety", "side_safety", "turn_axis", "timestamp", "host", "logger_timestamp")
# How many bad lines a report keeps the message of (the count is always exact).
KEPT_BAD_LINE_MESSAGES = 5


@dataclass(frozen=True)
class LaserScan:
    """One laser scan of a log, as logged.

    line:        1-based line number in the file.
    message:     "FLASER" or "ROBOTLASER1".
    pose:        (x, y, theta) of the laser: metres, radians counter-clockwise from +x.
    start_angle: radians from the laser's heading to beam 0.
    angle_step:  radians from one beam to the next (counter-clockwise when > 0).
    ranges:      float64 (B,) metres, finite and >= 0, including any "no return" value.
    sensor_max:  the line's ``maximum_range`` (ROBOTLASER1) in metres; None for FLASER, which has none.
    timestamp:   the line's ``ipc_timestamp`` / ``timestamp`` in seconds.
    """

    line: int
    message: str
    pose: tuple[float, float, float]
    start_angle: float
    angle_step: float
    ranges: np.ndarray
    sensor_max: float | None
    timestamp: float

    @property
    def beam_count(self) -> int:
        return len(self.ranges)

    def beam_angles(self) -> np.ndarray:
        """float64 (B,): each beam's angle from the laser's heading, radians counter-clockwise."""
        return self.start_angle + self.angle_step * np.arange(self.beam_count, dtype=np.float64)


@dataclass
class CarmenReport:
    """What one read of a log found, filled in while it is read.

    scans:       laser scans read, by message ("FLASER": 910).
    other_lines: the lines skipped because they carry no laser scan, by their first word
                 ("ODOM": 14541, "#": 2); blank lines as "".
    bad_lines:   laser lines that could not be read and were skipped (only with skip_bad_lines).
    bad_messages: the messages of the first KEPT_BAD_LINE_MESSAGES of them.
    """

    scans: Counter = field(default_factory=Counter)
    other_lines: Counter = field(default_factory=Counter)
    bad_lines: int = 0
    bad_messages: list[str] = field(default_factory=list)

    @property
    def scan_count(self) -> int:
        return sum(self.scans.values())

    def summary(self) -> str:
        """One line: 'read 910 FLASER scans; skipped 14541 ODOM, 910 NEFF, ...; 0 bad lines'."""
        read = ", ".join(f"{n} {kind}" for kind, n in self.scans.most_common()) or "no laser scans"
        other = ", ".join(f"{n} {_line_kind(kind)}" for kind, n in self.other_lines.most_common())
        text = f"read {read} scans" if self.scans else f"read {read}"
        if other:
            text += f"; skipped {other} lines (no laser scan)"
        text += f"; {self.bad_lines} bad laser line{'s' if self.bad_lines != 1 else ''} skipped"
        if self.bad_messages:
            text += f", the first: {self.bad_messages[0]}"
        return text


def _line_kind(kind: str) -> str:
    return {"": "blank", "#": "comment"}.get(kind, kind)


class BadLine(ValueError):
    """A laser line that cannot be read; the message says what was expected."""


def read_carmen_log(path: str | os.PathLike[str], skip_bad_lines: bool = False,
                    report: CarmenReport | None = None) -> Iterator[LaserScan]:
    """The laser scans of a CARMEN log (gzipped or plain text), in file order, one line at a time.

    report: filled in as the log is read (what was read and skipped; see CarmenReport).
    Raises ValueError "<file>: line <k>: <what was expected>" for the first laser line that cannot be
    read (unless skip_bad_lines), or for a damaged gzip stream; OSError when the file cannot be opened.
    """
    if not isinstance(skip_bad_lines, bool):
        raise TypeError(f"read_carmen_log: skip_bad_lines must be a bool, got {skip_bad_lines!r}")
    report = report if report is not None else CarmenReport()
    source = Path(path)
    number = 0
    with _open_text(source) as lines:
        try:
            for number, line in enumerate(lines, start=1):
                words = line.split()
                kind = words[0] if words else ""
                if kind.startswith("#"):
                    kind = "#"
                if kind not in LASER_MESSAGES:
                    report.other_lines[kind] += 1
                    continue
                try:
                    scan = _parse_flaser(words, number) if kind == "FLASER" else _parse_robotlaser(words, number)
                except BadLine as exc:
                    message = f"{source}: line {number}: {exc}"
                    if not skip_bad_lines:
                        raise ValueError(message) from None
                    report.bad_lines += 1
                    if len(report.bad_messages) < KEPT_BAD_LINE_MESSAGES:
                        report.bad_messages.append(message)
                    continue
                report.scans[kind] += 1
                yield scan
        except (EOFError, zlib.error, gzip.BadGzipFile) as exc:
            raise ValueError(f"{source}: after line {number}: the gzip stream is damaged or ends early ({exc})") from None


def _open_text(path: Path) -> IO[str]:
    """The file as text lines, through gzip when it starts with gzip's magic bytes. Bytes that are
    not UTF-8 become U+FFFD, so that they fail as "not a number" with the line's number."""
    with open(path, "rb") as probe:
        gzipped = probe.read(2) == GZIP_MAGIC
    if gzipped:
        return gzip.open(path, "rt", encoding="utf-8", errors="replace", newline=None)
    return open(path, encoding="utf-8", errors="replace")


def _count(words: list[str], index: int, name: str) -> int:
    """words[index] as a count >= 0."""
    text = words[index]
    try:
        value = int(text)
    except ValueError:
        raise BadLine(f"{words[0]}: field {index + 1} ({name}) must be a whole number, got {text!r}") from None
    if value < 0:
        raise BadLine(f"{words[0]}: field {index + 1} ({name}) must be >= 0, got {value}")
    return value


def _numbers(words: list[str], first: int, stop: int, names) -> np.ndarray:
    """float64 (stop - first,) from words[first:stop], each finite; ``names(i)`` names field i."""
    try:
        values = np.asarray(words[first:stop], dtype=np.float64)
    except ValueError:
        values = None
    if values is not None and np.all(np.isfinite(values)):
        return values
    for i in range(first, stop):  # the error path only: find the field to name
        try:
            ok = math.isfinite(float(words[i]))
        except ValueError:
            ok = False
        if not ok:
            raise BadLine(f"{words[0]}: field {i + 1} ({names(i)}) must be a finite number, got {words[i]!r}")
    raise AssertionError("unreachable")  # pragma: no cover


def _ranges(words: list[str], first: int, n: int) -> np.ndarray:
    ranges = _numbers(words, first, first + n, lambda i: f"range {i - first}")
    if np.any(ranges < 0):
        k = int(np.flatnonzero(ranges < 0)[0])
        raise BadLine(f"{words[0]}: field {first + k + 1} (range {k}) must be >= 0 metres, got {words[first + k]}")
    return ranges


def _check_length(words: list[str], expected: int, layout: str) -> None:
    got = len(words)
    if got < expected:
        raise BadLine(f"{words[0]}: expected {expected} fields ({layout}), got {got}: the line is truncated, or it "
                      f"has fewer ranges than its beam count")
    if got > expected:
        raise BadLine(f"{words[0]}: expected {expected} fields ({layout}), got {got}: the beam count does not match "
                      f"the values on the line")


def flaser_angles(n: int) -> tuple[float, float]:
    """(start_angle, angle_step) in radians of a FLASER line of n beams; raises ValueError for a beam
    count without a known rule."""
    if n in (180, 360):
        return -math.pi / 2, math.pi / n
    if n in (181, 361):
        return -math.pi / 2, math.pi / (n - 1)
    raise ValueError(f"no known angle rule for {n} beams: FLASER beam angles are known for 180 or 360 beams "
                     f"(-90 + i*180/n degrees) and 181 or 361 (-90 + i*180/(n-1))")


def _parse_flaser(words: list[str], number: int) -> LaserScan:
    if len(words) < 2:
        raise BadLine("FLASER: expected the beam count after FLASER: the line is truncated")
    n = _count(words, 1, "beam count n")
    try:
        start, step = flaser_angles(n)
    except ValueError as exc:
        raise BadLine(f"FLASER: {exc}") from None
    _check_length(words, 2 + n + len(FLASER_TAIL), f"FLASER, n, {n} ranges, {' '.join(FLASER_TAIL)}")
    ranges = _ranges(words, 2, n)
    tail = 2 + n
    pose = _numbers(words, tail, tail + 7, lambda i: FLASER_TAIL[i - tail])
    _numbers(words, tail + 8, tail + 9, lambda i: FLASER_TAIL[i - tail])
    return LaserScan(line=number, message="FLASER", pose=(float(pose[0]), float(pose[1]), float(pose[2])),
                     start_angle=start, angle_step=step, ranges=ranges, sensor_max=None, timestamp=float(pose[6]))


def _parse_robotlaser(words: list[str], number: int) -> LaserScan:
    head = 1 + len(ROBOTLASER_HEAD)
    if len(words) < head + 1:
        raise BadLine(f"ROBOTLASER1: expected {' '.join(ROBOTLASER_HEAD)} and the number of readings, got "
                      f"{len(words) - 1} fields: the line is truncated")
    header = _numbers(words, 1, head, lambda i: ROBOTLASER_HEAD[i - 1])
    start_angle, angular_resolution, maximum_range = float(header[1]), float(header[3]), float(header[4])
    n = _count(words, head, "num_readings")
    if n == 0:
        raise BadLine("ROBOTLASER1: field 9 (num_readings) must be >= 1, got 0")
    if len(words) < head + 1 + n + 1:
        raise BadLine(f"ROBOTLASER1: expected {n} ranges and num_remissions after num_readings, got "
                      f"{len(words) - head - 1} fields: the line is truncated")
    m = _count(words, head + 1 + n, "num_remissions")
    _check_length(words, head + 2 + n + m + len(ROBOTLASER_TAIL),
                  f"ROBOTLASER1, {' '.join(ROBOTLASER_HEAD)}, num_readings, {n} ranges, num_remissions, {m} "
                  f"remissions, {' '.join(ROBOTLASER_TAIL)}")
    ranges = _ranges(words, head + 1, n)
    _numbers(words, head + 2 + n, head + 2 + n + m, lambda i: f"remission {i - head - 2 - n}")
    tail = head + 2 + n + m
    values = _numbers(words, tail, tail + 12, lambda i: ROBOTLASER_TAIL[i - tail])
    _numbers(words, tail + 13, tail + 14, lambda i: ROBOTLASER_TAIL[i - tail])
    return LaserScan(line=number, message="ROBOTLASER1", pose=(float(values[0]), float(values[1]), float(values[2])),
                     start_angle=start_angle, angle_step=angular_resolution, ranges=ranges,
                     sensor_max=maximum_range if maximum_range > 0 else None, timestamp=float(values[11]))


__all__ = ["CarmenReport", "LASER_MESSAGES", "LaserScan", "flaser_angles", "read_carmen_log"]

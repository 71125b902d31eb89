"""The CARMEN reader: the real logs' counts and beam angles, ROBOTLASER1 lines, the errors a broken
line gives (file, line, what was expected), skipping bad lines with a count, and streaming."""

import gzip
import inspect
import math
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

from gridnav.formats.carmen import CarmenReport, flaser_angles, read_carmen_log

DATA = Path(__file__).resolve().parent.parent / "data" / "carmen"
INTEL = DATA / "intel-corrected.log.gz"
ACES = DATA / "aces-corrected.log.gz"
FREIBURG = DATA / "freiburg-101-corrected.log.gz"


def flaser_line(ranges, pose=(1.0, 2.0, 0.5), n=None, timestamp=7.25):
    """A FLASER line as CARMEN writes it; ``n`` overrides the beam count written."""
    n = len(ranges) if n is None else n
    x, y, theta = pose
    values = " ".join(f"{r:g}" if isinstance(r, float) else str(r) for r in ranges)
    return f"FLASER {n} {values} {x} {y} {theta} {x} {y} {theta} {timestamp} pippo {timestamp}\n"


def robotlaser_line(ranges, start_angle=-0.5, resolution=0.25, maximum_range=20.0, remissions=(0.1, 0.2),
                    laser=(1.0, 2.0, 0.3), robot=(0.9, 2.0, 0.3), timestamp=3.5):
    head = f"ROBOTLASER1 0 {start_angle} {resolution * (len(ranges) - 1)} {resolution} {maximum_range} 0.01 0"
    rs = " ".join(f"{r:g}" for r in ranges)
    rem = " ".join(f"{v:g}" for v in remissions)
    tail = " ".join(str(v) for v in (*laser, *robot)) + f" 0.2 0.0 0.5 0.3 10.0 {timestamp} host {timestamp}"
    return f"{head} {len(ranges)} {rs} {len(remissions)} {rem} {tail}\n"


def write_log(path: Path, lines, gzipped=False) -> Path:
    text = "# a test log\nPARAM robot_frontlaser_offset 0.0 nohost 0\nODOM 0 0 0 0 0 0 0.1 pippo 0.1\n" + "".join(lines)
    if gzipped:
        with gzip.open(path, "wt") as f:
            f.write(text)
    else:
        path.write_text(text)
    return path


@pytest.mark.parametrize("log, scans, beams", [(INTEL, 910, 180), (ACES, 440, 180), (FREIBURG, 292, 360)])
def test_the_real_logs_counts(log, scans, beams):
    report = CarmenReport()
    counts = {len(s.ranges) for s in read_carmen_log(log, report=report)}
    assert report.scans == {"FLASER": scans}
    assert counts == {beams}
    assert report.bad_lines == 0
    assert report.other_lines["ODOM"] > 0 and report.other_lines["NEFF"] == scans


def test_intel_first_scan_as_logged():
    first = next(read_carmen_log(INTEL))
    assert first.message == "FLASER"
    assert first.line == 175  # after 2 comments, 2 PARAM and 170 ODOM lines
    assert first.pose == (0.600266, -0.0320327, -0.354665)
    assert first.timestamp == 32.9068
    np.testing.assert_array_equal(first.ranges[:3], [1.09, 1.08, 1.08])
    assert first.sensor_max is None


def test_intel_beam_angles_at_beams_0_90_179():
    scan = next(read_carmen_log(INTEL))
    angles = np.degrees(scan.beam_angles())
    assert angles.shape == (180,)
    np.testing.assert_allclose(angles[[0, 90, 179]], [-90.0, 0.0, 89.0], atol=1e-12)


@pytest.mark.parametrize("n, last_deg", [(180, 89.0), (360, 89.5), (181, 90.0), (361, 90.0)])
def test_flaser_angle_rules(n, last_deg):
    start, step = flaser_angles(n)
    assert math.degrees(start) == pytest.approx(-90.0)
    assert math.degrees(start + (n - 1) * step) == pytest.approx(last_deg)


def test_the_no_return_value_is_logged_as_is():
    # The reader returns what the log says; 81.83 is Intel's no-return value (sources make it a miss).
    scan = next(s for s in read_carmen_log(INTEL) if np.any(s.ranges == 81.83))
    assert np.max(scan.ranges) == 81.83


def test_plain_and_gzipped_text_read_the_same(tmp_path):
    lines = [flaser_line([1.0] * 180), flaser_line([2.0] * 180, pose=(3.0, 4.0, -1.0))]
    plain = [s.ranges.tolist() + list(s.pose) for s in read_carmen_log(write_log(tmp_path / "a.log", lines))]
    packed = [s.ranges.tolist() + list(s.pose) for s in read_carmen_log(write_log(tmp_path / "a.log.gz", lines, True))]
    assert plain == packed and len(plain) == 2


def test_robotlaser1_angles_pose_and_sensor_maximum(tmp_path):
    log = write_log(tmp_path / "robot.log", [robotlaser_line([1.0, 2.0, 20.0, 25.0, 3.0])])
    report = CarmenReport()
    (scan,) = read_carmen_log(log, report=report)
    assert report.scans == {"ROBOTLASER1": 1}
    assert scan.message == "ROBOTLASER1"
    assert scan.pose == (1.0, 2.0, 0.3)  # the laser's pose, not the robot's (0.9, 2.0)
    np.testing.assert_allclose(scan.beam_angles(), [-0.5, -0.25, 0.0, 0.25, 0.5])
    np.testing.assert_array_equal(scan.ranges, [1.0, 2.0, 20.0, 25.0, 3.0])
    assert scan.sensor_max == 20.0
    assert scan.timestamp == 3.5
    assert scan.line == 4


def test_robotlaser1_and_flaser_in_one_log(tmp_path):
    log = write_log(tmp_path / "mixed.log", [flaser_line([1.0] * 180), robotlaser_line([1.0] * 5),
                                             "ODOM 0 0 0 0 0 0 0.2 pippo 0.2\n", flaser_line([1.0] * 361)])
    report = CarmenReport()
    assert [(s.message, len(s.ranges)) for s in read_carmen_log(log, report=report)] == [
        ("FLASER", 180), ("ROBOTLASER1", 5), ("FLASER", 361)]
    assert report.other_lines == {"#": 1, "PARAM": 1, "ODOM": 2}


def _bad_log(tmp_path, bad: str, name="bad.log"):
    """A log whose 5th line is ``bad`` between two good FLASER lines."""
    return write_log(tmp_path / name, [flaser_line([1.0] * 180), bad, flaser_line([2.0] * 180)])


GOOD = flaser_line([1.5] * 180)
BAD_LINES = {
    "truncated": (GOOD[: len(GOOD) // 2] + "\n", "truncated"),
    "non-number": (GOOD.replace(" 1.5 ", " 1.5x ", 1), "field 3 (range 0) must be a finite number, got '1.5x'"),
    "nan": (GOOD.replace(" 1.5 ", " nan ", 1), "must be a finite number, got 'nan'"),
    "negative": (GOOD.replace(" 1.5 ", " -1.5 ", 1), "field 3 (range 0) must be >= 0 metres, got -1.5"),
    "wrong count": (flaser_line([1.5] * 181, n=180), "the beam count does not match"),
    "too few ranges": (flaser_line([1.5] * 180, n=181), "fewer ranges than its beam count"),
    "unknown rule": (flaser_line([1.5] * 90), "no known angle rule for 90 beams"),
    "bad count": ("FLASER many 1.0 2.0\n", "field 2 (beam count n) must be a whole number, got 'many'"),
    "bad pose": (GOOD.replace(" 1.0 2.0 0.5 ", " 1.0 north 0.5 ", 1), "(y) must be a finite number, got 'north'"),
    "robotlaser truncated": (robotlaser_line([1.0] * 5)[:60] + "\n", "truncated"),
    "robotlaser remissions": (robotlaser_line([1.0] * 5, remissions=(0.1, 0.2)).replace(" 2 0.1 0.2 ", " 3 0.1 0.2 "),
                              "ROBOTLASER1: expected"),
}


@pytest.mark.parametrize("kind", sorted(BAD_LINES))
def test_a_bad_line_is_an_error_naming_file_and_line(tmp_path, kind):
    bad, expected = BAD_LINES[kind]
    log = _bad_log(tmp_path, bad)
    with pytest.raises(ValueError) as info:
        list(read_carmen_log(log))
    message = str(info.value)
    assert message.startswith(f"{log}: line 5: ")
    assert expected in message
    assert "\n" not in message


def test_the_first_bad_line_stops_the_read_after_the_good_ones(tmp_path):
    scans = read_carmen_log(_bad_log(tmp_path, BAD_LINES["truncated"][0]))
    assert next(scans).line == 4
    with pytest.raises(ValueError, match="line 5"):
        next(scans)


def test_skip_bad_lines_counts_them(tmp_path):
    bad = [BAD_LINES[k][0] for k in ("truncated", "non-number", "wrong count")]
    log = write_log(tmp_path / "bad.log", [flaser_line([1.0] * 180), *bad, flaser_line([2.0] * 180)])
    report = CarmenReport()
    scans = list(read_carmen_log(log, skip_bad_lines=True, report=report))
    assert [s.line for s in scans] == [4, 8]
    assert report.bad_lines == 3
    assert report.bad_messages[0].startswith(f"{log}: line 5: ")
    assert "3 bad laser lines skipped" in report.summary()


def test_skip_bad_lines_must_be_a_bool(tmp_path):
    with pytest.raises(TypeError, match="skip_bad_lines"):
        list(read_carmen_log(INTEL, skip_bad_lines="yes"))


def test_a_damaged_gzip_stream_is_an_error(tmp_path):
    cut = tmp_path / "cut.log.gz"
    cut.write_bytes(INTEL.read_bytes()[:100_000])
    with pytest.raises(ValueError, match=r"cut\.log\.gz: after line \d+: the gzip stream is damaged or ends early"):
        list(read_carmen_log(cut))


def test_a_missing_file_is_an_os_error(tmp_path):
    with pytest.raises(FileNotFoundError):
        list(read_carmen_log(tmp_path / "none.log"))


def test_the_reader_streams(tmp_path):
    """A generator that holds one line: reading a log 20 times the Intel log's scans costs no more
    memory than reading it once (tracemalloc's peak, not the file's size)."""
    lines = [line for line in gzip.open(INTEL, "rt") if line.startswith("FLASER")]
    once = write_log(tmp_path / "once.log", lines)
    many = write_log(tmp_path / "many.log", lines * 20)
    assert inspect.isgenerator(read_carmen_log(many))

    def peak(path):
        tracemalloc.start()
        count = sum(1 for _ in read_carmen_log(path))
        _, top = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        return count, top

    n1, peak1 = peak(once)
    n20, peak20 = peak(many)
    assert (n1, n20) == (910, 18200)
    assert many.stat().st_size > 15_000_000
    assert peak20 < 2 * peak1 + 100_000
    assert peak20 < 1_000_000

"""The real-scan fixture of the C++ OctoMap cross-validation (tests/data/intel_scans_200_279.txt) is
what gridnav's CARMEN reader gives today, and its beams are the log's readings.

The C++ test binary reads the fixture instead of the log, so that CARMEN's rules live only in the
Python reader; this test regenerates the fixture from data/carmen/intel-corrected.log.gz and fails
when the committed file differs (re-run tests/make_real_scan_fixture.py after changing the reader).
"""

from __future__ import annotations

import gzip
import math

import numpy as np
import pytest

from make_real_scan_fixture import DEFAULT_LOG, FIXTURE, FIXTURE_COUNT, FIXTURE_FIRST, fixture_text


def parse_fixture(text: str):
    """[(index, origin (2,), ends (B, 2), no_return (B,) bool)] from the file's text."""
    lines = [line for line in text.splitlines() if line and not line.startswith("#")]
    assert lines[0].split()[0] == "scans"
    scans, at = [], 1
    for _ in range(int(lines[0].split()[1])):
        _, index, beams, ox, oy = lines[at].split()
        rows = [line.split() for line in lines[at + 1:at + 1 + int(beams)]]
        ends = np.array([[float(x), float(y)] for x, y, _ in rows])
        scans.append((int(index), np.array([float(ox), float(oy)]), ends, np.array([m == "1" for *_, m in rows])))
        at += 1 + int(beams)
    assert at == len(lines)
    return scans


@pytest.fixture(scope="module")
def committed():
    return FIXTURE.read_text()


def test_the_committed_fixture_is_what_the_reader_gives(committed):
    regenerated = fixture_text(DEFAULT_LOG, FIXTURE_FIRST, FIXTURE_COUNT)
    assert committed == regenerated, "tests/data/intel_scans_200_279.txt has drifted from the reader: regenerate it"


def test_the_fixture_holds_the_logs_readings(committed):
    """Checked against the log's FLASER lines read here with str.split, not with the reader: each
    return's endpoint lies at its logged range from the logged position, at the heading plus
    -90 + i * 180 / 180 degrees; the no-return readings (81.83 m in this log) are flagged."""
    with gzip.open(DEFAULT_LOG, "rt") as f:
        flaser = [line.split() for line in f if line.startswith("FLASER ")]
    scans = parse_fixture(committed)
    assert [s[0] for s in scans] == list(range(FIXTURE_FIRST, FIXTURE_FIRST + FIXTURE_COUNT))
    no_returns = 0
    for index, origin, ends, no_return in scans:
        words = flaser[index]
        n = int(words[1])
        ranges = np.array(words[2:2 + n], dtype=float)
        x, y, theta = (float(v) for v in words[2 + n:5 + n])
        assert n == 180 and ends.shape == (n, 2)
        assert tuple(origin) == (x, y)
        np.testing.assert_array_equal(no_return, ranges >= 81.83)
        no_returns += int(no_return.sum())
        offset = ends - origin
        angles = theta - math.pi / 2 + np.arange(n) * math.pi / n
        hit = ~no_return
        np.testing.assert_allclose(np.hypot(offset[hit, 0], offset[hit, 1]), ranges[hit], rtol=0, atol=1e-12)
        turn = np.angle(np.exp(1j * (np.arctan2(offset[:, 1], offset[:, 0]) - angles)))
        np.testing.assert_allclose(turn[hit], 0.0, rtol=0, atol=1e-9)
        # A no-return's endpoint lies along its beam, beyond the max ranges the C++ test uses (30 m).
        assert np.all(np.hypot(offset[no_return, 0], offset[no_return, 1]) > 30.0)
        np.testing.assert_allclose(turn[no_return], 0.0, rtol=0, atol=1e-9)
    assert no_returns == 1234  # the C++ test's misses at 30 m

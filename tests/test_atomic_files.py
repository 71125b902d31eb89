"""Result files are written whole or not at all, with ordinary permissions."""

import os
import stat

import pytest

from gridnav.formats.atomic import atomic_write


def test_replaces_in_one_step(tmp_path):
    target = tmp_path / "sub" / "result.bin"
    with atomic_write(target) as f:
        f.write(b"first")
    with atomic_write(target) as f:
        f.write(b"second")
        assert target.read_bytes() == b"first"  # the old content until the rename
    assert target.read_bytes() == b"second"
    assert [p.name for p in target.parent.iterdir()] == ["result.bin"]


def test_failure_keeps_the_old_file(tmp_path):
    target = tmp_path / "result.txt"
    target.write_text("old")
    with pytest.raises(RuntimeError):
        with atomic_write(target, "w") as f:
            f.write("half")
            raise RuntimeError("interrupted")
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["result.txt"]


def test_permissions_follow_the_umask(tmp_path):
    old = os.umask(0o027)
    try:
        with atomic_write(tmp_path / "a.bin") as f:
            f.write(b"x")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "a.bin").stat().st_mode) == 0o640

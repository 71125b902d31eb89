"""A command's --out folder holds one complete run: the previous one until the new one has finished,
never a mix; a file, the user's folder or an unwritable place is refused before any work; Ctrl-C and
SIGTERM end with 130 / 143, one line and no traceback, leaving the previous results."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

import gridnav.io.output_folder as output_folder
from gridnav.cli import main
from gridnav.io.output_folder import MANIFEST, OutputFolder

THREE_POSES = """
[world]
width = 200
height = 200
[[world.obstacles]]
x_min = 100
y_min = 100
x_max = 120
y_max = 120
[sensor]
beams = 5
step_deg = 10.0
max_range = 30.0
[sensor_model]
l_occ = 0.9
l_free = -0.7
[mapping]
poses = [[80, 110, 90], [110, 80, 180], [140, 110, 270]]
snapshot_every = 1
"""


def _default_stop_signals() -> None:
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)


def _files(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir())


def _staging_folders(parent: Path) -> list[Path]:
    return [p for p in parent.iterdir() if output_folder.STAGING_MARK in p.name]


def test_a_shorter_run_leaves_no_stale_files_of_a_longer_one(tmp_path):
    out = tmp_path / "out"
    assert main(["map", "--out", str(out)]) == 0
    assert len(list(out.glob("map_step_*.png"))) == 10
    scenario = tmp_path / "three.toml"
    scenario.write_text(THREE_POSES)
    assert main(["map", "--scenario", str(scenario), "--out", str(out)]) == 0
    assert _files(out) == [MANIFEST, "map.npz", "map_step_01.png", "map_step_02.png", "map_step_03.png", "steps.png"]
    manifest = json.loads((out / MANIFEST).read_text())
    assert manifest["format"] == "gridnav-run" and manifest["version"] == 1 and manifest["command"] == "map"
    assert manifest["files"] == _files(out)[1:]
    assert _staging_folders(tmp_path) == []


def test_out_naming_a_file_fails_before_any_work(tmp_path, capsys):
    target = tmp_path / "results.txt"
    target.write_text("mine")
    started = time.perf_counter()
    assert main(["run", "--out", str(target)]) == 2
    assert time.perf_counter() - started < 5.0  # refused up front, not after mapping and planning (~20 s)
    err = capsys.readouterr().err.strip().splitlines()
    assert err == [f"gridnav run: error: --out {target} is a file, not a folder"]
    assert target.read_text() == "mine"


def test_a_folder_of_the_users_files_is_refused_not_replaced(tmp_path, capsys):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "notes.txt").write_text("keep me")
    assert main(["map", "--out", str(mine)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "holds notes.txt, which gridnav did not write" in err[0]
    assert _files(mine) == ["notes.txt"]
    assert _staging_folders(tmp_path) == []


def test_an_uncreatable_folder_names_the_folder_not_a_temporary_file(tmp_path, capsys):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    assert main(["map", "--out", str(blocker / "out")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"gridnav map: error: --out {blocker / 'out'}: cannot create a folder in "), err
    assert ".partial-" not in err[0] and ".tmp" not in err[0]


def test_a_read_only_parent_is_named(tmp_path, monkeypatch):
    def refuse(*args, **kwargs):  # a read-only folder, also when the tests run as root
        raise PermissionError(13, "Permission denied")

    monkeypatch.setattr(output_folder.tempfile, "mkdtemp", refuse)
    with pytest.raises(PermissionError, match=rf"--out .*: cannot write into the folder {tmp_path} \(permission denied\)"):
        OutputFolder(tmp_path / "out", "map")


def test_a_failed_run_keeps_the_previous_results(tmp_path):
    out = tmp_path / "out"
    with OutputFolder(out, "map") as first:
        (first.staging / "map.npz").write_bytes(b"first")
    with pytest.raises(RuntimeError):
        with OutputFolder(out, "map") as second:
            (second.staging / "map.npz").write_bytes(b"second, half written")
            raise RuntimeError("the run failed")
    assert (out / "map.npz").read_bytes() == b"first"
    assert _staging_folders(tmp_path) == []


def test_the_swap_without_renameat2_still_replaces_whole(tmp_path, monkeypatch):
    monkeypatch.setattr(output_folder, "_exchange", lambda a, b: False)
    out = tmp_path / "out"
    for content in (b"first", b"second"):
        with OutputFolder(out, "map") as folder:
            (folder.staging / f"{content.decode()}.npz").write_bytes(content)
    assert _files(out) == [MANIFEST, "second.npz"]
    assert [p.name for p in tmp_path.iterdir()] == ["out"]


def test_the_folder_gets_plain_permissions(tmp_path):
    out = tmp_path / "out"
    with OutputFolder(out, "map"):
        pass
    mask = os.umask(0o022)
    os.umask(mask)
    assert out.stat().st_mode & 0o777 == 0o777 & ~mask


@pytest.mark.parametrize("signum, code, why", [(signal.SIGINT, 130, "interrupted (Ctrl-C)"),
                                               (signal.SIGTERM, 143, "terminated (SIGTERM)")])
def test_a_signal_mid_run_exits_cleanly_and_keeps_the_previous_results(tmp_path, signum, code, why):
    out = tmp_path / "out"
    with OutputFolder(out, "map") as previous:
        (previous.staging / "map.npz").write_bytes(b"the previous run")
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    # The run as started from a terminal: a process started ignoring a signal (a background job of a
    # script, as CI may run the tests) keeps ignoring it, by design.
    proc = subprocess.Popen([sys.executable, "-m", "gridnav", "run", "--out", str(out)],
                            stderr=subprocess.PIPE, stdout=subprocess.DEVNULL, text=True,
                            preexec_fn=_default_stop_signals)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline:  # wait until the run is writing its figures
        staging = _staging_folders(tmp_path)
        if staging and any(staging[0].glob("map_step_*.png")):
            break
        time.sleep(0.05)
    else:
        proc.kill()
        pytest.fail("the run never started writing")
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == code, err
    assert "Traceback" not in err
    last = err.strip().splitlines()[-1]
    assert last == f"gridnav: {why}; {out} holds what it held before"
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    assert _staging_folders(tmp_path) == []


@pytest.mark.parametrize("signum, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_stop_whose_exception_was_lost_still_keeps_the_previous_results(tmp_path, monkeypatch, signum, code):
    """Python drops an exception raised inside a finalizer; a signal that lands there must still stop
    the run from committing."""
    import gridnav.cli.map_command as map_command

    def run_that_loses_the_exception(args):
        (args.out / "map.npz").write_bytes(b"the new run")
        try:
            signal.getsignal(signum)(signum, None)  # what the handler does, inside a finalizer
        except BaseException:
            pass
        return 0

    out = tmp_path / "out"
    with OutputFolder(out, "map") as previous:
        (previous.staging / "map.npz").write_bytes(b"the previous run")
    monkeypatch.setattr(map_command, "run", run_that_loses_the_exception)
    before = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
    try:  # as from a terminal, whatever the test runner's process was started with
        signal.signal(signal.SIGINT, signal.default_int_handler)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)
        assert main(["map", "--out", str(out)]) == code
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # handlers restored
        assert signal.getsignal(signal.SIGTERM) is signal.SIG_DFL
    finally:
        for s, handler in before.items():
            signal.signal(s, handler)
    assert (out / "map.npz").read_bytes() == b"the previous run"
    assert _staging_folders(tmp_path) == []


def test_a_signal_the_process_was_started_ignoring_stays_ignored(tmp_path, monkeypatch):
    import gridnav.cli.map_command as map_command

    seen = []
    monkeypatch.setattr(map_command, "run", lambda args: seen.append(signal.getsignal(signal.SIGINT)) or 0)
    before = signal.getsignal(signal.SIGINT)
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # as nohup or a script's background job starts it
        assert main(["map", "--out", str(tmp_path / "out")]) == 0
        assert seen == [signal.SIG_IGN] and signal.getsignal(signal.SIGINT) is signal.SIG_IGN
    finally:
        signal.signal(signal.SIGINT, before)

"""Ctrl-C (SIGINT) or SIGTERM in the first second of `gridnav`, while Python still imports numpy, the
core and the commands, ends like a stop later does: one line, exit code 130 or 143, no traceback. A
signal the process was started ignoring stays ignored then too. Each test starts the console script's
own entry point (as pip's `gridnav` script calls it) and sends the signal as soon as the process has
loaded gridnav's extension module, well before the commands are imported."""

import signal
import subprocess
import sys
import time
from importlib import metadata
from pathlib import Path

import pytest

SMALL = """
[world]
width = 60
height = 60
[sensor]
beams = 3
step_deg = 10.0
max_range = 20.0
[sensor_model]
l_occ = 0.9
l_free = -0.7
[mapping]
poses = [[30, 30, 90]]
"""


def console_script() -> list[str]:
    """The command that pip's `gridnav` script runs: its entry point, called from a fresh interpreter."""
    (entry,) = metadata.entry_points(group="console_scripts", name="gridnav")
    return [sys.executable, "-c", f"import sys; from {entry.module} import {entry.attr}; sys.exit({entry.attr}())"]


def start(args: list[str], ignoring: tuple[int, ...] = ()) -> subprocess.Popen:
    def stop_signals_as_from_a_terminal() -> None:  # whatever the test runner was started with
        for signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, signal.SIG_IGN if signum in ignoring else signal.SIG_DFL)

    return subprocess.Popen(console_script() + args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            preexec_fn=stop_signals_as_from_a_terminal)


def wait_until_importing_gridnav(proc: subprocess.Popen) -> None:
    """Until the process has mapped gridnav's _core extension: `import gridnav` has begun, and the
    commands (seconds of imports on a busy machine) have not been imported yet."""
    maps = Path(f"/proc/{proc.pid}/maps")
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            pytest.fail(f"the process ended before it imported gridnav: {proc.communicate()}")
        if "gridnav/_core" in maps.read_text():
            return
        time.sleep(0.002)
    proc.kill()
    pytest.fail("the process never imported gridnav")


@pytest.mark.parametrize("signum, code, why", [(signal.SIGINT, 130, "interrupted (Ctrl-C)"),
                                               (signal.SIGTERM, 143, "terminated (SIGTERM)")])
def test_a_stop_while_importing_is_one_line(tmp_path, signum, code, why):
    out = tmp_path / "out"
    proc = start(["run", "--out", str(out)])
    wait_until_importing_gridnav(proc)
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == code, err
    assert "Traceback" not in err
    assert err.strip().splitlines() == [f"gridnav: {why}"]
    assert list(tmp_path.iterdir()) == []  # stopped before the run began: no folder, staged or not


def test_a_signal_the_process_was_started_ignoring_stays_ignored_while_importing(tmp_path):
    scenario = tmp_path / "small.toml"
    scenario.write_text(SMALL)
    out = tmp_path / "out"
    proc = start(["map", "--scenario", str(scenario), "--out", str(out)], ignoring=(signal.SIGINT,))
    wait_until_importing_gridnav(proc)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err
    assert (out / "map.npz").is_file()

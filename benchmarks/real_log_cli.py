"""`gridnav ARGS...` in this process, then one JSON line on stdout: the process's peak RSS and the
seconds spent in the command (the driver times the whole process, interpreter start included).

The same function the `gridnav` console script calls (gridnav.cli.main), run here so that the peak
RSS is this image's own (VmHWM): getrusage's ru_maxrss of a child would carry over the driver's
memory across fork and exec (see benchmarks/cpp/measurement.hpp).

Usage: real_log_cli.py carmen LOG --out DIR [options of gridnav carmen]
"""

from __future__ import annotations

import json
import sys
import time


def peak_rss_bytes() -> int:
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) * 1024
    raise RuntimeError("no VmHWM in /proc/self/status")


def main() -> int:
    start = time.perf_counter()
    from gridnav.cli import main as gridnav_main  # imported here: the import is part of the command

    code = gridnav_main(sys.argv[1:])
    seconds = time.perf_counter() - start
    print(json.dumps({"exit_code": code, "command_seconds": seconds, "peak_rss_bytes": peak_rss_bytes()}))
    return code


if __name__ == "__main__":
    sys.exit(main())

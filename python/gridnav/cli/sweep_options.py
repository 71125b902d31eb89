"""What the sweep commands (``gridnav movingai``, ``gridnav sweep``) share on the command line: where
the work runs (``--serial``, ``--workers N``, ``--scheduler ADDRESS``) and the journal beside the
results folder."""

from __future__ import annotations

import argparse
import os
from collections.abc import Sequence
from pathlib import Path

from gridnav.config.errors import suggestion


class OutFolder(argparse.Action):
    """--out DIR, also kept as ``sweep_folder``: gridnav's main hands the command a staging folder as
    ``out`` (``gridnav.io.output_folder``), and the journal must outlive a staging folder."""

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        namespace.out = namespace.sweep_folder = Path(values)


def add_out_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--out", action=OutFolder, required=True, metavar="DIR",
                   help="folder for the results; the sweep's journal goes beside it, in DIR.journal")


def add_where_options(p: argparse.ArgumentParser) -> None:
    where = p.add_mutually_exclusive_group()
    where.add_argument("--serial", action="store_true", help="run every task in this process, one after the other")
    where.add_argument("--workers", type=int, default=None, metavar="N",
                       help="worker processes of the local cluster (default: the core count)")
    where.add_argument("--scheduler", default=None, metavar="ADDRESS",
                       help="the address of a running dask.distributed scheduler, e.g. tcp://host:8786")


def check_where(args: argparse.Namespace) -> None:
    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers: must be at least 1, got {args.workers}")


def where_text(args: argparse.Namespace) -> str:
    if args.serial:
        return "in this process"
    if args.scheduler:
        return f"on the cluster at {args.scheduler}"
    return f"on a local cluster of {args.workers or os.cpu_count() or 1} workers"


def journal_folder(args: argparse.Namespace) -> Path:
    """DIR.journal beside DIR: each task done, kept until removed, so that a sweep interrupted (or
    killed) and run again with the same --out runs only what is not done."""
    folder = args.sweep_folder.absolute()
    return folder.parent / f"{folder.name}.journal"


def retried_text(retried: dict[str, int]) -> str:
    return ", ".join(f"{k} ({n}x)" for k, n in retried.items()) or "none"


def comma_choices(text: str, option: str, choices: Sequence[str], kind: str) -> tuple[str, ...]:
    """'a,b' -> ('a', 'b'), each one of ``choices``; ValueError naming ``option`` and the nearest name."""
    names = tuple(n.strip() for n in text.split(","))
    for name in names:
        if name not in choices:
            raise ValueError(f"{option}: unknown {kind} {name!r}{suggestion(name, choices)} "
                             f"(the {kind}s are {', '.join(choices)})")
    return names

"""A command's output folder, replaced whole: the run writes into a staging folder beside it, which is
swapped in only when the run has finished. A reader (or a run that was interrupted, failed or killed)
therefore finds either the previous complete results or the new complete ones, never a mix of two
runs and never stale files of a longer run beside the files of a shorter one.

The swap is one ``renameat2(RENAME_EXCHANGE)`` on Linux (atomic); where that call is missing it is two
renames, between which the folder is briefly absent (never mixed). A folder holding files gridnav
would not have written (another extension, a subfolder) is refused rather than replaced, so that
``--out .`` or ``--out ~`` cannot delete anything of the user's. Each run leaves ``gridnav-run.json``:
what wrote the folder, when, and its files.
"""

from __future__ import annotations

import contextlib
import ctypes
import datetime
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path
from types import TracebackType

from gridnav.formats.atomic import current_umask

MANIFEST = "gridnav-run.json"
MANIFEST_FORMAT = "gridnav-run"
MANIFEST_VERSION = 1
# What gridnav's commands write: a folder holding only such files (and no manifest, e.g. one written
# before manifests existed) may be replaced; anything else in it is the user's.
GRIDNAV_SUFFIXES = frozenset({".png", ".json", ".npz", ".yaml", ".pgm", ".md", ".html", ".csv", ".log"})
STAGING_MARK = ".partial-"


class OutputFolder:
    """``with OutputFolder(path, "run") as out: ...write into out.staging...``; on a normal exit the
    staging folder becomes ``path`` (with the manifest), on any exception (Ctrl-C included) it is
    removed and ``path`` is left as it was.

    Everything that can be known up front is checked here, before any work: ``path`` naming a file,
    a folder that holds the user's files, a parent that cannot be written.
    """

    def __init__(self, path: str | os.PathLike[str], command: str, argv: list[str] | None = None):
        self.path = Path(path)
        self.command = command
        self.argv = list(sys.argv[1:] if argv is None else argv)
        check_replaceable(self.path)
        parent = self.path.absolute().parent
        try:
            parent.mkdir(parents=True, exist_ok=True)
            self.staging = Path(tempfile.mkdtemp(prefix=f".{self.path.name}{STAGING_MARK}", dir=parent))
        except PermissionError:
            raise PermissionError(f"--out {self.path}: cannot write into the folder {parent} (permission denied)") from None
        except OSError as exc:
            raise OSError(f"--out {self.path}: cannot create a folder in {parent} ({exc.strerror})") from None
        os.chmod(self.staging, 0o777 & ~current_umask())  # a plain mkdir's permissions, not mkdtemp's private 0700

    def __enter__(self) -> "OutputFolder":
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None) -> None:
        if kind is None:
            self.commit()
        else:
            self.discard()

    def commit(self) -> None:
        files = sorted(str(p.relative_to(self.staging)) for p in self.staging.rglob("*") if p.is_file())
        manifest = {"format": MANIFEST_FORMAT, "version": MANIFEST_VERSION, "command": self.command,
                    "argv": self.argv, "created": datetime.datetime.now(datetime.timezone.utc).isoformat(timespec="seconds"),
                    "files": files}
        (self.staging / MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
        swap_in(self.staging, self.path)

    def discard(self) -> None:
        shutil.rmtree(self.staging, ignore_errors=True)


def check_replaceable(path: Path) -> None:
    """ValueError unless ``path`` is absent, an empty folder, a folder a gridnav command wrote (its
    manifest), or a folder of only files of gridnav's kinds."""
    if path.exists() and not path.is_dir():
        raise ValueError(f"--out {path} is a file, not a folder")
    if not path.is_dir() or (path / MANIFEST).is_file():
        return
    for entry in path.iterdir():  # a results folder: a few dozen entries
        if entry.is_dir() or entry.suffix not in GRIDNAV_SUFFIXES:
            raise ValueError(f"--out {path} holds {entry.name}, which gridnav did not write; the folder is replaced "
                             f"whole, so give a new or empty folder, or one a gridnav command wrote")


def swap_in(staging: Path, path: Path) -> None:
    """Make ``staging`` be ``path``, removing what ``path`` held."""
    if not path.exists():
        os.rename(staging, path)
        return
    if _exchange(staging, path):
        shutil.rmtree(staging)  # now the previous results
        return
    old = path.with_name(f".{path.name}.old-{os.getpid()}")
    os.rename(path, old)
    os.rename(staging, path)
    shutil.rmtree(old, ignore_errors=True)


_RENAME_EXCHANGE = 2  # linux/fs.h
_AT_FDCWD = -100


def _exchange(a: Path, b: Path) -> bool:
    """Swap two paths atomically with Linux's renameat2; False where the call is unavailable or the
    file system refuses it (the caller then renames twice)."""
    with contextlib.suppress(OSError, AttributeError):
        libc = ctypes.CDLL(None, use_errno=True)
        renameat2 = libc.renameat2
        renameat2.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
        return renameat2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0
    return False


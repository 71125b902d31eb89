"""Saving the report's figures: matplotlib without a display, and each PNG replaced in one rename, so
that an interrupted run leaves the previous figure rather than half of a new one."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from gridnav.formats.atomic import atomic_write  # noqa: E402


def save_figure(fig: Any, path: Path, dpi: int) -> Path:
    """Lay out, write and close `fig`."""
    fig.tight_layout()
    with atomic_write(path, "wb") as f:
        fig.savefig(f, format="png", dpi=dpi)
    plt.close(fig)
    return path

"""``gridnav --version``: gridnav's version and those of the libraries its C++ core was compiled
against, what a bug report needs to say."""

from __future__ import annotations

import argparse

import gridnav
from gridnav import _core


def version_text() -> str:
    """'gridnav 0.1.0 (core built with Eigen 3.4.0, OMPL 1.5.2, pybind11 2.13.6; OctoMap 1.9.7 ...)'."""
    libraries = dict(_core.library_versions())
    octomap = libraries.pop("OctoMap", None)
    built_with = ", ".join(f"{name} {version}" for name, version in libraries.items())
    reference = ("no OctoMap found at build time" if octomap is None
                 else f"OctoMap {octomap} found at build time, the C++ tests' reference")
    return f"gridnav {gridnav.__version__} (core built with {built_with}; {reference})"


class ShowVersion(argparse.Action):
    """--version: the version text on stdout, exit code 0 (argparse's own action rewraps the text)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest, nargs=0, default=default,
                         help=help or "print gridnav's version and the core's libraries', and exit")

    def __call__(self, parser, namespace, values, option_string=None) -> None:
        print(version_text())
        parser.exit(0)

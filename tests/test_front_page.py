"""The two commands of the front page are the Makefile's and CI's: `make run` runs the canonical
scenario into out/, `make test` runs ctest and pytest, and .ci/run calls `make test`. A renamed target
or folder would otherwise leave README.md promising a command that does something else."""

from __future__ import annotations

import re
from pathlib import Path

from markdown_it import MarkdownIt

REPO = Path(__file__).resolve().parents[1]


def _commands_section() -> str:
    """The shell block of README.md's section "The two commands"."""
    tokens = MarkdownIt("commonmark").parse((REPO / "README.md").read_text(encoding="utf-8"))
    in_section = False
    for token, following in zip(tokens, tokens[1:]):
        if token.type == "heading_open":
            in_section = following.content == "The two commands"
        elif in_section and token.type == "fence":
            return token.content
    raise AssertionError("README.md has no shell block under 'The two commands'")


def _recipe(target: str) -> tuple[str, str]:
    """A Makefile target's prerequisites and recipe."""
    makefile = (REPO / "Makefile").read_text(encoding="utf-8")
    match = re.search(rf"^{re.escape(target)}:([^\n]*)\n((?:\t[^\n]*\n)*)", makefile, re.M)
    assert match, f"the Makefile has no target {target}"
    return match.group(1).split(), match.group(2)


def test_the_front_page_gives_exactly_the_two_commands():
    lines = [line.split("#")[0].strip() for line in _commands_section().splitlines()]
    assert lines == ["make run", "make test"]


def test_make_run_runs_the_canonical_scenario_into_out():
    _, recipe = _recipe("run")
    assert recipe.split() == ["$(VENV)/bin/gridnav", "run", "--out", "out"]  # no --scenario: the canonical one


def test_make_test_is_ctest_then_pytest_and_ci_calls_it():
    prerequisites, _ = _recipe("test")
    assert prerequisites == ["cpp-test", "py-test"]
    assert "ctest" in _recipe("cpp-test")[1] and "pytest" in _recipe("py-test")[1]
    ci = [line.strip() for line in (REPO / ".ci" / "run").read_text(encoding="utf-8").splitlines()]
    assert "make test" in ci

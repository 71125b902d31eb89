"""Every relative link and picture of README.md and docs/*.md points to a file of the repository, and
every #anchor to a heading of the page it names (as GitHub slugs headings), so that moving a page or
renaming a section cannot leave a dead link behind. The Markdown is parsed with markdown-it-py, so
that code blocks and inline code, which hold example syntax rather than links, are not read as links."""

from __future__ import annotations

import re
from pathlib import Path
from urllib.parse import unquote, urlsplit

import pytest
from markdown_it import MarkdownIt
from markdown_it.token import Token

REPO = Path(__file__).resolve().parents[1]
PAGES = [REPO / "README.md", *sorted((REPO / "docs").glob("*.md"))]


def _parser() -> MarkdownIt:
    return MarkdownIt("commonmark").enable("table")


def _inline_tokens(tokens: list[Token]):
    for token in tokens:
        yield token
        if token.children:
            yield from _inline_tokens(token.children)


def heading_slugs(text: str) -> set[str]:
    """The anchors GitHub gives a page's headings: the heading's text (inline code and emphasis
    reduced to their text) lower-cased, every character but letters, digits, spaces, hyphens and
    underscores dropped, spaces made hyphens; a repeated slug gets -1, -2, ..."""
    tokens = _parser().parse(text)
    slugs: set[str] = set()
    counts: dict[str, int] = {}
    for opening, inline in zip(tokens, tokens[1:]):
        if opening.type != "heading_open":
            continue
        words = "".join(t.content for t in _inline_tokens(inline.children or [])
                        if t.type in ("text", "code_inline"))
        slug = re.sub(r"[^\w\- ]", "", words.strip().lower()).replace(" ", "-")
        seen = counts.get(slug, 0)
        counts[slug] = seen + 1
        slugs.add(slug if seen == 0 else f"{slug}-{seen}")
    return slugs


def link_targets(text: str) -> list[str]:
    """The targets of a page's links and pictures (Markdown and inline HTML), in order."""
    targets = []
    for token in _inline_tokens(_parser().parse(text)):
        if token.type == "link_open":
            targets.append(str(token.attrGet("href")))
        elif token.type == "image":
            targets.append(str(token.attrGet("src")))
        elif token.type in ("html_inline", "html_block"):
            targets += re.findall(r"""(?:href|src)\s*=\s*["']([^"']+)["']""", token.content)
    return targets


def broken_links(page: Path, repo: Path = REPO) -> list[str]:
    """Each link of ``page`` that leads nowhere, with why: a missing file, a file outside the
    repository, or an anchor that no heading of the target page has. Links with a scheme (https:,
    mailto:) are left alone: they are not the repository's to keep."""
    problems = []
    for target in link_targets(page.read_text(encoding="utf-8")):
        parts = urlsplit(target)
        if parts.scheme or parts.netloc:
            continue
        path = (page.parent / unquote(parts.path)).resolve() if parts.path else page
        if not path.is_relative_to(repo.resolve()):
            problems.append(f"{target}: outside the repository")
        elif not path.exists():
            problems.append(f"{target}: no file {path.relative_to(repo.resolve())}")
        elif parts.fragment:
            if path.suffix != ".md" or not path.is_file():
                problems.append(f"{target}: an anchor into something that is not a Markdown page")
            elif unquote(parts.fragment) not in heading_slugs(path.read_text(encoding="utf-8")):
                problems.append(f"{target}: no heading #{parts.fragment} in {path.relative_to(repo.resolve())}")
    return problems


@pytest.mark.parametrize("page", PAGES, ids=lambda p: str(p.relative_to(REPO)))
def test_every_link_leads_somewhere(page):
    assert broken_links(page) == []


def test_the_pages_link_to_each_other():
    # The front page reaches every docs page, so that none is moved out of sight.
    readme = link_targets((REPO / "README.md").read_text(encoding="utf-8"))
    linked = {(REPO / urlsplit(t).path).resolve() for t in readme if not urlsplit(t).scheme}
    unlinked = [p.name for p in PAGES[1:] if p.resolve() not in linked]
    assert unlinked == []


def test_a_dead_link_is_found(tmp_path):
    (tmp_path / "docs").mkdir()
    (tmp_path / "docs" / "there.md").write_text("# A page\n\n## Its `first` part, again\n\n## Its first part again\n")
    page = tmp_path / "README.md"
    page.write_text(
        "[fine](docs/there.md#its-first-part-again) [fine too](docs/there.md#its-first-part-again-1)\n"
        "[missing](docs/gone.md) ![no picture](docs/figures/gone.png) [no anchor](docs/there.md#nowhere)\n"
        "[own anchor](#a-heading-it-lacks) [away](../elsewhere.md) <img src=\"docs/none.png\">\n"
        "[web](https://example.org/x.md#nowhere)\n\n"
        "```\n[in a code block](docs/not-a-link.md)\n```\n\nand `[inline code](docs/not-a-link.md)`\n")
    assert broken_links(page, tmp_path) == [
        "docs/gone.md: no file docs/gone.md",
        "docs/figures/gone.png: no file docs/figures/gone.png",
        "docs/there.md#nowhere: no heading #nowhere in docs/there.md",
        "#a-heading-it-lacks: no heading #a-heading-it-lacks in README.md",
        "../elsewhere.md: outside the repository",
        "docs/none.png: no file docs/none.png",
    ]

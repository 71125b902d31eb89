"""gridnav report --quick: every section and figure is there, the HTML is self-contained, and the
numbers of its tables are finite and carry their units."""

import math
import re
from pathlib import Path

import pytest

from gridnav.cli import main
from gridnav.report.builder import SECTIONS

PNG = b"\x89PNG\r\n\x1a\n"
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report")
    assert main(["report", "--out", str(out), "--quick", "--benchmark", str(REPO / "docs" / "performance.json"),
                 "--carmen-log", str(REPO / "data" / "carmen" / "intel-corrected.log.gz")]) == 0
    return out


def markdown_tables(text: str) -> list[list[list[str]]]:
    """Every pipe table of the markdown, as rows of cells (the header first, the rule left out)."""
    tables, current = [], []
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            current.append([c.strip() for c in line.strip().strip("|").split("|")])
        elif current:
            tables.append([current[0]] + current[2:])
            current = []
    return tables


def test_every_section_in_order(report):
    text = (report / "report.md").read_text()
    headings = re.findall(r"^## (.+)$", text, flags=re.M)
    assert headings == [s.TITLE for s in SECTIONS]


def test_every_section_has_a_figure_and_a_table(report):
    sections = re.split(r"^## ", (report / "report.md").read_text(), flags=re.M)[1:]
    assert len(sections) == len(SECTIONS)
    for section in sections:
        title = section.splitlines()[0]
        assert re.search(r"^!\[", section, flags=re.M), f"{title}: no figure"
        assert re.search(r"^\|", section, flags=re.M), f"{title}: no table"


def test_every_figure_is_a_png_the_markdown_shows(report):
    text = (report / "report.md").read_text()
    shown = re.findall(r"^!\[[^\]]+\]\(([^)]+)\)$", text, flags=re.M)
    assert shown, "no figure"
    assert sorted(set(shown)) == sorted(p.name for p in report.glob("*.png"))
    for name in shown:
        assert (report / name).read_bytes()[:8] == PNG


def test_html_is_self_contained(report):
    page = (report / "report.html").read_text()
    assert 'src="http' not in page and "src='http" not in page
    assert "<link" not in page and "<script" not in page and "@import" not in page
    images = re.findall(r'<img src="([^"]+)"', page)
    text = (report / "report.md").read_text()
    assert len(images) == len(re.findall(r"^!\[", text, flags=re.M))
    assert all(src.startswith("data:image/png;base64,") for src in images)
    for heading in re.findall(r"^## (.+)$", text, flags=re.M):
        assert f">{heading}</h2>" in page


def test_table_numbers_are_finite_and_have_units(report):
    tables = markdown_tables((report / "report.md").read_text())
    assert len(tables) >= len(SECTIONS)
    for table in tables:
        header, rows = table[0], table[1:]
        assert rows, header
        for column, name in enumerate(header[1:], start=1):
            assert re.search(r"\(([^)]+)\)\s*$", name), f"column {name!r} states no unit"
            for row in rows:
                cell = row[column]
                if re.fullmatch(r"[-+]?[\d,]*\.?\d+(e[-+]?\d+)?", cell):
                    value = float(cell.replace(",", ""))
                    assert math.isfinite(value), (name, cell)
                else:
                    assert not re.search(r"\b(nan|inf)\b", cell, flags=re.I), (name, cell)

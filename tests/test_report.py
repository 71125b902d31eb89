"""gridnav report --quick: every section and figure is there, the HTML is self-contained, and the
numbers of its tables are finite and carry their units."""

import math
import re
from pathlib import Path

import pytest

from gridnav.cli import main
from gridnav.report.benchmark_record import BenchmarkRecord
from gridnav.report.builder import SECTIONS
from gridnav.report.shipped_inputs import BENCHMARK, CARMEN_LOG, shipped

PNG = b"\x89PNG\r\n\x1a\n"
REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def report(tmp_path_factory):
    """The report as an installed command writes it from any folder: from an empty temporary folder,
    with the benchmark's record and the Intel log shipped with gridnav."""
    out = tmp_path_factory.mktemp("report")
    with pytest.MonkeyPatch.context() as patch:
        patch.chdir(tmp_path_factory.mktemp("elsewhere"))
        assert main(["report", "--out", str(out), "--quick"]) == 0
    return out


def test_the_shipped_inputs_are_the_repositorys_files():
    assert shipped(BENCHMARK).read_bytes() == (REPO / "docs" / "performance.json").read_bytes()
    assert shipped(CARMEN_LOG).read_bytes() == (REPO / "data" / "carmen" / "intel-corrected.log.gz").read_bytes()
    assert (shipped(CARMEN_LOG).parent / "LICENSE_ple_repo_GPL-3.0.txt").is_file()


def test_the_report_quotes_the_shipped_benchmark_record(report):
    """Run from elsewhere, the report still finds the record: every quote is dated, none is missing."""
    text = (report / "report.md").read_text()
    record = BenchmarkRecord.read(REPO / "docs" / "performance.json")
    for section in ("planning", "scaling"):
        assert f"*Quoted* from {record.provenance(section)}" in text
    assert "an unknown date" not in text and "holds no such figure" not in text


@pytest.mark.parametrize("option", ["--benchmark", "--carmen-log"])
def test_a_named_input_that_is_missing_is_one_line_before_any_work(tmp_path, capsys, option):
    missing = tmp_path / "missing.file"
    assert main(["report", "--out", str(tmp_path / "out"), "--quick", option, str(missing)]) == 2
    assert capsys.readouterr().err.strip().splitlines() == [f"gridnav report: error: {option}: no such file: {missing}"]
    assert not (tmp_path / "out").exists()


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

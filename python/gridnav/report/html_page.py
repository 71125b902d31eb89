"""report.html: the markdown report as one self-contained page. The figures are embedded as base64
data URIs and the style sheet is inline, so the file can be mailed or opened offline; links in the
text stay plain links.

The converter knows the markdown the report's templates write, no more: headings, paragraphs, pipe
tables, bullet lists, fenced code, a figure on a line of its own, and inline code, bold, italics and
links."""

from __future__ import annotations

import base64
import html
import re
from pathlib import Path

from jinja2 import Environment

_IMAGE = re.compile(r"^!\[(?P<alt>[^\]]*)\]\((?P<src>[^)\s]+)\)$")
_INLINE = re.compile(r"`(?P<code>[^`]+)`|\*\*(?P<bold>.+?)\*\*|\*(?P<em>[^*\s][^*]*?)\*|"
                     r"\[(?P<text>[^\]]+)\]\((?P<href>[^)\s]+)\)")


def anchor(heading: str) -> str:
    """The id of a heading, as GitHub makes it for the common case: "Task 2: ray casting" -> task-2-ray-casting."""
    return re.sub(r"[^a-z0-9]+", "-", heading.lower()).strip("-")


def inline(text: str) -> str:
    """Escape the text and turn `code`, **bold**, *italics* and [links](url) into HTML."""
    out, last = [], 0
    for m in _INLINE.finditer(text):
        out.append(html.escape(text[last:m.start()], quote=False))
        if m["code"] is not None:
            out.append(f"<code>{html.escape(m['code'], quote=False)}</code>")
        elif m["bold"] is not None:
            out.append(f"<strong>{inline(m['bold'])}</strong>")
        elif m["em"] is not None:
            out.append(f"<em>{inline(m['em'])}</em>")
        else:
            out.append(f'<a href="{html.escape(m["href"])}">{inline(m["text"])}</a>')
        last = m.end()
    out.append(html.escape(text[last:], quote=False))
    return "".join(out)


def data_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _table(lines: list[str]) -> str:
    def cells(line: str) -> list[str]:
        return [c.strip() for c in line.strip().strip("|").split("|")]

    head = "".join(f"<th>{inline(c)}</th>" for c in cells(lines[0]))
    body = "".join("<tr>" + "".join(f"<td>{inline(c)}</td>" for c in cells(line)) + "</tr>" for line in lines[2:])
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def markdown_to_html(markdown: str, figure_dir: Path) -> str:
    """The body of the page; every figure is read from ``figure_dir`` and embedded."""
    blocks: list[str] = []
    lines = markdown.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
        elif line.startswith("```"):
            end = next((j for j in range(i + 1, len(lines)) if lines[j].startswith("```")), len(lines))
            blocks.append("<pre><code>" + html.escape("\n".join(lines[i + 1:end]), quote=False) + "</code></pre>")
            i = end + 1
        elif m := re.match(r"^(#{1,4}) (.*)$", line):
            level = len(m[1])
            blocks.append(f'<h{level} id="{anchor(m[2])}">{inline(m[2])}</h{level}>')
            i += 1
        elif m := _IMAGE.match(line.strip()):
            blocks.append(f'<figure><img src="{data_uri(figure_dir / m["src"])}" alt="{html.escape(m["alt"])}">'
                          f"<figcaption>{inline(m['alt'])}</figcaption></figure>")
            i += 1
        else:
            kind = "table" if line.startswith("|") else "list" if line.startswith("- ") else "paragraph"
            j = i
            while j < len(lines) and lines[j].strip() and not lines[j].startswith(("#", "```")) and \
                    not _IMAGE.match(lines[j].strip()) and (kind != "paragraph" or not lines[j].startswith(("|", "- "))):
                j += 1
            chunk = lines[i:j]
            if kind == "table":
                blocks.append(_table(chunk))
            elif kind == "list":
                items, current = [], []
                for item in chunk:
                    if item.startswith("- ") and current:
                        items.append(" ".join(current))
                        current = []
                    current.append(item[2:] if item.startswith("- ") else item.strip())
                items.append(" ".join(current))
                blocks.append("<ul>" + "".join(f"<li>{inline(t)}</li>" for t in items) + "</ul>")
            else:
                blocks.append(f"<p>{inline(' '.join(s.strip() for s in chunk))}</p>")
            i = j
    return "\n".join(blocks)


def write_html(markdown: str, figure_dir: Path, environment: Environment, title: str) -> str:
    """The whole page, from templates/report.html.j2."""
    return environment.get_template("report.html.j2").render(title=title, body=markdown_to_html(markdown, figure_dir))

"""Markdown and HTML of the blocks of report_document.py: report.md with the figures linked,
report.html as one self-contained page with the figures embedded as base64 data URIs.
"""

from __future__ import annotations

import base64
import html
import re
from typing import Any

from report_blocks import Bullets, Cell, Figure, Heading, Para, Table


# ---- Markdown ----


def md_escape(text: str) -> str:
    return re.sub(r"([\\*_|<>])", r"\\\1", str(text)).replace("\n", " ")


# A link to an anchor or a replay page, [text](#x) or [text](replays/x.html). The text may hold
# balanced brackets, as a variant scene's name does ("Scene maze[walk_rate_hz=200]").
LINK_TEXT = r"(?:[^\[\]]|\[[^\[\]]*\])*"
LINK_TARGET = r"(?:#|replays/)[^)]*"


def md_inline(text: str) -> str:
    """Escapes text outside `code` spans and links, which pass through."""
    parts = re.split(rf"(`[^`]*`|\[{LINK_TEXT}\]\({LINK_TARGET}\))", text)
    return "".join(p if i % 2 else md_escape(p) for i, p in enumerate(parts))  # odd: matches


def md_table(table: Table) -> list[str]:
    def text(cell: Any) -> str:
        if not isinstance(cell, Cell):
            return md_escape(cell)
        return md_escape(f"{cell.text} {cell.sub}" if cell.sub else cell.text)

    align = ["---:" if i in table.numeric else "---" for i in range(len(table.headers))]
    lines = ["| " + " | ".join(md_escape(h) for h in table.headers) + " |",
             "|" + "|".join(align) + "|"]
    lines += ["| " + " | ".join(text(c) for c in row) + " |" for row in table.rows]
    return lines


def render_markdown(blocks: list) -> str:
    out: list[str] = []
    for block in blocks:
        if isinstance(block, Heading):
            # A blank line after the anchor: an HTML block ends only at a blank line.
            anchor = f'<a id="{block.anchor}"></a>\n\n' if block.anchor else ""
            out.append(f"{anchor}{'#' * block.level} {md_escape(block.text)}")
        elif isinstance(block, Para):
            out.append(md_inline(block.text))
        elif isinstance(block, Bullets):
            out.append("\n".join(f"- {md_inline(item)}" for item in block.items))
        elif isinstance(block, Table):
            out.append("\n".join(md_table(block)))
        elif isinstance(block, Figure):
            out.append(f"![{md_escape(block.caption)}]({block.rel})\n\n"
                       f"*{md_escape(block.caption)}*")
    return "\n\n".join(out) + "\n"


# ---- HTML ----

HTML_STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; margin: 2em auto;
       max-width: 1500px; padding: 0 1.5em; color: #222; line-height: 1.45; }
h1 { border-bottom: 2px solid #345; padding-bottom: .2em; }
h2 { border-bottom: 1px solid #ccc; margin-top: 2em; padding-bottom: .15em; }
h3 { margin-top: 1.6em; }
code { background: #f2f2f2; padding: 0 .25em; border-radius: 3px; font-size: 90%; }
.scroll { overflow-x: auto; }
table { border-collapse: collapse; font-size: 13px; margin: .6em 0 1.2em; }
th, td { border: 1px solid #d4d4d4; padding: 3px 7px; vertical-align: top; }
th { background: #eef1f5; text-align: left; }
tr:nth-child(even) td { background: #fafafa; }
td:first-child { white-space: nowrap; }
.sub { color: #666; font-size: 11px; }
td.num { text-align: right; white-space: nowrap; font-variant-numeric: tabular-nums; }
td.fail { color: #a31515; }
td.ok { color: #187a2f; font-weight: bold; text-align: center; }
td.bad { color: #a31515; font-weight: bold; text-align: center; }
figure { margin: 1em 0 2em; }
figure img { width: 100%; max-width: 1000px; height: auto; border: 1px solid #eee; }
figcaption { font-size: 13px; color: #555; margin-top: .3em; }
"""


def html_inline(text: str) -> str:
    """Escapes text; `code` spans become <code>, [text](#anchor) links and links to the
    replay pages ([text](replays/x.html)) become <a>."""
    out = html.escape(text, quote=False)
    out = re.sub(r"`([^`]*)`", r"<code>\1</code>", out)
    return re.sub(rf"\[({LINK_TEXT})\]\(({LINK_TARGET})\)", r'<a href="\2">\1</a>', out)


def html_table(table: Table) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in table.headers)
    body = []
    for row in table.rows:
        cells = []
        for i, cell in enumerate(row):
            cell = cell if isinstance(cell, Cell) else Cell(str(cell))
            classes = " ".join(c for c in (cell.cls, "num" if i in table.numeric else "") if c)
            attr = f' class="{classes}"' if classes else ""
            sub = f'<br><span class="sub">{html.escape(cell.sub)}</span>' if cell.sub else ""
            cells.append(f"<td{attr}>{html.escape(cell.text)}{sub}</td>")
        body.append("<tr>" + "".join(cells) + "</tr>")
    return (f'<div class="scroll"><table><thead><tr>{head}</tr></thead>'
            f"<tbody>\n{chr(10).join(body)}\n</tbody></table></div>")


def html_figure(figure: Figure) -> str:
    data = base64.b64encode(figure.path.read_bytes()).decode("ascii")
    caption = html.escape(figure.caption)
    return (f'<figure><img alt="{caption}" src="data:image/svg+xml;base64,{data}">'
            f"<figcaption>{caption} <code>{html.escape(figure.rel)}</code></figcaption>"
            "</figure>")


def render_html(blocks: list) -> str:
    title = next((b.text for b in blocks if isinstance(b, Heading)), "rtplan report")
    out = ["<!DOCTYPE html>", '<html lang="en"><head><meta charset="utf-8">',
           f"<title>{html.escape(title)}</title><style>{HTML_STYLE}</style></head><body>"]
    for block in blocks:
        if isinstance(block, Heading):
            anchor = f' id="{block.anchor}"' if block.anchor else ""
            out.append(f"<h{block.level}{anchor}>{html.escape(block.text)}</h{block.level}>")
        elif isinstance(block, Para):
            out.append(f"<p>{html_inline(block.text)}</p>")
        elif isinstance(block, Bullets):
            items = "".join(f"<li>{html_inline(i)}</li>" for i in block.items)
            out.append(f"<ul>{items}</ul>")
        elif isinstance(block, Table):
            out.append(html_table(block))
        elif isinstance(block, Figure):
            out.append(html_figure(block))
    out.append("</body></html>")
    return "\n".join(out) + "\n"

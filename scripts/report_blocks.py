"""The blocks of the report (headings, paragraphs, bullet lists, tables, figures):
report_document.py builds a list of them and report_render.py turns it into Markdown and HTML.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import Any


@dataclasses.dataclass
class Cell:
    text: str
    cls: str = ""  # HTML class: "fail", "ok", "bad"
    sub: str = ""  # secondary line (an interval): after a space in Markdown, below in HTML


@dataclasses.dataclass
class Heading:
    level: int
    text: str
    anchor: str = ""


@dataclasses.dataclass
class Para:
    text: str  # `backticks` become code


@dataclasses.dataclass
class Bullets:
    items: list[str]


@dataclasses.dataclass
class Table:
    headers: list[str]
    rows: list[list[Any]]  # str or Cell
    numeric: set = dataclasses.field(default_factory=set)  # right-aligned column indices


@dataclasses.dataclass
class Figure:
    path: Path  # absolute file
    rel: str  # relative to DIR
    caption: str

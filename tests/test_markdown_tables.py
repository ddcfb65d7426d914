"""Every Markdown table row in the README and docs/ has as many cells as its header: a ``|``
inside a cell is escaped (GitHub's and MyST's tables split on every unescaped one, in code spans
too)."""
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def cells(line: str) -> int:
    """The cells of one table row: the unescaped pipes, less the leading and trailing ones."""
    return len(re.findall(r"(?<!\\)\|", line.strip())) - 1


def mismatches(text: str) -> list[tuple[int, int, int]]:
    """(line number, header cells, row cells) of every row whose cells differ from its header's."""
    out, header, in_code = [], None, False
    for number, line in enumerate(text.splitlines(), 1):
        if line.lstrip().startswith("```"):
            in_code = not in_code
        if in_code or not line.lstrip().startswith("|"):
            header = None
            continue
        if header is None:
            header = cells(line)
        elif cells(line) != header:
            out.append((number, header, cells(line)))
    return out


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_every_table_row_has_its_headers_cells(page):
    assert mismatches(page.read_text()) == [], page.name


def test_the_check_fails_on_a_row_split_by_a_bare_pipe_and_passes_an_escaped_one():
    bare = "| claim | margin |\n|---|---|\n| 4 | |period error| +23% |\n"
    escaped = "| claim | margin |\n|---|---|\n| 4 | \\|period error\\| +23% |\n"
    assert mismatches(bare) == [(3, 2, 4)]
    assert mismatches(escaped) == []

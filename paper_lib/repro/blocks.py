"""The README's (and the docs pages') copies of notebook outputs.

A block is the text between ``<!-- begin: NAME -->`` and ``<!-- end: NAME -->`` in one of
:func:`files`; it holds the Markdown output of the one notebook cell whose metadata names it,
``"paper_lib": {"block": "NAME"}``, its relative links rebased from the notebooks' folder onto
the file's (:func:`rebased`). ``make figures`` rewrites every block after the notebooks have run
(:func:`sync`); ``tests/test_readme.py`` checks that each is its cell's output.
"""

from __future__ import annotations

import json
import os
import re
from pathlib import Path

from .._atomic import atomic_path
from ..errors import PaperLibError
from .notebooks import NOTEBOOK_DIR

ROOT = NOTEBOOK_DIR.parent
BLOCK = re.compile(r"<!-- begin: ([^>]+?) -->\n(.*?)<!-- end: \1 -->", re.S)
#: A Markdown link to a relative path (not an anchor, a URL or an absolute path), with its anchor.
LINK = re.compile(r"\]\((?![#/]|[a-z]+:)([^)#\s]+)(#[^)\s]*)?\)")


def rebased(text: str, path: Path) -> str:
    """A block's text as it reads in ``path``: its relative links, written from the notebooks'
    folder (where the cell's output reads them), rebased onto ``path``'s folder."""
    def move(m):
        target = Path(os.path.relpath(NOTEBOOK_DIR / m.group(1), path.parent)).as_posix()
        return f"]({target}{m.group(2) or ''})"

    return LINK.sub(move, text)


def files() -> list[Path]:
    """The Markdown files that hold blocks: the README and the pages of ``docs/``."""
    return [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def cell_outputs(notebooks=None) -> dict:
    """{block name: the Markdown output of the cell whose metadata names it}, over ``notebooks``
    (default: every notebook)."""
    out = {}
    for path in notebooks or sorted(NOTEBOOK_DIR.glob("*.ipynb")):
        for cell in json.loads(Path(path).read_text())["cells"]:
            name = cell.get("metadata", {}).get("paper_lib", {}).get("block")
            if name is None:
                continue
            if name in out:
                raise PaperLibError(f"{path}: two cells name the block {name!r}")
            markdown = [o for o in cell.get("outputs", []) if "text/markdown" in o.get("data", {})]
            if len(markdown) != 1:
                raise PaperLibError(f"{path}: the cell of block {name!r} has {len(markdown)} Markdown outputs, not one")
            out[name] = "".join(markdown[0]["data"]["text/markdown"]).strip()
    return out


def blocks(text: str) -> dict:
    """{name: the text between its begin and end markers} of a Markdown file's text."""
    return {m.group(1): m.group(2).strip() for m in BLOCK.finditer(text)}


def sync() -> list[str]:
    """Write every notebook cell's block output into the files' blocks; return "file: name" of
    each block that changed. A block no cell names is an error that names it."""
    outputs = cell_outputs()
    changed = []
    for path in files():
        text = path.read_text()
        missing = sorted(set(blocks(text)) - set(outputs))
        if missing:
            raise PaperLibError(f"{path.name}: no notebook cell names the block(s) {', '.join(missing)}")
        here = {n: rebased(outputs[n], path) for n in blocks(text)}
        new = BLOCK.sub(lambda m: f"<!-- begin: {m.group(1)} -->\n{here[m.group(1)]}\n<!-- end: {m.group(1)} -->",
                        text)
        if new != text:
            changed += [f"{path.name}: {n}" for n, body in blocks(text).items() if body != here[n]]
            with atomic_path(path) as tmp:
                tmp.write_text(new)
    return changed

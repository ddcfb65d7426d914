"""Paper / ours / why tables, printed as Markdown so notebooks and the README share them."""

from __future__ import annotations


def table(rows, headers=("item", "paper", "ours", "why they differ")) -> str:
    """A Markdown table; every cell is turned into text."""
    cells = [list(map(str, headers))] + [[str(c) for c in r] for r in rows]
    lines = ["| " + " | ".join(cells[0]) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(r) + " |" for r in cells[1:]]
    return "\n".join(lines)

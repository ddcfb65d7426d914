"""Paper / ours / why tables and study tables, printed as Markdown so notebooks and the
README share them."""

from __future__ import annotations

import numpy as np

OUTCOME_HEADERS = ("setting", "modes t", "natural k", "k", "cycle length", "data period (fr)",
                   "model period (fr)", "period error")


def table(rows, headers=("item", "paper", "ours", "why they differ")) -> str:
    """A Markdown table; every cell is turned into text."""
    cells = [list(map(str, headers))] + [[str(c) for c in r] for r in rows]
    lines = ["| " + " | ".join(cells[0]) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(r) + " |" for r in cells[1:]]
    return "\n".join(lines)


def _fmt(x, spec):
    return format(x, spec) if np.isfinite(x) else "n/a"


def outcomes_table(rows) -> str:
    """Sensitivity outcomes (:class:`paper_lib.analysis.sensitivity.Outcome`) as Markdown."""
    return table([(r.setting, r.n_modes, r.natural_k, r.k, r.cycle_length, _fmt(r.data_period, ".0f"),
                   _fmt(r.cycle_period, ".1f"), _fmt(r.period_error, "+.1%")) for r in rows], OUTCOME_HEADERS)


def order_table(rows) -> str:
    """First- against second-order chains (:class:`paper_lib.analysis.sensitivity.OrderComparison`)."""
    from ..analysis.sensitivity import ORDER_HEADERS

    return table([r.row() for r in rows], ORDER_HEADERS)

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


ORDER_HEADERS = ("k", "order-1 cycle", "order-1 period error", "order-2 cycle",
                 "order-2 error, order-1 dwell", "order-2 error, context dwell")


def order_table(rows) -> str:
    """First- against second-order chains (:class:`paper_lib.analysis.sensitivity.OrderComparison`)."""
    return table([(r.k, r.order1_cycle, _fmt(r.order1_error, "+.1%"), f"{r.order2_cycle} ({r.order2_distinct} distinct)",
                   _fmt(r.order2_error_order1_dwell, "+.1%"), _fmt(r.order2_error_context_dwell, "+.1%"))
                  for r in rows], ORDER_HEADERS)

"""Paper / ours / why tables and study tables, printed as Markdown so notebooks and the
README share them."""

from __future__ import annotations

import numpy as np

from ..analysis.verdicts import seed_spread

OUTCOME_HEADERS = ("setting", "modes t", "natural k", "k", "cycle length", "data period (fr)",
                   "model period (fr)", "period error")


def table(rows, headers=("item", "paper", "ours", "why they differ")) -> str:
    """A Markdown table; every cell is turned into text."""
    cells = [list(map(str, headers))] + [[str(c) for c in r] for r in rows]
    lines = ["| " + " | ".join(cells[0]) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(r) + " |" for r in cells[1:]]
    return "\n".join(lines)


def fmt(x, spec):
    return format(x, spec) if np.isfinite(x) else "n/a"


def outcomes_table(rows) -> str:
    """Sensitivity outcomes (:class:`paper_lib.analysis.sensitivity.Outcome`) as Markdown."""
    return table([(r.setting, r.n_modes, r.natural_k, r.k, r.cycle_length, fmt(r.data_period, ".0f"),
                   fmt(r.cycle_period, ".1f"), fmt(r.period_error, "+.1%")) for r in rows], OUTCOME_HEADERS)


ORDER_HEADERS = ("k", "order-1 cycle", "order-1 period error", "order-2 cycle",
                 "order-2 error, order-1 dwell", "order-2 error, context dwell")


def order_table(rows) -> str:
    """First- against second-order chains (:class:`paper_lib.analysis.sensitivity.OrderComparison`)."""
    return table([(r.k, r.order1_cycle, fmt(r.order1_error, "+.1%"), f"{r.order2_cycle} ({r.order2_distinct} distinct)",
                   fmt(r.order2_error_order1_dwell, "+.1%"), fmt(r.order2_error_context_dwell, "+.1%"))
                  for r in rows], ORDER_HEADERS)


def protocol_table(rules) -> str:
    """The written claims protocol (:data:`paper_lib.analysis.claims.PROTOCOL`) as Markdown."""
    names = {"paper_k": "the paper's k", "natural_k": "our natural k"}
    return table([(r.claim, r.paper, r.measure, r.threshold,
                   "once (the claim is about the natural k itself)" if r.once else
                   f"both; headline at {names[r.headline]}") for r in rules],
                 ("claim", "the paper says", "measure", "threshold", "judged at"))


def verdict_table(matrix, claim_ids, k_names=("paper_k", "natural_k")) -> str:
    """Trials x claims: "verdict at the paper's k / verdict at our natural k" per cell."""
    rows = []
    for t in matrix.trials:
        rows.append([f"{t} ({matrix.kinds[t]})"] + [" / ".join(matrix.verdict(t, c, n) for n in k_names)
                                                     for c in claim_ids])
    return table(rows, ("trial (paper's k / natural k)",) + tuple(claim_ids))


def spacing_table(matrix, k_names=("paper_k", "natural_k")) -> str:
    """Claim 5 per trial and reference k: 5a's Spearman rho over the seeds (mean and standard
    deviation), the verdicts of 5a and 5b over the seeds, and 5b's figures for the first seed."""
    rows = []
    for t in matrix.trials:
        for name in k_names:
            rho = seed_spread(matrix, t, "5a", name, "rho")
            rows.append((t, name, f"{rho[0]:+.2f} ± {rho[1]:.2f}" if rho else "n/a", matrix.verdict(t, "5a", name),
                         matrix.judged[t][0].claims["5b"][name].ours, matrix.verdict(t, "5b", name)))
    return table(rows, ("trial", "reference k", f"5a: Spearman rho over {len(matrix.seeds)} seeds (mean ± sd)", "5a",
                        "5b (first seed)", "5b"))


def tally_table(matrix, claim_ids, headline, statements, cross=None, once=()) -> str:
    """Per claim: "holds on N of M trials" at each k (M: trials where it is testable), with the
    partly / does not hold / unstable counts, the headline k first (the claims in ``once``, judged
    once, at it only); ``cross`` (from ``Matrix.cross_trial()``) adds the claims that compare
    trials, with their verdict."""
    names = {"paper_k": "paper's k", "natural_k": "natural k"}
    rows = []
    for c in sorted(set(claim_ids) | set(cross or ())):
        order = [headline[c]] + [n for n in names if n != headline[c]]
        cells = []
        for n in order:
            if c in once and n != headline[c]:
                cells.append("judged once")
                continue
            if c in (cross or {}):
                got = cross[c].get(n)
                cells.append(f"{names[n]}: {got[0]} ({got[2].ours})" if got else f"{names[n]}: -")
                continue
            t = matrix.tally(c, n)
            cells.append(f"{names[n]}: holds on {t['holds']} of {t['tested']} (partly {t['partly']}, not "
                         f"{t['does not hold']}, unstable {t['unstable']})" if t["tested"]
                         else f"{names[n]}: not testable on any trial")
        rows.append([c, statements[c], *cells])
    return table(rows, ("claim", "the paper says", "headline", "the other k"))

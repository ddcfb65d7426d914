"""Paper / ours / why tables and study tables, printed as Markdown so notebooks and the
README share them."""

from __future__ import annotations

import numpy as np

from ..analysis.claims import CURRENT, NOT_TESTABLE, VERSIONS, nearest_margin, unanimous
from ..analysis.claims import protocol
from ..analysis.claims.protocol import (DIAGNOSTIC_FPS, ELBOW_K_MAX, OBJECTIONS,
                                        headline)
from ..analysis.claims.core import over_seeds
from ..analysis.claims.v4 import DEPENDS_ON_MEASURE
from ..analysis.verdicts import CLAIMS, V2_OF, seed_spread

OUTCOME_HEADERS = ("setting", "modes t", "natural k", "k", "cycle length", "data period (fr)",
                   "model period (fr)", "period error")


def as_cell(value) -> str:
    """A value as the text of one Markdown table cell: a ``|`` in it (``|period error|``) is
    escaped, so that it does not end the cell."""
    return str(value).replace("|", "\\|")


def table(rows, headers=("item", "paper", "ours", "why they differ")) -> str:
    """A Markdown table; every cell is turned into text (:func:`as_cell`)."""
    cells = [[as_cell(h) for h in headers]] + [[as_cell(c) for c in r] for r in rows]
    lines = ["| " + " | ".join(cells[0]) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(r) + " |" for r in cells[1:]]
    return "\n".join(lines)


def interval(low: float, high: float, digits: int = 3) -> str:
    """``low - high`` as percentages, to the first decimal at which the two ends differ (at least
    ``digits``); an interval of zero width as its one value."""
    for d in range(digits, 10):
        a, b = format(low, f".{d}%"), format(high, f".{d}%")
        if a != b:
            return f"{a} - {b}"
    return f"{format(low, f'.{digits}%')} (zero width)"


def fmt(x, spec):
    """``x`` formatted, or "n/a" for a value that is not there (None or not finite)."""
    return format(x, spec) if x is not None and np.isfinite(x) else "n/a"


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
    """A written claims protocol (:data:`~paper_lib.analysis.claims.v2.PROTOCOL_V2`, or another version's) as Markdown."""
    names = {"paper_k": "the paper's k", "natural_k": "our natural k"}
    return table([(r.claim, r.paper, r.measure, r.threshold,
                   "once (the claim is about the natural k itself)" if r.once else
                   f"both; headline at {names[r.headline]}") for r in rules],
                 ("claim", "the paper says", "measure", "threshold", "judged at"))


def amendments_table(amendments, was: str = "v1", now: str = "v2") -> str:
    """A version's amendments: what the version before said, what it says, the paper's
    sentence, why."""
    return table([(f"A{i}", ", ".join(a.claims), a.was, a.now, a.sentence, a.why) for i, a in enumerate(amendments, 1)],
                 ("", "claim", was, now, "the paper", "why"))




def _set_label(matrix, name) -> str:
    return f"{name} ({matrix.kinds[name]})"


def verdict_table(matrix, version: str, sets=None, k_names=("paper_k", "natural_k")) -> str:
    """Sets x claims of one version: "verdict at the paper's k / verdict at our natural k" per
    cell, on the version's sets (or ``sets``)."""
    claim_ids = CLAIMS[version]
    rows = [[_set_label(matrix, s)] + [" / ".join(matrix.verdict(s, c, n, version) for n in k_names) for c in claim_ids]
            for s in (sets or matrix.headline_sets(version))]
    return table(rows, (f"{version}: model (paper's k / natural k)",) + tuple(claim_ids))


K_LABELS = {"paper_k": "paper's k", "natural_k": "natural k"}


def _tally_cell(matrix, claim, k_name, version) -> str:
    t = matrix.tally(claim, k_name, version)
    if not t["tested"]:
        return f"{K_LABELS[k_name]}: not testable on any model"
    fragile = f", fragile {t['fragile']}" if "fragile" in t else ""
    return (f"{K_LABELS[k_name]}: holds on {t['holds']} of {t['tested']} (partly {t['partly']}, not {t['does not hold']}, "
            f"unstable {t['unstable']}{fragile})")


def _cross_cell(cross, claim, k_name) -> str:
    got = cross[claim].get(k_name)
    return f"{K_LABELS[k_name]}: {got[0]} ({got[2].ours})" if got else f"{K_LABELS[k_name]}: -"


def _per_k(matrix, version: str, cross_cell, tally_cell) -> list:
    """Per rule of a version, its cells at the headline k and then the other: "judged once" for
    a claim judged at its headline only, ``cross_cell(cross, claim, k_name)`` for a claim that
    compares sets, ``tally_cell(claim, k_name)`` otherwise."""
    cross = matrix.cross_set(version)
    rows = []
    for r in VERSIONS[version]:
        cells = []
        for n in [r.headline] + [n for n in ("paper_k", "natural_k") if n != r.headline]:
            if r.once and n != r.headline:
                cells.append("judged once")
            elif r.claim in cross:
                cells.append(cross_cell(cross, r.claim, n))
            else:
                cells.append(tally_cell(r.claim, n))
        rows.append((r, cells))
    return rows


def tally_table(matrix, version: str) -> str:
    """Per claim of one version: "holds on N of M" at each k (M: the version's sets where it is
    testable), with the partly / does not hold / unstable counts, the headline k first (the
    claims judged once at it only); the claims that compare sets with their verdict."""
    rows = _per_k(matrix, version, _cross_cell, lambda claim, n: _tally_cell(matrix, claim, n, version))
    return table([[r.claim, r.paper, *cells] for r, cells in rows], ("claim", "the paper says", "headline", "the other k"))


def tallies_side_by_side(matrix) -> str:
    """Each claim's headline tally under every version in force, each on its own sets (v1 every
    single take, v2 the walks and the run models, v3 also the long single runs), an earlier
    version's claim beside the parts it was split into; fragile cells counted apart where a
    version checks robustness."""
    cross = {v: matrix.cross_set(v) for v in VERSIONS}

    def cell(version, claim):
        lead = headline(claim, version)
        return _cross_cell(cross[version], claim, lead) if claim in cross[version] else \
            _tally_cell(matrix, claim, lead, version)

    def named(version, claim):
        ids = CLAIMS[version] + tuple(cross[version])
        return claim if claim in ids else claim.rstrip("ab")

    rows = []
    for r in VERSIONS[CURRENT]:
        rows.append([r.claim, r.paper] + [f"{named(v, r.claim)}: {cell(v, named(v, r.claim))}" for v in VERSIONS])
    return table(rows, ("claim", "the paper says") + tuple(f"{v} ({len(matrix.headline_sets(v))} models)" for v in VERSIONS))


def moved_table(matrix, earlier: str = "v1", later: str = "v2", into_not_testable: bool = False) -> str:
    """The verdicts that moved from ``earlier`` to ``later`` (:meth:`Matrix.moves`, each cell
    once), with the amendments that bear on them: those that stay testable, or with
    ``into_not_testable`` those that became "not testable"."""
    rows = [(mv.set, mv.k_name, f"{mv.claim}: {mv.verdict}",
             "; ".join(f"{c}: {v}" for c, v in zip(mv.claims, mv.verdicts)), ", ".join(mv.amendments) or "-")
            for mv in matrix.moves(earlier, later) if mv.into_not_testable == into_not_testable]
    return table(rows, ("model", "k", earlier, later, "amendments"))


def take_changes_table(matrix, version: str = CURRENT) -> str:
    """Each run model's verdicts where one of its single takes differs."""
    return table([(s, c, n, mine, ", ".join(f"{t}: {v}" for t, v in takes.items()))
                  for s, c, n, mine, takes in matrix.take_changes(version)],
                 ("run model", "claim", "k", "the model", "its single takes"))


def diagnostics_table(matrix, name: str, claim: str = "2a") -> str:
    """A diagnostic of every v2 model beside the claim's own verdict (e.g. claim 2a at 30 fps)."""
    rows = []
    for s in matrix.headline_sets("v2"):
        for n in ("paper_k", "natural_k"):
            per_seed = [jd.diagnostics[name][n] for jd in matrix.judged[s]]
            verdict, _ = unanimous(per_seed)
            rows.append((_set_label(matrix, s), n, matrix.verdict(s, claim, n, "v2"), verdict, per_seed[0].ours))
    return table(rows, ("model", "k", f"{claim} at the capture rate", f"{claim}, {name[len(claim) + 1:]}",
                        "first seed"))


def spacing_table(matrix, version: str = CURRENT, k_names=("paper_k", "natural_k")) -> str:
    """Claim 5 per model and reference k: 5a's Spearman rho over the seeds (mean and standard
    deviation), the verdicts of 5a and 5b over the seeds, and 5b's figures for the first seed."""
    rows = []
    for s in matrix.headline_sets(version):
        for name in k_names:
            rho = seed_spread(matrix, s, "5a", name, "rho", version)
            first = matrix.judged[s][0].claim("5b", name, version)
            rows.append((s, name, f"{rho[0]:+.2f} ± {rho[1]:.2f}" if rho else "n/a", matrix.verdict(s, "5a", name, version),
                         first.ours if first.verdict != "not testable" else first.figures["why not testable"],
                         matrix.verdict(s, "5b", name, version)))
    return table(rows, ("model", "reference k", f"5a: Spearman rho over {len(matrix.seeds)} seeds (mean ± sd)", "5a",
                        "5b (first seed)", "5b"))


FPS = f"{DIAGNOSTIC_FPS:g}"


def response_table(matrix, earlier: str = "v3", later: str = CURRENT) -> str:
    """The response to the review that led to ``later`` (:data:`~paper_lib.analysis.claims.protocol.RESPONSES`):
    per point what it found, what the later version does, the amendments it rests on and the
    cells those amendments bear on among the moves from ``earlier`` (each move counted once;
    a move can bear on more than one amendment)."""
    moves = matrix.moves(earlier, later)
    moving = {f"A{i}" for i, a in enumerate(protocol.amendments(later), 1) if a.moves_cells}
    rows = []
    for point, found, does, amendments in protocol.RESPONSES[later]:
        hits = [mv for mv in moves if set(amendments) & set(mv.amendments)]
        gone = sum(mv.into_not_testable for mv in hits)
        if not amendments:
            moved = "- (reporting)"
        elif not set(amendments) & moving:
            moved = "- (reporting or tallying: no cell moves)"
        else:
            moved = f"{len(hits)} ({gone} into not testable)" if hits else "none"
        rows.append((point, found, does, ", ".join(amendments) or "-", moved))
    return table(rows, ("point", "the review found", f"what {later} does", "amendments",
                        f"cells moved from {earlier} on the claims they bear on (the conclusions' moves: their own table)"))


def _next(version: str) -> str:
    return f"v{int(version[1:]) + 1}"


def objections_table(version: str) -> str:
    """The objections to ``version`` (:data:`~paper_lib.analysis.claims.protocol.OBJECTIONS`), each
    open, answered by reporting, or answered by the next version's response."""
    later = dict((p, does) for p, _, does, _ in protocol.RESPONSES.get(_next(version), ()))
    return table([(f"O{i}", ", ".join(o.claims), o.found, o.remedy,
                   o.answered or (f"{_next(version)}: {later[f'O{i}']}" if f"O{i}" in later else "open"))
                  for i, o in enumerate(OBJECTIONS.get(version, ()), 1)],
                 ("objection", "claims", "found", "what a later version would change", "status"))


def errata_table(version: str = "v3") -> str:
    """The errata to the versions' written texts (:func:`~paper_lib.analysis.claims.protocol.errata`)
    and the objections to ``version`` (:func:`objections_table`), with who found them and when."""
    errata = table([(f"E{i}", e.version, e.where, e.said, e.correction) for i, e in enumerate(protocol.errata(), 1)],
                   ("erratum", "version", "where", "it said", "correction"))
    found = "; ".join(f"those of {v}, {when}" for v, when in protocol.FOUND.items())
    return (f"Found: {found}.\n\n**Errata.** The texts stay as committed.\n\n{errata}\n\n"
            f"**Objections to {version}.** An open one is answered by no amendment yet, and the conclusion marks "
            f"its claims as disputed; an answered one was answered by reporting alone.\n\n{objections_table(version)}")


def margins_table(matrix, version: str = CURRENT) -> str:
    """Per model of the version and claim judged per model, at the claim's headline k: the
    verdict over the seeds, the deciding test nearest its threshold over the seeds
    (:attr:`~paper_lib.analysis.claims.Claim.nearest`: measured value, threshold, margin on the
    passing side, negative on the failing side, and as a fraction of the threshold), and the
    perturbations that change the verdict (fragile) or "robust"."""
    rows = []
    for s in matrix.headline_sets(version):
        for c in CLAIMS[version]:
            name = headline(c, version)
            verdict = matrix.verdict(s, c, name, version)
            if verdict == NOT_TESTABLE:
                continue
            near = nearest_margin([jd.claim(c, name, version) for jd in matrix.judged[s]], list(matrix.seeds))
            changed = matrix.fragile(s, c, name, version)
            rows.append((s, c, K_LABELS[name], verdict, near["measure"] if near else "-",
                         f"{near['value']:g} {near['sense']} {near['threshold']:g}" if near else "-",
                         f"{near['margin']:+g}" if near else "-",
                         fmt(near["relative margin"], "+.0%") if near else "-", f"seed {near['seed']}" if near else "-",
                         "fragile: " + ", ".join(changed) if changed else "robust"))
    return table(rows, ("model", "claim", "k", "verdict", "deciding test", "value vs threshold", "margin",
                        "relative", "at", "robustness"))


def runs_table(matrix) -> str:
    """Every run the matrix judges: its takes, the strides (own periods) its training set holds,
    its takes' own periods, and which versions tally it."""
    rows = []
    for s in matrix.sets:
        if matrix.kinds[s] != "run":
            continue
        jd = matrix.judged[s][0]
        rows.append((s, len(matrix.members[s]), fmt(jd.strides, ".2f"),
                     ", ".join(v for v in VERSIONS if s in matrix.headline_sets(v)) or "none"))
    return table(rows, ("run", "takes", "strides (data periods) in the training set", "tallied by"))


def conclusion_moves_table(matrix, earlier: str, later: str = CURRENT) -> str:
    """Each claim whose conclusion moved from ``earlier`` to ``later`` (both by their own rules,
    on the same fits), and what moved it, with the amendments of ``later`` behind it: its per-seed
    conclusions (the verdicts moved: the amendments of the claim that move cells), the conclusion
    rule (the same per-seed conclusions read another way: the rule's amendment), or its words (a
    claim that reads its label in words of its own)."""
    before = {c.claim: c for c in matrix.conclusions(earlier)}
    amended = list(enumerate(protocol.amendments(later), 1))
    rows = []
    for c in matrix.conclusions(later):
        old = before.get(c.claim)
        if old is None or old.reads == c.reads:
            continue
        causes = []
        if old.per_seed != c.per_seed:
            causes.append(("its verdicts", [i for i, a in amended if c.claim in a.claims and a.moves_cells]))
        if DEPENDS_ON_MEASURE in (c.label, old.label) or (old.by_measure != c.by_measure and c.by_measure):
            causes.append(("its measures", [i for i, a in amended if c.claim in a.claims and a.moves_cells]))
        elif over_seeds(c.per_seed)[0] != c.label:
            causes.append(("the conclusion rule", [i for i, a in amended if "conclusion" in a.claims]))
        if c.reads != c.label:
            causes.append(("its words", [i for i, a in amended if c.claim in a.claims and not a.moves_cells]))
        rows.append((c.claim, f"{old.reads} ({old.agreeing} of {len(matrix.seeds)} seeds)",
                     f"{c.reads} ({c.agreeing} of {len(matrix.seeds)} seeds)",
                     "; ".join(f"{what} ({', '.join(f'A{i}' for i in ids) or 'no amendment'})" for what, ids in causes)))
    return table(rows, ("claim", f"{earlier}'s conclusion", f"{later}'s conclusion", "what moved it"))

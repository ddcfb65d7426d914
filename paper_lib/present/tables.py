"""Paper / ours / why tables and study tables, printed as Markdown so notebooks and the
README share them."""

from __future__ import annotations

import numpy as np

from ..analysis.claims import CURRENT, VERSIONS, unanimous
from ..analysis.claims.protocol import DIAGNOSTIC_FPS, ELBOW_K_MAX, headline
from ..analysis.verdicts import CLAIMS, V2_OF, seed_spread

OUTCOME_HEADERS = ("setting", "modes t", "natural k", "k", "cycle length", "data period (fr)",
                   "model period (fr)", "period error")


def table(rows, headers=("item", "paper", "ours", "why they differ")) -> str:
    """A Markdown table; every cell is turned into text."""
    cells = [list(map(str, headers))] + [[str(c) for c in r] for r in rows]
    lines = ["| " + " | ".join(cells[0]) + " |", "|" + "---|" * len(headers)]
    lines += ["| " + " | ".join(r) + " |" for r in cells[1:]]
    return "\n".join(lines)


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
    """A written claims protocol (:data:`~paper_lib.analysis.claims.protocol.PROTOCOL_V2`, or v1's) as Markdown."""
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
    return (f"{K_LABELS[k_name]}: holds on {t['holds']} of {t['tested']} (partly {t['partly']}, not {t['does not hold']}, "
            f"unstable {t['unstable']})")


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
    """Each claim's headline tally under v1 (every single take) and v2 (walks, run models),
    v1's claims 3, 6 and 7 beside both of their v2 halves."""
    cross = {v: matrix.cross_set(v) for v in VERSIONS}
    v1_of = {new: old for old, news in V2_OF.items() for new in news}

    def cell(version, claim):
        lead = headline(claim, version)
        return _cross_cell(cross[version], claim, lead) if claim in cross[version] else \
            _tally_cell(matrix, claim, lead, version)

    rows = []
    for r in VERSIONS["v2"]:
        old = v1_of.get(r.claim, r.claim)
        rows.append([r.claim, r.paper, f"{old}: {cell('v1', old)}", cell("v2", r.claim)])
    return table(rows, ("claim", "the paper says", f"v1 ({len(matrix.headline_sets('v1'))} single takes)",
                        f"v2 ({len(matrix.headline_sets('v2'))} models: walks, run models)"))


#: ReScience's labels of one model's verdict (holds: reproduced, partly: partially reproduced).
RESCIENCE = {"holds": "[Re]", "partly": "partly [Re]", "does not hold": "[¬Re]", "unstable": "unstable",
             "not testable": "not testable"}


def rescience_label(tally: dict) -> str:
    """A claim's label over several models (a :meth:`Matrix.tally`): [Re] when it holds on at
    least half of those where it is testable, [¬Re] when it holds, or partly holds, on none,
    "partly [Re]" in between; "not testable" when no model can test it."""
    if not tally["tested"]:
        return RESCIENCE["not testable"]
    if 2 * tally["holds"] >= tally["tested"]:
        return RESCIENCE["holds"]
    return RESCIENCE["partly"] if tally["holds"] + tally["partly"] else RESCIENCE["does not hold"]


def rescience_table(matrix, version: str = CURRENT) -> str:
    """Per claim of one version, ReScience's label at the headline k and at the other
    (:func:`rescience_label` over the version's models; a claim that compares models takes its
    one verdict's label), with the counts it rests on."""

    def cross_cell(cross, claim, n):
        got = cross[claim].get(n)
        return f"{RESCIENCE[got[0]]} ({got[0]})" if got else "-"

    def tally_cell(claim, n):
        t = matrix.tally(claim, n, version)
        return f"{rescience_label(t)} ({t['holds']} of {t['tested']})" if t["tested"] else rescience_label(t)

    rows = _per_k(matrix, version, cross_cell, tally_cell)
    return table([[r.claim, r.paper, f"{'paper' if r.headline == 'paper_k' else 'natural'} k", *cells] for r, cells in rows],
                 ("claim", "the paper says", "headline k", "at the headline k (holds on)", "at the other k"))


def moved_table(matrix, earlier: str = "v1", later: str = "v2", into_not_testable: bool = False) -> str:
    """The verdicts that moved from ``earlier`` to ``later`` (:meth:`Matrix.moves`, each cell
    once), with the amendments that bear on them: those that stay testable, or with
    ``into_not_testable`` those that became "not testable"."""
    rows = [(mv.set, mv.k_name, f"{mv.claim}: {mv.verdict}",
             "; ".join(f"{c}: {v}" for c, v in zip(mv.claims, mv.verdicts)), ", ".join(mv.amendments) or "-")
            for mv in matrix.moves(earlier, later) if mv.into_not_testable == into_not_testable]
    return table(rows, ("model", "k", earlier, later, "amendments"))


def take_changes_table(matrix) -> str:
    """Under v2, each run model's verdicts where one of its single takes differs."""
    return table([(s, c, n, mine, ", ".join(f"{t}: {v}" for t, v in takes.items()))
                  for s, c, n, mine, takes in matrix.take_changes()],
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


def _of(t) -> str:
    """ "holds on H of N (partly P, not F, unstable U)" from a tally, naming only the non-zero others."""
    rest = [f"{name} {t[key]}" for key, name in (("partly", "partly"), ("does not hold", "not"), ("unstable", "unstable"))
            if t[key]]
    return f"holds on {t['holds']} of {t['tested']}" + (f" ({', '.join(rest)})" if rest else "")


def findings(matrix, calibration) -> str:
    """What the verdicts of protocol v2 mean, as Markdown bullets whose every number and every
    "every" or "none" is computed from ``matrix`` and the ``calibration`` rows
    (:func:`paper_lib.analysis.verdicts.calibrations`); the README quotes them."""
    v, paper_k, ours = "v2", "paper_k", "natural_k"
    sets = matrix.headline_sets(v)
    walks = [s for s in sets if matrix.kinds[s] == "walk"]
    cross = matrix.cross_set(v)
    first = {s: matrix.judged[s][0] for s in sets}
    out = []

    t = matrix.tally("1a", ours, v)
    strengths = [float(e.max()) for s in sets for jd in matrix.judged[s] for _, e in [jd.elbow] if len(e)]
    found = [c for c in calibration if c.tolerance is not None]
    out.append(f"**Claim 1, the natural number of clusters.** Of the {t['tested']} models' cost curves (to k = "
               f"{ELBOW_K_MAX}), {t['does not hold']} show no elbow at all, {t['partly']} an elbow away from the "
               f"paper's k and {t['holds']} one within 20% of it"
               + (f" ({t['unstable']} unstable)" if t["unstable"] else "") +
               f"; the largest elbow strength over every model and seed is {min(strengths):.2f}-{max(strengths):.2f} "
               f"(an elbow needs 2, a power law gives 1). Some tolerance of the gain rule gives exactly the paper's k "
               f"on {len(found)} of {len(calibration)} (model, variance kept) pairs. The walks need more clusters "
               f"than the runs (1b): {cross['1b']['natural_k'][0]} ({cross['1b']['natural_k'][2].ours}).")

    t2, t2o = matrix.tally("2a", paper_k, v), matrix.tally("2a", ours, v)
    diag = [unanimous([jd.diagnostics[f"2a at {FPS} fps"][paper_k] for jd in matrix.judged[s]])[0] for s in sets]
    testable = [d for d in diag if d != "not testable"]
    out.append(f"**Claim 2, the diagonal.** Diagonal dominance (2a) {_of(t2)} at the paper's k and {_of(t2o)} at "
               f"ours. Resampled to {FPS} fps it holds on {testable.count('holds')} of {len(testable)} at the "
               f"paper's k (a diagnostic: at 120 fps a visit of more than two frames is enough). The walks' "
               f"self-transitions are higher than the runs' (2b): {cross['2b'][paper_k][0]} at the paper's k "
               f"({cross['2b'][paper_k][2].ours}), {cross['2b'][ours][0]} at ours.")

    t3, t3b = matrix.tally("3a", paper_k, v), matrix.tally("3b", paper_k, v)
    out.append(f"**Claim 3, self-starting.** From every start to one cycle covering a stride (3a): {_of(t3)} at the "
               f"paper's k, {_of(matrix.tally('3a', ours, v))} at ours. Quickly from the start-up (3b) is testable on "
               f"{t3b['tested']} of {len(sets)} models (those with a standing start and start-up clusters): "
               f"{_of(t3b)} at the paper's k.")

    t4, t4o = matrix.tally("4", paper_k, v), matrix.tally("4", ours, v)
    once = sum(bool(first[s].claim("4", paper_k, v).figures.get("passes each cluster once")) for s in sets)
    out.append(f"**Claim 4, the period.** The model's period is within 10% of the data's at the paper's k: {_of(t4)}; "
               f"at our natural k: {_of(t4o)}. At the paper's k the cycle passes each of its clusters once on "
               f"{once} of the {len(sets)} models (first seed): the test then asks whether the cycle "
               f"covers one stride.")

    t5b = matrix.tally("5b", paper_k, v)
    out.append(f"**Claim 5, too many clusters.** Key frames more unequally spaced as k grows above the reference "
               f"(5a): {_of(matrix.tally('5a', paper_k, v))} above the paper's k, "
               f"{_of(matrix.tally('5a', ours, v))} above ours. A multiple of the period above twice k (5b): "
               f"{_of(matrix.tally('5b', ours, v))} above ours; above the paper's k "
               + (f"{_of(t5b)}." if t5b["tested"] else "not testable on any model (the table of claim 5 says why)."))

    t6a, t6b = matrix.tally("6a", paper_k, v, walks), matrix.tally("6b", paper_k, v, walks)
    out.append(f"**Claim 6, the walk's cycle.** At the paper's k = 30, the cycle passes 50-75% of the clusters (6a) "
               f"on the walks: {_of(t6a)}; that the other clusters model the start-up (6b) is testable on "
               f"{t6b['tested']} of the {len(walks)} walks (those that start standing): {_of(t6b)}.")

    t7, t7b = matrix.tally("7a", paper_k, v), matrix.tally("7b", paper_k, v)
    key = [first[s].claim("7a", paper_k, v).figures.get("bone-length error, key frames") for s in sets]
    mid = [first[s].claim("7a", paper_k, v).figures.get("bone-length error, interpolated") for s in sets]
    pairs = [(a, b) for a, b in zip(key, mid) if a is not None and b is not None]
    out.append(f"**Claim 7, interpolation and projection.** On a PDM keeping 99%: interpolated frames deform more "
               f"than the key frames they join (7a) {_of(t7)} at the paper's k; their bone-length error is higher than "
               f"the key frames' on {sum(b > a for a, b in pairs)} of {len(pairs)} models (first seed). Projection "
               "reduces it by 5% (7b): " + (f"{_of(t7b)}, where it is testable." if t7b["tested"] else
                                           "not testable on any model: interpolation adds no bone-length error there."))

    changes = matrix.take_changes()
    out.append(f"**Runs on several takes.** Of the {len(CLAIMS['v2']) * 2} (claim, k) cells of each run model, "
               + "; ".join(f"{s}: {sum(1 for c in changes if c[0] == s)} differ from one of its single takes"
                           for s in sets if len(matrix.members[s]) > 1) + ".")
    moves = matrix.moves("v1", "v2")
    gone = sum(mv.into_not_testable for mv in moves)
    by = {}
    for mv in moves:
        for a in mv.amendments or ("-",):
            by[a] = by.get(a, 0) + 1
    out.append(f"**From v1 to v2.** {len(moves)} (model, claim, k) cells moved, each counted once, {gone} of them into "
               "'not testable'; the amendments they bear on: "
               + "; ".join(f"{a} {n}" for a, n in sorted(by.items(), key=lambda x: (-x[1], x[0]))) + " (a move can bear "
               "on more than one; the amendments table).")
    return "\n".join(f"* {line}" for line in out)

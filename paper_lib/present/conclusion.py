"""What the replication concludes about the paper, computed from the verdict matrix of the
current protocol (:meth:`~paper_lib.analysis.verdicts.Matrix.conclusions`, by the version's
rule, :data:`~paper_lib.analysis.claims.protocol.CONCLUDING`): a few sentences, what reproduces,
what does not, what cannot be tested on these data and why, and how robust each finding is, and
one compact table beside them. The README and the site's landing page quote it."""

from __future__ import annotations

from collections import Counter

import numpy as np

from .. import paper
from ..method.model import MotionModel
from ..analysis import claims
from ..analysis.claims.protocol import (CONCLUDING, FOUND, DOES_NOT_REPRODUCE, NOT_TESTABLE_HERE,
                                        OBJECTIONS, PARTLY_REPRODUCES, REPRODUCES, UNSTABLE)
from ..analysis.claims.v4 import DEPENDS_ON_MEASURE, FRAGILE_CONCLUSION
from .findings import WRITTEN_FOR, joined, what_we_found
from .tables import table

K_WORDS = {"paper_k": "the paper's k", "natural_k": "the natural k"}
#: Where a version's objections are defined, from the notebooks' folder (a block is rebased
#: onto the page that copies it: :func:`paper_lib.repro.blocks.rebased`).
OBJECTIONS_PAGE = "../docs/protocol.md#the-objections-to-{version}"
#: The order the conclusion names its labels in.
ORDER = (REPRODUCES, PARTLY_REPRODUCES, DOES_NOT_REPRODUCE, DEPENDS_ON_MEASURE, FRAGILE_CONCLUSION, UNSTABLE,
         NOT_TESTABLE_HERE)


def _counts(c) -> str:
    t = c.counts
    parts = [f"{t['holds']} holds", f"{t['partly']} partly", f"{t['does not hold']} not"]
    if t.get("unstable"):
        parts.append(f"{t['unstable']} unstable")
    parts.append(f"{t['not testable']} not testable")
    if t.get("fragile"):
        parts.append(f"{t['fragile']} fragile")
    return ", ".join(parts)


def _robustness(c) -> str:
    if c.robust is None:
        return "not checked"
    return "robust" if c.robust else "changed by " + ", ".join(c.changed_by)


def _holds_per_seed(c) -> str:
    """On each seed, the models the claim holds on, of those that test it: what the rule reads."""
    if not c.holds_per_seed:
        return "one verdict per seed"
    tested = {n for _, n in c.holds_per_seed}
    if len(tested) == 1:
        return ", ".join(str(h) for h, _ in c.holds_per_seed) + f" of {tested.pop()}"
    return ", ".join(f"{h} of {n}" for h, n in c.holds_per_seed)


def _objections(claim: str, version: str) -> list[str]:
    """The open objections to ``version`` that bear on a claim."""
    return [f"O{i}" for i, o in enumerate(OBJECTIONS.get(version, ()), 1) if claim in o.claims and not o.answered]


def _n_disputed(found, version: str) -> int:
    """How many of the conclusions ``found`` an open objection bears on."""
    return sum(bool(_objections(c.claim, version)) for c in found)


def _edge(c) -> str:
    if c.edge is None:
        return "-"
    where, test = c.edge
    return f"{where}: {test['measure']} {test['relative margin']:+.0%}"


def _why_not(matrix, c, version) -> str:
    """The most common reasons the models give for not testing a claim (first seed)."""
    cross = matrix.cross_set(version)
    if c.claim in cross:
        return cross[c.claim][c.k_name][2].figures.get("why not testable", "")
    reasons = Counter()
    for s in matrix.headline_sets(version):
        got = matrix.judged[s][0].claim(c.claim, c.k_name, version)
        if got.verdict == claims.NOT_TESTABLE:
            reasons[got.figures["why not testable"]] += 1
    return "; ".join(f"{why} ({n})" for why, n in reasons.most_common(2))


def _named(measures) -> str:
    """Measures by name, their common leading words said once ("the gain rule at 0.5% and 0.2%")."""
    if len(measures) < 2:
        return joined(measures)
    words = [m.split(" ") for m in measures]
    shortest = min(map(len, words))
    n = next((i for i in range(shortest) if len({w[i] for w in words}) > 1), shortest - 1)  # a word left to each
    return joined(measures) if n == 0 else " ".join(words[0][:n]) + " " + joined(" ".join(w[n:]) for w in words)


def _reads(c, full: bool = True) -> str:
    """The conclusion as the rule words it: its label (the claim's own words for it), with what a
    fragile conclusion or one that depends on the measure stands on; ``full``: with how many
    models each measure holds or partly holds on and what an unstable one's perturbations span,
    else the landing's short form (the measures that can test the claim, by name; the seeds'
    split)."""
    if c.label == FRAGILE_CONCLUSION:
        return f"fragile (at the stated thresholds: {c.words.get(c.stated, c.stated)})"
    if c.label == DEPENDS_ON_MEASURE:
        def rests(m):
            held, tested = c.measure_models.get(m, (0, 0))
            return f" (holds or partly on {held} of {tested} models)" if tested > 1 else ""

        shown = [v for v in ORDER if v in c.by_measure.values() and (full or v != NOT_TESTABLE_HERE)]
        return "depends on the measure: " + "; ".join(
            f"{c.words.get(v, v)} by " + (", ".join(m + rests(m) for m, x in c.by_measure.items() if x == v) if full
                                          else _named([m for m, x in c.by_measure.items() if x == v]))
            for v in shown)
    if c.label == UNSTABLE and not full:
        split = sorted(set(c.per_seed), key=lambda x: (-c.per_seed.count(x), x))
        return "unstable: " + ", ".join(f"{c.words.get(x, x)} on {c.per_seed.count(x)}" + (" of {} seeds".format(
            len(c.per_seed)) if i == 0 else "") for i, x in enumerate(split))
    if c.label == UNSTABLE and len(c.spans) > 1:
        common = max(set(c.per_seed), key=lambda x: (c.per_seed.count(x), x))
        return (f"unstable: {c.words.get(common, common)} on {c.per_seed.count(common)} of {len(c.per_seed)} seeds (its "
                f"seeds and perturbations span {', '.join(c.words.get(x, x) for x in c.spans)})")
    return c.reads


def _gaps(matrix, c, version: str) -> str:
    """For a claim that compares walks with runs by several measures (1b): over the measures that
    give each model a k and over the seeds, the walks' mean k minus the runs' mean k, against the
    paper's."""
    if c.claim not in claims.across_models(version) or not c.by_measure:
        return ""
    gaps = [float(np.mean(list(f["walks"].values())) - np.mean(list(f["runs"].values())))
            for got in matrix.across_seeds(c.claim, version, c.k_name) for m in c.by_measure
            for f in [got.figures.get(m)] if isinstance(f, dict) and {"walks", "runs"} <= set(f)]
    if not gaps:
        return ""
    held = [m for m, v in c.by_measure.items() if v == REPRODUCES]
    return (f"{'no measure reproduces it' if not held else 'reproduced by ' + ', '.join(held)}; the walks' mean k "
            f"minus the runs' is {min(gaps):+.1f} to {max(gaps):+.1f} clusters over the measures and seeds (the "
            f"paper: {paper.CLUSTERS['walk'] - paper.CLUSTERS['run']:+d})")


def _note(c, matrix, version: str) -> str:
    """What the conclusion states beside its label: its scope, the figure it reports over the
    models it holds on (first seed; claim 4: the k from which the period stays within), and for a
    comparison of walks with runs by several measures the gap it measured (:func:`_gaps`)."""
    notes = [c.scope] if c.scope else []
    first = f" by its first measure ({next(iter(c.by_measure))})" if c.by_measure else ""
    if c.holds_per_seed:
        notes.append(f"holds{first} on {_holds_per_seed(c)} models (seeds {matrix.seeds[0]}-{matrix.seeds[-1]})")
    notes += [f"met on every model and seed, so it decides nothing: {m}" for m in c.always_met]
    notes.append(_gaps(matrix, c, version))
    if c.claim in claims.across_models(version) and not c.by_measure:
        notes.append(f"first seed: {matrix.across_seeds(c.claim, version, c.k_name)[0].found}")
    if c.scope and claims.FPS_LABEL in c.changed_by:
        notes.append(f"its conclusion changes at {claims.FPS_LABEL}")
    tested = {s: (v, k) for s, (v, verdict, k) in c.reported.items() if verdict != claims.NOT_TESTABLE}
    held = {s: (v, k) for s, (v, verdict, k) in c.reported.items() if verdict == claims.HOLDS}
    if held:  # claim 4: where it holds at the paper's k, whether it also holds below it, or leaves it above
        below = [f"{s} {v}" for s, (v, k) in held.items() if v is not None and v <= k]
        above = [f"{s} (back from {v})" if v is not None else f"{s} (out at the sweep's end)"
                 for s, (v, k) in held.items() if v is None or v > k]
        notes.append(f"holds at the paper's k on {len(held)} of {len(tested)} models (first seed)"
                     + (f"; on {len(below)} of them at every k from K on, K below the paper's k: "
                        f"{', '.join(below)}" if below else "")
                     + (f"; leaves the tolerance above the paper's k on {', '.join(above)}" if above else ""))
    return "; ".join(n for n in notes if n) or "-"


def conclusion_table(matrix, version: str = claims.CURRENT) -> str:
    """One row per claim, five columns a reader takes in at a glance: the claim, the paper's
    words, the conclusion with how many seeds give it, its robustness (the perturbations that
    change it), and what it rests on (its scope, the open objections)."""
    return _table(matrix, matrix.conclusions(version), version)


def _table(matrix, found, version: str) -> str:
    rows = []
    for c in found:
        note = _note(c, matrix, version)
        objections = _objections(c.claim, version)
        if objections:
            note = f"disputed: {', '.join(objections)}" + ("" if note == "-" else f"; {note}")
        rows.append((c.claim, c.paper, _concluded(c, matrix), _robustness(c), note))
    return table(rows, ("claim", "the paper says", "conclusion", "robustness", "rests on"))


def _concluded(c, matrix, full: bool = True) -> str:
    """The conclusion as the rule words it (:func:`_reads`), with how many seeds give it."""
    return _reads(c, full) + ("" if c.label == UNSTABLE else f", {c.agreeing} of {len(matrix.seeds)} seeds")


def landing_table(matrix, found, version: str) -> str:
    """The landing page's table, one row per claim: the claim, the paper's words, what we found
    (one sentence with its key number, :mod:`.findings`), the conclusion (with the open
    objections that dispute it) and its robustness; what each conclusion rests on is
    :func:`conclusion_table`'s."""
    rows = []
    for c in found:
        objections = _objections(c.claim, version)
        linked = ", ".join(f"[{o}]({OBJECTIONS_PAGE.format(version=version)})" for o in objections)
        rows.append((c.claim, c.paper, what_we_found(matrix, c, version),
                     _concluded(c, matrix, full=False) + (f" (disputed: {linked})" if objections else ""),
                     _robustness(c)))
    return table(rows, ("claim", "the paper says", f"what we found (seed {matrix.seeds[0]})", "conclusion",
                        "robustness"))


def details_table(matrix, version: str = claims.CURRENT) -> str:
    """The conclusion's working, one row per claim: the k, each seed's conclusion, the models it
    holds on per seed (what the rule reads), the verdicts' counts over the models (a model whose
    verdict differs between seeds counts as unstable), the conclusion by each measure, and the
    model whose deciding test is nearest its threshold with its relative margin (negative: on the
    failing side)."""
    rows = [(c.claim, K_WORDS[c.k_name], ", ".join(c.per_seed), _holds_per_seed(c), _counts(c),
             "; ".join(f"{m}: {v}" + (f" (holds or partly holds on {c.measure_models[m][0]} of "
                                     f"{c.measure_models[m][1]} models, first seed)"
                                     if c.measure_models.get(m, (0, 0))[1] > 1 else "")
                       for m, v in c.by_measure.items()) or "one measure", _edge(c))
            for c in matrix.conclusions(version)]
    return table(rows, ("claim", "at", f"per seed ({matrix.seeds[0]}-{matrix.seeds[-1]})", "holds on, per seed",
                        "verdicts over the models (stable over the seeds)", "by measure",
                        "nearest its threshold (relative margin)"))


def _labels(found) -> dict:
    """{label as read: its conclusions}, in the rule's order."""
    rank = {label: i for i, label in enumerate(ORDER)}
    labels = sorted({c.reads for c in found}, key=lambda r: (min(rank[c.label] for c in found if c.reads == r), r))
    return {label: [c for c in found if c.reads == label] for label in labels}


def _spanned(c) -> str:
    """What a conclusion that depends on the measure, or is unstable, spans ("does not reproduce
    or partly reproduces")."""
    spans = (list(dict.fromkeys(c.by_measure.values())) if c.label == DEPENDS_ON_MEASURE else list(c.spans))
    spans = [x for x in ORDER if x in spans and x != NOT_TESTABLE_HERE]  # a measure that cannot test it is left out
    return " or ".join(c.words.get(x, x) for x in spans)


def _lead(matrix, found, version: str) -> str:
    """One paragraph: what was judged, and each label with the claims it names (what a claim that
    depends on the measure, or is unstable, spans beside it), then whether the cost curves show
    an elbow on every seed (claim 1a's first measure; the table has the rest)."""
    sets = matrix.headline_sets(version)
    walks = sum(matrix.kinds[s] == "walk" for s in sets)
    by = _labels(found)

    def named(c):
        spans = _spanned(c) if c.label in (DEPENDS_ON_MEASURE, UNSTABLE) else ""
        return c.claim + (f" ({spans})" if spans else "") + (" (disputed)" if _objections(c.claim, version) else "")

    elbow = matrix.tally("1a", "natural_k", version)
    none = elbow["does not hold"] == elbow["tested"]
    scale = (f"No cost curve singles out the paper's k: none of the {elbow['tested']} has an elbow" if none else
             f"{elbow['does not hold']} of {elbow['tested']} cost curves show no elbow") + " (claim 1a)."
    once = [r.claim for r in claims.WRITTEN[version] if r.once]
    return (f"Judged by protocol {version} on {len(sets)} models of the CMU captures ({walks} walks, "
            f"{len(sets) - walks} runs), k-means seeds {matrix.seeds[0]}-{matrix.seeds[-1]}, each claim at the k the "
            f"paper states it for ({', '.join(f'{kind} {k}' for kind, k in paper.CLUSTERS.items())}"
            + (f"; {' and '.join(once)}, about the natural number itself, at the natural k" if once else "")
            + f"), {len(found)} claims: " + "; ".join(f"**{label}** {len(cs)}: {', '.join(named(c) for c in cs)}"
                                   for label, cs in by.items()) + ". " + scale)


def legend(matrix, found, version: str) -> str:
    """How to read the figure and the table, in the version's own numbers: a cell is one model's
    verdict, a conclusion counts them (:func:`~paper_lib.analysis.claims.core.conclusion`), over
    the seeds (:data:`~paper_lib.analysis.claims.protocol.CONCLUDING`), the measures and the
    perturbations."""
    rule = CONCLUDING[version]
    n = len(matrix.seeds)
    seeds = f"{rule.seeds} of the {n} seeds" if rule.seeds else f"a majority of the {n} seeds"
    risks = [f"{c.claim}" for c in found if c.words]
    across = claims.across_models(version)
    first = [f"{c.claim}: {next(iter(c.by_measure))}" for c in found
             if c.label == DEPENDS_ON_MEASURE and c.claim not in across]
    fragile = (f"**Fragile**: {rule.fragile_at} or more of the perturbations change it (its conclusion at the "
               "stated thresholds beside it); one that does is named under robustness" if rule.fragile_at else
               "**Fragile**: a perturbation changes it (named under robustness)")
    return ("How to read them: a cell of the figure is one model's verdict on one claim (holds, partly, does not "
            "hold; ? when its seeds disagree, * when a perturbation changes it"
            + (f"; {joined(across)}, which compare walks with runs, have no column" if across else "")
            + "), and a claim's conclusion counts the cells, seed by seed. It "
            "**reproduces** when it holds on more than half of the models that can test it, **partly reproduces** "
            "when it holds on fewer but holds or partly holds on at least one, **does not reproduce** when on none"
            + (f" (**observed** and **not observed** for the risk the paper warns of: {', '.join(risks)})" if risks
               else "")
            + f"; a conclusion needs {seeds} (seeds {matrix.seeds[0]}-{matrix.seeds[-1]}), else it is **unstable**, "
            "shown with what its seeds give. "
            + (f"**Depends on the measure**: the claim's defensible measures give different conclusions, each shown "
               f"(the figure shows the first, {'; '.join(first)}). " if first else "")
            + fragile + "; **robust**: none changes it (one may change a model's verdict, *, and leave the count as "
            "it was). **Disputed**: an open objection of a referee bears on it. " + _natural_k())


def _natural_k() -> str:
    """What "the natural k" is: the model's default rule, in words."""
    model = MotionModel()
    if model.rule == "gain":
        return (f"The natural k is our stated rule's (the model's default): the smallest k from which no further "
                f"cluster buys more than {model.tol:.0%} of cost(1).")
    return f"The natural k is our stated rule's (the model's default): rule '{model.rule}'."


def conclusion(matrix, version: str = claims.CURRENT) -> str:
    """The conclusion at a glance, as Markdown: the lead paragraph (each label with its claims),
    then :func:`landing_table` and its :func:`legend`; :func:`conclusion_table` has what each conclusion rests on,
    :func:`conclusion_in_words` each claim's robustness, the rule and the open objections,
    :func:`details_table` the working. A version the sentences were not written for
    (:data:`~.findings.WRITTEN_FOR`) shows what each conclusion rests on in their place."""
    found = matrix.conclusions(version)
    parts = [_lead, landing_table, legend] if version in WRITTEN_FOR else [_lead, _table]
    return "\n\n".join(part(matrix, found, version) for part in parts)


def conclusion_in_words(matrix, version: str = claims.CURRENT) -> str:
    """One bullet per conclusion label naming its claims with their robustness (the reasons
    beside "not testable here"), how many are robust to every perturbation, the rule, and the
    open objections."""
    found = matrix.conclusions(version)
    by = _labels(found)
    words = {REPRODUCES: "**Reproduces**", PARTLY_REPRODUCES: "**Partly reproduces**",
             DOES_NOT_REPRODUCE: "**Does not reproduce**", UNSTABLE: "**Unstable across seeds**",
             NOT_TESTABLE_HERE: "**Not testable on these data**", DEPENDS_ON_MEASURE: "**Depends on the measure**",
             FRAGILE_CONCLUSION: "**Fragile**"}
    bullets = []
    for label, cs in by.items():
        items = []
        for c in cs:
            why = f": {_why_not(matrix, c, version)}" if c.label == NOT_TESTABLE_HERE else ""
            disputed = _objections(c.claim, version)
            stated = (f"; {_reads(c)}" if c.label in (DEPENDS_ON_MEASURE, FRAGILE_CONCLUSION) else
                      f"; {c.agreeing} of {len(matrix.seeds)} seeds" if c.label == UNSTABLE else "")
            items.append(f"{c.claim} ({c.paper}{stated}; {_robustness(c)}"
                         + (f"; disputed: {', '.join(disputed)}" if disputed else "") + f"){why}")
        bullets.append(f"* {words.get(label, '**' + label.capitalize() + '**')}: " + "; ".join(items) + ".")
    robust = [c for c in found if c.robust]
    disputed_robust = _n_disputed(robust, version)
    rule = CONCLUDING[version]
    objections = [(i, o) for i, o in enumerate(OBJECTIONS.get(version, ()), 1) if not o.answered]
    disputed = ("" if not objections else
                f"**Disputed.** Open objections to {version}, found {FOUND[version]}, answered by no "
                "amendment yet (each claim's conclusion stands as the rule gives it): "
                + "; ".join(f"O{i} ({', '.join(o.claims)}): {o.found}" for i, o in objections) + ".")
    return "\n\n".join(part for part in [
        "\n".join(bullets),
        f"{len(robust)} of {len(found)} conclusions are robust to every perturbation "
        f"({'; '.join(rule.perturbations)})" + (f", {disputed_robust} of them disputed" if disputed_robust else "")
        + f". The rule, fixed on {rule.fixed} before any {version} verdict: {rule.text}.", disputed] if part)

"""What the replication concludes about the paper, computed from the verdict matrix of the
current protocol (:meth:`~paper_lib.analysis.verdicts.Matrix.conclusions`, by
:data:`~paper_lib.analysis.claims.protocol.CONCLUSION_RULE`): a few sentences, what reproduces,
what does not, what cannot be tested on these data and why, and how robust each finding is, and
one compact table beside them. The README and the site's landing page quote it."""

from __future__ import annotations

from collections import Counter

from .. import paper
from ..analysis import claims
from ..analysis.claims.protocol import (CONCLUSION_RULE_FIXED, CONCLUSIONS, DOES_NOT_REPRODUCE, ERRATA_FOUND,
                                        NOT_TESTABLE_HERE, OBJECTIONS, PARTLY_REPRODUCES, REPRODUCES, UNSTABLE)
from .tables import table

K_WORDS = {"paper_k": "the paper's k", "natural_k": "the natural k"}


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
    return "robust" if c.robust else "fragile: " + ", ".join(c.changed_by)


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


def conclusion_table(matrix, version: str = claims.CURRENT) -> str:
    """One row per claim: the paper's words, the k, the conclusion with how many seeds give it,
    the models it holds on per seed (what the rule reads), the verdicts' counts over the models
    (a model whose verdict differs between seeds counts as unstable), the robustness, the model
    whose deciding test is nearest its threshold with its relative margin (negative: on the failing
    side), and the open objections to the claim."""
    return _table(matrix, matrix.conclusions(version), version)


def _table(matrix, found, version: str) -> str:
    n = len(matrix.seeds)
    rows = [(c.claim, c.paper, K_WORDS[c.k_name], f"{c.label} ({c.agreeing} of {n} seeds)", _holds_per_seed(c),
             _counts(c), _robustness(c), _edge(c), ", ".join(_objections(c.claim, version)) or "-")
            for c in found]
    return table(rows, ("claim", "the paper says", "at", "conclusion", f"holds on, seeds {matrix.seeds[0]}-{matrix.seeds[-1]}",
                        "verdicts over the models (stable over the seeds)", "robustness",
                        "nearest its threshold (relative margin)", "open objections"))


def conclusion(matrix, version: str = claims.CURRENT) -> str:
    """The conclusion as Markdown: a lead paragraph, one bullet per conclusion label naming its
    claims with their robustness (the reasons beside "not testable here"), then
    :func:`conclusion_table`."""
    found = matrix.conclusions(version)
    sets = matrix.headline_sets(version)
    walks = sum(matrix.kinds[s] == "walk" for s in sets)
    by = {label: [c for c in found if c.label == label] for label in CONCLUSIONS}
    seeds = f"{matrix.seeds[0]}-{matrix.seeds[-1]}"
    elbow = matrix.tally("1a", "natural_k", version)
    lead = (f"Judged by protocol {version} on {len(sets)} models of the CMU captures ({walks} walks, "
            f"{len(sets) - walks} runs), k-means seeds {seeds}, each claim at the k the paper states it for "
            f"({', '.join(f'{kind} {k}' for kind, k in paper.CLUSTERS.items())}), {len(found)} claims: "
            + "; ".join(f"{label}: {len(by[label])}" + (f" ({n} disputed)" if (n := _n_disputed(by[label], version))
                                                          else "") for label in CONCLUSIONS if by[label]) + ". "
            f"The paper's k is a choice these cost curves do not single out: {elbow['does not hold']} of "
            f"{elbow['tested']} show no elbow at all (claim 1a).")
    words = {REPRODUCES: "**Reproduces**", PARTLY_REPRODUCES: "**Partly reproduces**",
             DOES_NOT_REPRODUCE: "**Does not reproduce**", UNSTABLE: "**Unstable across seeds**",
             NOT_TESTABLE_HERE: "**Not testable on these data**"}
    bullets = []
    for label in CONCLUSIONS:
        if not by[label]:
            continue
        items = []
        for c in by[label]:
            why = f": {_why_not(matrix, c, version)}" if label == NOT_TESTABLE_HERE else ""
            disputed = _objections(c.claim, version)
            items.append(f"{c.claim} ({c.paper}; {_robustness(c)}"
                         + (f"; disputed: {', '.join(disputed)}" if disputed else "") + f"){why}")
        bullets.append(f"* {words[label]}: " + "; ".join(items) + ".")
    robust = [c for c in found if c.robust]
    disputed_robust = _n_disputed(robust, version)
    rule = f"The rule, fixed on {CONCLUSION_RULE_FIXED} before any {version} verdict: {claims.CONCLUSION_RULE}."
    objections = [(i, o) for i, o in enumerate(OBJECTIONS.get(version, ()), 1) if not o.answered]
    disputed = ("" if not objections else
                f"**Disputed.** Open objections to {version}, found {ERRATA_FOUND}, answered by no amendment yet "
                "(each claim's conclusion stands as the rule gives it): "
                + "; ".join(f"O{i} ({', '.join(o.claims)}): {o.found}" for i, o in objections) + ".")
    return "\n\n".join(part for part in [
        lead, "\n".join(bullets),
        f"{len(robust)} of {len(found)} conclusions are robust to every perturbation "
        f"({'; '.join(claims.PERTURBATIONS)})" + (f", {disputed_robust} of them disputed" if disputed_robust else "")
        + f". {rule} The rule reads each seed's verdicts (the table's 'holds on' "
        "column); the counts beside them are the verdicts stable over the seeds, a model whose verdict differs "
        "between seeds counted as unstable.", disputed, _table(matrix, found, version)] if part)

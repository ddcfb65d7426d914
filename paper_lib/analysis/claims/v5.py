"""Protocol v5, in one place: v4 amended on the objections its referee raised after it was in
force (:data:`~.v4.OBJECTIONS` of v4, :data:`RESPONSE_V5`): its thresholds, rows
(:data:`PROTOCOL_V5`), amendments (:data:`AMENDMENTS_V5`), conclusion rule
(:data:`CONCLUSION_RULE_V5`), what was known when it was written (:data:`FIXED_V5`) and the
verdicts it changes (7a, 7b, 1b); the other claims are v4's, unchanged.
"""

from __future__ import annotations

import numpy as np

from ... import paper
from . import measures as m
from . import protocol
from .core import Finding, Test, inherit, rounded, verdict, verdict_of
from .protocol import (FOUND, LATER_ERRATA, OBJECTIONS, DEFORMITY_VARIANCE, FAILS, HOLDS, PARTLY, PATCH_VARIANCE, REDUCTION, SEEDS, THRESHOLD_FACTORS,
                       Amendment, Concluding, Erratum, Objection, Rule)
from .v4 import (CONCLUSION_RULE_V4, FRAGILE_AT, PERTURBATIONS_V4, PROTOCOL_V4, SEED_SUPERMAJORITY, SLIGHT,
                 STRONGEST_ELBOW, _compare, _shortening_figures)

# --- v5's thresholds (fixed before any v5 verdict was computed; see FIXED_V5) ---------------------
#: Claim 7a's second measure: "slight" read at this percentile of every frame and bone, the
#: shortening against the PDM's own bending at the same percentile (like against like).
PERCENTILE = 95.0
#: Claim 1b: the common tolerances of the gain rule (fractions of cost(1)), each a measure, the
#: model's default (1%) first; from 2% (the walks' k near the cost curve's start) to 0.05% (near
#: its end, k = 48).
COMMON_TOLERANCES_V5 = (0.01, 0.02, 0.005, 0.002, 0.001, 0.0005)
#: The names of the measures of 7a and 7b.
MEAN, PEAK = "mean", f"{PERCENTILE:g}th percentile"
FROM_BLEND, FROM_SKELETON = "deviation from the key frames' blend", "deviation from the skeleton"


def tolerance_name(tol: float) -> str:
    """The name of claim 1b's measure at a common tolerance ("gain rule at 0.05%"; v4's names for
    its two)."""
    return f"gain rule at {tol * 100:g}%"

PROTOCOL_V5 = (
    PROTOCOL_V4[0],
    Rule("1b", PROTOCOL_V4[1].paper,
         "the natural k of the gain rule at one tolerance common to every model, each of "
         f"{', '.join(f'{t * 100:g}%' for t in COMMON_TOLERANCES_V5)} of cost(1) a "
         "measure (the first the verdict's); and v3's strongest elbow", PROTOCOL_V4[1].threshold, "natural_k", once=True),
    *PROTOCOL_V4[2:11],
    Rule("7a", PROTOCOL_V4[11].paper,
         f"on a linear PDM keeping {DEFORMITY_VARIANCE:.0%}: each frame of one played cycle between two key frames "
         "(straight lines), each bone's signed shortening against the blend of the two key frames' lengths of that "
         "bone at the frame's position (>= 0 by the triangle inequality: only its size is tested), against the PDM's "
         f"own bending of the captured frames' bones (abs(length / skeleton's - 1)); two measures: the means, and "
         f"the {PERCENTILE:g}th percentiles of every frame and bone",
         f"holds: at most {SLIGHT:g} x the PDM's own bending (slight); partly: larger (deformities, not slight); "
         "does not hold: no shortening", "paper_k"),
    Rule("7b", PROTOCOL_V4[12].paper,
         f"7a's frames before and after projection onto the closest allowable shape (patches keeping "
         f"{PATCH_VARIANCE:.0%}); two measures of the whole deformity, each bone either way: the mean abs(length - "
         "blend of the key frames' lengths), and the mean abs(length / skeleton's - 1)",
         f"holds: projection cuts it by >= {REDUCTION:.0%}; does not hold: less", "paper_k"),
)

CONCLUSION_RULE_V5 = (
    CONCLUSION_RULE_V4 + ". v5: a conclusion that fewer than "
    f"{SEED_SUPERMAJORITY} of the {len(SEEDS)} seeds give reads 'unstable' whatever the perturbations do, shown with "
    "the conclusions its seeds and its perturbations span; each measure's conclusion is shown with the models it "
    "rests on")

AMENDMENTS_V5 = (
    Amendment(("7a",), "'slight' on the mean shortening only; a second baseline, the captured frames' of the key "
              "frames' clusters",
              f"'slight' on the means and on the {PERCENTILE:g}th percentiles (like against like), each a measure; the "
              "second baseline dropped",
              '"This does however introduce slight non-linear deformities"',
              "a mean can be slight while the worst frames are not (v4's O1); the captured baseline is as "
              "one-signed as the key frames' (E8) and adds nothing"),
    Amendment(("7b",), "two tests: the signed cut of the mean shortening and the per-bone scatter; partly when one",
              "one test per measure of the whole deformity, each bone either way: from the key frames' blend, and "
              "from the skeleton's lengths (v3's)",
              '"These deformities can be reduced by projecting the interpolated model into the constrained space"',
              "the signed cut passes any movement of the bones that averages out (v4's O2); a deformity is each "
              "bone's, either way"),
    Amendment(("1b",), "the common tolerance at 1% and 0.1%",
              f"at each of {len(COMMON_TOLERANCES_V5)} common tolerances from 2% to 0.05%, each a measure",
              '"The larger number for the walking model is due to the model translation introduced as the subject '
              'establishes a consistent gait"',
              "two tolerances chosen by the review left the comparison unperturbed (v4's O4)"),
    Amendment(("conclusion",), "a conclusion fewer than 4 of 5 seeds give, changed by 2 perturbations, reads 'fragile'",
              "it reads 'unstable', with the conclusions it spans; each measure's conclusion with the models it "
              "rests on", "(the standards: a verdict that flips with the k-means seed is unstable)",
              "a seed split filed under 'fragile' hid what the seeds and perturbations agree on (v4's O5); a "
              "measure's conclusion can rest on one model (v4's O3)", moves_cells=False),
)

RESPONSE_V5 = (
    ("O1", "7a's 'slight' on the mean only", "accepted: the 95th percentile as a second measure", ("A1",)),
    ("O2", "7b's signed cut passes any movement that averages out", "accepted: the whole deformity, two measures",
     ("A2",)),
    ("O3", "1a's measure split rests on one model", "accepted, as reporting: each measure's conclusion shows the "
     "models it rests on", ("A4",)),
    ("O4", "1b's common tolerance unperturbed", "accepted: six common tolerances, each a measure", ("A3",)),
    ("O5", "3b's and 5a's seed split read 'fragile'", "accepted: 'unstable' first, with the conclusions it spans",
     ("A4",)),
    ("O6", "6b's infinite ratio on 38_02", "rejected (as v4 answered it): the off-cycle clusters hold start-up "
     "frames only, the claim's strongest case", ()),
    ("O7", "claim 4's note", "answered: by reporting, per model", ()),
)

FIXED_V5 = (
    "v5, 2026-12-25: its rows, amendments, response, conclusion rule, the measures they need, the verdict code and its "
    "tests on synthetic data were committed together, before any v5 verdict was computed on a capture (git log -S "
    "FIXED_V5 finds the commit). Known then: every v1-v4 verdict and conclusion on the converged fuzzy k-means, and "
    "v4's referee's numbers: the mean shortening 0.04-0.15 of the PDM's mean bending, the largest 1.0-2.0 x it; the "
    "per-bone scatter against the key frames' blend rising under projection on 8 of 8 models; at common tolerances "
    "0.2%, 0.5% and 0.15% the walks' mean k above the runs' on 4-5 of 5 seeds, no tolerance from 2% to 0.05% putting "
    "every walk above every run; 3b and 5a reproducing or partly reproducing on every seed and perturbation. So 7b's "
    "first measure (does not hold on 8 of 8) and 1b's partly at some tolerances could be foreseen; 7a at the 95th "
    "percentile and 7b against the skeleton were not computed before")

protocol.write("v5", PROTOCOL_V5, AMENDMENTS_V5,
               Concluding(CONCLUSION_RULE_V5, "2026-12-25", PERTURBATIONS_V4, SEED_SUPERMAJORITY, FRAGILE_AT,
                          THRESHOLD_FACTORS, unstable_first=True), RESPONSE_V5)

inherit("v5", "v4", "1a", "2a", "2b", "3a", "3b", "4", "5a", "5b", "6a", "6b")


@verdict("v5", "1b", takes="sets", reads=verdict_of("1b", "v4").reads)
def walk_needs_more(walks: dict, runs: dict) -> Finding:
    """Claim 1b (v5): the natural k at each common tolerance of the gain rule, walks against
    runs; ``walks`` and ``runs`` map a model to its cost curve."""
    walks, runs = ({n: c for n, c in d.items() if c is not None} for d in (walks, runs))
    if not walks or not runs:
        raise m.NotTestable(f"no {'walk' if not walks else 'run'} model")
    found, ks = {}, {}
    for tol in COMMON_TOLERANCES_V5:
        walk_k, run_k = ({n: m.natural_k_at(c, tol) for n, c in d.items()} for d in (walks, runs))
        found[tolerance_name(tol)] = _compare(walk_k, run_k)
        ks[tolerance_name(tol)] = {"walks": walk_k, "runs": run_k}
    elbow = verdict_of("1b", "v3").judge({n: m.elbow_strength(c) for n, c in walks.items()},
                                         {n: m.elbow_strength(c) for n, c in runs.items()})
    first = tolerance_name(COMMON_TOLERANCES_V5[0])
    return Finding(f"walk {paper.CLUSTERS['walk']} > run {paper.CLUSTERS['run']}",
                   "; ".join(f"at {t * 100:g}%: walks k = {sorted(v['walks'].values())}, runs "
                             f"{sorted(v['runs'].values())}" for t, v in zip(COMMON_TOLERANCES_V5, ks.values())),
                   found[first][0], {**ks, STRONGEST_ELBOW: elbow.found}, found[first][1],
                   tuple((name, v[0]) for name, v in found.items()) + ((STRONGEST_ELBOW, elbow.verdict),))


def _slight(short: float, bending: float, slight: float, what: str) -> tuple[str, tuple[Test, ...]]:
    tests = (Test(f"shortening, {what}", short, ">", 0.0, fixed=True),
             Test(f"shortening / the PDM's own bending, {what}", short / bending, "<=", slight))
    return (FAILS if not tests[0].passes else HOLDS if tests[1].passes else PARTLY), tests


@verdict("v5", "7a", takes="patched")
def deformity(model, *, slight=SLIGHT) -> Finding:
    """Claim 7a (v5): the frames between key frames shorten bones by no more than the PDM's own
    bending of real frames, on the means and at the 95th percentiles."""
    s = m.shortening(model)
    peak, bending = s.shortening_percentile(PERCENTILE), m.bending_percentile(model, PERCENTILE)
    mean_v, mean_tests = _slight(s.shortening("key"), s.pdm_error, slight, MEAN)
    peak_v, _ = _slight(peak, bending, slight, PEAK)
    return Finding("slight non-linear deformities",
                   f"bones shortened by {s.shortening('key'):.3%} of their length on average ({peak:.2%} at the "
                   f"{PEAK}) against the PDM's own bending {s.pdm_error:.2%} ({bending:.2%})", mean_v,
                   {**_shortening_figures(s, model), f"shortening, {PEAK}": rounded(peak, 6),
                    f"PDM's own bending, {PEAK}": rounded(bending, 6)}, mean_tests, ((MEAN, mean_v), (PEAK, peak_v)))


@verdict("v5", "7b", takes="patched")
def projection(model, *, reduction=REDUCTION) -> Finding:
    """Claim 7b (v5): does projection cut the whole deformity, each bone either way, from the key
    frames' blend and from the skeleton, by at least 5%?"""
    s = m.shortening(model)
    blend = Test(f"cut of the {FROM_BLEND}", 1 - s.scatter("key", True) / s.scatter("key"), ">=", reduction)
    skeleton = Test(f"cut of the {FROM_SKELETON}", 1 - s.skeleton_error(True) / s.skeleton_error(), ">=", reduction)
    verdicts = [HOLDS if t.passes else FAILS for t in (blend, skeleton)]
    return Finding("reduced by projection",
                   f"{FROM_BLEND} {s.scatter('key'):.3%} -> {s.scatter('key', True):.3%} projected; {FROM_SKELETON} "
                   f"{s.skeleton_error():.2%} -> {s.skeleton_error(True):.2%}; patches keeping {s.local_modes:.1f} of "
                   f"{s.n_modes} modes", verdicts[0],
                   {**_shortening_figures(s, model), f"{FROM_SKELETON}": rounded(s.skeleton_error(), 6),
                    f"{FROM_SKELETON}, projected": rounded(s.skeleton_error(True), 6)}, (blend,),
                   ((FROM_BLEND, verdicts[0]), (FROM_SKELETON, verdicts[1])))


# --- found after v5 was put in force ---------------------------------------------------------------
# (the text above stays as committed; these say what it got wrong, and what a later version should take up)

FOUND["v5"] = ("2026-12-25, a second independent referee, of v5, reading the files, the git history and notebook "
               "08's outputs after v5 was put in force, and recomputing the verdict matrix")

LATER_ERRATA.append(
    Erratum("v5", "CONCLUSION_RULE_V5", "over the models v4 judges (v4's rule, quoted whole)",
            "v5's rule applies to the models v5 judges, the same sets as v4's"))

OBJECTIONS["v5"] = (
    Objection(("7b",), "A2 keeps two of v4's measures and drops two that were known to disagree with them: against "
              "the captured frames' blend the per-bone deviation falls under projection on the 3 runs (-7% to -19%) "
              "and rises on the walks (+11% to +44%), and v4's measure by that baseline held on the 3 runs on every "
              "seed; the signed cut removes 81-96% of the mean shortening on 8 of 8. The reason given (E8, 'adds "
              "nothing') is about 7a's sign test, not 7b; with every defensible measure, 7b depends on the measure",
              "judge 7b by every defensible measure (both baselines, the signed cut, the skeleton)"),
    Objection(("7b",), "the deviation from the skeleton can hardly pass: the interpolated frames are already nearer "
              "the skeleton (0.93-1.59%) than the PDM's own captured frames (1.03-2.09%); the shortening is 4-15% of "
              "what the measure counts, so removing all of it would cut the measure by 2.4-8.5%, under 5% on 4 of 8",
              "judge projection on what interpolation added, not on the PDM's own error"),
    Objection(("7a",), "the 95th-percentile measure cannot disagree with the mean: the ratio is 0.03-0.18 at the 95th "
              "percentile and 0.09-0.24 even at the largest; v4's O1 point, the largest shortening against the PDM's "
              "mean bending (1.0-2.0 x), is reframed rather than tested, and PERCENTILE is not perturbed",
              "test the worst frames against the typical bending, as a measure of its own"),
    Objection(("1b",), "the tolerance grid was chosen knowing that 0.2% and 0.5% come out partly (FIXED_V5 says so); "
              "and 'depends on the measure' does not say that no tolerance reproduces, 4 of 6 do not, and the two "
              "partly ones rest on at most 1.3 clusters against the paper's 5",
              "state the gap beside the label",
              answered="reporting: the conclusion states, beside 1b, that no measure reproduces it and the walks' "
                       "mean k minus the runs' over the measures and seeds, against the paper's +5"),
    Objection(("1a", "1b"), "the models a measure rests on are counted on the first seed only, and the wording "
              "'does not reproduce on 0 of 8 models' reads backwards",
              "say what is counted", answered="reporting: 'holds or partly holds on N of M models, first seed'"),
)

__all__ = ["AMENDMENTS_V5", "COMMON_TOLERANCES_V5", "CONCLUSION_RULE_V5", "FIXED_V5", "FROM_BLEND", "FROM_SKELETON",
           "MEAN", "PEAK", "PERCENTILE", "PROTOCOL_V5", "RESPONSE_V5", "deformity", "projection", "tolerance_name",
           "walk_needs_more"]

"""Protocol v6, in one place: v5 amended on the objections its referee raised after it was in
force (:data:`RESPONSE_V6`): claims 7a and 7b by every defensible measure, so that the
conclusion says where the answer depends on what "slight" and "reduced" mean. Its rows
(:data:`PROTOCOL_V6`), amendments (:data:`AMENDMENTS_V6`), conclusion rule
(:data:`CONCLUSION_RULE_V6`, v5's), what was known when it was written (:data:`FIXED_V6`) and
the two verdicts it changes; the other claims are v5's, unchanged.
"""

from __future__ import annotations

from . import measures as m
from . import protocol
from .core import Finding, Test, inherit, rounded, verdict
from .protocol import (FOUND, LATER_ERRATA, OBJECTIONS, FAILS, HOLDS, REDUCTION, THRESHOLD_FACTORS, Amendment,
                       Concluding, Erratum, Objection, Rule)
from .v4 import FRAGILE_AT, PERTURBATIONS_V4, SEED_SUPERMAJORITY, SLIGHT, _shortening_figures
from .v5 import CONCLUSION_RULE_V5, FROM_BLEND, MEAN, PEAK, PERCENTILE, PROTOCOL_V5, _slight

#: The names of the measures v6 adds.
LARGEST = "largest"
FROM_CAPTURED = "deviation from the captured frames' blend"
SIGNED_CUT = "signed cut of the mean shortening"

PROTOCOL_V6 = (
    *PROTOCOL_V5[:11],
    Rule("7a", PROTOCOL_V5[11].paper,
         PROTOCOL_V5[11].measure + f"; third measure: the largest shortening of any bone in any frame against the "
         "PDM's mean bending (the worst frame against the typical error)", PROTOCOL_V5[11].threshold, "paper_k"),
    Rule("7b", PROTOCOL_V5[12].paper,
         "7a's frames before and after projection onto the closest allowable shape (patches keeping 95%); three "
         "measures: the whole deformity, each bone either way, from the key frames' blend (the first) and from the "
         "blend of the mean lengths of the captured frames of the key frames' clusters (mean abs(length - "
         "baseline)), and the signed cut of the mean shortening against the key frames (1 - abs(mean after) / mean "
         "before)", PROTOCOL_V5[12].threshold, "paper_k"),
)

CONCLUSION_RULE_V6 = CONCLUSION_RULE_V5.replace("the models v4 judges", "the models v6 judges")

AMENDMENTS_V6 = (
    Amendment(("7a",), "two measures of 'slight': the means, the 95th percentiles",
              "a third: the largest shortening of any bone in any frame against the PDM's mean bending",
              '"This does however introduce slight non-linear deformities"',
              "the percentile against the percentile cannot disagree with the mean; the worst frame against the "
              "typical error is what v4's referee asked to be tested (v5's O3)"),
    Amendment(("7b",), "two measures: the whole deformity from the key frames' blend, and from the skeleton",
              "three: the whole deformity from the key frames' blend and from the captured frames', and v4's signed "
              "cut; the skeleton's dropped",
              '"These deformities can be reduced by projecting the interpolated model into the constrained space"',
              "v5 dropped two defensible measures known to disagree (v5's O1); the deviation from the skeleton counts "
              "the PDM's own error, which projection cannot remove, so it can hardly pass (v5's O2)"),
)

RESPONSE_V6 = (
    ("O1", "7b dropped two measures known to disagree", "accepted: both restored as measures", ("A2",)),
    ("O2", "7b's deviation from the skeleton can hardly pass", "accepted: dropped", ("A2",)),
    ("O3", "7a's percentile measure cannot disagree with the mean", "accepted: the largest shortening as a third "
     "measure (the percentile kept: it was committed as a measure, and removing it would be choosing)", ("A1",)),
    ("O4", "1b's grid and gap", "answered: by reporting (the gap beside the label)", ()),
    ("O5", "the measure counts", "answered: by reporting", ()),
)

FIXED_V6 = (
    "v6, 2026-12-25: its rows, amendments, response and verdict code, with tests on synthetic data, were committed "
    "together before any v6 verdict was computed on a capture (git log -S FIXED_V6 finds the commit). Known then: "
    "every v1-v5 verdict and conclusion and v5's referee's numbers, from which v6's two conclusions can be foreseen: "
    "7a's largest shortening is 1.0-2.0 x the PDM's mean bending on every model (partly on 8 of 8), so 7a depends "
    "on the measure; 7b's signed cut passes on 8 of 8 and its deviation from the captured frames' blend falls on the "
    "3 runs only, so 7b depends on the measure. v6 adds no threshold")

protocol.write("v6", PROTOCOL_V6, AMENDMENTS_V6,
               Concluding(CONCLUSION_RULE_V6, "2026-12-25", PERTURBATIONS_V4, SEED_SUPERMAJORITY, FRAGILE_AT,
                          THRESHOLD_FACTORS, unstable_first=True), RESPONSE_V6)

inherit("v6", "v5", "1a", "1b", "2a", "2b", "3a", "3b", "4", "5a", "5b", "6a", "6b")


@verdict("v6", "7a", takes="patched")
def deformity(model, *, slight=SLIGHT) -> Finding:
    """Claim 7a (v6): the frames between key frames shorten bones by no more than the PDM's own
    bending of real frames: on the means, at the 95th percentiles, and the largest against the
    mean."""
    s = m.shortening(model)
    peak, bending = s.shortening_percentile(PERCENTILE), m.bending_percentile(model, PERCENTILE)
    largest = s.shortening_percentile(100.0)
    mean_v, mean_tests = _slight(s.shortening("key"), s.pdm_error, slight, MEAN)
    peak_v, _ = _slight(peak, bending, slight, PEAK)
    largest_v, _ = _slight(largest, s.pdm_error, slight, LARGEST)
    return Finding("slight non-linear deformities",
                   f"bones shortened by {s.shortening('key'):.3%} of their length on average ({peak:.2%} at the "
                   f"{PEAK}, {largest:.2%} at the largest) against the PDM's own bending {s.pdm_error:.2%} "
                   f"({bending:.2%} at the {PEAK})", mean_v,
                   {**_shortening_figures(s, model), f"shortening, {PEAK}": rounded(peak, 6),
                    f"PDM's own bending, {PEAK}": rounded(bending, 6), "shortening, largest": rounded(largest, 6)},
                   mean_tests, ((MEAN, mean_v), (PEAK, peak_v), (LARGEST, largest_v)))


@verdict("v6", "7b", takes="patched")
def projection(model, *, reduction=REDUCTION) -> Finding:
    """Claim 7b (v6): does projection cut the deformity by at least 5%: the whole of it, each bone
    either way, from the key frames' blend and from the captured frames', and its signed mean?"""
    s = m.shortening(model)
    before, after = s.shortening("key"), s.shortening("key", True)
    tests = {FROM_BLEND: Test(f"cut of the {FROM_BLEND}", 1 - s.scatter("key", True) / s.scatter("key"), ">=", reduction),
             FROM_CAPTURED: Test(f"cut of the {FROM_CAPTURED}", 1 - s.scatter("captured", True) / s.scatter("captured"),
                                 ">=", reduction),
             SIGNED_CUT: Test(SIGNED_CUT, 1 - abs(after) / before if before > 0 else float("nan"), ">=", reduction)}
    by_measure = tuple((name, HOLDS if t.passes else FAILS) for name, t in tests.items())
    return Finding("reduced by projection",
                   f"{FROM_BLEND} {s.scatter('key'):.3%} -> {s.scatter('key', True):.3%} projected; {FROM_CAPTURED} "
                   f"{s.scatter('captured'):.3%} -> {s.scatter('captured', True):.3%}; mean shortening {before:.3%} -> "
                   f"{after:+.3%}; patches keeping {s.local_modes:.1f} of {s.n_modes} modes", by_measure[0][1],
                   _shortening_figures(s, model), (tests[FROM_BLEND],), by_measure)


# --- found after v6 was put in force ---------------------------------------------------------------
# (the text above stays as committed; these say what it got wrong, and what a later version should take up)

FOUND["v6"] = ("2026-12-25, a third independent referee, of v6, reading the files, the git history and notebook "
               "08's outputs after v6 was put in force, and recomputing the verdict matrix")

LATER_ERRATA.append(
    Erratum("v6", "FIXED_V6", "largest partly on 8 of 8; v6 adds no threshold",
            "partly on 8 of 8 on seeds 0, 1 and 4 only (one model holds on seeds 2 and 3); and comparing the largest "
            "shortening with the mean bending is in effect a threshold 13-38 times stricter than SLIGHT on the mean "
            "(the shortening's own largest is 13-38 x its mean); it omits v5's like-for-like figure (the largest "
            "shortening 0.09-0.24 of the PDM's largest bending)"))

OBJECTIONS["v6"] = (
    Objection(("7a",), "the 'largest' measure fails by construction: it sets the largest shortening against the mean "
              "bending, a test the PDM's own captured frames fail 8-15 times over (their largest bending is 8.3-15.6 "
              "x their mean); like for like the worst shortening is 0.09-0.24 of the PDM's worst bending. So 7a's "
              "'depends on the measure' rests on a measure no frame of the model could pass",
              "drop it, as v6 dropped 7b's deviation from the skeleton for the same reason, or compare like with like"),
    Objection(("7b",), "the signed cut, which v5 accepted passes any movement of the bones that averages out, is "
              "restored without answering that; after projection the mean shortening keeps -0.19 to +0.11 of its "
              "size, its sign reversed on 4 of 8, while the per-bone deviation rises on 8 of 8 from the key frames' "
              "blend (+6% to +114%) and on the 5 walks from the captured frames' (+12% to +43%)",
              "rebut the objection or drop the measure",
              answered="rejected: the signed cut reads 'reduced' as the paper's figure shows it, the mean shape of the "
                       "bones; it is one defensible reading among three, kept so that the conclusion shows the answer "
                       "turns on it; without it 7b still depends on the measure (does not reproduce by the key frames' "
                       "blend, partly by the captured frames')"),
    Objection(("7a", "7b"), "the response table says 'none' moved for O1 and O3 although 7a's and 7b's conclusions "
              "moved: the column counts cell moves only", "say so",
              answered="reporting: the column is headed as the cell moves, and the conclusion moves are a table of "
                       "their own"),
    Objection(("1a", "1b", "7a"), "'depends on the measure: 4' in the lead hides that 1a and 1b do not reproduce by "
              "most measures (1a's kneedle 'partly' rests on 07_01 alone; 1b's two 'partly' tolerances on walks "
              "exceeding runs by +0.0 to +1.3 clusters against the paper's +5); and 7a's model counts are 8 of 8 by "
              "construction (its 'does not hold' cannot occur)", "name in the lead what each such claim spans",
              answered="reporting: the lead names the conclusions each claim that depends on the measure spans"),
)

__all__ = ["AMENDMENTS_V6", "CONCLUSION_RULE_V6", "FIXED_V6", "FROM_CAPTURED", "LARGEST", "PROTOCOL_V6", "RESPONSE_V6",
           "SIGNED_CUT", "deformity", "projection"]

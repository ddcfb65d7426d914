"""Protocol v7, in one place: v6 amended on the objection its referee raised to claim 7a after
it was in force (:data:`RESPONSE_V7`): "slight" by three measures, each shortening against the
PDM's own bending at the same point of its distribution (the means, the 95th percentiles, the
largest), since a test the model's own captured frames fail cannot tell whether interpolation
adds a slight deformity. Its rows (:data:`PROTOCOL_V7`), amendment, conclusion rule (v6's, for
the models v7 judges), what was known when it was written (:data:`FIXED_V7`) and the one
verdict it changes; the other claims are v6's, unchanged.
"""

from __future__ import annotations

from . import measures as m
from . import protocol
from .core import Finding, inherit, rounded, verdict
from .protocol import FOUND, LATER_ERRATA, OBJECTIONS, THRESHOLD_FACTORS, Amendment, Concluding, Erratum, Objection, Rule
from .v4 import FRAGILE_AT, PERTURBATIONS_V4, SEED_SUPERMAJORITY, SLIGHT, _shortening_figures
from .v5 import MEAN, PEAK, PERCENTILE, _slight
from .v6 import CONCLUSION_RULE_V6, LARGEST, PROTOCOL_V6

PROTOCOL_V7 = (
    *PROTOCOL_V6[:11],
    Rule("7a", PROTOCOL_V6[11].paper,
         PROTOCOL_V6[11].measure.split("; third measure")[0] + "; third measure: the largest shortening of any bone "
         "in any frame against the PDM's largest bending of any captured frame's bone (like against like at every "
         "point of the distribution)", PROTOCOL_V6[11].threshold, "paper_k"),
    PROTOCOL_V6[12],
)

CONCLUSION_RULE_V7 = CONCLUSION_RULE_V6.replace("the models v6 judges", "the models v7 judges")

AMENDMENTS_V7 = (
    Amendment(("7a",), "the third measure: the largest shortening against the PDM's mean bending",
              "the largest shortening against the PDM's largest bending",
              '"This does however introduce slight non-linear deformities"',
              "the PDM's own captured frames fail the old test 8-15 times over (their largest bending is 8.3-15.6 x "
              "their mean), so it could not tell a slight deformity from none (v6's O1); v6 dropped 7b's deviation "
              "from the skeleton for the same reason"),
)

RESPONSE_V7 = (
    ("O1", "7a's 'largest' fails by construction", "accepted: like against like", ("A1",)),
    ("O2", "7b's signed cut restored without a rebuttal", "rejected (as answered beside the objection): one "
     "defensible reading of 'reduced', kept; 7b depends on the measure without it", ()),
    ("O3", "the response table's 'none'", "answered: by reporting", ()),
    ("O4", "the lead's 'depends on the measure' tally", "answered: by reporting", ()),
)

FIXED_V7 = (
    "v7, 2026-12-25: its rows, amendment, response and verdict code, with tests on synthetic data, were committed "
    "together before any v7 verdict was computed on a capture (git log -S FIXED_V7 finds the commit). Known then: "
    "every v1-v6 verdict and conclusion and v6's referee's numbers, among them the largest shortening at 0.09-0.24 of "
    "the PDM's largest bending on every model, so v7's 7a (reproduces by all three measures) could be foreseen. v7 adds "
    "no threshold")

protocol.write("v7", PROTOCOL_V7, AMENDMENTS_V7,
               Concluding(CONCLUSION_RULE_V7, "2026-12-25", PERTURBATIONS_V4, SEED_SUPERMAJORITY, FRAGILE_AT,
                          THRESHOLD_FACTORS, unstable_first=True), RESPONSE_V7)

inherit("v7", "v6", "1a", "1b", "2a", "2b", "3a", "3b", "4", "5a", "5b", "6a", "6b", "7b")


@verdict("v7", "7a", takes="patched")
def deformity(model, *, slight=SLIGHT) -> Finding:
    """Claim 7a (v7): the frames between key frames shorten bones by no more than the PDM's own
    bending of real frames, like against like: on the means, at the 95th percentiles, and at the
    largest."""
    s = m.shortening(model)
    peak, bending = s.shortening_percentile(PERCENTILE), m.bending_percentile(model, PERCENTILE)
    largest, worst = s.shortening_percentile(100.0), m.bending_percentile(model, 100.0)
    mean_v, mean_tests = _slight(s.shortening("key"), s.pdm_error, slight, MEAN)
    peak_v, _ = _slight(peak, bending, slight, PEAK)
    largest_v, _ = _slight(largest, worst, slight, LARGEST)
    return Finding("slight non-linear deformities",
                   f"bones shortened by {s.shortening('key'):.3%} of their length on average, {peak:.2%} at the "
                   f"{PEAK}, {largest:.2%} at the largest, against the PDM's own bending {s.pdm_error:.2%}, "
                   f"{bending:.2%} and {worst:.2%}", mean_v,
                   {**_shortening_figures(s, model), f"shortening, {PEAK}": rounded(peak, 6),
                    f"PDM's own bending, {PEAK}": rounded(bending, 6), "shortening, largest": rounded(largest, 6),
                    "PDM's own bending, largest": rounded(worst, 6)},
                   mean_tests, ((MEAN, mean_v), (PEAK, peak_v), (LARGEST, largest_v)))


# --- found after v7 was put in force ---------------------------------------------------------------
# (the text above stays as committed; these say what it got wrong, and what a later version should take up)

FOUND["v7"] = ("2026-12-25, a fourth independent referee, of v7 and the README's headline, reading the files, the "
               "git history and notebook 08's outputs after v7 was put in force, and recomputing the verdict matrix")

LATER_ERRATA.extend((
    Erratum("v7", "FIXED_V7", "the largest shortening at 0.09-0.24 of the PDM's largest bending on every model",
            "0.09-0.24 on the first seed; 0.082-0.240 over the five"),
    Erratum("v7", "A1", "the old test could not tell a slight deformity from none",
            "a zero shortening passes it too: what it could not tell was a slight deformity from one not slight"),
))

OBJECTIONS["v7"] = (
    Objection(("1a", "1b"), "'depends on the measure' where the claim fails in substance: 1a's kneedle 'partly' rests "
              "on 07_01 alone on every seed (a knee at k = 4 against its power law's 7, nothing near 25 or 30); 1b's "
              "two 'partly' tolerances rest on the walks' mean k exceeding the runs' by +0.47 and +0.93 clusters, "
              "against the paper's +5", "let a measure's 'partly' need more than one model, or a gap of some size; "
              "as written, both read 'does not reproduce'"),
    Objection(("7a",), "its 'does not hold' cannot occur (the shortening is positive on every bone and frame), so 7a "
              "can only reproduce or partly reproduce: only 'slight' is tested", "say so beside the conclusion",
              answered="reporting: the conclusion's 'rests on' names each condition met on every model and seed, "
                       "so not tested"),
    Objection(("7a",), "the moves from v6 to v7 credit nothing for 7a (depends on the measure -> reproduces)",
              "credit its measures", answered="reporting: a move into or out of 'depends on the measure', or of "
                                               "what the measures conclude, is credited to the claim's amendments"),
    Objection(("1a", "3a", "7b"), "the README works as a tally, not an explanation: the models each measure rests on "
              "were dropped from it, nine rows gave no reason, 1a and 1b are judged at the natural k not the paper's, "
              "and the verdict figure shows each claim's first measure without saying so",
              "restore the counts and say what each row rests on",
              answered="reporting: each measure with the models it rests on, each per-model claim with the models it "
                       "holds on per seed, the once-per-model claims named, and the figure's first measure said"),
)

__all__ = ["AMENDMENTS_V7", "CONCLUSION_RULE_V7", "FIXED_V7", "PROTOCOL_V7", "RESPONSE_V7", "deformity"]

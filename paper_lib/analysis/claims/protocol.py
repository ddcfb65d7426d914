"""The written protocol of the claims (data only): for each claim of the paper the measure,
the threshold, and the k it is judged and headlined at, with the thresholds as named
constants.

Two versions, both kept: :data:`PROTOCOL_V1` (fixed on 2026-12-15, :data:`FIXED`) and
:data:`PROTOCOL_V2`, its amendment after a second review, each change a row of
:data:`AMENDMENTS` (what v1 said, what v2 says, the paper's sentence it follows from, why),
written and committed before any v2 verdict was computed (:data:`FIXED_V2`). No amendment
is motivated by the verdict it gives. The verdicts of both are shown side by side.
"""

from __future__ import annotations

from dataclasses import dataclass

from ...method.periods import EQUAL_PERIOD

HOLDS, PARTLY, FAILS, NOT_TESTABLE, UNSTABLE = "holds", "partly", "does not hold", "not testable", "unstable"
VERDICTS = (HOLDS, PARTLY, FAILS, UNSTABLE, NOT_TESTABLE)
#: The motion kinds the paper gives a number of clusters for.
KINDS = ("run", "walk")

# --- the protocol's thresholds (fixed before any verdict was computed; see FIXED) ------------
#: Claim 1: local log-log slope windows span k x [1/WINDOW, 1] and k x [1, WINDOW].
ELBOW_WINDOW = 4 / 3
#: Claim 1: an elbow at k when the log-log slope before k is at least this many times the slope after.
ELBOW_RATIO = 2.0
#: Claims 1 and 4: "at the paper's k" / "singles out k" means within this fraction of k.
K_TOLERANCE = 0.2
#: Claim 2: a state is dominant when p_ii exceeds the rest of its row.
DOMINANT = 0.5
#: Claim 3: a cycle covers a whole stride when its period is at least this fraction of the data's.
STRIDE_FRACTION = 0.8
#: Claim 3: "quickly" = the start-up reaches a stride cycle within this many transitions.
QUICKLY = 3
#: Claim 4: the model's period matches the data's within this fraction (the model's own
#: period warning uses the same number).
PERIOD_TOLERANCE = EQUAL_PERIOD
#: Claim 5a: more uneven key-frame spacing with k: Spearman rho > 0 with one-sided p below this.
SPACING_P = 0.05
#: Claim 5a: fewest k above the reference k for a rank correlation.
SPACING_MIN_K = 5
#: Claim 5b: a period ratio within this fraction of an integer n >= 2 is "a multiple".
MULTIPLE_TOLERANCE = 0.1
#: Claim 6: the cycle holds between these shares of the clusters (19 of 30 is 63%).
CYCLE_SHARE = (0.5, 0.75)
#: Claim 7: projection "reduces" a deviation when it lowers it by at least this fraction.
REDUCTION = 0.05
#: Seed stability: k-means seeds (MotionModel.random_state) every verdict is computed for.
SEEDS = (0, 1, 2, 3, 4)

FIXED = ("v1, 2026-12-15, session 3: its measures and thresholds were written and committed before any of its own "
         "verdicts was computed; an earlier claims module (session 2) had produced a different set of verdicts on the "
         "same captures, and its numbers were known when v1 was written. The defaults of the model (variance kept "
         "0.95, rule 'gain' with tol 1%) date from session 1, before the paper's numbers were compared")


@dataclass(frozen=True)
class Rule:
    """One row of the written protocol."""

    claim: str
    paper: str
    measure: str
    threshold: str
    headline: str  # "paper_k" or "natural_k": where the paper states the claim
    once: bool = False  # judged once, not per k: the claim is about the natural k itself


PROTOCOL_V1 = (
    Rule("1a", "a natural number of clusters shows on the cost curve: run 25, walk 30",
         f"elbow strength E(k) = log-log slope of cost over k x [{1 / ELBOW_WINDOW:.2f}, 1] / slope over k x "
         f"[1, {ELBOW_WINDOW:.2f}], k = 4..{int(40 / ELBOW_WINDOW)}; calibration: the tolerances of the gain rule "
         "that give the paper's k",
         f"holds: an elbow (E >= {ELBOW_RATIO:g}) within {K_TOLERANCE:.0%} of the paper's k; partly: no elbow "
         "anywhere (the k is a tolerance choice); does not hold: an elbow elsewhere", "natural_k", once=True),
    Rule("1b", "the walk needs more clusters than the run (its start-up)",
         "natural k of every walk against every run (our rule)",
         "holds: every walk above every run; partly: the walks' mean above the runs'", "natural_k", once=True),
    Rule("2a", "the transition matrix is diagonal-dominant",
         "p_ii of the occupied states that are left at least once",
         f"holds: every p_ii > {DOMINANT:g}; partly: their mean > {DOMINANT:g}", "paper_k"),
    Rule("2b", "the walk's self-transitions are higher than the run's",
         "mean p_ii of every (walk, run) pair of trials",
         "holds: the walk higher in every pair; partly: in more than half", "paper_k"),
    Rule("3", "from any start the argmax path reaches a cycle; from the walk's start-up, quickly",
         "every cycle of the argmax (j != i) graph, the starts that lead to each, its period; start-up = "
         "off-cycle clusters with most frames before gait onset",
         f"each of: (a) no start ends in a dead end, (b) a cycle covers a whole stride (period >= "
         f"{STRIDE_FRACTION:.0%} of the data's), (c) every start-up cluster reaches such a cycle within "
         f"{QUICKLY} transitions; holds: all, partly: some", "paper_k"),
    Rule("4", "with the natural k the cycle's period equals the motion's",
         f"period error (sum of 1/(1-p_ii) on the cycle vs the data period) at every k = 2..k_max; k_enter = "
         f"the smallest k from which it stays within {PERIOD_TOLERANCE:.0%}",
         f"holds: within {PERIOD_TOLERANCE:.0%} at k and k_enter within {K_TOLERANCE:.0%} of k (k is singled "
         f"out); partly: within {PERIOD_TOLERANCE:.0%} at k only; does not hold: not within", "natural_k"),
    Rule("5a", "too many clusters give unequally spaced key frames (a jerky playback)",
         "coefficient of variation of consecutive key-frame distances, against k, for every k above k",
         f"holds: Spearman rho > 0 with one-sided p < {SPACING_P:g} (at least {SPACING_MIN_K} k)", "natural_k"),
    Rule("5b", "more than twice the natural k risks a cycle spanning a multiple of the period",
         "model/data period ratio for every k in (2k, 3k] up to k_max",
         f"holds: some ratio within {MULTIPLE_TOLERANCE:.0%} of an integer >= 2", "natural_k"),
    Rule("6", "walk: 19 of its 30 clusters lie on the cycle; most of the other 11 model the start-up",
         "share of clusters on the cycle; off-cycle clusters with most frames before gait onset",
         f"holds: share in {CYCLE_SHARE[0]:.0%}-{CYCLE_SHARE[1]:.0%} and most off-cycle clusters are "
         "start-up; partly: one of the two", "paper_k"),
    Rule("7", "interpolated frames deviate; projection into the constrained space reduces the deviation",
         "one played cycle (key frames joined by straight lines) against the mean captured stride at the "
         "same phase (joint error, fraction of body height), and the bone-length error, each without and "
         "with projection",
         f"holds: projection lowers both by >= {REDUCTION:.0%}; partly: one; does not hold: neither", "paper_k"),
)

# --- protocol v2 (2026-12-17, session 4): the amendments of the second review -------------------
#: Claim 1a (v2): the cost curve is computed to this k, so that the elbow windows (k x 4/3)
#: cover the walk's band of +-20% round 30 (24..36); the sweep of claims 4-5 stays at k <= 40.
ELBOW_K_MAX = 48
SWEEP_K_MAX = 40
#: Claims 3b and 6b (v2): a motion has a start-up when its gait onset comes at least this late.
STARTUP_SECONDS = 0.5
#: Claim 5b (v2): a multiple of the period needs a period ratio of at least n (1 - tolerance)
#: with n = 2, and no model period exceeds the frames of the training set, so the training
#: set must hold at least this many of its own periods for 5b to be testable.
MULTIPLE_STRIDES = 2 * (1 - MULTIPLE_TOLERANCE)
#: Claim 7 (v2): the linear PDM of the models claim 7 is judged on keeps this much variance,
#: so that its own bending of the bones does not mask what interpolation adds.
DEFORMITY_VARIANCE = 0.99
#: Claim 7a (v2): interpolated frames lie outside the allowable space when their mean distance
#: to it exceeds this fraction of the reduced data's extent (the key frames lie in it).
OUTSIDE = 1e-3
#: Claim 2a (v2 diagnostic): the frame rate the data are also resampled to.
DIAGNOSTIC_FPS = 30.0
#: Runs (v2): one model of several takes of one subject; every registered run holds fewer
#: than two strides. Walks stay single takes (each holds more than two: 2.5 to 4.4).
RUN_MODELS = {"16_35+16_46": ("16_35", "16_46"), "09_01+09_03+09_07": ("09_01", "09_03", "09_07")}

FIXED_V2 = ("v2, 2026-12-17, session 4: the amendments below were written and committed before any v2 verdict was "
            "computed; the v1 verdicts and the review that asked for them were known")


PROTOCOL_V2 = (
    Rule("1a", "a natural number of clusters shows on the cost curve: run 25, walk 30",
         f"elbow strength E(k) = log-log slope of cost over k x [{1 / ELBOW_WINDOW:.2f}, 1] / slope over k x "
         f"[1, {ELBOW_WINDOW:.2f}], every k whose windows fit in the cost curve to k = {ELBOW_K_MAX} (k = "
         f"4..{int(ELBOW_K_MAX / ELBOW_WINDOW)}); every elbow counts; calibration: the tolerances of the gain rule "
         "that give the paper's k",
         f"holds: an elbow (E >= {ELBOW_RATIO:g}) within {K_TOLERANCE:.0%} of the paper's k; partly: elbows only "
         "elsewhere (a natural number shows, at another k); does not hold: no elbow anywhere", "natural_k",
         once=True),
    Rule("1b", "the walk needs more clusters than the run (its start-up)",
         "natural k of every walk model against every run model (our rule)",
         "holds: every walk above every run; partly: the walks' mean above the runs'", "natural_k", once=True),
    Rule("2a", "the transition matrix is diagonal-dominant",
         f"p_ii of the occupied states that are left at least once; diagnostic: the same on the data resampled to "
         f"{DIAGNOSTIC_FPS:g} fps, at the same k",
         f"holds: every p_ii > {DOMINANT:g}; partly: their mean > {DOMINANT:g}", "paper_k"),
    Rule("2b", "the walk's self-transitions are higher than the run's",
         "mean p_ii of every (walk model, run model) pair",
         "holds: the walk higher in every pair; partly: in more than half", "paper_k"),
    Rule("3a", "from any start the argmax path settles into a cycle",
         f"every cycle of the model's chain, the starts whose walks end on each, its period; a cycle covers a "
         f"stride when its period is >= {STRIDE_FRACTION:.0%} of the data's",
         "holds: every walk ends on one cycle that covers a stride; partly: a cycle covers a stride, but some "
         "walks end elsewhere (another cycle or a dead end); does not hold: no cycle covers a stride", "paper_k"),
    Rule("3b", "from the walk's start-up the chain moves quickly onto the cycle",
         "start-up clusters (off the cycle, most of their frames before gait onset): transitions before a cycle "
         "that covers a stride",
         f"holds: every start-up cluster within {QUICKLY} transitions; partly: some; does not hold: none; not "
         f"testable: no start-up (gait onset before {STARTUP_SECONDS:g} s) or no start-up cluster", "paper_k"),
    Rule("4", "with the natural k the cycle's period equals the motion's",
         "period error (sum of 1/(1-p_ii) on the cycle vs the data period) at k; diagnostics: the k from which "
         "it stays within the tolerance to the sweep's end, and whether the cycle passes each of its clusters once",
         f"holds: within {PERIOD_TOLERANCE:.0%}; does not hold: not within", "paper_k"),
    Rule("5a", "too many clusters give unequally spaced key frames (a jerky playback)",
         f"coefficient of variation of consecutive key-frame distances, against k, for every k above k up to "
         f"{SWEEP_K_MAX}",
         f"holds: Spearman rho > 0 with one-sided p < {SPACING_P:g} (at least {SPACING_MIN_K} k)", "paper_k"),
    Rule("5b", "more than twice the natural k risks a cycle spanning a multiple of the period",
         f"model/data period ratio for every k in (2k, 3k] up to k = {SWEEP_K_MAX}",
         f"holds: some ratio within {MULTIPLE_TOLERANCE:.0%} of an integer >= 2; not testable: the training set "
         f"holds fewer than {MULTIPLE_STRIDES:g} of its periods (no model period can reach a multiple), or no k "
         f"of (2k, 3k] is swept", "paper_k"),
    Rule("6a", "walk: 19 of its 30 clusters lie on the cycle",
         "share of the clusters that the cycle passes (distinct clusters, whatever the chain's order)",
         f"holds: share in {CYCLE_SHARE[0]:.0%}-{CYCLE_SHARE[1]:.0%}; does not hold: outside", "paper_k"),
    Rule("6b", "walk: the other clusters partly model the start-up (the introductory gait acceleration)",
         "off-cycle clusters with most of their frames before gait onset",
         f"holds: most off-cycle clusters; partly: some; does not hold: none; not testable: no start-up (gait onset "
         f"before {STARTUP_SECONDS:g} s) or every cluster on the cycle", "paper_k"),
    Rule("7a", "interpolating between key frames introduces slight non-linear deformities",
         f"on a linear PDM keeping {DEFORMITY_VARIANCE:.0%} of the variance, at the same k as the other claims: the "
         "frames of one played cycle "
         "between its key frames (straight lines) against the key frames they join: mean bone-length error, and "
         "mean distance to the allowable space (the key frames lie in it); reported: local modes per patch",
         f"holds: the interpolated frames' bone-length error >= {1 + REDUCTION:g} x the key frames' and their "
         f"distance above {OUTSIDE:.1%} of the data's extent; partly: one; does not hold: neither", "paper_k"),
    Rule("7b", "projecting the interpolated frames into the constrained space reduces the deformities",
         "the interpolated frames' mean bone-length error before and after projection onto the closest allowable "
         "shape; diagnostic: v1's joint error against the captured stride at the same phase",
         f"holds: projection lowers it by >= {REDUCTION:.0%}; does not hold: less; not testable: interpolation adds "
         "no bone-length error (7a's first half fails)", "paper_k"),
)


@dataclass(frozen=True)
class Amendment:
    """One change from v1 to v2."""

    claims: str
    v1: str
    v2: str
    sentence: str  # the paper's sentence the change follows from
    why: str


AMENDMENTS = (
    Amendment("1a", "partly: no elbow anywhere; does not hold: an elbow elsewhere",
              "partly: an elbow elsewhere; does not hold: no elbow anywhere",
              '"there becomes a point where increasing the number of clusters further no longer provides a '
              'significant reduction in cost, this is said to be the natural number of clusters"',
              "the claim has two parts, a natural number shows on the curve and it is 25 or 30: no elbow fails both, "
              "an elbow elsewhere the second only; v1 scored them the other way round"),
    Amendment("1a", "E(k) for k = 4..30 (cost curve to k = 40); only the largest E is checked",
              f"cost curve to k = {ELBOW_K_MAX}, E(k) for k = 4..{int(ELBOW_K_MAX / ELBOW_WINDOW)}; every k with "
              f"E >= {ELBOW_RATIO:g} counts",
              '"the natural number of clusters for the run and walk trajectory files can be estimated to be 25 and 30"',
              "v1's windows left half the walk's band (24-36) unmeasured, and an elbow near 30 beside a larger one "
              "elsewhere scored as none"),
    Amendment("3", "one claim of three parts: (a) no start ends in a dead end, (b) a cycle covers a stride, (c) every "
              "start-up cluster reaches it within 3 transitions, true when there is no start-up",
              "3a (the path settles into a stride cycle from every start) and 3b (from the start-up, quickly), "
              "3b not testable without a start-up",
              '"If any cluster of the model is chosen at random ... the model should settle within a natural path" '
              'and "if the model is initiated within the low probability startup area of the space, the chain '
              'quickly moves the model to the circular region"',
              "two statements; v1's (c) was vacuously true on the trials without a start-up and counted as a pass"),
    Amendment("4", "holds: within 10% at k and k_enter within 20% of k (k is singled out); partly: within 10% at k "
              "only; headline at our natural k",
              "holds: within 10% at k; k_enter reported, not judged; headline at the paper's k",
              '"If the natural number of clusters selected is correct then the cyclic period of the model should be '
              'equal to that of the training set"',
              "the paper states equality at the chosen k, not that k is singled out; k_enter depends on where the "
              "sweep stops (16_35: 24 when it ends at 27, 39 when it ends at 40); claim 1a shows our rule's k to be "
              "a tolerance choice, so the natural number is the paper's. The model period is the sum of mean visits "
              "on the cycle, about one stride whenever the cycle passes each cluster of the stride once: what the "
              "test tests is that the cycle covers one stride, once"),
    Amendment("5a, 5b", "headline at our natural k", "headline at the paper's k",
              '"If the cluster number is too high ... If the cluster number is greater than twice the natural number"',
              "as for claim 4: the natural number the paper refers to is its own; ours is shown beside it"),
    Amendment("5b", "judged on every motion; 'not testable at the paper's k (k > 50)'",
              f"not testable when the training set holds fewer than {MULTIPLE_STRIDES:g} of its periods; the reason "
              f"names the sweep's end (k = {SWEEP_K_MAX}, our cost choice)",
              '"the model risks having a cyclic period of multiples of that of the true motion"',
              "a model period is at most the frames of its training set, so on a run of 1.7-1.9 strides no ratio can "
              "reach 1.8: v1 scored an impossibility as a failure"),
    Amendment("6", "one claim: share on the cycle in 50-75% and most off-cycle clusters start-up",
              "6a (the share, counting distinct clusters) and 6b (the others partly model the start-up: holds most, "
              "partly some), 6b not testable without a start-up",
              '"consisting of 19 key frames ... The original model contained 30 clusters and the redundant 11 '
              'clusters partly model the introductory gait acceleration"',
              "two statements; a walk that starts mid-stride cannot test the second; 'partly' is the paper's word; an "
              "order-2 cycle can pass a cluster twice"),
    Amendment("7", "one played cycle against the mean captured stride at the same phase (joint error) and its "
              "bone-length error, each without and with projection; PDM at 95%",
              "7a: do interpolated frames deform more than the key frames they join (bone-length error, distance to "
              "the allowable space), on a PDM at 99%; 7b: does projection reduce their bone-length error, testable "
              "when 7a finds it raised; the joint error kept as a diagnostic",
              '"This does however introduce slight non-linear deformities. These deformities can be reduced by '
              'projecting the interpolated model into the constrained space"',
              "v1 tested only the second sentence, with a measure of fidelity, not deformity; at 95% the PDM bends "
              "captured frames' bones by 1.5%, more than interpolation does, which masks the effect"),
    Amendment("runs", "every run judged as one take", "runs headlined on one model of several takes of one subject "
              "(16_35 + 16_46; 09_01 + 09_03 + 09_07), single takes shown beside",
              '"It is apparent that the motion is cyclic and consistent in nature and repeats in accordance with the '
              'period of the stride"',
              "every registered run holds fewer than two strides, so single-take verdicts are artefacts of the file's "
              "length (a dead end at its last frames, a minimum p_ii of exactly 0.5, k up to 40 on 136 frames)"),
    Amendment("2a", "at the capture rate only", f"also at {DIAGNOSTIC_FPS:g} fps, as a diagnostic (verdicts unchanged)",
              '"As both sequences were captured at the same rate, the slower movement of the walking model generates '
              'more frames in each local patch"',
              "p_ii > 0.5 needs only a mean visit longer than two frames, which 120 fps nearly guarantees; the paper "
              "gives no frame rate"),
)

#: Every version, by name, and the current one: the version the command line and the notebooks'
#: headlines judge by (the flat names of :mod:`paper_lib.analysis.claims` are its verdicts).
VERSIONS = {"v1": PROTOCOL_V1, "v2": PROTOCOL_V2}
CURRENT = "v2"
PROTOCOL = VERSIONS[CURRENT]


def headline(number: str, version: str = CURRENT) -> str:
    """The k name a claim is headlined at in a version."""
    return next(r.headline for r in VERSIONS[version] if r.claim == number)

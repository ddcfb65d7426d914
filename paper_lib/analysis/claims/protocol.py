"""The written protocol of the claims (data only): for each claim of the paper the measure,
the threshold, and the k it is judged and headlined at, with the thresholds as named
constants.

Three versions, all kept and all runnable: :data:`PROTOCOL_V1` (fixed on 2026-12-15,
:data:`FIXED`), :data:`PROTOCOL_V2`, its amendment after a second review (:data:`AMENDMENTS`,
:data:`FIXED_V2`), and :data:`PROTOCOL_V3`, its amendment after a third
(:data:`AMENDMENTS_V3`, :data:`FIXED_V3`), with the perturbations every v3 verdict is re-judged
under (:data:`PERTURBATIONS`), the rule that turns verdicts into the conclusion
(:data:`CONCLUSION_RULE`) and the answer to each point of the review (:data:`RESPONSE`). Each
amendment says what the earlier version said, what the new one says, the paper's sentence it
follows from and why. No amendment is motivated by the verdict it gives.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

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

FIXED = ("v1, 2026-12-15 (commit 39de88b): its measures and thresholds were written and committed before any of its own "
         "verdicts was computed; an earlier claims module (commit 94cd039, the same day) had produced a different set of "
         "verdicts on the same captures, and its numbers were known when v1 was written. The defaults of the model "
         "(variance kept 0.95, rule 'gain' with tol 1%) date from 2026-12-13 (commit a996162), before the paper's numbers "
         "were compared")


@dataclass(frozen=True)
class Rule:
    """One row of the written protocol."""

    claim: str
    paper: str
    measure: str
    threshold: str
    headline: str  # "paper_k" or "natural_k": where the paper states the claim
    once: bool = False  # judged once, not per k: the claim is about the natural k itself
    #: (v4 on) the conclusion's own words for this claim: {conclusion: what it reads as} (a
    #: claim of risk reads "not observed" for "does not reproduce")
    words: tuple = ()
    #: (v4 on) what the conclusion states beside its label: the scope of the measure (the frame
    #: rate, say), and the figure of the models' first seed shown as its range over them
    scope: str = ""
    reports: str = ""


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

# --- protocol v2 (2026-12-17): the amendments of the second review -------------------------------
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

FIXED_V2 = ("v2, 2026-12-17: the protocol's rows and the amendments below were written and committed (commit 68aca14, "
            "protocol.py alone) before any v2 verdict was computed; its measures, its verdict code, the label rule of its "
            "ReScience table and its findings text came with the verdicts (commit 02c04a4). The v1 verdicts and the review "
            "that asked for them were known")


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
    """One change from a version to the next: the claims it bears on (the earlier version's ids
    and the later's), what the earlier version said, what the later says, the paper's sentence
    it follows from and why."""

    claims: tuple[str, ...]
    was: str
    now: str
    sentence: str  # the paper's sentence the change follows from
    why: str
    #: False for an amendment that changes only where a claim is headlined (which k, which
    #: models are tallied) or adds a diagnostic: it moves no verdict of a cell.
    moves_cells: bool = True


AMENDMENTS = (
    Amendment(("1a",), "partly: no elbow anywhere; does not hold: an elbow elsewhere",
              "partly: an elbow elsewhere; does not hold: no elbow anywhere",
              '"there becomes a point where increasing the number of clusters further no longer provides a '
              'significant reduction in cost, this is said to be the natural number of clusters"',
              "the claim has two parts, a natural number shows on the curve and it is 25 or 30: no elbow fails both, "
              "an elbow elsewhere the second only; v1 scored them the other way round"),
    Amendment(("1a",), "E(k) for k = 4..30 (cost curve to k = 40); only the largest E is checked",
              f"cost curve to k = {ELBOW_K_MAX}, E(k) for k = 4..{int(ELBOW_K_MAX / ELBOW_WINDOW)}; every k with "
              f"E >= {ELBOW_RATIO:g} counts",
              '"the natural number of clusters for the run and walk trajectory files can be estimated to be 25 and 30"',
              "v1's windows left half the walk's band (24-36) unmeasured, and an elbow near 30 beside a larger one "
              "elsewhere scored as none"),
    Amendment(("3",), "one claim of three parts: (a) no start ends in a dead end, (b) a cycle covers a stride, (c) every "
              "start-up cluster reaches it within 3 transitions, true when there is no start-up",
              "3a (the path settles into a stride cycle from every start) and 3b (from the start-up, quickly), "
              "3b not testable without a start-up",
              '"If any cluster of the model is chosen at random ... the model should settle within a natural path" '
              'and "if the model is initiated within the low probability startup area of the space, the chain '
              'quickly moves the model to the circular region"',
              "two statements; v1's (c) was vacuously true on the trials without a start-up and counted as a pass"),
    Amendment(("4",), "holds: within 10% at k and k_enter within 20% of k (k is singled out); partly: within 10% at k "
              "only; headline at our natural k",
              "holds: within 10% at k; k_enter reported, not judged; headline at the paper's k",
              '"If the natural number of clusters selected is correct then the cyclic period of the model should be '
              'equal to that of the training set"',
              "the paper states equality at the chosen k, not that k is singled out; k_enter depends on where the "
              "sweep stops (16_35: 24 when it ends at 27, 39 when it ends at 40); claim 1a shows our rule's k to be "
              "a tolerance choice, so the natural number is the paper's. The model period is the sum of mean visits "
              "on the cycle, about one stride whenever the cycle passes each cluster of the stride once: what the "
              "test tests is that the cycle covers one stride, once"),
    Amendment(("5a", "5b"), "headline at our natural k", "headline at the paper's k",
              '"If the cluster number is too high ... If the cluster number is greater than twice the natural number"',
              "as for claim 4: the natural number the paper refers to is its own; ours is shown beside it", moves_cells=False),
    Amendment(("5b",), "judged on every motion; 'not testable at the paper's k (k > 50)'",
              f"not testable when the training set holds fewer than {MULTIPLE_STRIDES:g} of its periods; the reason "
              f"names the sweep's end (k = {SWEEP_K_MAX}, our cost choice)",
              '"the model risks having a cyclic period of multiples of that of the true motion"',
              "a model period is at most the frames of its training set, so on a run of 1.7-1.9 strides no ratio can "
              "reach 1.8: v1 scored an impossibility as a failure"),
    Amendment(("6",), "one claim: share on the cycle in 50-75% and most off-cycle clusters start-up",
              "6a (the share, counting distinct clusters) and 6b (the others partly model the start-up: holds most, "
              "partly some), 6b not testable without a start-up",
              '"consisting of 19 key frames ... The original model contained 30 clusters and the redundant 11 '
              'clusters partly model the introductory gait acceleration"',
              "two statements; a walk that starts mid-stride cannot test the second; 'partly' is the paper's word; an "
              "order-2 cycle can pass a cluster twice"),
    Amendment(("7",), "one played cycle against the mean captured stride at the same phase (joint error) and its "
              "bone-length error, each without and with projection; PDM at 95%",
              "7a: do interpolated frames deform more than the key frames they join (bone-length error, distance to "
              "the allowable space), on a PDM at 99%; 7b: does projection reduce their bone-length error, testable "
              "when 7a finds it raised; the joint error kept as a diagnostic",
              '"This does however introduce slight non-linear deformities. These deformities can be reduced by '
              'projecting the interpolated model into the constrained space"',
              "v1 tested only the second sentence, with a measure of fidelity, not deformity; at 95% the PDM bends "
              "captured frames' bones by 1.5%, more than interpolation does, which masks the effect"),
    Amendment(("runs",), "every run judged as one take", "runs headlined on one model of several takes of one subject "
              "(16_35 + 16_46; 09_01 + 09_03 + 09_07), single takes shown beside",
              '"It is apparent that the motion is cyclic and consistent in nature and repeats in accordance with the '
              'period of the stride"',
              "every registered run holds fewer than two strides, so single-take verdicts are artefacts of the file's "
              "length (a dead end at its last frames, a minimum p_ii of exactly 0.5, k up to 40 on 136 frames)", moves_cells=False),
    Amendment(("2a",), "at the capture rate only", f"also at {DIAGNOSTIC_FPS:g} fps, as a diagnostic (verdicts unchanged)",
              '"As both sequences were captured at the same rate, the slower movement of the walking model generates '
              'more frames in each local patch"',
              "p_ii > 0.5 needs only a mean visit longer than two frames, which 120 fps nearly guarantees; the paper "
              "gives no frame rate", moves_cells=False),
)

# --- protocol v3 (2026-12-23): the amendments of the third review --------------------------------
#: Claims 5a and 5b (v3): the sweep over k reaches this many times the reference k (5b's (2k, 3k])...
SWEEP_FACTOR = 3
#: ... wherever the frames allow: at most one cluster per this many training frames on average,
#: so that each cluster can hold a direction of its own (a PCA of one frame has none).
FRAMES_PER_CLUSTER = 2
#: Claim 4 (v3, a diagnostic): the period is also reported at this fraction of k (rounded down).
FEWER = 0.5
#: Claims 4 and 5b (v3): a model of several takes is of one fixed speed when the takes' own
#: periods differ by at most this fraction.
SPEED_TOLERANCE = PERIOD_TOLERANCE
#: Claims 3a and 3b (v3): a stride is cut into this many phase bins (each take's own period) ...
PHASE_BINS = 20
#: ... a bin is covered by a cycle when more than this share of its steady frames lie in the
#: cycle's clusters ...
BIN_SHARE = 0.5
#: ... and a cycle covers a stride when it covers this share of the bins.
STRIDE_COVERAGE = 0.8
#: Claim 3b (v3): "quickly" = the played start (each cluster of the argmax path held for its
#: expected visit, 1 / (1 - p_ii), as the playback holds it) reaches a stride cycle within this
#: many strides (data periods).
QUICKLY_STRIDES = 1.0
#: Claims 3b, 6a and 6b: a start-up cluster holds more than this share of its frames before gait onset.
STARTUP_MAJORITY = 0.5
#: Claim 6b (v3): the off-cycle clusters model the start-up when the share of the start-up
#: frames (before gait onset) that lie in them is at least this many times the share of the
#: steady frames that do.
STARTUP_ENRICHMENT = 2.0
#: Claim 2b: the walk is darker in more than this share of the (walk, run) pairs (v1's "more than half").
PAIR_MAJORITY = 0.5
#: Claim 7b (v3): each patch keeps this much of its cluster's variance, the share the linear PDM
#: keeps of the whole data by default (variance_kept 0.95), fixed before any v3 verdict ...
PATCH_VARIANCE = 0.95
#: ... and the calibration reports claim 7 at these values too (never used as a default).
PATCH_VARIANCE_CALIBRATION = (1.0, 0.95, 0.9, 0.8, 0.5)
#: Runs (v3): a single-take run is tallied beside the run models when it holds at least this
#: many of its own periods (the length claim 5b needs) and belongs to no run model.
RUN_STRIDES = MULTIPLE_STRIDES

#: Robustness (v3): every verdict is judged again with each of its thresholds (its keyword
#: parameters, listed in the protocol table; the defining ones too, such as p_ii > 0.5) times
#: each of these factors, one threshold at a time (a band: its half-width, about its centre), ...
THRESHOLD_FACTORS = (0.8, 1.2)
#: ... with the sweep's end times this factor (claims 5a and 5b, which read the sweep above k), ...
SWEEP_END_FACTOR = 0.8
SWEEP_END_CLAIMS = ("5a", "5b")
#: ... on the data resampled to this frame rate (with its own natural k), ...
ROBUSTNESS_FPS = 60.0
#: ... and with these k-means seeds in place of :data:`SEEDS`.
ROBUSTNESS_SEEDS = (5, 6, 7, 8, 9)
#: A verdict or a conclusion that any perturbation changes.
FRAGILE = "fragile"
PERTURBATIONS = (f"each threshold x {' and x '.join(f'{f:g}' for f in THRESHOLD_FACTORS)}, one at a time (a band: "
                 "its half-width, about its centre)",
                 f"the sweep's end x {SWEEP_END_FACTOR:g} (claims {', '.join(SWEEP_END_CLAIMS)})",
                 f"the data resampled to {ROBUSTNESS_FPS:g} fps (with its own natural k)",
                 f"k-means seeds {ROBUSTNESS_SEEDS[0]}-{ROBUSTNESS_SEEDS[-1]} in place of {SEEDS[0]}-{SEEDS[-1]}")

REPRODUCES, PARTLY_REPRODUCES, DOES_NOT_REPRODUCE, NOT_TESTABLE_HERE = (
    "reproduces", "partly reproduces", "does not reproduce", "not testable here")
CONCLUSIONS = (REPRODUCES, PARTLY_REPRODUCES, DOES_NOT_REPRODUCE, UNSTABLE, NOT_TESTABLE_HERE)
#: How the verdicts of v3 become the conclusion, and when it was fixed (before any v3 verdict).
CONCLUSION_RULE_FIXED = "2026-12-23"
CONCLUSION_RULE = (
    "Per claim and per k-means seed, over the models v3 judges at the k the paper states the claim for: it reproduces "
    "when it holds on more than half of the models that can test it; it does not reproduce when it holds, or partly "
    "holds, on none of them; it partly reproduces in between; it is not testable here when no model can test it. A "
    "claim that compares models has one verdict per seed: holds, partly and does not hold read as reproduces, partly "
    f"reproduces and does not reproduce. The claim's conclusion is the one a majority of seeds {SEEDS[0]}-{SEEDS[-1]} "
    "give, shown with their count ('unstable' when no conclusion has a majority). It is robust when every "
    "perturbation gives the same conclusion, fragile when one changes it (the perturbations are named)")

FIXED_V3 = ("v3, 2026-12-23: the amendments below, the measures they need, the verdict code, the perturbations, the "
            "conclusion rule, the matrix code that applies it, and their tests on synthetic data were committed "
            "together, before any v3 verdict was computed on a capture (git log -S FIXED_V3 finds the commit); an "
            "independent referee read the amendments, the measures and the verdict code, from the files alone, before "
            "that commit, and the draft was revised on its findings (the matrix code was written after that reading). Known then: every v1 and v2 verdict and diagnostic (among them the k from which each "
            "model's period stays within 10%, and 16_31's start-up reaching its cycle in 4 and 5 transitions), the "
            "third review, and, seen while timing the longer sweep, the period ratios of the walk 16_32 at k = "
            "41..90 (0.97-1.05), which decide its claim 5b at the paper's k (no multiple)")


def _sweep_end(k: str) -> str:
    return f"{SWEEP_FACTOR} x {k}, at most one cluster per {FRAMES_PER_CLUSTER} training frames"


_COVERS = (f"a cycle covers a stride when, of the stride's {PHASE_BINS} phase bins (each take's own period, from gait "
           f"onset on), at least {STRIDE_COVERAGE:.0%} have more than {BIN_SHARE:.0%} of their frames in the cycle's "
           "clusters")
_STARTUP = (f"start-up clusters: off the cycle, more than {STARTUP_MAJORITY:.0%} of their frames before the first "
            f"take's gait onset")

PROTOCOL_V3 = (
    PROTOCOL_V2[0],
    Rule("1b", "the walk needs more clusters than the run (its start-up)",
         f"the k of each model's strongest elbow (E >= {ELBOW_RATIO:g}, claim 1a's measure); a model without an elbow "
         "is left out",
         "holds: every walk above every run; partly: the walks' mean above the runs'; does not hold: neither; not "
         "testable: no walk or no run shows an elbow (without one the natural k is the rule's tolerance)", "natural_k",
         once=True),
    PROTOCOL_V2[2],
    PROTOCOL_V2[3],
    Rule("3a", "from any start the argmax path settles into a cycle",
         f"every cycle of the model's chain and the starts whose walks end on each; {_COVERS}",
         "holds: every walk ends on one cycle that covers a stride; partly: a cycle covers a stride, but some walks "
         "end elsewhere (another cycle or a dead end); does not hold: no cycle covers a stride", "paper_k"),
    Rule("3b", "from the walk's start-up the chain moves quickly onto the cycle",
         f"{_STARTUP}; from each, the argmax path played as the playback plays it (each cluster held for 1 / (1 - "
         "p_ii) frames) until a cycle that covers a stride (3a's)",
         f"holds: from every start-up cluster within {QUICKLY_STRIDES:g} stride (data period); partly: from some; "
         f"does not hold: from none; not testable: no start-up (gait onset before {STARTUP_SECONDS:g} s) or no "
         "start-up cluster", "paper_k"),
    Rule("4", "with the natural k the cycle's period equals the motion's",
         f"period error (sum of 1/(1-p_ii) on the cycle vs the data period) at k; diagnostic: the same at {FEWER:g} "
         "k (rounded down; no cycle there counts as not within)",
         f"holds: within {PERIOD_TOLERANCE:.0%}; does not hold: not within; not testable: no period, no cycle at k, "
         f"or a model of takes whose own periods differ by more than {SPEED_TOLERANCE:.0%} (the paper's fixed "
         "speeds)", "paper_k"),
    Rule("5a", "too many clusters give unequally spaced key frames (a jerky playback)",
         f"coefficient of variation of consecutive key-frame distances, against k, for every k above k up to "
         f"{_sweep_end('k')}",
         f"holds: Spearman rho > 0 with one-sided p < {SPACING_P:g} (at least {SPACING_MIN_K} k)", "paper_k"),
    Rule("5b", "more than twice the natural k risks a cycle spanning a multiple of the period",
         f"model/data period ratio for every k in (2k, 3k], up to {_sweep_end('k')}",
         f"holds: some ratio within {MULTIPLE_TOLERANCE:.0%} of an integer >= 2; not testable: the training set holds "
         f"fewer than {MULTIPLE_STRIDES:g} of its periods, no k of (2k, 3k] has the frames and a cycle, or the takes' "
         f"own periods differ by more than {SPEED_TOLERANCE:.0%}", "paper_k"),
    Rule("6a", "walk: 19 of its 30 clusters lie on the cycle",
         "share of the clusters that the cycle passes (distinct clusters, whatever the chain's order)",
         f"holds: share in {CYCLE_SHARE[0]:.0%}-{CYCLE_SHARE[1]:.0%}; does not hold: outside; not testable: a walk "
         f"without a start-up (gait onset before {STARTUP_SECONDS:g} s: the paper explains the other 11 by it), or no "
         "cycle", "paper_k"),
    Rule("6b", "walk: the other clusters partly model the start-up (the introductory gait acceleration)",
         "the share of the start-up frames (before gait onset) that lie in off-cycle clusters, against the share of "
         f"the steady frames that do; reported: the {_STARTUP}",
         f"holds: at least {STARTUP_ENRICHMENT:g} x; does not hold: less; not testable: no start-up (gait onset "
         f"before {STARTUP_SECONDS:g} s) or every cluster on the cycle", "paper_k"),
    Rule("7a", "interpolating between key frames introduces slight non-linear deformities",
         f"on a linear PDM keeping {DEFORMITY_VARIANCE:.0%} of the variance: each frame of one played cycle between "
         "two key frames (straight lines) against the blend of those key frames' bone-length errors at its position "
         "(the line's own weights). The key frames are cluster means, fitted before the patches, so this does not "
         "depend on the patches; and a straight line between two poses can only shorten a bone, so the question is "
         "by how much. Reported: the frames' distance to the allowable space",
         f"holds: the frames' mean bone-length error exceeds the blend's by >= {REDUCTION:.0%}; does not hold: less",
         "paper_k"),
    Rule("7b", "projecting the interpolated frames into the constrained space reduces the deformities",
         f"7a's frames' mean bone-length error before and after projection onto the closest allowable shape, the "
         f"patches keeping {PATCH_VARIANCE:.0%} of their cluster's variance; diagnostic: v1's joint error against "
         "the captured stride at the same phase (a projection that lowers bone error by moving frames away from the "
         "captured stride shows there)",
         f"holds: projection lowers it by >= {REDUCTION:.0%}; does not hold: less", "paper_k"),
)

AMENDMENTS_V3 = (
    Amendment(("7a",), "the frames between key frames against the key frames' plain mean bone-length error, and their "
              f"distance to the allowable space above {OUTSIDE:.1%} of the data's extent",
              "each frame between two key frames against the blend of their errors at its position; the distance "
              "reported, not judged",
              '"This does however introduce slight non-linear deformities"',
              "the frames between long-dwell key frames weighed more than the plain mean of the key frames, so the two "
              f"were not comparable; {OUTSIDE:.1%} decided every 'partly' at the paper's k (review points 1, 10)"),
    Amendment(("7b",), "patches keep every local mode (patch_variance_kept 1.0)",
              f"patches keep {PATCH_VARIANCE:.0%} of their cluster's variance, fixed here; claim 7 also reported at "
              f"{', '.join(f'{v:g}' for v in PATCH_VARIANCE_CALIBRATION)}",
              '"Each cluster was then modeled by performing further PCA upon its members" and "each linear patch '
              'must encode less information"',
              "a patch that keeps every mode is a box: projection onto it can only clip (review point 2); 7a does not "
              "depend on the patches"),
    Amendment(("7b",), "not testable unless interpolation raises the bone-length error (7a's first half)",
              "measured on every model with a cycle",
              '"These deformities can be reduced by projecting the interpolated model into the constrained space"',
              "the gate hid projection's effect (review point 1)"),
    Amendment(("5a", "5b"), f"k above k up to {SWEEP_K_MAX} (a cost choice)", f"up to {_sweep_end('k')}",
              '"If the cluster number is greater than twice the natural number then the model risks having a cyclic '
              'period of multiples of that of the true motion"',
              f"(2k, 3k] was empty at the paper's k, and 5a rested on the ten k from 31 to {SWEEP_K_MAX} (review point 4)"),
    Amendment(("1b",), "our rule's natural k, a tolerance choice (v2's A4)",
              "the k of each model's strongest elbow; not testable unless a walk and a run show one",
              '"The larger number for the walking model is due to the model translation introduced as the subject '
              'establishes a consistent gait"',
              "without an elbow the natural k is the tolerance's, and 1b compared tolerances (review point 6)"),
    Amendment(("4", "5b"), f"within {PERIOD_TOLERANCE:.0%} at k; the cycle's passing each cluster once reported; takes "
              "of different speeds pooled into one period",
              f"within {PERIOD_TOLERANCE:.0%} at k, the period at {FEWER:g} k beside it (a diagnostic); not testable "
              "on takes of different speeds",
              '"If the natural number of clusters selected is correct then the cyclic period of the model should be '
              'equal to that of the training set" and "the pattern of movement repeats at regular intervals for fixed '
              'speeds of motion"',
              "the sentence runs one way (a correct k gives the period), so a test that another k must give a wrong "
              "period would test more than the paper says; whether the period singles out k is reported, not judged. "
              "An order-1 argmax cycle passes each cluster once by construction; one pooled period stood for two "
              "speeds (review point 5)"),
    Amendment(("3a", "3b"), f"a cycle covers a stride when its period is >= {STRIDE_FRACTION:.0%} of the data's",
              _COVERS, '"the model should settle within a natural path through the space"',
              "3a and 4 rested on the same period ratio (review point 5)"),
    Amendment(("3b",), f"within {QUICKLY} transitions", f"within {QUICKLY_STRIDES:g} stride of playing time",
              '"the chain quickly moves the model to the circular region, where constant cyclic movement occurs"',
              "an absolute count of transitions against cycles of 20-28 clusters; the motion's own time scale is its "
              "stride (review point 10)"),
    Amendment(("6a", "6b"), "6a judged on every walk; 6b holds when most off-cycle clusters are start-up, partly some",
              f"6a not testable on a walk without a start-up; 6b: the start-up frames at least {STARTUP_ENRICHMENT:g} "
              "x as often off the cycle as the steady frames",
              '"The original model contained 30 clusters and the redundant 11 clusters partly model the introductory '
              'gait acceleration"',
              "the paper explains its 19 of 30 by the start-up; 'partly model' says some, and 'at least one start-up "
              "cluster' could hardly fail on a walk that starts standing, so 6b asks whether the off-cycle clusters "
              "hold the start-up more than the gait (review point 9)"),
    Amendment(("runs",), "runs tallied on the run models of several takes only",
              f"and on each single-take run holding at least {RUN_STRIDES:g} of its own periods and in no run model",
              '"the pattern of movement repeats at regular intervals"',
              f"02_03 holds more than {RUN_STRIDES:g} strides, v2's own bar for claim 5b, and was left out without a "
              "reason; a run that long has a whole stride and more to be judged on (review point 8)", moves_cells=False),
)

#: One answer per point of the third review: (point, what it found, what v3 does, the
#: amendments of :data:`AMENDMENTS_V3` it rests on, as "A1", ...; none for a change of
#: reporting only). The moves each amendment bears on are counted by the verdict matrix.
RESPONSE = (
    (1, "7a's baseline biased; 7b gated by 7a; findings misread", "a comparable baseline (the blend at each frame's "
        "position); 7b measured on its own; the findings replaced by the computed conclusion", ("A1", "A3")),
    (2, "claim 7's patches keep every mode (boxes)", f"patches keep {PATCH_VARIANCE:.0%} of their cluster's variance "
        "for 7b, chosen before the verdicts, with a calibration over the patch variance; 7a does not depend on the "
        "patches (the key frames are cluster means)", ("A2",)),
    (3, "the ReScience labels: rule not stated, headings, counts, 'unstable' for 2b", "the labels replaced by the "
        "conclusion rule, stated and dated in the protocol, applied seed by seed and taken by a majority of seeds, "
        "with every count beside it", ()),
    (4, "5b untestable at the paper's k by our choice", f"the sweep to {SWEEP_FACTOR} x k where the frames allow",
        ("A4",)),
    (5, "claim 4 does not single out k; 'passes once' by construction; 3a and 4 on one ratio; pooled speeds",
        "the paper's sentence runs one way, so claim 4 stays the period at k, and the period at half k is shown "
        "beside it; the 'once' figure dropped; 3a by phase coverage; takes of different speeds not testable",
        ("A6", "A7")),
    (6, "1b judged on a tolerance choice", "1b on the elbows; not testable when no walk or no run has one", ("A5",)),
    (7, "'108 cells moved' double counts", "every move counted once per (model, claim, k), a claim judged once at its "
        "headline k only, moves into 'not testable' apart, and each amendment listed with the moves that bear on its "
        "claims (a move can bear on more than one)", ()),
    (8, "A6's facts; 02_03 dropped without a word", "the strides of every run computed and shown (v2's A6 said "
        "1.7-1.9; the table of runs gives them); 02_03 tallied", ("A10",)),
    (9, "A7's 'partly' and 6a without a start-up", "6a not testable without a start-up; 6b by how much more the "
        "start-up than the gait lies off the cycle", ("A9",)),
    (10, "knife edges", f"{OUTSIDE:.1%} and the absolute 3 transitions gone; every verdict with its margin (a margin "
         "of 0, as at p_ii = 0.500, shows as 0) and re-judged under the perturbations, a fragile verdict counted apart; "
         "the calibration prints its interval's ends to the digit that separates them", ("A1", "A8")),
    (11, "README errors; thresholds typed as literals", "the README's results and findings are computed blocks whose "
         "thresholds are the protocol's constants; the gallery states no verdict", ()),
    (12, "pre-registration overstated", "v2's note says what 68aca14 held; v3's measures, verdict code, matrix code and "
         "tests committed with its amendments, before its verdicts", ()),
    (13, "no overall conclusion", "a computed conclusion leads the README and the site", ()),
)


@dataclass(frozen=True)
class Erratum:
    """A correction to a version's written text, found after its verdicts (by whom and when in
    :data:`ERRATA_FOUND`): the text stays as committed; the erratum says what it got wrong. For an
    amendment (``where`` "A1", ...), ``claims`` and ``moves_cells`` correct what the matrix credits
    it with (None: as written)."""

    version: str
    where: str
    said: str
    correction: str
    claims: tuple[str, ...] | None = None
    moves_cells: bool | None = None


#: Who found the errata and the open objections below, and when.
ERRATA_FOUND = ("2026-12-23, an independent referee of v3 reading the files, the git history and notebook 08's "
                "outputs after v3 was put in force")

#: Errors in the written text of the versions in force, each numbered E1, ... .
ERRATA = (
    Erratum("v2", "A6", "on a run of 1.7-1.9 strides no ratio can reach 1.8",
            "the range is wrong (the table of runs gives each run's strides, some below 1.7) and 02_03 holds more "
            "than 1.8 strides, where a ratio of 1.8 can be reached; v3's A10 tallies it"),
    Erratum("v3", "A10", "moves no verdict of a cell (it changes only which models are tallied)",
            "2b compares the walks with the tallied runs, so adding 02_03 moves it: A10 bears on 2b and the matrix "
            "credits it with 2b's moves (1b reads the runs too, but its move is A5's: no walk has an elbow)",
            claims=("2b",), moves_cells=True),
    Erratum("v3", "FIXED_V3", "'Known then' lists what was seen before v3 was written",
            "it omits two things v2's outputs showed: no model had an elbow, so A5's 'not testable unless a walk "
            "and a run have an elbow' was foreseeable for 1b; and 6a failed on walks without a start-up, which A9 "
            "makes not testable"),
    Erratum("v3", "RESPONSE, point 10", "every verdict with its margin: the test nearest its threshold",
            "the nearest test compared relative margins with absolute ones (at a threshold of 0), so a verdict "
            "that failed could show a passing test's margin; the margin shown is now the deciding test's (see "
            "Claim.nearest); and the calibration's interval ends were printed to a fixed 3 decimals, so 38_02's "
            "narrow interval read as two equal ends: they are now printed to the digit that separates them"),
    Erratum("v3", "RESPONSE, point 11", "the gallery states no verdict",
            "it said of the order-2 chain timed per context that claim 4 'holds for the walk as well'; reworded "
            "as the measurement it is"),
    Erratum("v3", "RESPONSE, 'cells moved'", "the cells each amendment moved",
            "the column counts the moves on the claims an amendment bears on, not the moves it alone caused: a "
            "move of a claim two amendments bear on (5b: A4 and A6) is listed under both"),
    Erratum("v2", "A9", "moves no verdict of a cell (it changes only where the runs are headlined)",
            "2b compares the walks with the tallied runs, and A9 changed them (the run models in place of the "
            "single takes), so it moved 2b: the matrix credits it with 2b's moves from v1", claims=("2b",),
            moves_cells=True),
)


@dataclass(frozen=True)
class Objection:
    """A finding against a version in force: the claims it bears on, what was found, what a later
    version would have to change, and ``answered``: how it was answered without changing the
    version (reporting only), or "" while it is open. The conclusion marks the claims of an open
    objection as disputed."""

    claims: tuple[str, ...]
    found: str
    remedy: str
    answered: str = ""


#: The objections to each version in force (found as :data:`ERRATA_FOUND` says), numbered O1, ...
#: per version.
OBJECTIONS = {"v3": (
    Objection(("7a",), "the blended baseline compares unsigned bone-length errors; a straight line between two "
              "poses can only shorten a bone, so where a key frame's bone is too long interpolation cancels part "
              "of its error, and the ratio reads the sign of the key frames' errors rather than whether "
              "interpolation deforms",
              "measure the shortening itself (the blend of the key frames' bone lengths minus the frame's); it "
              "is never negative (the triangle inequality), so the test must be of its size, what 'slight' means, "
              "on a threshold fixed before it is measured"),
    Objection(("7b",), "patches that keep fewer modes than the space bend bones by projection alone (the "
              "calibration over the patch variance shows the error after projection growing as the patches keep "
              "less, on every model but the pooled 09 runs at the first step), so 7b as measured can hardly hold",
              "judge 7b against the model's own floor: captured frames projected onto their own patch"),
    Objection(("4",), "the period is also within its tolerance at half the paper's k on the models where claim 4 "
              "holds (on the first seed on every one of them; the half-k column beside it), so the verdict does "
              "not single out the paper's k",
              "contrast k with k/2 in the test, or state claim 4 as 'some k near the paper's'"),
    Objection(("2a",), "diagonal dominance depends on the frame rate: it holds at the capture's 120 fps, not at "
              "the perturbation's 60 fps (it is fragile) nor at the 30 fps diagnostic",
              "state the frame rate the paper's captures had, or judge at the paper's rate if it can be found"),
    Objection(("5b",), "the paper says more clusters 'risk' a cycle of several periods: 'does not reproduce' "
              "means no such cycle was observed, not that the risk is absent",
              "word the conclusion of a claim of risk as 'not observed'"),
    Objection(("2b",), f"which runs are tallied rests on RUN_STRIDES ({RUN_STRIDES:g} strides), a threshold no "
              "perturbation moves, and 02_03 enters just above it: every conclusion tallied on the runs counts it "
              "among its models, and 2b, which compares the walks with the runs, moves with it",
              "perturb RUN_STRIDES as every other threshold, or fix the tallied runs on another ground"),
    Objection(("4", "6a"), "a verdict robust to thresholds x0.8 and x1.2 can still sit close to them (the margins "
              "table); the conclusion counts only robust or fragile",
              "show in the conclusion each claim's smallest relative margin over the models",
              answered="the conclusion's table shows, per claim, the smallest relative margin of any tallied "
                       "model's deciding test, and that model (reporting; no verdict changes)"),
)}

@dataclass(frozen=True)
class Concluding:
    """How a version turns verdicts into conclusions: the rule's text and the day it was fixed;
    ``seeds``, the fewest k-means seeds that must give a conclusion (None: a majority);
    ``fragile_at``, how many perturbations changing a conclusion make it read "fragile" in place
    of its label (None: never; it is marked fragile beside it); the perturbations as words."""

    text: str
    fixed: str
    perturbations: tuple[str, ...] = ()
    seeds: int | None = None
    fragile_at: int | None = None
    #: the factors RUN_STRIDES (which single-take runs are tallied) is moved by, as a perturbation
    run_strides: tuple = ()
    #: a seed split reads "unstable" whatever the perturbations do (v5 on)
    unstable_first: bool = False


#: Every version as written, by name (v4 on, each version's module writes its own: :func:`write`).
WRITTEN = {"v1": PROTOCOL_V1, "v2": PROTOCOL_V2, "v3": PROTOCOL_V3}
#: The versions in force, judged on the captures, and the current one: the version the command
#: line and the notebooks' headlines judge by (the flat names of :mod:`paper_lib.analysis.claims`
#: are its verdicts). A version is written, and committed, before it is in force.
IN_FORCE = ("v1", "v2", "v3", "v4", "v5", "v6", "v7")
CURRENT = "v7"
VERSIONS = {v: WRITTEN[v] for v in IN_FORCE if v in WRITTEN}
#: The amendments that made each version from the one before.
AMENDED = {"v2": AMENDMENTS, "v3": AMENDMENTS_V3}
#: Each version's conclusion rule (v1 and v2 had labels of their own, kept in their outputs).
CONCLUDING = {"v3": Concluding(CONCLUSION_RULE, CONCLUSION_RULE_FIXED, PERTURBATIONS)}
#: Each version's answers to the review that led to it: (point, found, what the version does,
#: amendments).
RESPONSES = {"v3": RESPONSE}


def write(version: str, rules: tuple, amended: tuple, concluding: Concluding, response: tuple):
    """Write a version kept in a module of its own (v4 on): its rows, its amendments, its
    conclusion rule and its response; in force when :data:`IN_FORCE` names it."""
    WRITTEN[version], AMENDED[version], CONCLUDING[version], RESPONSES[version] = rules, amended, concluding, response
    if version in IN_FORCE:
        VERSIONS[version] = rules


#: Errata found later, written beside the version they correct (v4 on: in its module), and who
#: found each version's errata and objections, and when.
LATER_ERRATA: list = []
FOUND = {"v3": ERRATA_FOUND}


def errata() -> tuple[Erratum, ...]:
    """Every erratum, numbered E1, ... in this order: v1-v3's (:data:`ERRATA`), then the later ones."""
    return ERRATA + tuple(LATER_ERRATA)


def amendments(version: str) -> tuple[Amendment, ...]:
    """The amendments that made ``version``, as the errata (:func:`errata`) correct what they bear on."""
    out = list(AMENDED[version])
    for e in errata():
        if e.version == version and e.where.startswith("A") and e.where[1:].isdigit():
            a = out[int(e.where[1:]) - 1]
            out[int(e.where[1:]) - 1] = replace(a, claims=a.claims if e.claims is None else e.claims,
                                                moves_cells=a.moves_cells if e.moves_cells is None else e.moves_cells)
    return tuple(out)


#: The versions whose verdicts state their margins and are judged again under their
#: perturbations (each on the same refits), so that each one's conclusions read as it published them.
MARGINS = ("v3", "v4", "v5", "v6", "v7")
ROBUSTNESS = ("v3", "v4", "v5", "v6", "v7")


def headline(number: str, version: str = CURRENT) -> str:
    """The k name a claim is headlined at in a version."""
    return next(r.headline for r in WRITTEN[version] if r.claim == number)

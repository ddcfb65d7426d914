"""The written protocol of the claims (data only): for each claim of the paper the measure,
the threshold, and the k it is judged and headlined at, with the thresholds as named
constants (:data:`PROTOCOL`).

The measures and thresholds below were fixed on 2026-12-15, before this protocol's verdicts
were computed on any capture (see :data:`FIXED`); none is tuned to a verdict.
"""

from __future__ import annotations

from dataclasses import dataclass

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
#: Claim 4: the model's period matches the data's within this fraction.
PERIOD_TOLERANCE = 0.1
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

FIXED = ("2026-12-15, session 3: the measures and thresholds of this table were written and committed "
         "before any of them was computed on a capture; the defaults of the model (variance kept 0.95, "
         "rule 'gain' with tol 1%) date from session 1, before the paper's numbers were compared")


@dataclass(frozen=True)
class Rule:
    """One row of the written protocol."""

    claim: str
    paper: str
    measure: str
    threshold: str
    headline: str  # "paper_k" or "natural_k": where the paper states the claim
    once: bool = False  # judged once, not per k: the claim is about the natural k itself


PROTOCOL = (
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
HEADLINE = {r.claim: r.headline for r in PROTOCOL}
ONCE = {r.claim for r in PROTOCOL if r.once}


def statement(number: str) -> str:
    """What the paper says, as the protocol words it."""
    return next(r.paper for r in PROTOCOL if r.claim == number)

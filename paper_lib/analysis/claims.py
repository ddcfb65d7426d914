"""The paper's claims 1-7 as tests on fitted models, by one written protocol (:data:`PROTOCOL`).

Every claim is judged at the paper's k for the motion's kind (run 25, walk 30; Figure 10's
15 is shown for runs too) and at the natural k of our stated rule; a claim the paper states
for a particular model is headlined at that model's k. Each test returns a :class:`Claim`:
what was measured, the paper's number, ours, a verdict ("holds", "partly", "does not hold",
"not testable") and the key figures. :func:`across_seeds` turns the verdicts of several
k-means seeds into one, "unstable" when they differ.

The measures and thresholds below were fixed on 2026-12-15, before this protocol's verdicts
were computed on any capture (see :data:`FIXED`); none is tuned to a verdict. A claim that
needs what a model does not have (a periodic motion, a cycle, enough frames) is "not
testable" with the reason, never an error.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.stats import spearmanr

from .. import paper
from ..errors import PaperLibError, ParameterError
from ..method.markov import canonical_cycle
from .synthesis import body_height

HOLDS, PARTLY, FAILS, NOT_TESTABLE, UNSTABLE = "holds", "partly", "does not hold", "not testable", "unstable"
VERDICTS = (HOLDS, PARTLY, FAILS, UNSTABLE, NOT_TESTABLE)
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
         f"model/data period ratio for every k in (2k, 3k] up to k_max",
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


@dataclass(frozen=True)
class Claim:
    """One claim judged on one model at one k."""

    number: str
    statement: str
    paper: str
    ours: str
    verdict: str
    figures: dict = field(default_factory=dict)

    def __str__(self):
        lines = [f"Claim {self.number}: {self.statement}", f"  paper:   {self.paper}", f"  ours:    {self.ours}",
                 f"  verdict: {self.verdict}"]
        return "\n".join(lines + [f"    {k}: {v}" for k, v in self.figures.items()])


def _statement(number: str) -> str:
    return next(r.paper for r in PROTOCOL if r.claim == number)


def _verdict(*conditions) -> str:
    """Holds when every condition does, partly when some do."""
    return HOLDS if all(conditions) else PARTLY if any(conditions) else FAILS


def not_testable(number: str, reason: str) -> Claim:
    return Claim(number, _statement(number), "-", "-", NOT_TESTABLE, {"why not testable": reason})


NO_PERIOD = "the training motion shows no period"


def _missing(m, cycle: bool = True) -> str | None:
    """Why a period claim cannot be tested on model m (no period, or no cycle), or None."""
    if m.data_period_ is None:
        return NO_PERIOD
    return "the chain has no cycle" if cycle and not m.cycle_ else None


def _r(x, nd=3):
    return None if x is None or not np.isfinite(x) else float(np.round(x, nd))


# --- claim 1: the natural number of clusters ------------------------------------------------

def _slope(ks, costs, lo, hi) -> float:
    """Least-squares slope of log cost against log k over lo <= k <= hi."""
    sel = (ks >= lo) & (ks <= hi)
    return float(np.polyfit(np.log(ks[sel]), np.log(costs[sel]), 1)[0])


def elbow_strength(curve, window: float = ELBOW_WINDOW):
    """(ks, E): E(k) = the cost curve's log-log slope over [k / window, k] divided by its
    slope over [k, k x window]. A power law, cost ~ k^-a, has E = 1 at every k; an elbow,
    where further clusters stop paying, has E well above 1. Defined for every k whose
    windows fit in the curve and hold two points each."""
    ks, costs = np.asarray(curve.ks, dtype=float), np.asarray(curve.costs, dtype=float)
    out_k, out_e = [], []
    for k in ks:
        lo, hi = np.ceil(k / window), np.floor(k * window)
        if k < 4 or hi > ks[-1] or costs[ks == hi][0] <= 0 or k - lo < 1 or hi - k < 1:
            continue
        out_k.append(int(k))
        out_e.append(_slope(ks, costs, lo, k) / _slope(ks, costs, k, hi))
    return np.array(out_k), np.array(out_e)


def calibration(curve, k: int):
    """The tolerances (as fractions of cost(1)) for which the gain rule gives natural k = ``k``:
    (low, high], or None when no tolerance does (a later cluster buys more than the k-th)."""
    gains = -np.diff(curve.costs) / curve.costs[0]  # gains[i]: what cluster ks[i] + 1 buys
    i = int(np.flatnonzero(curve.ks == k)[0]) if k in curve.ks else None
    if i is None or i == 0 or i >= len(gains):
        return None
    high, low = gains[i - 1], gains[i:].max()
    return (float(low), float(high)) if high > low else None


def natural_k_of(model, kind: str) -> Claim:
    """Claim 1a on one model (see :data:`PROTOCOL`)."""
    target = paper.NATURAL_K[kind]
    ks, e = elbow_strength(model.cost_curve_)
    if not len(ks):
        return not_testable("1a", f"the cost curve (k = 1..{model.cost_curve_.ks[-1]}) is too short for the elbow "
                                  f"windows")
    best = int(ks[np.argmax(e)])
    elbow = bool(e.max() >= ELBOW_RATIO)
    near = abs(best - target) <= K_TOLERANCE * target
    verdict = (HOLDS if near else FAILS) if elbow else PARTLY
    cal = calibration(model.cost_curve_, target)
    at = {int(k): _r(v, 2) for k, v in zip(ks, e) if k in (target, model.cost_curve_.natural_k)}
    return Claim("1a", _statement("1a"), str(target),
                 f"largest elbow strength {e.max():.2f} at k = {best} (an elbow needs {ELBOW_RATIO:g}); our rule "
                 f"('{model.cost_curve_.rule}', tol {model.cost_curve_.tol:.0%}) gives k = "
                 f"{model.cost_curve_.natural_k}", verdict,
                 {"largest elbow strength": _r(e.max(), 2), "at k": best, "elbow strength at": at,
                  f"tolerance giving k = {target}": None if cal is None else [_r(c, 5) for c in cal],
                  "natural k (our rule)": int(model.cost_curve_.natural_k)})


def walk_needs_more(walk_k: dict, run_k: dict) -> Claim:
    """Claim 1b across trials: ``walk_k`` and ``run_k`` map trial to natural k."""
    if not walk_k or not run_k:
        return not_testable("1b", "needs at least one walk and one run")
    every = min(walk_k.values()) > max(run_k.values())
    mean = np.mean(list(walk_k.values())) > np.mean(list(run_k.values()))
    verdict = HOLDS if every else PARTLY if mean else FAILS
    return Claim("1b", _statement("1b"), "walk 30 > run 25",
                 f"walks {sorted(walk_k.values())}, runs {sorted(run_k.values())}", verdict,
                 {"walks": walk_k, "runs": run_k})


# --- claim 2: diagonal dominance ----------------------------------------------------------

def self_transitions(m) -> np.ndarray:
    """p_ii of the states that are occupied and left at least once (a dead end's p_ii = 1
    is a convention, not a measurement)."""
    states = [s for s in np.flatnonzero(m.chain_.occupancy_ > 0) if s not in m.chain_.dead_ends_]
    return np.diag(m.chain_.transitions_)[states]


def dominance(model) -> Claim:
    """Claim 2a on one model."""
    d = self_transitions(model)
    if not len(d):
        return not_testable("2a", "no state is ever left")
    verdict = HOLDS if d.min() > DOMINANT else PARTLY if d.mean() > DOMINANT else FAILS
    return Claim("2a", _statement("2a"), "strong diagonal",
                 f"mean p_ii {d.mean():.3f}, min {d.min():.3f} (k = {model.n_clusters_})", verdict,
                 {"mean p_ii": _r(d.mean()), "min p_ii": _r(d.min()),
                  "mean frames per visit 1/(1-p_ii)": _r(np.mean(1 / (1 - d)), 2),
                  "dead ends (left out)": [int(s) for s in model.chain_.dead_ends_]})


def walk_darker(walks: dict, runs: dict) -> Claim:
    """Claim 2b across trials: ``walks``/``runs`` map trial to its mean p_ii (see :func:`dominance`)."""
    if not walks or not runs:
        return not_testable("2b", "needs at least one walk and one run")
    pairs = [walks[w] > runs[r] for w in walks for r in runs]
    verdict = HOLDS if all(pairs) else PARTLY if np.mean(pairs) > 0.5 else FAILS
    return Claim("2b", _statement("2b"), "darker for the walk",
                 f"walk higher in {sum(pairs)} of {len(pairs)} (walk, run) pairs", verdict,
                 {"mean p_ii, walks": walks, "mean p_ii, runs": runs})


# --- claim 3: self-starting ---------------------------------------------------------------

@dataclass(frozen=True)
class ChainCycle:
    """One cycle of the argmax (j != i) graph and the starts whose paths end on it."""

    states: tuple[int, ...]
    starts: tuple[int, ...]
    period_frames: float
    period_ratio: float  # to the data period (NaN without one)

    @property
    def covers_stride(self) -> bool:
        return bool(np.isfinite(self.period_ratio) and self.period_ratio >= STRIDE_FRACTION)


def chain_cycles(model) -> tuple[ChainCycle, ...]:
    """Every cycle the first-order chain's argmax paths end on, most starts first (ties: the
    longer), so that for an order-1 model the first is the one it plays (``cycle_``)."""
    data = model.data_period_.frames if model.data_period_ is not None else float("nan")
    out = [ChainCycle(c, tuple(sorted(s)), model.chain_.cycle_period(c), model.chain_.cycle_period(c) / data)
           for c, s in model.chain_.cycles().items()]
    return tuple(sorted(out, key=lambda c: (-len(c.starts), -len(c.states), c.states)))  # the played one first


def startup_states(walk, majority=0.5) -> tuple[int, ...]:
    """Clusters off the cycle most of whose frames (> ``majority``) come before gait onset."""
    onset = walk.gait_onset()
    first = walk.sequence_labels()[0]
    states = []
    for s in range(walk.n_clusters_):
        frames = np.flatnonzero(first == s)
        if s not in walk.cycle_ and len(frames) and np.mean(frames < onset) > majority:
            states.append(s)
    return tuple(states)


def self_starting(model) -> Claim:
    """Claim 3 on one model (see :data:`PROTOCOL`)."""
    if model.data_period_ is None:
        return not_testable("3", NO_PERIOD + " (a whole stride is measured against it)")
    paths = model.chain_.paths()
    cycles = chain_cycles(model)
    no_dead_end = all(p.cycle for p in paths)
    stride = {c.states for c in cycles if c.covers_stride}
    starts = startup_states(model)
    steps = {}
    for s in starts:
        p = model.chain_.highest_probability_path(s)
        steps[s] = len(p.transient) if canonical_cycle(p.cycle) in stride else None
    quick = all(n is not None and n <= QUICKLY for n in steps.values())
    verdict = _verdict(no_dead_end, bool(stride), quick)
    return Claim("3", _statement("3"), "self-starting; quickly onto the circular region",
                 f"{len(cycles)} cycle(s), {len(stride)} covering a stride; "
                 f"{sum(bool(p.cycle) for p in paths)}/{len(paths)} starts reach a cycle; start-up clusters "
                 f"{list(starts)} need {[steps[s] for s in starts]} transitions (None: never reach a stride)",
                 verdict,
                 {"cycles": [{"states": list(map(int, c.states)), "starts": list(map(int, c.starts)),
                              "period_ratio": _r(c.period_ratio), "covers_stride": c.covers_stride} for c in cycles],
                  "start-up clusters": [int(s) for s in starts],
                  "dead ends": [int(s) for s in model.chain_.dead_ends_]})


# --- claims 4 and 5: one sweep over k -------------------------------------------------------

def key_frame_spacing(model) -> float:
    """Coefficient of variation of the distances between consecutive key frames on the cycle
    (NaN without a cycle of two or more states)."""
    if len(model.cycle_) < 2:
        return float("nan")
    K = model.key_frames()
    d = np.linalg.norm(np.roll(K, -1, axis=0) - K, axis=1)
    return float(d.std() / d.mean())


@dataclass(frozen=True)
class KSweep:
    """A model refitted at every k: its period error, cycle length and key-frame spacing."""

    ks: np.ndarray
    period_error: np.ndarray  # NaN where the chain has no cycle (or the motion no period)
    spacing_cv: np.ndarray
    cycle_length: np.ndarray

    @property
    def period_ratio(self) -> np.ndarray:
        """Model period / data period."""
        return 1 + self.period_error


def sweep_range(model) -> range:
    """k = 2..k_max of the model's cost curve (fewer when the motion has fewer frames)."""
    return range(2, min(int(model.cost_curve_.ks[-1]), model.training_.n_frames - 1) + 1)


def k_sweep(model, ks=None, keep=()) -> tuple[KSweep, dict]:
    """The model refitted at every k of ``ks`` (default :func:`sweep_range`): the sweep, and
    the refitted models at the k listed in ``keep``."""
    ks = list(sweep_range(model) if ks is None else ks)
    error, cv, length, kept = [], [], [], {}
    for k in ks:
        m = model if k == model.n_clusters_ else model.with_clusters(k)
        error.append(m.period_error() if m.cycle_ else float("nan"))
        cv.append(key_frame_spacing(m))
        length.append(len(m.cycle_))
        if k in keep:
            kept[k] = m
    return KSweep(np.array(ks), np.array(error, dtype=float), np.array(cv), np.array(length)), kept


def k_enter(sweep: KSweep, tolerance: float = PERIOD_TOLERANCE):
    """The smallest k from which the period stays within ``tolerance`` to the sweep's end
    (a k without a cycle breaks it); None when the last k is out."""
    ok = np.abs(sweep.period_error) <= tolerance  # NaN compares False
    if not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return int(sweep.ks[bad[-1] + 1]) if len(bad) else int(sweep.ks[0])


def period_at(model, sweep: KSweep, k: int) -> Claim:
    """Claim 4 at k (see :data:`PROTOCOL`)."""
    if _missing(model, cycle=False):
        return not_testable("4", _missing(model, cycle=False))
    if k not in sweep.ks:
        return not_testable("4", f"k = {k} is outside the sweep (k = {sweep.ks[0]}..{sweep.ks[-1]})")
    e = sweep.period_error[sweep.ks == k][0]
    if not np.isfinite(e):
        return not_testable("4", f"the chain at k = {k} has no cycle")
    within = abs(e) <= PERIOD_TOLERANCE
    enter = k_enter(sweep)
    singled = enter is not None and abs(enter - k) <= K_TOLERANCE * k
    verdict = (HOLDS if singled else PARTLY) if within else FAILS
    stays = (f"within {PERIOD_TOLERANCE:.0%} from k = {enter} on" if enter is not None else
             f"not within {PERIOD_TOLERANCE:.0%} at the sweep's end (k = {sweep.ks[-1]})")
    return Claim("4", _statement("4"), "equal", f"period error {e:+.1%} at k = {k}; {stays}", verdict,
                 {"period error": _r(e), "k_enter": enter, "data period (frames)": int(model.data_period_.frames)})


def uneven_spacing(model, sweep: KSweep, k: int) -> Claim:
    """Claim 5a above k (see :data:`PROTOCOL`)."""
    if _missing(model, cycle=False):
        return not_testable("5a", _missing(model, cycle=False))
    sel = (sweep.ks > k) & np.isfinite(sweep.spacing_cv)
    if sel.sum() < SPACING_MIN_K:
        return not_testable("5a", f"{sel.sum()} k above {k} with a cycle in the sweep (k <= {sweep.ks[-1]}); "
                                  f"needs {SPACING_MIN_K}")
    res = spearmanr(sweep.ks[sel], sweep.spacing_cv[sel], alternative="greater")
    rho, p = float(res.statistic), float(res.pvalue)
    verdict = HOLDS if rho > 0 and p < SPACING_P else FAILS
    return Claim("5a", _statement("5a"), "jerky above the natural k",
                 f"Spearman rho {rho:+.2f} (p = {p:.2f}) over k = {sweep.ks[sel][0]}..{sweep.ks[sel][-1]}", verdict,
                 {"rho": _r(rho, 2), "p": _r(p, 3), "k": sweep.ks[sel].tolist(),
                  "spacing CV": [_r(c, 2) for c in sweep.spacing_cv[sel]]})


def period_multiples(model, sweep: KSweep, k: int) -> Claim:
    """Claim 5b above 2k (see :data:`PROTOCOL`)."""
    if _missing(model, cycle=False):
        return not_testable("5b", _missing(model, cycle=False))
    factor = paper.MULTIPLE_PERIOD_FACTOR
    sel = (sweep.ks > factor * k) & (sweep.ks <= (factor + 1) * k)
    if not sel.any():
        return not_testable("5b", f"needs k in ({factor * k}, {(factor + 1) * k}]; the sweep ends at k = "
                                  f"{sweep.ks[-1]}")
    r = sweep.period_ratio[sel]
    n = np.round(r)
    multiple = np.isfinite(r) & (n >= 2) & (np.abs(r / np.maximum(n, 1) - 1) <= MULTIPLE_TOLERANCE)
    verdict = HOLDS if multiple.any() else FAILS
    finite = r[np.isfinite(r)]
    return Claim("5b", _statement("5b"), "multiples of the period above 2x",
                 f"period ratio {finite.min() if len(finite) else float('nan'):.2f}-"
                 f"{finite.max() if len(finite) else float('nan'):.2f} over k = {sweep.ks[sel][0]}..{sweep.ks[sel][-1]}; "
                 f"{int(multiple.sum())} multiple(s)", verdict,
                 {"k": sweep.ks[sel].tolist(), "period ratio": [_r(x, 2) for x in r]})


# --- claim 6: the walk's cycle --------------------------------------------------------------

def walk_cycle(walk) -> Claim:
    """Claim 6 on one model (see :data:`PROTOCOL`)."""
    k, n_cycle = walk.n_clusters_, len(walk.cycle_)
    if not n_cycle:
        return not_testable("6", "the chain has no cycle")
    off = [s for s in range(k) if s not in walk.cycle_]
    starts = startup_states(walk)
    most = len(off) > 0 and len(starts) > len(off) / 2
    share = n_cycle / k
    verdict = _verdict(most, CYCLE_SHARE[0] <= share <= CYCLE_SHARE[1])
    return Claim("6", _statement("6"), f"{paper.WALK_CYCLE_STATES} of {paper.WALK_CLUSTERS} on the cycle",
                 f"{n_cycle} of {k} on the cycle; {len(starts)} of the {len(off)} others are start-up", verdict,
                 {"on the cycle": n_cycle, "clusters": k, "off-cycle": off, "start-up": list(starts)})


# --- claim 7: interpolation and projection ---------------------------------------------------

def _steady_phases(model):
    """(frame indices into the training matrix, their phase in [0, 1)) of every frame from
    each sequence's gait onset on, phase 0 at the onset, one data period per stride."""
    P = model.data_period_.frames
    idx, phase, start = [], [], 0
    for s, n in enumerate(model.training_.lengths):
        onset = min(model.gait_onset(s), n - 1)
        f = np.arange(onset, n)
        idx.append(start + f)
        phase.append(((f - onset) % P) / P)
        start += n
    return np.concatenate(idx), np.concatenate(phase)


def phase_matched_error(model, *played) -> list[float]:
    """For each played cycle B (rows at times 0..len(B)-1): the mean joint distance from the
    mean captured stride at the same phase, as a fraction of body height. The played cycle's
    phase is set by its key frames: the circular mean, over the key frames, of (mean phase of
    the cluster's captured frames - the key frame's time in the cycle); one stride and one phase
    for every B given (with and without projection, say)."""
    P = model.data_period_.frames
    idx, phase = _steady_phases(model)
    labels = model.labels_[idx]
    knots = np.concatenate([[0.0], np.cumsum(model.cycle_dwell_times())])[:-1] / model.cycle_period_frames_
    shifts = [np.angle(np.mean(np.exp(2j * np.pi * phase[labels == s]))) / (2 * np.pi) - t
              for s, t in zip(model.cycle_, knots) if np.any(labels == s)]
    offset = np.angle(np.mean(np.exp(2j * np.pi * np.array(shifts)))) / (2 * np.pi)
    real = model.training_.to_poses(model.training_.X[idx])
    bins = np.round(phase * P).astype(int) % P
    stride = np.stack([real[bins == b].mean(axis=0) if np.any(bins == b) else np.full(real.shape[1:], np.nan)
                       for b in range(P)])
    errors = []
    for B in played:
        t = np.arange(len(B)) / model.cycle_period_frames_
        at = np.round(((offset + t) % 1.0) * P).astype(int) % P
        d = np.linalg.norm(model.poses(B) - stride[at], axis=2).mean(axis=1)
        errors.append(float(np.nanmean(d) / body_height(model)))
    return errors


def projection(model) -> Claim:
    """Claim 7 on one model (see :data:`PROTOCOL`)."""
    if _missing(model):
        return not_testable("7", _missing(model))
    raw = model.synthesize(project=False)
    projected = model.csspdm_.closest_allowable(raw)[0]
    bone = [float(model.bone_length_error(model.poses(b)).mean()) for b in (raw, projected)]
    joint = phase_matched_error(model, raw, projected)
    falls = [after <= (1 - REDUCTION) * before for before, after in (bone, joint)]
    verdict = _verdict(*falls)
    return Claim("7", _statement("7"), "slight deformities, reduced by projection",
                 f"joint error vs the captured stride {joint[0]:.2%} -> {joint[1]:.2%} of height; bone-length "
                 f"error {bone[0]:.2%} -> {bone[1]:.2%}", verdict,
                 {"joint error (fraction of height)": [_r(j, 5) for j in joint],
                  "bone-length error": [_r(b, 5) for b in bone],
                  "patch_variance_kept": model.patch_variance_kept})


# --- every claim on one model, at several k ---------------------------------------------------

def judged_k(model, kind: str) -> dict:
    """The k each claim is judged at: the paper's for the kind, our natural k, and for a run
    Figure 10's 15."""
    if kind not in KINDS:
        raise ParameterError(f"kind must be one of {', '.join(KINDS)}; got {kind!r}")
    ks = {"paper_k": paper.NATURAL_K[kind], "natural_k": int(model.cost_curve_.natural_k)}
    if kind == "run":
        ks["figure_10_k"] = paper.RUN_K_FIG10
    return ks


def _guarded(number, fn) -> Claim:
    """A claim, or "not testable" with the reason when the model lacks what it needs."""
    try:
        return fn()
    except PaperLibError as exc:
        return not_testable(number, str(exc))


@dataclass(frozen=True)
class Judgement:
    """Every claim on one model (one seed): ``claims[claim][k name]`` is a :class:`Claim`,
    ``k`` the k each name stands for, ``sweep`` the model refitted at every k (claims 4 and
    5), ``elbow`` the cost curve's elbow strength (ks, E) (claim 1a), ``warnings`` the model's
    own diagnostics."""

    k: dict
    claims: dict
    sweep: KSweep
    elbow: tuple
    warnings: tuple = ()


def judge(model, kind: str) -> Judgement:
    """Claims 1a and 2a-7 on one fitted model (one seed), at every k of :func:`judged_k`. One
    sweep over k serves claims 4 and 5."""
    ks = judged_k(model, kind)
    sweep, at = k_sweep(model, keep=set(ks.values()))

    def model_at(k):
        if k not in at:
            raise ParameterError(f"k = {k} is outside the sweep (k = {sweep.ks[0]}..{sweep.ks[-1]}: k_max and the "
                                 f"{model.training_.n_frames} frames allow no more)")
        return at[k]

    per_k = {
        "2a": lambda k: dominance(model_at(k)),
        "3": lambda k: self_starting(model_at(k)),
        "4": lambda k: period_at(model, sweep, k),
        "5a": lambda k: uneven_spacing(model, sweep, k),
        "5b": lambda k: period_multiples(model, sweep, k),
        "6": lambda k: walk_cycle(model_at(k)) if kind == "walk" else not_testable(
            "6", "the paper states it for the walk"),
        "7": lambda k: projection(model_at(k)),
    }
    once = _guarded("1a", lambda: natural_k_of(model, kind))
    out = {"1a": {name: once for name in ks}}
    for number, test in per_k.items():
        out[number] = {name: _guarded(number, lambda k=k, t=test: t(k)) for name, k in ks.items()}
    return Judgement(ks, out, sweep, elbow_strength(model.cost_curve_), tuple(model.warnings()))


def _fit_and_judge(motions, kind, params, seed) -> Judgement:
    from ..method import MotionModel

    return judge(MotionModel(**{**params, "random_state": seed, "n_jobs": 1}).fit(motions), kind)


def judge_seeds(sets, seeds=SEEDS, n_jobs=None, **params) -> list[list[Judgement]]:
    """:func:`judge` on one model per (motions, kind) of ``sets`` and per k-means seed
    (``MotionModel(**params)`` otherwise): one list of judgements per set, in seed order.
    The fits run side by side in ``n_jobs`` processes (None: one per core)."""
    from joblib import Parallel, delayed

    from ..method.clustering import available_cores

    sets, seeds = list(sets), list(seeds)
    if not seeds:
        raise ParameterError("seeds must name at least one seed")
    tasks = [(motions, kind, s) for motions, kind in sets for s in seeds]
    jobs = min(n_jobs or available_cores(), len(tasks))
    done = Parallel(n_jobs=jobs)(delayed(_fit_and_judge)(m, kind, params, s) for m, kind, s in tasks)
    return [done[i * len(seeds):(i + 1) * len(seeds)] for i in range(len(sets))]


def across_seeds(judged: list[Judgement]) -> dict:
    """One verdict per claim and k name from several seeds' judgements: the common verdict, or
    "unstable" when the seeds disagree. {claim: {k name: (verdict, per-seed verdicts)}}."""
    out = {}
    for number, by_k in judged[0].claims.items():
        out[number] = {}
        for name in by_k:
            each = [j.claims[number][name].verdict for j in judged]
            out[number][name] = (each[0] if len(set(each)) == 1 else UNSTABLE, each)
    return out


def summary(judged: list[Judgement]) -> list[dict]:
    """Plain-JSON claims of several seeds: one object per claim (claim 5's halves apart) with
    ``id`` ("5a"), ``number`` (5), ``part``, ``statement``, ``headline`` (the k name the paper
    states it at), ``verdicts`` and ``per_seed`` keyed by k name, and ``figures`` (the first
    seed's numbers, or the reason the claim is not testable)."""
    stable = across_seeds(judged)
    rows = []
    for number, by_k in judged[0].claims.items():
        rows.append({"id": number, "number": int(number[0]), "part": number[1:] or None,
                     "statement": _statement(number), "headline": HEADLINE[number],
                     "verdicts": {name: v for name, (v, _) in stable[number].items()},
                     "per_seed": {name: each for name, (_, each) in stable[number].items()},
                     "figures": {name: c.ours if c.verdict != NOT_TESTABLE else c.figures["why not testable"]
                                 for name, c in by_k.items()}})
    return rows

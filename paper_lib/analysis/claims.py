"""The paper's claims 1-7 as tests on fitted models (see ../shared/paper/READING.md).

Each function returns a :class:`Claim`: what was tested, the paper's number, ours, a
verdict ("holds", "partly", "does not hold") and the evidence. The thresholds that turn
numbers into verdicts are parameters with the defaults stated in each docstring. A claim
that needs what a model does not have (a periodic motion, a cycle) is "not testable", with
the reason in its evidence, never an error.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .. import paper
from ..errors import PaperLibError, ParameterError

HOLDS, PARTLY, FAILS, NOT_TESTABLE = "holds", "partly", "does not hold", "not testable"


@dataclass(frozen=True)
class Claim:
    number: int
    statement: str
    test: str
    paper: str
    ours: str
    verdict: str
    evidence: dict

    def __str__(self):
        lines = [f"Claim {self.number}: {self.statement}", f"  test:    {self.test}",
                 f"  paper:   {self.paper}", f"  ours:    {self.ours}", f"  verdict: {self.verdict}"]
        lines += [f"    {k}: {v}" for k, v in self.evidence.items()]
        return "\n".join(lines)


def _verdict(*conditions) -> str:
    """Holds when every condition does, partly when some do."""
    return HOLDS if all(conditions) else PARTLY if any(conditions) else FAILS


def _not_testable(number, statement, paper, reason) -> Claim:
    return Claim(number, statement, "-", paper, "-", NOT_TESTABLE, {"why not testable": reason})


NO_PERIOD = "the training motion shows no period"


def _missing(m, cycle: bool = True) -> str | None:
    """Why a period claim cannot be tested on model m (no period, or no cycle), or None."""
    if m.data_period_ is None:
        return NO_PERIOD
    return "the chain has no cycle" if cycle and not m.cycle_ else None


def _r(x, nd=3):
    return float(np.round(x, nd))


def natural_k(run, walk, paper_k=(paper.NATURAL_K["run"], paper.NATURAL_K["walk"]), tolerance=0.2) -> Claim:
    """Claim 1. Holds when both natural k are within ``tolerance`` (20%) of the paper's and
    the walk's is larger; partly when only the ordering holds."""
    kr, kw = run.cost_curve_.natural_k, walk.cost_curve_.natural_k
    close = all(abs(o - p) <= tolerance * p for o, p in ((kr, paper_k[0]), (kw, paper_k[1])))
    verdict = _verdict(close, kw > kr)
    gain = lambda m, k: _r((m.cost_curve_.costs[k - 1] - m.cost_curve_.costs[k]) / m.cost_curve_.costs[0], 5)
    return Claim(1, "natural number of clusters: run 25, walk 30 (walk more, for its start-up)",
                 f"cost-curve rule '{run.cost_curve_.rule}', tol {run.cost_curve_.tol:.0%} of cost(1)",
                 f"run {paper_k[0]}, walk {paper_k[1]}", f"run {kr}, walk {kw}", verdict,
                 {"gain of cluster k+1 at the paper's k (fraction of cost(1))":
                      f"run {gain(run, paper_k[0])}, walk {gain(walk, paper_k[1])}",
                  "cost(paper's k) / cost(1)":
                      f"run {_r(run.cost_curve_.cost_at(paper_k[0]) / run.cost_curve_.costs[0], 4)}, "
                      f"walk {_r(walk.cost_curve_.cost_at(paper_k[1]) / walk.cost_curve_.costs[0], 4)}"})


def _self_stats(m):
    """Self-transition probabilities of the states that are occupied and left at least once
    (a dead end's p_ii = 1 is a convention, not a measurement)."""
    states = [s for s in np.flatnonzero(m.chain_.occupancy_ > 0) if s not in m.chain_.dead_ends_]
    d = np.diag(m.chain_.transitions_)[states]
    return d, float(np.mean(d))


def diagonal_dominance(run, walk) -> Claim:
    """Claim 2. Holds when every occupied state of both chains has p_ii > 1/2 (so p_ii
    exceeds the rest of its row) and the walk's mean p_ii exceeds the run's."""
    (dr, mr), (dw, mw) = _self_stats(run), _self_stats(walk)
    dominant = bool(dr.min() > 0.5 and dw.min() > 0.5)
    walk_higher = mw > mr
    verdict = _verdict(dominant, walk_higher)
    return Claim(2, "both matrices diagonal-dominant; the walk's self-transitions higher than the run's",
                 "p_ii over occupied states that are left at least once, at each model's k",
                 "strong diagonal, darker for the walk",
                 f"mean p_ii run {mr:.3f} (k={run.n_clusters_}), walk {mw:.3f} (k={walk.n_clusters_})",
                 verdict, {"min p_ii": f"run {dr.min():.3f}, walk {dw.min():.3f}",
                           "mean frames per visit 1/(1-p_ii)":
                               f"run {np.mean(1 / (1 - dr)):.2f}, walk {np.mean(1 / (1 - dw)):.2f}",
                           "dead ends (left out)": f"run {list(run.chain_.dead_ends_)}, walk {list(walk.chain_.dead_ends_)}"})


def startup_states(walk, majority=0.5, onset=None) -> tuple[int, ...]:
    """Clusters off the cycle most of whose frames (> ``majority``) come before gait onset."""
    onset = walk.gait_onset() if onset is None else onset
    first = walk.sequence_labels()[0]
    states = []
    for s in range(walk.n_clusters_):
        frames = np.flatnonzero(first == s)
        if s not in walk.cycle_ and len(frames) and np.mean(frames < onset) > majority:
            states.append(s)
    return tuple(states)


def self_starting(walk, quickly=3) -> Claim:
    """Claim 3. Holds when every start reaches a cycle (none a dead end) and every
    start-up state (if the motion has any) reaches the dominant cycle within ``quickly`` (3)
    transitions."""
    paths = walk.chain_.paths()
    reach_cycle = sum(bool(p.cycle) for p in paths)
    on_dominant = sum(set(p.cycle) == set(walk.cycle_) for p in paths)
    onset = walk.gait_onset()
    starts = startup_states(walk, onset=onset)
    from_start = {s: walk.chain_.highest_probability_path(s) for s in starts}
    steps = {s: len(p.transient) for s, p in from_start.items()}
    dwell = walk.chain_.dwell_times()
    frames = [float(dwell[list(p.transient)].sum()) for p in from_start.values()]
    elsewhere = [s for s, p in from_start.items() if set(p.cycle) != set(walk.cycle_)]
    # A motion already in its gait at the first frame (a run) has no start-up to be quick from.
    fast = not starts or (not elsewhere and max(steps.values()) <= quickly)
    verdict = HOLDS if reach_cycle == len(paths) and fast else PARTLY if reach_cycle == len(paths) else FAILS
    return Claim(3, "from any start the argmax (j != i) path reaches a cycle; from the walk's start-up quickly",
                 f"paths from every occupied state; start-up = off-cycle clusters mostly before gait onset "
                 f"(frame {onset})",
                 "self-starting; quickly onto the circular region",
                 f"{reach_cycle}/{len(paths)} starts reach a cycle, {on_dominant}/{len(paths)} the dominant one; "
                 f"start-up states {list(starts)} need {list(steps.values())} transitions",
                 verdict, {"expected frames before the dominant cycle, per start-up state": [_r(f, 1) for f in frames],
                           "start-up states on another cycle": elsewhere,
                           "cycle": list(walk.cycle_), "dead ends": list(walk.chain_.dead_ends_)})


def period(models: dict, tolerance=0.1) -> Claim:
    """Claim 4. Holds when at the natural k every model's cycle period is within
    ``tolerance`` (10%) of the data's period; partly when some are. Models whose motion has
    no period (or whose chain has no cycle) are left out as not testable."""
    statement = "with the natural k the cycle's period equals the training motion's period"
    rows, ok = {}, []
    for label, m in models.items():
        if _missing(m):
            rows[label] = f"not testable: {_missing(m)}"
            continue
        twice = m.with_clusters(2 * m.n_clusters_)
        ok.append(abs(m.period_error()) <= tolerance)
        rows[label] = (f"data {m.data_period_.frames} fr; model at k={m.n_clusters_}: "
                       f"{m.cycle_period_frames_:.1f} fr ({m.period_error():+.1%}); at 2k={twice.n_clusters_}: "
                       f"{twice.cycle_period_frames_:.1f} fr ({twice.period_error():+.1%})")
    if not ok:
        return _not_testable(4, statement, "equal", "; ".join(f"{k}: {v}" for k, v in rows.items()))
    verdict = _verdict(*ok)
    return Claim(4, statement,
                 f"sum of 1/(1-p_ii) on the cycle vs autocorrelation period of b(t); within {tolerance:.0%}",
                 "equal", f"{sum(ok)}/{len(ok)} models within {tolerance:.0%}", verdict, rows)


def key_frame_spacing(model) -> float:
    """Coefficient of variation of the distances between consecutive key frames on the cycle
    (NaN without a cycle of two or more states)."""
    if len(model.cycle_) < 2:
        return float("nan")
    K = model.key_frames()
    d = np.linalg.norm(np.roll(K, -1, axis=0) - K, axis=1)
    return float(d.std() / d.mean())


def too_many_clusters(model, ks=None) -> Claim:
    """Claim 5. Sweeps k from 5 to 3x the natural k. Holds when the key-frame spacing gets
    more unequal as k grows (Spearman rho > 0) and some k > 2x natural gives a cycle of
    1.5x the data period or more; partly when one of the two is seen."""
    from scipy.stats import spearmanr

    statement = "too many clusters: unequal key-frame spacing (jerky); above 2x natural k, multiples of the period"
    if _missing(model, cycle=False):
        return _not_testable(5, statement, "jerky above the natural k; multiples of the period above 2x", NO_PERIOD)
    k0 = model.n_clusters_
    ks = list(ks or range(5, 3 * k0 + 1))
    fits = [model.with_clusters(k) for k in ks]
    cv = np.array([key_frame_spacing(f) for f in fits])
    ratio = 1 + np.array([f.period_error() for f in fits])
    has = np.isfinite(cv)
    rho = float(spearmanr(np.array(ks)[has], cv[has]).statistic)
    beyond = (np.array(ks) > paper.MULTIPLE_PERIOD_FACTOR * k0) & np.isfinite(ratio)
    multiple = bool(np.any(ratio[beyond] >= 1.5))
    verdict = _verdict(rho > 0, multiple)
    return Claim(5, statement,
                 f"k = {ks[0]}..{ks[-1]}: spacing CV of key frames, cycle period / data period",
                 "jerky above the natural k; multiples of the period above 2x",
                 f"spacing CV vs k: Spearman rho {rho:+.2f}; max period ratio above 2k: "
                 f"{ratio[beyond].max() if beyond.any() else float('nan'):.2f}",
                 verdict, {"k without a cycle": [k for k, c in zip(ks, has) if not c], "k": ks, "spacing CV": [_r(c, 2) for c in cv], "period ratio": [_r(r, 2) for r in ratio]})


def walk_cycle(walk, paper_counts=(paper.WALK_CYCLE_STATES, paper.WALK_CLUSTERS), share=(0.5, 0.75)) -> Claim:
    """Claim 6. Holds when most (> half) of the off-cycle clusters are start-up clusters
    and the cycle holds a ``share`` (50-75%) of the clusters, as 19 of 30 (63%) does."""
    k, n_cycle = walk.n_clusters_, len(walk.cycle_)
    off = [s for s in range(k) if s not in walk.cycle_]
    starts = startup_states(walk)
    on_cycle = n_cycle / k
    most = len(off) > 0 and len(starts) > len(off) / 2
    verdict = _verdict(most, share[0] <= on_cycle <= share[1])
    return Claim(6, "walk: 19 of the 30 clusters lie on the cycle; most of the other 11 model the start-up",
                 "cycle length; off-cycle clusters whose frames are mostly before gait onset",
                 f"{paper_counts[0]} of {paper_counts[1]} on the cycle", f"{n_cycle} of {k} on the cycle; "
                 f"{len(starts)} of the {len(off)} others are start-up", verdict,
                 {"off-cycle": off, "start-up": list(starts)})


def projection_reduces_deformity(model) -> Claim:
    """Claim 7. Plays the cycle (key frames linearly interpolated at the model's timing) and
    measures bone-length error and distance to the nearest patch before and after projecting
    each frame to the closest allowable shape. Holds when both fall; partly when one does.
    Not testable without a cycle to play back (or a periodic motion)."""
    statement = "interpolated frames deviate from the model; projection into the constrained space reduces it"
    if _missing(model):
        return _not_testable(7, statement, "slight deformities, reduced by projection", _missing(model))
    raw = model.synthesize(project=False)
    projected = model.csspdm_.closest_allowable(raw)[0]
    before, after = model.deformity(raw), model.deformity(projected)
    keys = float(model.bone_length_error(model.poses(model.key_frames())).mean())
    train = float(model.bone_length_error(model.poses(model.reduced_)).mean())
    falls = [after[k] < before[k] for k in before]
    verdict = _verdict(*falls)
    return Claim(7, statement,
                 f"{len(raw)} interpolated frames of one cycle, before and after projection",
                 "slight deformities, reduced by projection",
                 f"bone-length error {before['bone_length_error']:.4f} -> {after['bone_length_error']:.4f}; "
                 f"distance to model {before['distance_to_model']:.3f} -> {after['distance_to_model']:.3f}",
                 verdict, {"bone-length error of the key frames": f"{keys:.4f}",
                           "bone-length error of the training frames in the PDM": f"{train:.4f}"})


# --- every claim on one model, at the paper's k and at the natural k (the `claims` command) ----

KINDS = ("run", "walk")


def diagonal_dominance_of(model) -> Claim:
    """Claim 2 on one model (the walk-against-run half needs both). Holds when every occupied
    state that is left has p_ii > 1/2; partly when their mean does."""
    d, mean = _self_stats(model)
    verdict = HOLDS if d.min() > 0.5 else PARTLY if mean > 0.5 else FAILS
    return Claim(2, "the transition matrix is diagonal-dominant", "p_ii over occupied states that are left",
                 "strong diagonal", f"mean p_ii {mean:.3f}, min {d.min():.3f} (k={model.n_clusters_})", verdict,
                 {"dead ends (left out)": list(model.chain_.dead_ends_)})


def natural_k_of(model, kind: str, tolerance=0.2) -> Claim:
    """Claim 1 on one model: its natural k within ``tolerance`` (20%) of the paper's for its kind."""
    k, p = model.cost_curve_.natural_k, paper.NATURAL_K[kind]
    verdict = HOLDS if abs(k - p) <= tolerance * p else FAILS
    return Claim(1, f"natural number of clusters of the {kind}: {p}", f"rule '{model.cost_curve_.rule}', "
                 f"tol {model.cost_curve_.tol:.0%} of cost(1); within {tolerance:.0%}", str(p), str(k), verdict, {})


def _guarded(number, statement, fn) -> Claim:
    """A claim, or "not testable" with the reason when the model lacks what it needs."""
    try:
        return fn()
    except PaperLibError as exc:
        return _not_testable(number, statement, "-", str(exc))


def at_both_k(model, kind: str) -> list[dict]:
    """Claims 1-7 on one fitted model of a run or a walk, each judged at the paper's k for that
    kind and at the model's natural k: one dict per claim with ``number``, ``statement``,
    ``verdicts`` and ``figures`` (the key numbers) keyed "paper_k" and "natural_k"."""
    if kind not in KINDS:
        raise ParameterError(f"kind must be one of {', '.join(KINDS)}; got {kind!r}")
    natural, paper_k = model.cost_curve_.natural_k, paper.NATURAL_K[kind]
    n_frames = model.training_.n_frames

    def refit(k):
        if k > n_frames:
            raise ParameterError(f"k = {k} is more than the {n_frames} frames")
        return model if k == model.n_clusters_ else model.with_clusters(k)

    # Claims 1 and 5 are about the natural k itself: judged once, shown under both keys (and
    # no model at the paper's k is fitted for them, which a short motion could not have).
    once = {
        1: ("natural number of clusters", lambda: natural_k_of(model, kind)),
        5: ("too many clusters", lambda: too_many_clusters(refit(natural))),
    }
    per_k = {
        2: ("diagonal dominance", diagonal_dominance_of),
        3: ("self-starting", self_starting),
        4: ("the cycle's period equals the motion's", lambda m: period({kind: m})),
        6: ("19 of 30 clusters on the walk's cycle", lambda m: walk_cycle(m) if kind == "walk" else _not_testable(
            6, "the walk's cycle", "-", "the paper states it for the walk")),
        7: ("projection reduces the deformity", projection_reduces_deformity),
    }
    out = []
    for number in range(1, 8):
        if number in once:
            statement, test = once[number]
            claim = _guarded(number, statement, test)
            results = {"paper_k": claim, "natural_k": claim}
        else:
            statement, test = per_k[number]
            results = {key: _guarded(number, statement, lambda k=k: test(refit(k)))
                       for key, k in (("paper_k", paper_k), ("natural_k", natural))}
        out.append({"number": number, "statement": results["natural_k"].statement,
                    "verdicts": {key: c.verdict for key, c in results.items()},
                    "figures": {key: c.ours if c.verdict != NOT_TESTABLE else c.evidence["why not testable"]
                                for key, c in results.items()}})
    return out

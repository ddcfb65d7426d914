"""One verdict per claim of protocol v1 (:data:`~.protocol.PROTOCOL_V1`): its thresholds
applied to the measures (:mod:`.measures`); :mod:`.judge_v2` has the amended ones. Each function returns a :class:`Claim`: what was measured, the
paper's number, ours, a verdict ("holds", "partly", "does not hold", "not testable") and the
key figures. A measure that cannot be taken on these data makes the claim "not testable"
with the reason (:func:`guarded`); any other error propagates.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

import numpy as np

from ... import paper
from . import measures as m
from .protocol import (CYCLE_SHARE, DOMINANT, ELBOW_RATIO, FAILS, HOLDS, K_TOLERANCE, MULTIPLE_TOLERANCE,
                       NOT_TESTABLE, PARTLY, PERIOD_TOLERANCE, QUICKLY, REDUCTION, SPACING_MIN_K, SPACING_P,
                       SWEEP_K_MAX, statement)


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


def _verdict(*conditions) -> str:
    """Holds when every condition does, partly when some do."""
    return HOLDS if all(conditions) else PARTLY if any(conditions) else FAILS


def not_testable(number: str, reason: str) -> Claim:
    return Claim(number, statement(number), "-", "-", NOT_TESTABLE, {"why not testable": reason})


def guarded(number: str, verdict) -> Claim:
    """``verdict()``, or "not testable" with the reason when a measure cannot be taken."""
    try:
        return verdict()
    except m.NotTestable as exc:
        return not_testable(number, str(exc))


def claim(number: str):
    """A verdict function of claim ``number``: "not testable" with the reason when one of its
    measures cannot be taken on these data (:func:`guarded`)."""
    def wrap(verdict):
        @functools.wraps(verdict)
        def judged(*args, **kwargs):
            return guarded(number, lambda: verdict(*args, **kwargs))

        return judged

    return wrap


def _r(x, nd=3):
    return None if x is None or not np.isfinite(x) else float(np.round(x, nd))


# --- claim 1 ------------------------------------------------------------------------------------

@claim("1a")
def natural_k_of(model, kind: str) -> Claim:
    """Claim 1a on one model."""
    target = paper.CLUSTERS[kind]
    curve = m.truncated(model.cost_curve_, SWEEP_K_MAX)  # v1's cost curve ended at k = 40
    ks, e = m.elbow_strength(curve)
    if not len(ks):
        raise m.NotTestable(f"the cost curve (k = 1..{curve.ks[-1]}) is too short for the elbow windows")
    best = int(ks[np.argmax(e)])
    elbow = bool(e.max() >= ELBOW_RATIO)
    near = abs(best - target) <= K_TOLERANCE * target
    verdict = (HOLDS if near else FAILS) if elbow else PARTLY
    cal = m.calibration(curve, target)
    at = {int(k): _r(v, 2) for k, v in zip(ks, e) if k in (target, curve.natural_k)}
    return Claim("1a", statement("1a"), str(target),
                 f"largest elbow strength {e.max():.2f} at k = {best} (an elbow needs {ELBOW_RATIO:g}); our rule "
                 f"('{curve.rule}', tol {curve.tol:.0%}) gives k = {curve.natural_k}", verdict,
                 {"largest elbow strength": _r(e.max(), 2), "at k": best, "elbow strength at": at,
                  f"tolerance giving k = {target}": None if cal is None else [_r(c, 5) for c in cal],
                  "natural k (our rule)": int(curve.natural_k)})


@claim("1b")
def walk_needs_more(walk_k: dict, run_k: dict) -> Claim:
    """Claim 1b across trials: ``walk_k`` and ``run_k`` map trial to natural k."""
    if not walk_k or not run_k:
        raise m.NotTestable("needs at least one walk and one run")
    every = min(walk_k.values()) > max(run_k.values())
    mean = np.mean(list(walk_k.values())) > np.mean(list(run_k.values()))
    verdict = HOLDS if every else PARTLY if mean else FAILS
    return Claim("1b", statement("1b"), f"walk {paper.CLUSTERS['walk']} > run {paper.CLUSTERS['run']}",
                 f"walks {sorted(walk_k.values())}, runs {sorted(run_k.values())}", verdict,
                 {"walks": walk_k, "runs": run_k})


# --- claim 2 ------------------------------------------------------------------------------------

@claim("2a")
def dominance(model) -> Claim:
    """Claim 2a on one model."""
    d = m.self_transitions(model)
    verdict = HOLDS if d.min() > DOMINANT else PARTLY if d.mean() > DOMINANT else FAILS
    return Claim("2a", statement("2a"), "strong diagonal",
                 f"mean p_ii {d.mean():.3f}, min {d.min():.3f} (k = {model.n_clusters_})", verdict,
                 {"mean p_ii": _r(d.mean()), "min p_ii": _r(d.min()),
                  "mean frames per visit 1/(1-p_ii)": _r(np.mean(1 / (1 - d)), 2),
                  "dead ends (left out)": list(m.never_left(model))})


@claim("2b")
def walk_darker(walks: dict, runs: dict) -> Claim:
    """Claim 2b across trials: ``walks``/``runs`` map trial to its mean p_ii (see :func:`dominance`)."""
    if not walks or not runs:
        raise m.NotTestable("needs at least one walk and one run")
    pairs = [walks[w] > runs[r] for w in walks for r in runs]
    verdict = HOLDS if all(pairs) else PARTLY if np.mean(pairs) > 0.5 else FAILS
    return Claim("2b", statement("2b"), "darker for the walk",
                 f"walk higher in {sum(pairs)} of {len(pairs)} (walk, run) pairs", verdict,
                 {"mean p_ii, walks": walks, "mean p_ii, runs": runs})


# --- claim 3 ------------------------------------------------------------------------------------

@claim("3")
def self_starting(model) -> Claim:
    """Claim 3 on one model."""
    s = m.starting_up(model)
    quick = all(n is not None and n <= QUICKLY for n in s.transitions_to_stride.values())
    verdict = _verdict(s.reach_a_cycle == s.starts, bool(s.stride_cycles), quick)
    return Claim("3", statement("3"), "self-starting; quickly onto the circular region",
                 f"{len(s.cycles)} cycle(s), {len(s.stride_cycles)} covering a stride; "
                 f"{s.reach_a_cycle}/{s.starts} starts reach a cycle; start-up clusters "
                 f"{list(s.startup)} need {[s.transitions_to_stride[c] for c in s.startup]} transitions (None: never "
                 f"reach a stride)", verdict,
                 {"cycles": [{"states": list(map(int, c.states)), "starts": list(map(int, c.starts)),
                              "period_ratio": _r(c.period_ratio), "covers_stride": c.covers_stride} for c in s.cycles],
                  "start-up clusters": [int(c) for c in s.startup],
                  "transitions to a stride cycle": {int(c): n for c, n in s.transitions_to_stride.items()},
                  "dead ends": list(s.dead_ends)})


# --- claims 4 and 5 -------------------------------------------------------------------------------

@claim("4")
def period_at(model, sweep: m.KSweep, k: int) -> Claim:
    """Claim 4 at k."""
    m.require_period(model)
    e = m.period_error_at(sweep, k)
    within = abs(e) <= PERIOD_TOLERANCE
    enter = m.k_enter(sweep)
    singled = enter is not None and abs(enter - k) <= K_TOLERANCE * k
    verdict = (HOLDS if singled else PARTLY) if within else FAILS
    stays = (f"within {PERIOD_TOLERANCE:.0%} from k = {enter} on" if enter is not None else
             f"not within {PERIOD_TOLERANCE:.0%} at the sweep's end (k = {sweep.ks[-1]})")
    return Claim("4", statement("4"), "equal", f"period error {e:+.1%} at k = {k}; {stays}", verdict,
                 {"period error": _r(e), "k_enter": enter, "data period (frames)": model.data_period_frames_})


@claim("5a")
def uneven_spacing(model, sweep: m.KSweep, k: int) -> Claim:
    """Claim 5a above k."""
    m.require_period(model)
    sel = (sweep.ks > k) & np.isfinite(sweep.spacing_cv)
    if sel.sum() < SPACING_MIN_K:
        raise m.NotTestable(f"{sel.sum()} k above {k} with a cycle in the sweep (k <= {sweep.ks[-1]}); needs "
                            f"{SPACING_MIN_K}")
    from scipy.stats import spearmanr  # scipy.stats takes most of a second to import

    res = spearmanr(sweep.ks[sel], sweep.spacing_cv[sel], alternative="greater")
    rho, p = float(res.statistic), float(res.pvalue)
    verdict = HOLDS if rho > 0 and p < SPACING_P else FAILS
    return Claim("5a", statement("5a"), "jerky above the natural k",
                 f"Spearman rho {rho:+.2f} (p = {p:.2f}) over k = {sweep.ks[sel][0]}..{sweep.ks[sel][-1]}", verdict,
                 {"rho": _r(rho, 2), "p": _r(p, 3), "k": sweep.ks[sel].tolist(),
                  "spacing CV": [_r(c, 2) for c in sweep.spacing_cv[sel]]})


def multiples_above(sweep: m.KSweep, k: int, end_note: str = "", extra: dict | None = None) -> Claim:
    """Claim 5b's measure and verdict above twice k (both versions; ``end_note`` follows the
    sweep's end in the reason it is not testable, ``extra`` adds figures)."""
    factor = paper.MULTIPLE_PERIOD_FACTOR
    sel = (sweep.ks > factor * k) & (sweep.ks <= (factor + 1) * k)
    if not sel.any():
        raise m.NotTestable(f"needs k in ({factor * k}, {(factor + 1) * k}]; the sweep ends at k = {sweep.ks[-1]}"
                            f"{end_note}")
    r = sweep.period_ratio[sel]
    n = np.round(r)
    multiple = np.isfinite(r) & (n >= 2) & (np.abs(r / np.maximum(n, 1) - 1) <= MULTIPLE_TOLERANCE)
    finite = r[np.isfinite(r)]
    return Claim("5b", statement("5b"), "multiples of the period above 2x",
                 f"period ratio {finite.min() if len(finite) else float('nan'):.2f}-"
                 f"{finite.max() if len(finite) else float('nan'):.2f} over k = {sweep.ks[sel][0]}..{sweep.ks[sel][-1]}; "
                 f"{int(multiple.sum())} multiple(s)", HOLDS if multiple.any() else FAILS,
                 {"k": sweep.ks[sel].tolist(), "period ratio": [_r(x, 2) for x in r], **(extra or {})})


@claim("5b")
def period_multiples(model, sweep: m.KSweep, k: int) -> Claim:
    """Claim 5b above 2k."""
    m.require_period(model)
    return multiples_above(sweep, k)


# --- claim 6 ------------------------------------------------------------------------------------

@claim("6")
def walk_cycle(walk) -> Claim:
    """Claim 6 on one model."""
    k, n_cycle = walk.n_clusters_, len(walk.cycle_)
    if not n_cycle:
        raise m.NotTestable("the chain has no cycle")
    off = [s for s in range(k) if s not in walk.cycle_]
    starts = m.startup_states(walk)
    most = len(off) > 0 and len(starts) > len(off) / 2
    share = n_cycle / k
    verdict = _verdict(most, CYCLE_SHARE[0] <= share <= CYCLE_SHARE[1])
    return Claim("6", statement("6"), f"{paper.WALK_CYCLE_STATES} of {paper.WALK_CLUSTERS} on the cycle",
                 f"{n_cycle} of {k} on the cycle; {len(starts)} of the {len(off)} others are start-up", verdict,
                 {"on the cycle": n_cycle, "clusters": k, "off-cycle": off, "start-up": list(starts)})


# --- claim 7 ------------------------------------------------------------------------------------

@claim("7")
def projection(model) -> Claim:
    """Claim 7 on one model."""
    p = m.projection_effect(model)
    joint, bone = p.joint_error, p.bone_length_error
    falls = [after <= (1 - REDUCTION) * before for before, after in (bone, joint)]
    return Claim("7", statement("7"), "slight deformities, reduced by projection",
                 f"joint error vs the captured stride {joint[0]:.2%} -> {joint[1]:.2%} of height; bone-length "
                 f"error {bone[0]:.2%} -> {bone[1]:.2%}", _verdict(*falls),
                 {"joint error (fraction of height)": [_r(j, 5) for j in joint],
                  "bone-length error": [_r(b, 5) for b in bone],
                  "patch_variance_kept": model.patch_variance_kept})

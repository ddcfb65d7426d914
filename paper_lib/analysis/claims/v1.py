"""Protocol v1, in one place: its rows (:data:`PROTOCOL_V1`), what was known when it was written
(:data:`FIXED`) and its verdicts, one function per claim, registered under ("v1", its id)
(:func:`~.core.verdict`), applying v1's thresholds to the measures (:mod:`.measures`). Its
thresholds are named constants of :mod:`.protocol` (later versions and the measures read them);
:mod:`.v2` has the amended version."""

from __future__ import annotations

import numpy as np

from ... import paper
from . import measures as m
from . import protocol
from .core import Finding, Test, combine, rounded, verdict
from .protocol import (CYCLE_SHARE, DOMINANT, ELBOW_RATIO, ELBOW_WINDOW, FAILS, HOLDS, K_TOLERANCE, MULTIPLE_TOLERANCE,
                       PAIR_MAJORITY, PARTLY, PERIOD_TOLERANCE, QUICKLY, REDUCTION, Rule, SPACING_MIN_K, SPACING_P,
                       STRIDE_FRACTION, SWEEP_K_MAX)

# --- v1 as written ----------------------------------------------------------------------------
FIXED = ("v1, 2026-12-15 (commit 39de88b): its measures and thresholds were written and committed before any of its own "
         "verdicts was computed; an earlier claims module (commit 94cd039, the same day) had produced a different set of "
         "verdicts on the same captures, and its numbers were known when v1 was written. The defaults of the model "
         "(variance kept 0.95, rule 'gain' with tol 1%) date from 2026-12-13 (commit a996162), before the paper's numbers "
         "were compared")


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

protocol.write("v1", PROTOCOL_V1)


# --- claim 1 ------------------------------------------------------------------------------------

@verdict("v1", "1a", takes="once")
def natural_k_of(model, kind: str) -> Finding:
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
    at = {int(k): rounded(v, 2) for k, v in zip(ks, e) if k in (target, curve.natural_k)}
    return Finding(str(target),
                 f"largest elbow strength {e.max():.2f} at k = {best} (an elbow needs {ELBOW_RATIO:g}); our rule "
                 f"('{curve.rule}', tol {curve.tol:.0%}) gives k = {curve.natural_k}", verdict,
                 {"largest elbow strength": rounded(e.max(), 2), "at k": best, "elbow strength at": at,
                  f"tolerance giving k = {target}": None if cal is None else [rounded(c, 5) for c in cal],
                  "natural k (our rule)": int(curve.natural_k)})


def natural_k(model) -> int:
    """What claim 1b (v1, v2) compares: the model's natural k by our rule."""
    return int(model.natural_k_)


def mean_self_transition(model) -> float | None:
    """What claim 2b compares: the model's mean p_ii (claim 2a's measure); None when no state is left."""
    try:
        return float(m.self_transitions(model).mean())
    except m.NotTestable:
        return None


@verdict("v1", "1b", takes="sets", reads=natural_k)
def walk_needs_more(walk_k: dict, run_k: dict) -> Finding:
    """Claim 1b across trials: ``walk_k`` and ``run_k`` map trial to natural k."""
    if not walk_k or not run_k:
        raise m.NotTestable("needs at least one walk and one run")
    every = min(walk_k.values()) > max(run_k.values())
    mean = np.mean(list(walk_k.values())) > np.mean(list(run_k.values()))
    verdict = HOLDS if every else PARTLY if mean else FAILS
    return Finding(f"walk {paper.CLUSTERS['walk']} > run {paper.CLUSTERS['run']}",
                 f"walks {sorted(walk_k.values())}, runs {sorted(run_k.values())}", verdict,
                 {"walks": walk_k, "runs": run_k})


# --- claim 2 ------------------------------------------------------------------------------------

@verdict("v1", "2a", takes="at")
def dominance(model, *, dominant=DOMINANT) -> Finding:
    """Claim 2a on one model."""
    d = m.self_transitions(model)
    tests = (Test("min p_ii", float(d.min()), ">", dominant), Test("mean p_ii", float(d.mean()), ">", dominant))
    verdict = HOLDS if tests[0].passes else PARTLY if tests[1].passes else FAILS
    return Finding("strong diagonal",
                 f"mean p_ii {d.mean():.3f}, min {d.min():.3f} (k = {model.n_clusters_})", verdict,
                 {"mean p_ii": rounded(d.mean()), "min p_ii": rounded(d.min()),
                  "mean frames per visit 1/(1-p_ii)": rounded(np.mean(1 / (1 - d)), 2),
                  "dead ends (left out)": list(m.never_left(model))}, tests)


@verdict("v1", "2b", takes="sets", reads=mean_self_transition)
def walk_darker(walks: dict, runs: dict, *, majority=PAIR_MAJORITY) -> Finding:
    """Claim 2b across trials: ``walks``/``runs`` map trial to its mean p_ii (see :func:`dominance`;
    a model without one is left out)."""
    walks, runs = ({n: v for n, v in d.items() if v is not None} for d in (walks, runs))
    if not walks or not runs:
        raise m.NotTestable("needs at least one walk and one run")
    pairs = [walks[w] > runs[r] for w in walks for r in runs]
    share = Test("share of (walk, run) pairs with the walk higher", float(np.mean(pairs)), ">", majority)
    verdict = HOLDS if all(pairs) else PARTLY if share.passes else FAILS
    return Finding("darker for the walk",
                 f"walk higher in {sum(pairs)} of {len(pairs)} (walk, run) pairs", verdict,
                 {"mean p_ii, walks": walks, "mean p_ii, runs": runs}, (share,))


# --- claim 3 ------------------------------------------------------------------------------------

@verdict("v1", "3", takes="at")
def self_starting(model) -> Finding:
    """Claim 3 on one model."""
    s = m.starting_up(model)
    quick = all(n is not None and n <= QUICKLY for n in s.transitions_to_stride.values())
    verdict = combine(s.reach_a_cycle == s.starts, bool(s.stride_cycles), quick)
    return Finding("self-starting; quickly onto the circular region",
                 f"{len(s.cycles)} cycle(s), {len(s.stride_cycles)} covering a stride; "
                 f"{s.reach_a_cycle}/{s.starts} starts reach a cycle; start-up clusters "
                 f"{list(s.startup)} need {[s.transitions_to_stride[c] for c in s.startup]} transitions (None: never "
                 f"reach a stride)", verdict,
                 {"cycles": [{"states": list(map(int, c.states)), "starts": list(map(int, c.starts)),
                              "period_ratio": rounded(c.period_ratio), "covers_stride": c.covers_stride} for c in s.cycles],
                  "start-up clusters": [int(c) for c in s.startup],
                  "transitions to a stride cycle": {int(c): n for c, n in s.transitions_to_stride.items()},
                  "dead ends": list(s.dead_ends)})


# --- claims 4 and 5 -------------------------------------------------------------------------------

@verdict("v1", "4", takes="sweep")
def period_at(model, sweep: m.KSweep, k: int) -> Finding:
    """Claim 4 at k."""
    m.require_period(model)
    e = m.period_error_at(sweep, k)
    within = abs(e) <= PERIOD_TOLERANCE
    enter = m.k_enter(sweep)
    singled = enter is not None and abs(enter - k) <= K_TOLERANCE * k
    verdict = (HOLDS if singled else PARTLY) if within else FAILS
    stays = (f"within {PERIOD_TOLERANCE:.0%} from k = {enter} on" if enter is not None else
             f"not within {PERIOD_TOLERANCE:.0%} at the sweep's end (k = {sweep.ks[-1]})")
    return Finding("equal", f"period error {e:+.1%} at k = {k}; {stays}", verdict,
                 {"period error": rounded(e), "k_enter": enter, "data period (frames)": model.data_period_frames_})


@verdict("v1", "5a", takes="sweep")
def uneven_spacing(model, sweep: m.KSweep, k: int, *, spacing_p=SPACING_P) -> Finding:
    """Claim 5a above k."""
    m.require_period(model)
    sel = (sweep.ks > k) & np.isfinite(sweep.spacing_cv)
    if sel.sum() < SPACING_MIN_K:
        raise m.NotTestable(f"{sel.sum()} k above {k} with a cycle in the sweep (k <= {sweep.ks[-1]}); needs "
                            f"{SPACING_MIN_K}")
    from scipy.stats import spearmanr  # scipy.stats takes most of a second to import

    res = spearmanr(sweep.ks[sel], sweep.spacing_cv[sel], alternative="greater")
    rho, p = float(res.statistic), float(res.pvalue)
    tests = (Test("Spearman rho", rho, ">", 0.0), Test("one-sided p", p, "<", spacing_p))
    verdict = HOLDS if all(t.passes for t in tests) else FAILS
    return Finding("jerky above the natural k",
                 f"Spearman rho {rho:+.2f} (p = {p:.2f}) over k = {sweep.ks[sel][0]}..{sweep.ks[sel][-1]}", verdict,
                 {"rho": rounded(rho, 2), "p": rounded(p, 3), "k": sweep.ks[sel].tolist(),
                  "spacing CV": [rounded(c, 2) for c in sweep.spacing_cv[sel]]}, tests)


def multiples_above(sweep: m.KSweep, k: int, end_note: str = "", extra: dict | None = None) -> Finding:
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
    return Finding("multiples of the period above 2x",
                 f"period ratio {finite.min() if len(finite) else float('nan'):.2f}-"
                 f"{finite.max() if len(finite) else float('nan'):.2f} over k = {sweep.ks[sel][0]}..{sweep.ks[sel][-1]}; "
                 f"{int(multiple.sum())} multiple(s)", HOLDS if multiple.any() else FAILS,
                 {"k": sweep.ks[sel].tolist(), "period ratio": [rounded(x, 2) for x in r], **(extra or {})})


@verdict("v1", "5b", takes="sweep")
def period_multiples(model, sweep: m.KSweep, k: int) -> Finding:
    """Claim 5b above 2k."""
    m.require_period(model)
    return multiples_above(sweep, k)


# --- claim 6 ------------------------------------------------------------------------------------

@verdict("v1", "6", takes="at", walk_only=True)
def walk_cycle(walk) -> Finding:
    """Claim 6 on one model."""
    k, n_cycle = walk.n_clusters_, len(walk.cycle_)
    if not n_cycle:
        raise m.NotTestable("the chain has no cycle")
    off = [s for s in range(k) if s not in walk.cycle_]
    starts = m.startup_states(walk)
    most = len(off) > 0 and len(starts) > len(off) / 2
    share = n_cycle / k
    verdict = combine(most, CYCLE_SHARE[0] <= share <= CYCLE_SHARE[1])
    return Finding(f"{paper.WALK_CYCLE_STATES} of {paper.WALK_CLUSTERS} on the cycle",
                 f"{n_cycle} of {k} on the cycle; {len(starts)} of the {len(off)} others are start-up", verdict,
                 {"on the cycle": n_cycle, "clusters": k, "off-cycle": off, "start-up": list(starts)})


# --- claim 7 ------------------------------------------------------------------------------------

@verdict("v1", "7", takes="at")
def projection(model) -> Finding:
    """Claim 7 on one model."""
    p = m.projection_effect(model)
    joint, bone = p.joint_error, p.bone_length_error
    falls = [after <= (1 - REDUCTION) * before for before, after in (bone, joint)]
    return Finding("slight deformities, reduced by projection",
                 f"joint error vs the captured stride {joint[0]:.2%} -> {joint[1]:.2%} of height; bone-length "
                 f"error {bone[0]:.2%} -> {bone[1]:.2%}", combine(*falls),
                 {"joint error (fraction of height)": [rounded(j, 5) for j in joint],
                  "bone-length error": [rounded(b, 5) for b in bone],
                  "patch_variance_kept": model.patch_variance_kept})

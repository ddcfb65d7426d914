"""Protocol v3's verdicts (:data:`~.protocol.PROTOCOL_V3`): the claims its amendments changed
(:data:`~.protocol.AMENDMENTS_V3`), each registered under ("v3", its id); claims 1a, 2a and 5a
are v2's, registered for v3 unchanged (:func:`~.core.inherit`; 5a reads v3's longer sweep).
Every verdict returns the :class:`~.core.Test` of each threshold it applied, and takes each
threshold as a keyword-only parameter (robustness moves them one at a time)."""

from __future__ import annotations

import numpy as np

from ... import paper
from . import measures as m
from .core import Finding, Test, inherit, rounded, verdict
from .protocol import (BIN_SHARE, CYCLE_SHARE, ELBOW_RATIO, FAILS, FEWER, FRAMES_PER_CLUSTER, HOLDS, MULTIPLE_TOLERANCE,
                       PARTLY, PERIOD_TOLERANCE, QUICKLY_STRIDES, REDUCTION, SPEED_TOLERANCE, STARTUP_ENRICHMENT,
                       STARTUP_MAJORITY, STARTUP_SECONDS, STRIDE_COVERAGE)

inherit("v3", "v2", "1a", "2a", "5a")


def strongest_elbow(model) -> tuple:
    """What claim 1b (v3) compares: the cost curve's elbow strength (ks, E) (claim 1a's measure)."""
    return m.elbow_strength(model.cost_curve_)


@verdict("v3", "1b", takes="sets", reads=strongest_elbow)
def walk_needs_more(walks: dict, runs: dict, *, elbow_ratio=ELBOW_RATIO) -> Finding:
    """Claim 1b (v3): the k of each model's strongest elbow, walks against runs; ``walks`` and
    ``runs`` map a model to its elbow strength (ks, E)."""
    def strongest(d):
        return {n: (int(v[0][np.argmax(v[1])]), float(v[1].max())) for n, v in d.items() if v is not None and len(v[1])}

    walk, run = strongest(walks), strongest(runs)
    walk_k, run_k = ({n: k for n, (k, e) in d.items() if e >= elbow_ratio} for d in (walk, run))
    if not walk_k or not run_k:
        raise m.NotTestable(f"no {'walk' if not walk_k else 'run'} shows an elbow (E >= {elbow_ratio:g}): without one "
                            f"the natural k is the rule's tolerance")
    gate = min(max(e for _, e in walk.values()), max(e for _, e in run.values()))
    tests = (Test("strongest elbow of the kind with the weaker one", gate, ">=", elbow_ratio),
             Test("smallest walk k - largest run k", min(walk_k.values()) - max(run_k.values()), ">", 0.0),
             Test("walks' mean k - runs' mean k", float(np.mean(list(walk_k.values())) - np.mean(list(run_k.values()))),
                  ">", 0.0))
    return Finding(f"walk {paper.CLUSTERS['walk']} > run {paper.CLUSTERS['run']}",
                   f"elbows of walks at k = {sorted(walk_k.values())}, runs {sorted(run_k.values())}",
                   HOLDS if tests[1].passes else PARTLY if tests[2].passes else FAILS,
                   {"walks": walk_k, "runs": run_k}, tests)


inherit("v3", "v1", "2b")


@verdict("v3", "3a", takes="at")
def settles(model, *, coverage=STRIDE_COVERAGE, bin_share=BIN_SHARE) -> Finding:
    """Claim 3a (v3): from every start the walk settles into one cycle that covers a stride
    (by phase coverage)."""
    s = m.settling(model, bin_share)
    stride = s.stride_cycles(coverage)
    onto = sum(len(c.starts) for c in s.cycles if c.states in stride)
    best = max(s.coverage) if s.coverage else 0.0
    tests = (Test("stride covered by the best cycle", best, ">=", coverage),
             Test("share of starts ending on a stride cycle", onto / s.starts, ">=", 1.0, fixed=True))
    verdict = HOLDS if len(stride) == 1 and onto == s.starts else PARTLY if stride else FAILS
    return Finding("settles within a natural (circular) path",
                   f"{len(s.cycles)} cycle(s), {len(stride)} covering a stride (best covers {best:.0%} of its phases); "
                   f"{onto} of {s.starts} starts end on one; {len(s.dead_ends)} dead end(s)", verdict,
                   {"cycles": [{"states": list(map(int, c.states)), "starts": list(map(int, c.starts)),
                                "stride coverage": rounded(v), "period_ratio": rounded(c.period_ratio)}
                               for c, v in zip(s.cycles, s.coverage)], "dead ends": list(s.dead_ends)}, tests)


@verdict("v3", "3b", takes="at")
def startup_quickly(model, *, quickly=QUICKLY_STRIDES, coverage=STRIDE_COVERAGE, bin_share=BIN_SHARE,
                    startup_seconds=STARTUP_SECONDS, startup_majority=STARTUP_MAJORITY) -> Finding:
    """Claim 3b (v3): from each start-up cluster, played as the playback plays it, a stride
    cycle within one stride."""
    m.require_startup(model, startup_seconds)
    s = m.settling(model, bin_share, startup_majority)
    if not s.startup:
        raise m.NotTestable("no start-up cluster: every cluster holding start-up frames is on the cycle")
    stride, period = s.stride_cycles(coverage), model.data_period_frames_
    strides = {c: frames / period if cycle in stride else np.inf for c, (frames, cycle, _) in s.to_cycle.items()}
    quick = [v <= quickly for v in strides.values()]
    tests = (Test("slowest start-up cluster: strides before a stride cycle", max(strides.values()), "<=", quickly),
             Test("quickest start-up cluster: strides before a stride cycle", min(strides.values()), "<=", quickly))
    verdict = HOLDS if all(quick) else PARTLY if any(quick) else FAILS
    return Finding("quickly moves the model to the circular region",
                   f"{sum(quick)} of {len(quick)} start-up clusters reach a stride cycle within {quickly:g} stride "
                   f"({', '.join(f'{v:.2f}' for v in strides.values())} strides)", verdict,
                   {"start-up clusters": [int(c) for c in s.startup],
                    "strides before a stride cycle (inf: never)": {int(c): rounded(v) for c, v in strides.items()},
                    "transitions before it": {int(c): n for c, (_, _, n) in s.to_cycle.items()}}, tests)


@verdict("v3", "4", takes="sweep")
def period_at(model, sweep: m.KSweep, k: int, *, tolerance=PERIOD_TOLERANCE, speed_tolerance=SPEED_TOLERANCE) -> Finding:
    """Claim 4 (v3): the period within 10% of the data's at k, on a model of one fixed speed;
    the period at half as many clusters beside it."""
    m.require_period(model)
    m.require_fixed_speed(model, speed_tolerance)
    e = m.period_error_at(sweep, k)
    fewer = max(2, int(FEWER * k))
    try:
        e_fewer = m.period_error_at(sweep, fewer)
    except m.NotTestable:  # no cycle at fewer clusters: not within
        e_fewer = float("inf")
    test = Test(f"|period error| at k = {k}", abs(e), "<=", tolerance)
    return Finding("equal", f"period error {e:+.1%} at k = {k} ({e_fewer:+.1%} at k = {fewer}, a diagnostic)",
                   HOLDS if test.passes else FAILS,
                   {"period error": rounded(e), f"period error at k = {fewer} (diagnostic)": rounded(e_fewer),
                    "within at both": bool(test.passes and abs(e_fewer) <= tolerance),
                    "data period (frames)": model.data_period_frames_, "takes' own periods": m.take_periods(model)},
                   (test,))


@verdict("v3", "5b", takes="sweep")
def period_multiples(model, sweep: m.KSweep, k: int, *, multiple_tolerance=MULTIPLE_TOLERANCE,
                     speed_tolerance=SPEED_TOLERANCE) -> Finding:
    """Claim 5b (v3): a multiple of the period above twice k, on the sweep to three times k."""
    m.require_fixed_speed(model, speed_tolerance)
    strides = m.strides(model)
    if strides < 2 * (1 - multiple_tolerance):
        raise m.NotTestable(f"the training set holds {strides:.2f} of its periods: no model period can reach a multiple "
                            f"(a ratio of {2 * (1 - multiple_tolerance):g} or more)")
    factor = paper.MULTIPLE_PERIOD_FACTOR
    sel = (sweep.ks > factor * k) & (sweep.ks <= (factor + 1) * k) & np.isfinite(sweep.period_ratio)
    if not sel.any():
        raise m.NotTestable(f"no k in ({factor * k}, {(factor + 1) * k}] with a cycle: the sweep ends at k = "
                            f"{sweep.ks[-1]} (at most one cluster per {FRAMES_PER_CLUSTER} frames)")
    r = sweep.period_ratio[sel]
    off = np.abs(r / np.maximum(2, np.round(r)) - 1)  # from the nearest multiple n >= 2
    test = Test("nearest a multiple: |ratio / n - 1|, n >= 2", float(off.min()), "<=", multiple_tolerance)
    return Finding("multiples of the period above 2x",
                   f"period ratio {r.min():.2f}-{r.max():.2f} over k = {sweep.ks[sel][0]}..{sweep.ks[sel][-1]}; "
                   f"{int((off <= multiple_tolerance).sum())} multiple(s)", HOLDS if test.passes else FAILS,
                   {"k": sweep.ks[sel].tolist(), "period ratio": [rounded(x, 2) for x in r], "strides": rounded(strides, 2)},
                   (test,))


@verdict("v3", "6a", takes="at", walk_only=True)
def cycle_share(walk, *, share=CYCLE_SHARE, startup_seconds=STARTUP_SECONDS) -> Finding:
    """Claim 6a (v3): the share of distinct clusters the cycle passes, on a walk with a start-up."""
    m.require_startup(walk, startup_seconds)
    k, on = walk.n_clusters_, len(set(walk.cycle_))
    if not on:
        raise m.NotTestable("the chain has no cycle")
    tests = (Test("share of clusters on the cycle", on / k, ">=", share[0]),
             Test("share of clusters on the cycle", on / k, "<=", share[1]))
    return Finding(f"{paper.WALK_CYCLE_STATES} of {paper.WALK_CLUSTERS} on the cycle",
                   f"{on} of {k} clusters on the cycle ({on / k:.0%})", HOLDS if all(t.passes for t in tests) else FAILS,
                   {"on the cycle": on, "clusters": k, "share": rounded(on / k)}, tests)


@verdict("v3", "6b", takes="at", walk_only=True)
def startup_clusters(walk, *, enrichment=STARTUP_ENRICHMENT, startup_seconds=STARTUP_SECONDS) -> Finding:
    """Claim 6b (v3): the off-cycle clusters hold the start-up more than the steady gait."""
    m.require_startup(walk, startup_seconds)
    off = [s for s in range(walk.n_clusters_) if s not in set(walk.cycle_)]
    if not off:
        raise m.NotTestable("every cluster is on the cycle")
    startup, steady, starts = m.startup_enrichment(walk)
    ratio = startup / steady if steady > 0 else (np.inf if startup > 0 else 0.0)
    test = Test("start-up frames off the cycle / steady frames off the cycle", float(ratio), ">=", enrichment)
    return Finding("the redundant clusters partly model the start-up",
                   f"{startup:.0%} of the start-up frames and {steady:.0%} of the steady ones lie off the cycle; "
                   f"{len(starts)} of the {len(off)} off-cycle clusters are start-up clusters",
                   HOLDS if test.passes else FAILS,
                   {"start-up frames off the cycle": rounded(startup), "steady frames off the cycle": rounded(steady),
                    "off-cycle": off, "start-up": list(starts)}, (test,))


def _deformity_figures(d: m.BlendedDeformity, model) -> dict:
    return {"bone-length error, interpolated": rounded(d.interpolated, 5), "bone-length error, blend of the key frames":
            rounded(d.blend, 5), "bone-length error, projected": rounded(d.projected, 5),
            "bone-length error, key frames (plain mean)": rounded(d.key, 5),
            "distance to the model (of the extent)": rounded(d.distance, 6), "local modes per patch":
            rounded(d.local_modes, 2), "modes": d.n_modes, "patch_variance_kept": model.patch_variance_kept}


@verdict("v3", "7a", takes="patched")
def deformity(model, *, reduction=REDUCTION) -> Finding:
    """Claim 7a (v3): do the frames between key frames deform more than the blend of their key
    frames at their position?"""
    d = m.blended_deformity(model)
    test = Test("interpolated / blend of the key frames - 1", d.ratio - 1, ">=", reduction)
    return Finding("slight non-linear deformities",
                   f"bone-length error {d.interpolated:.2%} between key frames against {d.blend:.2%} for the blend of "
                   f"their key frames ({d.ratio - 1:+.1%})", HOLDS if test.passes else FAILS,
                   _deformity_figures(d, model), (test,))


@verdict("v3", "7b", takes="patched")
def projection(model, *, reduction=REDUCTION) -> Finding:
    """Claim 7b (v3): does projection reduce the bone-length error of the frames between key frames?"""
    d = m.blended_deformity(model)
    test = Test("1 - projected / interpolated", 1 - d.reduction, ">=", reduction)
    fidelity = m.phase_matched_error(model, model.synthesize(project=False), model.synthesize())
    return Finding("reduced by projection",
                   f"bone-length error between key frames {d.interpolated:.2%} -> {d.projected:.2%} projected "
                   f"({d.reduction - 1:+.1%}), patches keeping {d.local_modes:.1f} of {d.n_modes} modes; joint error "
                   f"against the captured stride {fidelity[0]:.2%} -> {fidelity[1]:.2%} of height (diagnostic)",
                   HOLDS if test.passes else FAILS,
                   {**_deformity_figures(d, model), "joint error (fraction of height)": [rounded(f, 5) for f in fidelity]},
                   (test,))

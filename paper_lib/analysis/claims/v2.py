"""Protocol v2's verdicts (:data:`~.protocol.PROTOCOL_V2`): the claims the amendments changed
(:data:`~.protocol.AMENDMENTS`), each registered under ("v2", its id); the others are v1's,
registered for v2 unchanged (:func:`~.core.inherit`)."""

from __future__ import annotations

import numpy as np

from ... import paper
from . import measures as m
from .core import Finding, Test, combine, inherit, rounded, verdict
from .protocol import (CYCLE_SHARE, ELBOW_RATIO, FAILS, HOLDS, K_TOLERANCE, OUTSIDE, PARTLY, PERIOD_TOLERANCE, QUICKLY,
                       REDUCTION)
from .v1 import multiples_above

inherit("v2", "v1", "1b", "2a", "2b", "5a")


@verdict("v2", "1a", takes="once")
def natural_k_of(model, kind: str, *, elbow_ratio=ELBOW_RATIO, k_tolerance=K_TOLERANCE) -> Finding:
    """Claim 1a (v2): is there an elbow within 20% of the paper's k, elsewhere, or none?"""
    target = paper.CLUSTERS[kind]
    curve = model.cost_curve_
    ks, e = m.elbow_strength(curve)
    if not len(ks):
        raise m.NotTestable(f"the cost curve (k = 1..{curve.ks[-1]}) is too short for the elbow windows")
    elbows = ks[e >= elbow_ratio]
    in_band = np.abs(ks - target) <= k_tolerance * target
    band = [int(k) for k in elbows if abs(k - target) <= k_tolerance * target]
    covered = ks[(ks >= target * (1 - k_tolerance)) & (ks <= target * (1 + k_tolerance))]
    tests = (Test(f"largest E within {k_tolerance:.0%} of k = {target}", float(e[in_band].max()) if in_band.any()
                  else float("nan"), ">=", elbow_ratio), Test("largest E anywhere", float(e.max()), ">=", elbow_ratio))
    verdict = HOLDS if band else PARTLY if len(elbows) else FAILS
    cal = m.calibration(curve, target)
    return Finding(str(target),
                 f"{len(elbows)} elbow(s) (E >= {elbow_ratio:g}) over k = {ks[0]}..{ks[-1]}, {len(band)} within "
                 f"{k_tolerance:.0%} of {target}; largest E {e.max():.2f} at k = {int(ks[np.argmax(e)])}", verdict,
                 {"elbows at k": [int(k) for k in elbows], "largest elbow strength": rounded(e.max(), 2),
                  "at k": int(ks[np.argmax(e)]), "band measured": [int(covered[0]), int(covered[-1])] if len(covered)
                  else None, f"tolerance giving k = {target}": None if cal is None else [rounded(c, 5) for c in cal],
                  "natural k (our rule)": int(curve.natural_k)}, tests)


@verdict("v2", "3a", takes="at")
def settles(model) -> Finding:
    """Claim 3a (v2): from every start the walk settles into a cycle that covers a stride."""
    s = m.starting_up(model)
    stride = s.stride_cycles
    onto = sum(len(c.starts) for c in s.cycles if c.states in stride)
    one = len(stride) == 1 and onto == s.starts
    verdict = HOLDS if one else PARTLY if stride else FAILS
    return Finding("settles within a natural (circular) path",
                 f"{len(s.cycles)} cycle(s), {len(stride)} covering a stride; {onto} of {s.starts} starts end on one; "
                 f"{s.starts - s.reach_a_cycle} in a dead end", verdict,
                 {"cycles": [{"states": list(map(int, c.states)), "starts": list(map(int, c.starts)),
                              "period_ratio": rounded(c.period_ratio), "covers_stride": c.covers_stride} for c in s.cycles],
                  "dead ends": list(s.dead_ends)})


@verdict("v2", "3b", takes="at")
def startup_quickly(model) -> Finding:
    """Claim 3b (v2): from the start-up clusters, a stride cycle within 3 transitions."""
    m.require_startup(model)
    s = m.starting_up(model)
    if not s.startup:
        raise m.NotTestable("no start-up cluster: every cluster holding start-up frames is on the cycle")
    steps = s.transitions_to_stride
    quick = [n is not None and n <= QUICKLY for n in steps.values()]
    verdict = HOLDS if all(quick) else PARTLY if any(quick) else FAILS
    return Finding("quickly moves the model to the circular region",
                 f"{sum(quick)} of {len(quick)} start-up clusters reach a stride cycle within {QUICKLY} transitions "
                 f"({ {int(c): n for c, n in steps.items()} }; None: never)", verdict,
                 {"start-up clusters": [int(c) for c in s.startup],
                  "transitions to a stride cycle": {int(c): n for c, n in steps.items()}})


@verdict("v2", "4", takes="sweep")
def period_at(model, sweep: m.KSweep, k: int) -> Finding:
    """Claim 4 (v2): the model's period within 10% of the data's at k."""
    m.require_period(model)
    e = m.period_error_at(sweep, k)
    at = model.space_.at(k, **model.settings)
    once = len(set(at.cycle_)) == len(at.cycle_)
    enter = m.k_enter(sweep)
    verdict = HOLDS if abs(e) <= PERIOD_TOLERANCE else FAILS
    return Finding("equal",
                 f"period error {e:+.1%} at k = {k}; the cycle passes each of its {len(set(at.cycle_))} clusters "
                 f"{'once' if once else 'more than once'}", verdict,
                 {"period error": rounded(e), "passes each cluster once": once,
                  "within the tolerance from k (to the sweep's end)": enter, "sweep ends at k": int(sweep.ks[-1]),
                  "data period (frames)": model.data_period_frames_})


@verdict("v2", "5b", takes="sweep")
def period_multiples(model, sweep: m.KSweep, k: int) -> Finding:
    """Claim 5b (v2): a multiple of the period above twice k, when the data are long enough."""
    m.require_strides_for_multiples(model)
    return multiples_above(sweep, k, " (a cost choice)", {"strides": rounded(m.strides(model), 2)})


@verdict("v2", "6a", takes="at", walk_only=True)
def cycle_share(walk) -> Finding:
    """Claim 6a (v2): the share of distinct clusters the cycle passes."""
    k, on = walk.n_clusters_, len(set(walk.cycle_))
    if not on:
        raise m.NotTestable("the chain has no cycle")
    share = on / k
    return Finding(f"{paper.WALK_CYCLE_STATES} of {paper.WALK_CLUSTERS} on the cycle",
                 f"{on} of {k} clusters on the cycle ({share:.0%})",
                 HOLDS if CYCLE_SHARE[0] <= share <= CYCLE_SHARE[1] else FAILS,
                 {"on the cycle": on, "clusters": k, "share": rounded(share)})


@verdict("v2", "6b", takes="at", walk_only=True)
def startup_clusters(walk) -> Finding:
    """Claim 6b (v2): the off-cycle clusters (partly) model the start-up."""
    m.require_startup(walk)
    off = [s for s in range(walk.n_clusters_) if s not in set(walk.cycle_)]
    if not off:
        raise m.NotTestable("every cluster is on the cycle")
    starts = m.startup_states(walk)
    verdict = HOLDS if len(starts) > len(off) / 2 else PARTLY if starts else FAILS
    return Finding("the redundant clusters partly model the start-up",
                 f"{len(starts)} of the {len(off)} off-cycle clusters are start-up clusters", verdict,
                 {"off-cycle": off, "start-up": list(starts)})


@verdict("v2", "7a", takes="deforming")
def deformity(model) -> Finding:
    """Claim 7a (v2), on a model whose linear PDM keeps 99%: do the interpolated frames deform
    more than the key frames they join?"""
    d = m.interpolation_deformity(model)
    bones = d.interpolated_bone_error >= (1 + REDUCTION) * d.key_bone_error
    outside = d.distance > OUTSIDE
    return Finding("slight non-linear deformities",
                 f"bone-length error {d.key_bone_error:.2%} (key frames) -> {d.interpolated_bone_error:.2%} (between "
                 f"them); distance to the allowable space {d.distance:.3%} of the data's extent; patches keep "
                 f"{d.local_modes:.1f} of {d.n_modes} modes", combine(bones, outside),
                 {"bone-length error, key frames": rounded(d.key_bone_error, 5),
                  "bone-length error, interpolated": rounded(d.interpolated_bone_error, 5),
                  "distance to the model (of the extent)": rounded(d.distance, 6), "local modes per patch":
                  rounded(d.local_modes, 2), "modes": d.n_modes, "patch_variance_kept": model.patch_variance_kept})


@verdict("v2", "7b", takes="deforming")
def projection(model) -> Finding:
    """Claim 7b (v2), on what 7a found: does projection reduce the interpolated frames'
    bone-length error?"""
    d = m.interpolation_deformity(model)
    if d.interpolated_bone_error < (1 + REDUCTION) * d.key_bone_error:
        raise m.NotTestable(f"interpolation adds no bone-length error to remove ({d.key_bone_error:.2%} at the key "
                            f"frames, {d.interpolated_bone_error:.2%} between them)")
    fidelity = m.phase_matched_error(model, model.synthesize(project=False), model.synthesize())
    return Finding("reduced by projection",
                 f"bone-length error between key frames {d.interpolated_bone_error:.2%} -> "
                 f"{d.projected_bone_error:.2%} projected; joint error against the captured stride "
                 f"{fidelity[0]:.2%} -> {fidelity[1]:.2%} of height (diagnostic)",
                 HOLDS if d.projected_bone_error <= (1 - REDUCTION) * d.interpolated_bone_error else FAILS,
                 {"bone-length error": [rounded(d.interpolated_bone_error, 5), rounded(d.projected_bone_error, 5)],
                  "joint error (fraction of height)": [rounded(f, 5) for f in fidelity],
                  "patch_variance_kept": model.patch_variance_kept})

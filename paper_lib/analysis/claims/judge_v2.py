"""Protocol v2's verdicts (:data:`~.protocol.PROTOCOL_V2`): the claims the amendments
changed (:data:`~.protocol.AMENDMENTS`); the others are v1's (:mod:`.judge_v1`)."""

from __future__ import annotations

import numpy as np

from ... import paper
from . import measures as m
from .judge_v1 import (Claim, _r, _verdict, claim, dominance, multiples_above, uneven_spacing, walk_darker,
                       walk_needs_more)
from .protocol import (CYCLE_SHARE, ELBOW_RATIO, FAILS, HOLDS, K_TOLERANCE, OUTSIDE, PARTLY,
                       PERIOD_TOLERANCE, QUICKLY, REDUCTION, statement)

__all__ = ["natural_k_of", "walk_needs_more", "dominance", "walk_darker", "settles", "startup_quickly", "period_at",
           "uneven_spacing", "period_multiples", "cycle_share", "startup_clusters", "deformity", "projection"]


@claim("1a")
def natural_k_of(model, kind: str) -> Claim:
    """Claim 1a (v2): is there an elbow within 20% of the paper's k, elsewhere, or none?"""
    target = paper.CLUSTERS[kind]
    curve = model.cost_curve_
    ks, e = m.elbow_strength(curve)
    if not len(ks):
        raise m.NotTestable(f"the cost curve (k = 1..{curve.ks[-1]}) is too short for the elbow windows")
    elbows = ks[e >= ELBOW_RATIO]
    band = [int(k) for k in elbows if abs(k - target) <= K_TOLERANCE * target]
    covered = ks[(ks >= target * (1 - K_TOLERANCE)) & (ks <= target * (1 + K_TOLERANCE))]
    verdict = HOLDS if band else PARTLY if len(elbows) else FAILS
    cal = m.calibration(curve, target)
    return Claim("1a", statement("1a"), str(target),
                 f"{len(elbows)} elbow(s) (E >= {ELBOW_RATIO:g}) over k = {ks[0]}..{ks[-1]}, {len(band)} within "
                 f"{K_TOLERANCE:.0%} of {target}; largest E {e.max():.2f} at k = {int(ks[np.argmax(e)])}", verdict,
                 {"elbows at k": [int(k) for k in elbows], "largest elbow strength": _r(e.max(), 2),
                  "at k": int(ks[np.argmax(e)]), "band measured": [int(covered[0]), int(covered[-1])] if len(covered)
                  else None, f"tolerance giving k = {target}": None if cal is None else [_r(c, 5) for c in cal],
                  "natural k (our rule)": int(curve.natural_k)})


@claim("3a")
def settles(model) -> Claim:
    """Claim 3a (v2): from every start the walk settles into a cycle that covers a stride."""
    s = m.starting_up(model)
    stride = s.stride_cycles
    onto = sum(len(c.starts) for c in s.cycles if c.states in stride)
    one = len(stride) == 1 and onto == s.starts
    verdict = HOLDS if one else PARTLY if stride else FAILS
    return Claim("3a", statement("3a"), "settles within a natural (circular) path",
                 f"{len(s.cycles)} cycle(s), {len(stride)} covering a stride; {onto} of {s.starts} starts end on one; "
                 f"{s.starts - s.reach_a_cycle} in a dead end", verdict,
                 {"cycles": [{"states": list(map(int, c.states)), "starts": list(map(int, c.starts)),
                              "period_ratio": _r(c.period_ratio), "covers_stride": c.covers_stride} for c in s.cycles],
                  "dead ends": list(s.dead_ends)})


@claim("3b")
def startup_quickly(model) -> Claim:
    """Claim 3b (v2): from the start-up clusters, a stride cycle within 3 transitions."""
    m.require_startup(model)
    s = m.starting_up(model)
    if not s.startup:
        raise m.NotTestable("no start-up cluster: every cluster holding start-up frames is on the cycle")
    steps = s.transitions_to_stride
    quick = [n is not None and n <= QUICKLY for n in steps.values()]
    verdict = HOLDS if all(quick) else PARTLY if any(quick) else FAILS
    return Claim("3b", statement("3b"), "quickly moves the model to the circular region",
                 f"{sum(quick)} of {len(quick)} start-up clusters reach a stride cycle within {QUICKLY} transitions "
                 f"({ {int(c): n for c, n in steps.items()} }; None: never)", verdict,
                 {"start-up clusters": [int(c) for c in s.startup],
                  "transitions to a stride cycle": {int(c): n for c, n in steps.items()}})


@claim("4")
def period_at(model, sweep: m.KSweep, k: int) -> Claim:
    """Claim 4 (v2): the model's period within 10% of the data's at k."""
    m.require_period(model)
    e = m.period_error_at(sweep, k)
    at = model.space_.at(k, **model.settings)
    once = len(set(at.cycle_)) == len(at.cycle_)
    enter = m.k_enter(sweep)
    verdict = HOLDS if abs(e) <= PERIOD_TOLERANCE else FAILS
    return Claim("4", statement("4"), "equal",
                 f"period error {e:+.1%} at k = {k}; the cycle passes each of its {len(set(at.cycle_))} clusters "
                 f"{'once' if once else 'more than once'}", verdict,
                 {"period error": _r(e), "passes each cluster once": once,
                  "within the tolerance from k (to the sweep's end)": enter, "sweep ends at k": int(sweep.ks[-1]),
                  "data period (frames)": model.data_period_frames_})


@claim("5b")
def period_multiples(model, sweep: m.KSweep, k: int) -> Claim:
    """Claim 5b (v2): a multiple of the period above twice k, when the data are long enough."""
    m.require_strides_for_multiples(model)
    return multiples_above(sweep, k, " (a cost choice)", {"strides": _r(m.strides(model), 2)})


@claim("6a")
def cycle_share(walk) -> Claim:
    """Claim 6a (v2): the share of distinct clusters the cycle passes."""
    k, on = walk.n_clusters_, len(set(walk.cycle_))
    if not on:
        raise m.NotTestable("the chain has no cycle")
    share = on / k
    return Claim("6a", statement("6a"), f"{paper.WALK_CYCLE_STATES} of {paper.WALK_CLUSTERS} on the cycle",
                 f"{on} of {k} clusters on the cycle ({share:.0%})",
                 HOLDS if CYCLE_SHARE[0] <= share <= CYCLE_SHARE[1] else FAILS,
                 {"on the cycle": on, "clusters": k, "share": _r(share)})


@claim("6b")
def startup_clusters(walk) -> Claim:
    """Claim 6b (v2): the off-cycle clusters (partly) model the start-up."""
    m.require_startup(walk)
    off = [s for s in range(walk.n_clusters_) if s not in set(walk.cycle_)]
    if not off:
        raise m.NotTestable("every cluster is on the cycle")
    starts = m.startup_states(walk)
    verdict = HOLDS if len(starts) > len(off) / 2 else PARTLY if starts else FAILS
    return Claim("6b", statement("6b"), "the redundant clusters partly model the start-up",
                 f"{len(starts)} of the {len(off)} off-cycle clusters are start-up clusters", verdict,
                 {"off-cycle": off, "start-up": list(starts)})


@claim("7a")
def deformity(model) -> Claim:
    """Claim 7a (v2), on a model whose linear PDM keeps 99%: do the interpolated frames deform
    more than the key frames they join?"""
    d = m.interpolation_deformity(model)
    bones = d.interpolated_bone_error >= (1 + REDUCTION) * d.key_bone_error
    outside = d.distance > OUTSIDE
    return Claim("7a", statement("7a"), "slight non-linear deformities",
                 f"bone-length error {d.key_bone_error:.2%} (key frames) -> {d.interpolated_bone_error:.2%} (between "
                 f"them); distance to the allowable space {d.distance:.3%} of the data's extent; patches keep "
                 f"{d.local_modes:.1f} of {d.n_modes} modes", _verdict(bones, outside),
                 {"bone-length error, key frames": _r(d.key_bone_error, 5),
                  "bone-length error, interpolated": _r(d.interpolated_bone_error, 5),
                  "distance to the model (of the extent)": _r(d.distance, 6), "local modes per patch":
                  _r(d.local_modes, 2), "modes": d.n_modes, "patch_variance_kept": model.patch_variance_kept})


@claim("7b")
def projection(model) -> Claim:
    """Claim 7b (v2), on what 7a found: does projection reduce the interpolated frames'
    bone-length error?"""
    d = m.interpolation_deformity(model)
    if d.interpolated_bone_error < (1 + REDUCTION) * d.key_bone_error:
        raise m.NotTestable(f"interpolation adds no bone-length error to remove ({d.key_bone_error:.2%} at the key "
                            f"frames, {d.interpolated_bone_error:.2%} between them)")
    fidelity = m.phase_matched_error(model, model.synthesize(project=False), model.synthesize())
    return Claim("7b", statement("7b"), "reduced by projection",
                 f"bone-length error between key frames {d.interpolated_bone_error:.2%} -> "
                 f"{d.projected_bone_error:.2%} projected; joint error against the captured stride "
                 f"{fidelity[0]:.2%} -> {fidelity[1]:.2%} of height (diagnostic)",
                 HOLDS if d.projected_bone_error <= (1 - REDUCTION) * d.interpolated_bone_error else FAILS,
                 {"bone-length error": [_r(d.interpolated_bone_error, 5), _r(d.projected_bone_error, 5)],
                  "joint error (fraction of height)": [_r(f, 5) for f in fidelity],
                  "patch_variance_kept": model.patch_variance_kept})

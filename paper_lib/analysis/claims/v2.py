"""Protocol v2, in one place: its rows (:data:`PROTOCOL_V2`), what was known when it was written
(:data:`FIXED_V2`), the amendments that made it from v1 after the second review
(:data:`AMENDMENTS`) and its verdicts of the claims they changed, each registered under ("v2",
its id); the others are v1's, registered for v2 unchanged (:func:`~.core.inherit`). The
thresholds it adds are named constants of :mod:`.protocol`; its errata are written with v3's
(:mod:`.v3`)."""

from __future__ import annotations

import numpy as np

from ... import paper
from . import measures as m
from . import protocol
from .core import Finding, Test, combine, inherit, rounded, verdict
from .protocol import (Amendment, CYCLE_SHARE, DEFORMITY_VARIANCE, DIAGNOSTIC_FPS, DOMINANT, ELBOW_K_MAX, ELBOW_RATIO,
                       ELBOW_WINDOW, FAILS, HOLDS, K_TOLERANCE, MULTIPLE_STRIDES, MULTIPLE_TOLERANCE, OUTSIDE, PARTLY,
                       PERIOD_TOLERANCE, QUICKLY, REDUCTION, Rule, SPACING_MIN_K, SPACING_P, STARTUP_SECONDS,
                       STRIDE_FRACTION, SWEEP_K_MAX)
from .v1 import multiples_above

# --- v2 as written ----------------------------------------------------------------------------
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

protocol.write("v2", PROTOCOL_V2, AMENDMENTS)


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

"""The protocol's measures: what is measured on a fitted model for each claim, before any
threshold is applied (the verdicts of :mod:`.v1`, :mod:`.v2` and :mod:`.v3` apply them).

A measure reads the model through its face only. When the data cannot support it (no
period, no cycle, a k outside the sweep, too few k) it raises :class:`NotTestable` with the
reason; any other error is a bug and propagates.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import PaperLibError
from ...method.clustering import CostCurve, natural_k
from ...method.markov import canonical_cycle
from ..synthesis import body_height
from .protocol import (BIN_SHARE, ELBOW_WINDOW, FRAMES_PER_CLUSTER, MULTIPLE_STRIDES, PERIOD_TOLERANCE, PHASE_BINS,
                       SPEED_TOLERANCE, STARTUP_MAJORITY, STARTUP_SECONDS, STRIDE_FRACTION, SWEEP_FACTOR)


class NotTestable(PaperLibError):
    """The data cannot test this claim (the message says why)."""


NO_PERIOD = "the training motion shows no period"


def require_period(model, cycle: bool = False):
    """Raise NotTestable when the motion has no period (or, with ``cycle``, the chain no cycle)."""
    if model.data_period_frames_ is None:
        raise NotTestable(NO_PERIOD)
    if cycle and not model.cycle_:
        raise NotTestable("the chain has no cycle")


# --- claim 1: the cost curve ------------------------------------------------------------------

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
        before, after = _slope(ks, costs, lo, k), _slope(ks, costs, k, hi)
        # a curve flat after k (no k-means cost curve is; a made-up one can be) has an elbow of
        # infinite strength there, whichever way the last bits of a zero slope round
        out_e.append(before / after if abs(after) > 1e-12 * max(abs(before), 1.0) else np.inf)
    return np.array(out_k), np.array(out_e)


def truncated(curve, k_max: int) -> CostCurve:
    """The cost curve up to ``k_max`` (each k is its own fit, so the costs are the same), its
    natural k by its rule re-read on that range."""
    keep = curve.ks <= k_max
    ks, costs = curve.ks[keep], curve.costs[keep]
    return CostCurve(ks, costs, curve.rule, curve.tol, natural_k(ks, costs, curve.rule, curve.tol),
                     curve.centres[:int(keep.sum())])


def calibration(curve, k: int):
    """The tolerances (as fractions of cost(1)) for which the gain rule gives natural k = ``k``:
    (low, high], or None when no tolerance does (a later cluster buys more than the k-th)."""
    gains = -np.diff(curve.costs) / curve.costs[0]  # gains[i]: what cluster ks[i] + 1 buys
    i = int(np.flatnonzero(curve.ks == k)[0]) if k in curve.ks else None
    if i is None or i == 0 or i >= len(gains):
        return None
    high, low = gains[i - 1], gains[i:].max()
    return (float(low), float(high)) if high > low else None


def power_law(curve) -> tuple[float, np.ndarray]:
    """(slope, fitted costs): the power law cost = c k^slope fitted to the cost curve by least
    squares on log-log axes, over all its k (claim 1a's null, v4: a curve with no preferred
    scale)."""
    ks, costs = np.asarray(curve.ks, dtype=float), np.asarray(curve.costs, dtype=float)
    keep = costs > 0
    if keep.sum() < 3:
        raise NotTestable("the cost curve has fewer than 3 positive costs")
    slope, intercept = np.polyfit(np.log(ks[keep]), np.log(costs[keep]), 1)
    return float(slope), np.exp(intercept) * ks ** slope


def kneedle(ks, costs) -> int | None:
    """The knee of a decreasing convex curve as the ``kneed`` library finds it (Satopaa et al.
    2011's Kneedle, its default sensitivity S = 1); None when it finds none."""
    from kneed import KneeLocator  # the reference implementation, imported only where it is used

    knee = KneeLocator(np.asarray(ks, dtype=float), np.asarray(costs, dtype=float), curve="convex",
                       direction="decreasing").knee
    return None if knee is None else int(round(float(knee)))


def knee_against_power_law(curve) -> tuple[int | None, int | None, float]:
    """Claim 1a's second measure (v4): (the cost curve's kneedle knee, the knee of the power law
    fitted to it, the power law's slope)."""
    slope, fitted = power_law(curve)
    return kneedle(curve.ks, curve.costs), kneedle(curve.ks, fitted), slope


def natural_k_at(curve, tol: float) -> int:
    """The natural k the gain rule gives the cost curve at tolerance ``tol`` (claim 1b, v4)."""
    return natural_k(curve.ks, curve.costs, "gain", tol)


# --- claim 2: the transition matrix -----------------------------------------------------------

def never_left(model) -> tuple[int, ...]:
    """Clusters whose p_ii is 1: never left for another (a convention, not a measurement)."""
    return tuple(int(s) for s in np.flatnonzero(np.diag(model.transitions_) == 1.0))


def self_transitions(model) -> np.ndarray:
    """p_ii of the clusters that are occupied and left at least once."""
    p = np.diag(model.transitions_)
    states = (model.occupancy_ > 0) & (p < 1.0)
    if not states.any():
        raise NotTestable("no state is ever left")
    return p[states]


# --- claims 3 and 6: the chain's cycles and the start-up -------------------------------------------

def has_startup(model, seconds: float = STARTUP_SECONDS) -> bool:
    """Whether the first training motion has a start-up: its gait onset comes at least
    ``seconds`` (:data:`~.protocol.STARTUP_SECONDS`) after its first frame."""
    return model.gait_onset() * model.frame_time_ >= seconds


def require_startup(model, seconds: float = STARTUP_SECONDS):
    """Raise NotTestable when the motion has no start-up."""
    if not has_startup(model, seconds):
        raise NotTestable(f"the motion has no start-up (steady gait from {model.gait_onset() * model.frame_time_:.2f} "
                          f"s, before {seconds:g} s)")


@dataclass(frozen=True)
class ChainCycle:
    """One cycle of the model's chain and the starts whose walks end on it."""

    states: tuple[int, ...]
    starts: tuple[int, ...]
    period_frames: float
    period_ratio: float | None  # to the data period (None without one)

    @property
    def covers_stride(self) -> bool:
        return self.period_ratio is not None and bool(self.period_ratio >= STRIDE_FRACTION)


def chain_cycles(model) -> tuple[ChainCycle, ...]:
    """Every cycle the model's chain walks end on, most starts first (ties: the longer), so
    that the first is the one the model plays (``cycle_``)."""
    data = model.data_period_frames_
    out = [ChainCycle(c, tuple(sorted(s)), model.cycle_period(c), None if data is None else model.cycle_period(c) / data)
           for c, s in model.cycles().items()]
    return tuple(sorted(out, key=lambda c: (-len(c.starts), -len(c.states), c.states)))


def startup_states(walk, majority: float = STARTUP_MAJORITY) -> tuple[int, ...]:
    """Clusters off the cycle more than ``majority`` of whose frames (in the first take) come
    before its gait onset."""
    onset = walk.gait_onset()
    first = walk.sequence_labels()[0]
    states = []
    for s in range(walk.n_clusters_):
        frames = np.flatnonzero(first == s)
        if s not in walk.cycle_ and len(frames) and np.mean(frames < onset) > majority:
            states.append(s)
    return tuple(states)


@dataclass(frozen=True)
class StartingUp:
    """Claim 3's measures on one model."""

    cycles: tuple[ChainCycle, ...]
    starts: int  # walks, one per start
    reach_a_cycle: int  # walks that end on a cycle, not in a dead end
    startup: tuple[int, ...]
    transitions_to_stride: dict  # start-up cluster -> transitions before a stride cycle (None: never)
    dead_ends: tuple[int, ...]

    @property
    def stride_cycles(self) -> set:
        return {c.states for c in self.cycles if c.covers_stride}


def starting_up(model) -> StartingUp:
    """Every cycle, the walks from every start, and how soon the start-up reaches a cycle
    that covers a stride (claim 3)."""
    require_period(model)
    cycles = chain_cycles(model)
    paths = model.paths()
    stride = {c.states for c in cycles if c.covers_stride}
    startup = startup_states(model)
    steps = {}
    for s in startup:
        p = model.path_from(s)
        steps[s] = len(p.transient) if canonical_cycle(p.cycle) in stride else None
    return StartingUp(cycles, len(paths), sum(bool(p.cycle) for p in paths), startup, steps,
                      tuple(sorted({p.dead_end for p in paths if p.dead_end is not None})))


def _steady_phases(model, own: bool = False):
    """(frame indices into the training frames, their phase in [0, 1)) of every frame from
    each sequence's gait onset on, phase 0 at the onset, one period per stride: the data's
    period, or with ``own`` each sequence's own (the data's where a sequence shows none)."""
    P = model.data_period_frames_
    periods = model.sequence_periods() if own else [P] * len(model.sequence_lengths_)
    idx, phase, start = [], [], 0
    for s, (n, own_p) in enumerate(zip(model.sequence_lengths_, periods)):
        onset = min(model.gait_onset(s), n - 1)
        f = np.arange(onset, n)
        p = own_p or P
        idx.append(start + f)
        phase.append(((f - onset) % p) / p)
        start += n
    return np.concatenate(idx), np.concatenate(phase)


def stride_coverage(model, states, bins: int = PHASE_BINS, bin_share: float = BIN_SHARE) -> float:
    """The share of a stride's ``bins`` phase bins (each take's own period, from gait onset on)
    in which more than ``bin_share`` of the steady frames lie in one of the clusters ``states``
    (claim 3, v3): how much of the stride a cycle through those clusters passes. A bin no steady
    frame falls in is not covered."""
    require_period(model)
    idx, phase = _steady_phases(model, own=True)
    on = np.isin(model.labels_[idx], list(states))
    b = np.minimum((phase * bins).astype(int), bins - 1)
    frames, inside = np.bincount(b, minlength=bins), np.bincount(b, weights=on, minlength=bins)
    return float(np.mean(inside > bin_share * np.maximum(frames, 1)))


@dataclass(frozen=True)
class Settling:
    """Claim 3's measures (v3) on one model: every cycle with the share of the stride its
    clusters cover, the walks from every start, and where each start-up cluster's walk goes."""

    cycles: tuple[ChainCycle, ...]
    coverage: tuple[float, ...]  # per cycle, :func:`stride_coverage`
    starts: int
    dead_ends: tuple[int, ...]
    startup: tuple[int, ...]
    to_cycle: dict  # start-up cluster -> (frames played before its cycle, that cycle's states or None, transitions)

    def stride_cycles(self, coverage: float) -> tuple:
        """The cycles (their states) whose coverage reaches ``coverage``."""
        return tuple(c.states for c, v in zip(self.cycles, self.coverage) if v >= coverage)


def settling(model, bin_share: float = BIN_SHARE, majority: float = STARTUP_MAJORITY) -> Settling:
    """Every cycle of the model's chain with its stride coverage, and the argmax walks of the
    start-up clusters, each cluster held for its expected visit 1 / (1 - p_ii) as the playback
    holds it (claim 3, v3)."""
    require_period(model)
    cycles = chain_cycles(model)
    p = np.diag(model.transitions_)
    dwell = np.where(p < 1, 1 / np.maximum(1 - p, 1e-300), np.inf)
    walks = {}
    for s in startup_states(model, majority):
        path = model.path_from(s)
        walks[s] = (float(dwell[list(path.transient)].sum()), canonical_cycle(path.cycle) if path.cycle else None,
                    len(path.transient))
    paths = model.paths()
    return Settling(cycles, tuple(stride_coverage(model, c.states, bin_share=bin_share) for c in cycles), len(paths),
                    tuple(sorted({q.dead_end for q in paths if q.dead_end is not None})), tuple(walks), walks)


def startup_enrichment(walk, majority: float = STARTUP_MAJORITY) -> tuple[float, float, tuple[int, ...]]:
    """(the share of the first take's start-up frames, before its gait onset, that lie in
    off-cycle clusters; the share of its steady frames that do; the start-up clusters) (claim 6b, v3)."""
    onset = walk.gait_onset()
    first = walk.sequence_labels()[0]
    off = ~np.isin(first, list(set(walk.cycle_)))
    before = np.arange(len(first)) < onset
    if not before.any() or before.all():
        raise NotTestable("the first take has no start-up frames or no steady ones")
    return float(off[before].mean()), float(off[~before].mean()), startup_states(walk, majority)


def take_periods(model) -> list[int]:
    """The periods of the training sequences that show one (claims 4 and 5b, v3)."""
    return [p for p in model.sequence_periods() if p is not None]


def require_fixed_speed(model, tolerance: float = SPEED_TOLERANCE):
    """Raise NotTestable when the model's takes have own periods differing by more than
    ``tolerance`` (the paper's "for fixed speeds of motion"): one pooled period then stands
    for two speeds."""
    periods = take_periods(model)
    if len(periods) > 1 and max(periods) / min(periods) - 1 > tolerance:
        raise NotTestable(f"the takes' own periods ({', '.join(map(str, periods))} frames) differ by more than "
                          f"{tolerance:.0%}: not one fixed speed")


# --- claims 4 and 5: one sweep over k ---------------------------------------------------------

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
    """A model at every k of its shape space: its period error, cycle length and key-frame spacing."""

    ks: np.ndarray
    period_error: np.ndarray  # NaN where the chain has no cycle (or the motion no period)
    spacing_cv: np.ndarray
    cycle_length: np.ndarray
    converged: np.ndarray  # whether the fuzzy k-means at k met its stopping rule

    @property
    def period_ratio(self) -> np.ndarray:
        """Model period / data period."""
        return 1 + self.period_error

    def upto(self, k_max: int) -> "KSweep":
        """The sweep's k up to ``k_max``."""
        keep = self.ks <= k_max
        return KSweep(self.ks[keep], self.period_error[keep], self.spacing_cv[keep], self.cycle_length[keep],
                      self.converged[keep])


def sweep_range(model) -> range:
    """k = 2..k_max of the model's cost curve (fewer when the motion has fewer frames)."""
    return range(2, min(int(model.cost_curve_.ks[-1]), model.n_frames_ - 1) + 1)


def sweep_end(model, k: int, factor: float = 1.0) -> int:
    """Where the sweep of claims 4 and 5 ends above a reference k (v3): :data:`~.protocol.SWEEP_FACTOR`
    x k, at most one cluster per :data:`~.protocol.FRAMES_PER_CLUSTER` training frames, times
    ``factor`` (the robustness perturbation of the sweep's end)."""
    return int(min(SWEEP_FACTOR * k, model.n_frames_ // FRAMES_PER_CLUSTER) * factor)


def k_sweep(model, ks=None) -> KSweep:
    """The model at every k of ``ks`` (default :func:`sweep_range`), on its shape space."""
    ks = list(sweep_range(model) if ks is None else ks)
    at = [model.space_.at(k, **model.settings) for k in ks]
    errors = [m.period_error() for m in at]  # None: no cycle (NaN in the sweep's array)
    return KSweep(np.array(ks), np.array([np.nan if e is None else e for e in errors]),
                  np.array([key_frame_spacing(m) for m in at]), np.array([len(m.cycle_) for m in at]),
                  np.array([m.csspdm_.fuzzy_.converged for m in at]))


def k_enter(sweep: KSweep, tolerance: float = PERIOD_TOLERANCE):
    """The smallest k from which the period stays within ``tolerance`` to the sweep's end
    (a k without a cycle breaks it); None when the last k is out."""
    ok = np.abs(sweep.period_error) <= tolerance  # NaN compares False
    if not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return int(sweep.ks[bad[-1] + 1]) if len(bad) else int(sweep.ks[0])


def strides(model) -> float:
    """How many of its own periods the training set holds (every sequence's frames)."""
    require_period(model)
    return model.n_frames_ / model.data_period_frames_


def require_strides_for_multiples(model):
    """Raise NotTestable when the training set is too short for any model period to reach a
    multiple of the data's (claim 5b, v2)."""
    n = strides(model)
    if n < MULTIPLE_STRIDES:
        raise NotTestable(f"the training set holds {n:.2f} of its periods: no model period can reach a multiple (a "
                          f"ratio of {MULTIPLE_STRIDES:g} or more)")


def period_error_at(sweep: KSweep, k: int) -> float:
    """The sweep's period error at k."""
    if k not in sweep.ks:
        raise NotTestable(f"k = {k} is outside the sweep (k = {sweep.ks[0]}..{sweep.ks[-1]})")
    e = float(sweep.period_error[sweep.ks == k][0])
    if not np.isfinite(e):
        raise NotTestable(f"the chain at k = {k} has no cycle")
    return e


# --- claim 7: interpolation and projection -----------------------------------------------------

def phase_matched_error(model, *played) -> list[float]:
    """For each played cycle B (rows at times 0..len(B)-1): the mean joint distance from the
    mean captured stride at the same phase, as a fraction of body height. The played cycle's
    phase is set by its key frames: the circular mean, over the key frames, of (mean phase of
    the cluster's captured frames - the key frame's time in the cycle); one stride and one phase
    for every B given (with and without projection, say)."""
    P = model.data_period_frames_
    idx, phase = _steady_phases(model)
    labels = model.labels_[idx]
    knots = np.concatenate([[0.0], np.cumsum(model.cycle_dwell_times())])[:-1] / model.cycle_period_frames_
    shifts = [np.angle(np.mean(np.exp(2j * np.pi * phase[labels == s]))) / (2 * np.pi) - t
              for s, t in zip(model.cycle_, knots) if np.any(labels == s)]
    offset = np.angle(np.mean(np.exp(2j * np.pi * np.array(shifts)))) / (2 * np.pi)
    real = model.training_poses()[idx]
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


@dataclass(frozen=True)
class Projection:
    """Claim 7's measures on one played cycle: (without, with) projection."""

    joint_error: tuple[float, float]  # against the captured stride at the same phase, of body height
    bone_length_error: tuple[float, float]


def projection_effect(model) -> Projection:
    """One cycle played with straight lines between key frames, without and with projection
    onto the closest allowable shape."""
    require_period(model, cycle=True)
    raw = model.synthesize(project=False)
    projected = model.closest_allowable(raw)[0]
    bone = tuple(float(model.bone_length_error(model.poses(b)).mean()) for b in (raw, projected))
    return Projection(tuple(phase_matched_error(model, raw, projected)), bone)


@dataclass(frozen=True)
class Deformity:
    """Claim 7's measures (v2) on one played cycle: the frames between its key frames against
    the key frames themselves."""

    key_bone_error: float  # mean bone-length error of the key frames
    interpolated_bone_error: float  # of the frames between them (straight lines)
    projected_bone_error: float  # of those frames after projection onto the closest allowable shape
    distance: float  # mean distance of the interpolated frames to the allowable space, of the data's extent
    local_modes: float  # mean local modes kept per patch
    n_modes: int  # modes of the linear PDM (a patch keeping all of them is a box: projection only clips)


def _between_key_frames(model):
    """One cycle played with straight lines between its key frames (no projection): (the
    frames that are not key frames, each one's (key frame before, key frame after, weight of the
    one after))."""
    require_period(model, cycle=True)
    played = model.synthesize(project=False)
    knots = np.concatenate([[0.0], np.cumsum(model.cycle_dwell_times())])
    t = np.arange(len(played))
    between = ~np.isclose(t[:, None], knots[None], atol=1e-9).any(axis=1)
    if not between.any():
        raise NotTestable("the played cycle has no frame between its key frames")
    t = np.mod(t[between], knots[-1])  # as the playback wraps time round the cycle
    before = np.searchsorted(knots, t, side="right") - 1
    weight = (t - knots[before]) / (knots[before + 1] - knots[before])
    return played[between], (before, (before + 1) % (len(knots) - 1), weight)


def interpolation_deformity(model) -> Deformity:
    """One cycle played with straight lines between its key frames (no projection): the
    key frames' deformity against that of the frames between them, and the latter after
    projection (claim 7, v2)."""
    B, _ = _between_key_frames(model)
    projected = model.closest_allowable(B)[0]
    extent = float(np.ptp(model.reduced_, axis=0).max())
    return Deformity(float(model.bone_length_error(model.poses(model.key_frames())).mean()),
                     float(model.bone_length_error(model.poses(B)).mean()),
                     float(model.bone_length_error(model.poses(projected)).mean()),
                     float(model.distance_to_model(B).mean() / extent),
                     float(np.mean([len(p.eigenvalues) for p in model.patches_])), model.n_modes_)


@dataclass(frozen=True)
class BlendedDeformity:
    """Claim 7's measures (v3) on one played cycle: each frame between two key frames against
    the blend of those key frames' bone-length errors at its position."""

    interpolated: float  # mean bone-length error of the frames between key frames (straight lines)
    blend: float  # mean, over the same frames, of (1 - w) e(before) + w e(after): the line's own weights
    projected: float  # of those frames after projection onto the closest allowable shape
    key: float  # plain mean over the key frames (v2's baseline; reported)
    distance: float  # mean distance of the frames to the allowable space, of the data's extent (reported)
    local_modes: float  # mean local modes kept per patch
    n_modes: int  # modes of the linear PDM

    @property
    def ratio(self) -> float:
        """Interpolated over blend: above 1 when interpolation deforms more than its key frames."""
        return self.interpolated / self.blend

    @property
    def reduction(self) -> float:
        """Projected over interpolated: below 1 when projection reduces the deformity."""
        return self.projected / self.interpolated


def blended_deformity(model) -> BlendedDeformity:
    """Claim 7a and 7b's measures (v3): the frames of one played cycle between its key frames,
    their bone-length error against the blend of their two key frames' errors at their
    position, and after projection."""
    B, (before, after, w) = _between_key_frames(model)
    key = model.bone_length_error(model.poses(model.key_frames()))
    projected = model.closest_allowable(B)[0]
    extent = float(np.ptp(model.reduced_, axis=0).max())
    return BlendedDeformity(float(model.bone_length_error(model.poses(B)).mean()),
                            float(np.mean((1 - w) * key[before] + w * key[after])),
                            float(model.bone_length_error(model.poses(projected)).mean()), float(key.mean()),
                            float(model.distance_to_model(B).mean() / extent),
                            float(np.mean([len(p.eigenvalues) for p in model.patches_])), model.n_modes_)


@dataclass(frozen=True)
class Shortening:
    """Claim 7's measures (v4) on one played cycle, per frame between two key frames and per bone
    (relative lengths, 1 = the skeleton's), each against a baseline at the frame's position on
    its line (the line's own weights): ``key``, the blend of the two key frames' bone lengths
    (a straight line between two poses can only shorten a bone, so ``key`` - frame >= 0 by the
    triangle inequality); ``captured``, the blend of the mean bone lengths of the captured frames
    of the two key frames' clusters, as the PDM reconstructs them. ``pdm_error`` is the PDM's own
    bending of the captured frames: their mean abs(length - 1)."""

    interpolated: np.ndarray  # (frames, bones): the frames between key frames
    projected: np.ndarray  # the same frames after projection onto the closest allowable shape
    key: np.ndarray  # the blend of the key frames' lengths at each frame
    captured: np.ndarray  # the blend of the key frames' clusters' captured frames' mean lengths
    pdm_error: float
    local_modes: float  # mean local modes kept per patch
    n_modes: int

    def baseline(self, against: str) -> np.ndarray:
        if against not in ("key", "captured"):
            raise ValueError(f"against must be 'key' or 'captured'; got {against!r}")
        return self.key if against == "key" else self.captured

    def shortening(self, against: str, projected: bool = False) -> float:
        """Mean signed shortening, baseline minus the frames' lengths (positive: shorter)."""
        return float(np.mean(self.baseline(against) - (self.projected if projected else self.interpolated)))

    def shortening_percentile(self, q: float) -> float:
        """The signed shortening against the key frames at percentile ``q`` of every frame and bone."""
        return float(np.percentile(self.key - self.interpolated, q))

    def skeleton_error(self, projected: bool = False) -> float:
        """Mean abs(length - 1) of the frames' bones: their deviation from the skeleton's lengths."""
        return float(np.mean(np.abs((self.projected if projected else self.interpolated) - 1)))

    def scatter(self, against: str, projected: bool = False) -> float:
        """Mean abs(frame's length - baseline) per bone: how far bones move either way."""
        return float(np.mean(np.abs((self.projected if projected else self.interpolated) - self.baseline(against))))


def shortening(model) -> Shortening:
    """Claim 7a and 7b's measures (v4): :class:`Shortening` of one played cycle."""
    B, (before, after, w) = _between_key_frames(model)
    cycle = np.asarray(model.cycle_)
    lengths = model.relative_bone_lengths
    key = lengths(model.poses(model.key_frames()))
    captured = lengths(model.poses(model.reduced_))
    members = np.stack([captured[model.labels_ == c].mean(axis=0) for c in cycle])  # every cluster has members
    w = w[:, None]
    return Shortening(lengths(model.poses(B)), lengths(model.poses(model.closest_allowable(B)[0])),
                      (1 - w) * key[before] + w * key[after], (1 - w) * members[before] + w * members[after],
                      float(np.mean(np.abs(captured - 1))), float(np.mean([len(p.eigenvalues) for p in model.patches_])),
                      model.n_modes_)


def bending_percentile(model, q: float) -> float:
    """The PDM's own bending of the captured frames' bones at percentile ``q`` (of every frame and
    bone: abs(length / skeleton's - 1)) (claim 7a's second measure, v5)."""
    return float(np.percentile(np.abs(model.relative_bone_lengths(model.poses(model.reduced_)) - 1), q))

"""Playback: step 8 (section 3.4, Figs. 10-11).

The patch means along the highest-probability cycle are the key frames
(:meth:`ModelAtK.key_frames <paper_lib.method.at_k.ModelAtK.key_frames>`). Linear
interpolation between consecutive key frames smooths the animation but bends the body
slightly (a straight line between two poses is not a pose); projecting each interpolated
frame to the closest allowable shape of the CSSPDM reduces that (:func:`synthesize`). Two
deformity measures say by how much: the bone-length error against the skeleton, and the
distance from the frame to the nearest patch.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .._validation import as_data_matrix, check_range
from .markov import runs

CURVES = ("linear", "cubic")
SYNTHESIS_MODES = ("cycle", "sample")


def through_keys(keys, durations, times, closed: bool = True, curve: str = "linear") -> np.ndarray:
    """Points at ``times`` (in frames) on a curve through key frames, key i lasting
    ``durations[i]`` frames. ``closed``: the last key leads back to the first and time wraps
    round; otherwise the curve holds the last key. ``curve="linear"`` joins keys by straight
    lines (the paper's playback); ``"cubic"`` by a C2 cubic spline, periodic on a cycle: the
    smooth piecewise-polynomial curve the paper suggests fitting through the key frames."""
    keys = as_data_matrix(keys, name="keys")
    if curve not in CURVES:
        raise ParameterError(f"curve must be one of {', '.join(CURVES)}; got {curve!r}")
    durations = np.asarray(durations, dtype=float)
    if durations.shape != (len(keys),) or np.any(~np.isfinite(durations)) or np.any(durations <= 0):
        raise ParameterError("durations must be one positive finite number per key frame")
    knots = np.concatenate([[0.0], np.cumsum(durations)])
    pts = np.vstack([keys, keys[:1]]) if closed else np.vstack([keys, keys[-1:]])
    t = np.asarray(times, dtype=float)
    t = np.mod(t, knots[-1]) if closed else np.clip(t, 0, knots[-1])
    if curve == "cubic" and len(keys) >= 3:
        from scipy.interpolate import CubicSpline  # 0.3-0.8 s to import: only for the curve that needs it

        return CubicSpline(knots, pts, bc_type="periodic" if closed else "not-a-knot")(t)
    return np.column_stack([np.interp(t, knots, pts[:, d]) for d in range(pts.shape[1])])


def roughness(B, frame_time: float) -> float:
    """Mean squared acceleration of a trajectory B (n, t) in reduced units per s^2: how
    jerky a playback is. A straight-line interpolation concentrates it at the key frames."""
    acc = np.diff(np.asarray(B, dtype=float), n=2, axis=0) / frame_time ** 2
    return float(np.mean(np.sum(acc ** 2, axis=1)))


def _bones(poses, parents, lengths) -> tuple[np.ndarray, np.ndarray]:
    """(each bone's length in each pose (n, J, 3), the skeleton's), bones of zero length in the
    skeleton left out."""
    poses = np.asarray(poses, dtype=float)
    parents, lengths = np.asarray(parents), np.asarray(lengths, dtype=float)
    child = np.flatnonzero((parents >= 0) & (lengths > 0))
    return np.linalg.norm(poses[:, child] - poses[:, parents[child]], axis=2), lengths[child]


def relative_bone_lengths(poses, parents, lengths) -> np.ndarray:
    """Each bone's length in each pose (n, J, 3) over the skeleton's (n, bones): 1 where a
    bone keeps its length, below 1 where it is shortened."""
    got, skeleton = _bones(poses, parents, lengths)
    return got / skeleton


def bone_length_error(poses, parents, lengths) -> np.ndarray:
    """Mean relative bone-length error of each pose (n, J, 3) against the skeleton's lengths.
    Bones of zero length in the skeleton are left out."""
    got, skeleton = _bones(poses, parents, lengths)
    return (np.abs(got - skeleton) / skeleton).mean(axis=1)


def sample_labels(model, n_frames: int, random_state: int = 0) -> np.ndarray:
    """A label sequence sampled from a model's chain (of its order), starting on the cycle's
    first state (or, when the chain has no cycle, on its most occupied state)."""
    start = model.cycle_[0] if model.cycle_ else int(np.argmax(model.occupancy_))
    return model.chain_.sample(n_frames, start=start, random_state=random_state)


def synthesize(model, n_frames: int | None = None, mode: str = "cycle", curve: str = "linear", project: bool = True,
               random_state: int = 0, variation: bool = False) -> np.ndarray:
    """New motion from a model (:class:`~paper_lib.method.at_k.ModelAtK`) as reduced coordinates
    (n_frames, t); ``model.poses`` turns it into joints.

    ``mode="cycle"``: the highest-probability cycle, key frames held for their dwell times,
    repeated (by default one pass: the cycle's period, rounded); ``mode="sample"``: a label
    sequence sampled from the chain (:func:`sample_labels`), the visited patch means held for
    the sampled durations. ``curve``: straight lines between key frames (the paper's playback)
    or a cubic spline (see :func:`through_keys`). ``project``: move each frame to its closest
    allowable shape (section 3.4).

    ``variation`` (sample mode): each visit to a patch draws its key shape from the patch's own
    modes, mean + sum_i z_i sqrt(lambda_i) phi_i with z_i ~ N(0, 1) clipped to the +-bound box
    (the paper: the model "represents statistically how the models can deform from this mean
    trajectory"). One draw per visit, joined by the same curve as the means, so the variation
    changes smoothly and never flickers. The cycle mode needs a cycle and a periodic motion; the
    sample mode works on any model."""
    if mode not in SYNTHESIS_MODES:
        raise ParameterError(f"mode must be one of {', '.join(SYNTHESIS_MODES)}; got {mode!r}")
    if curve not in CURVES:
        raise ParameterError(f"curve must be one of {', '.join(CURVES)}; got {curve!r}")
    if mode == "cycle":
        _require_cycle(model)
    if variation and mode != "sample":
        raise ParameterError("variation needs mode='sample' (the cycle replays the patch means)")
    if n_frames is None and not np.isfinite(model.cycle_period_frames_):
        raise ParameterError("n_frames is needed: the model has no cycle period to default to")
    n = int(round(model.cycle_period_frames_)) if n_frames is None else n_frames
    check_range("n_frames", n, 1, integer=True)
    times = np.arange(n)
    if mode == "cycle":
        B = through_keys(model.key_frames(), model.cycle_dwell_times(), times, closed=True, curve=curve)
    else:
        visited, frames = runs(sample_labels(model, n, random_state))
        keys = model.patch_means_[visited]
        if variation:
            keys = keys + _patch_variation(model, visited, random_state)
        B = through_keys(keys, frames, times, closed=False, curve=curve)
    return model.closest_allowable(B)[0] if project else B


def _patch_variation(model, visited, random_state) -> np.ndarray:
    """One draw from each visited patch's modes: (len(visited), t) offsets from the means."""
    rng = np.random.default_rng([random_state, 1])  # a stream of its own, apart from the labels'
    out = np.zeros((len(visited), model.n_modes_))
    for i, s in enumerate(visited):
        patch = model.patches_[s]
        z = np.clip(rng.standard_normal(len(patch.eigenvalues)), -model.bound, model.bound)
        out[i] = (z * np.sqrt(patch.eigenvalues)) @ patch.modes
    return out


def _require_cycle(model):
    if not model.cycle_:
        raise ParameterError("the cycle mode needs a cycle, and this model's chain has none (every path "
                             "ends in a dead end); use mode='sample'")
    if model.data_period_frames_ is None:
        raise ParameterError("the cycle mode needs a cyclic motion, and the training motion shows no "
                             "period; use mode='sample'")


def travel(model, poses, start=None) -> np.ndarray:
    """Poses (n, J, 3) of the aligned frame moved forward at the training motion's mean
    horizontal velocity, from ``start`` (x, z; default: where the first training motion's root
    starts): the synthesised walk walks. Needs ``alignment="root-horizontal"``, whose poses keep
    their height and facing and lose only the horizontal travel."""
    if model.alignment != "root-horizontal":
        raise ParameterError(f"travel needs alignment='root-horizontal'; this model uses {model.alignment!r}")
    poses = np.array(poses, dtype=float)
    x0, z0 = model.template_.positions[0, 0, [0, 2]] if start is None else start
    shift = np.arange(len(poses))[:, None] * model.frame_time_ * model.velocity_ + [x0, 0.0, z0]
    return poses + shift[:, None, :]

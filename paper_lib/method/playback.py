"""Playback: step 8 (section 3.4, Figs. 10-11).

The patch means along the highest-probability cycle are the key frames
(:meth:`MotionModel.key_frames <paper_lib.method.model.MotionModel.key_frames>`). Linear
interpolation between consecutive key frames smooths the animation but bends the body
slightly (a straight line between two poses is not a pose); projecting each interpolated
frame to the closest allowable shape of the CSSPDM reduces that. Two deformity measures
say by how much: the bone-length error against the skeleton, and the distance from the
frame to the nearest patch.
"""

from __future__ import annotations

import numpy as np

from ..errors import ParameterError
from .._validation import as_data_matrix

CURVES = ("linear", "cubic")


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


def bone_length_error(poses, parents, lengths) -> np.ndarray:
    """Mean relative bone-length error of each pose (n, J, 3) against the skeleton's lengths.
    Bones of zero length in the skeleton are left out."""
    poses = np.asarray(poses, dtype=float)
    parents = np.asarray(parents)
    child = np.flatnonzero((parents >= 0) & (np.asarray(lengths) > 0))
    got = np.linalg.norm(poses[:, child] - poses[:, parents[child]], axis=2)
    return (np.abs(got - lengths[child]) / lengths[child]).mean(axis=1)

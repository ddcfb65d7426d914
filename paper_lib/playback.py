"""Playback: step 8 (section 3.4, Figs. 10-11).

The patch means along the highest-probability cycle are the key frames. Linear
interpolation between consecutive key frames smooths the animation but bends the body
slightly (a straight line between two poses is not a pose); projecting each interpolated
frame to the closest allowable shape of the CSSPDM reduces that. Two deformity measures
say by how much: the bone-length error against the skeleton, and the distance from the
frame to the nearest patch.
"""

from __future__ import annotations

import numpy as np

from .validation import as_data_matrix, check_range


def key_frames(csspdm, cycle) -> np.ndarray:
    """Patch means (in the reduced space) along the cycle, in order: (len(cycle), t)."""
    return np.array([csspdm.patches_[s].mean for s in cycle])


def interpolate(keys, n_frames: int, durations=None, closed: bool = True) -> np.ndarray:
    """``n_frames`` frames linearly interpolated between key frames.

    Key frame i is held for ``durations[i]`` frames' worth of time (equal by default; pass
    the chain's dwell times to play the cycle at the model's own speed). With ``closed``
    the last key frame leads back to the first, as on a cycle; the frames are sampled at
    equal times over one pass.
    """
    keys = as_data_matrix(keys, name="keys")
    check_range("n_frames", n_frames, 1, integer=True)
    durations = np.ones(len(keys)) if durations is None else np.asarray(durations, dtype=float)
    if durations.shape != (len(keys),) or np.any(~np.isfinite(durations)) or np.any(durations <= 0):
        raise ValueError("durations must be one positive finite number per key frame")
    pts = np.vstack([keys, keys[:1]]) if closed else keys
    knots = np.concatenate([[0.0], np.cumsum(durations if closed else durations[:-1])])
    total = knots[-1]
    t = np.arange(n_frames) * total / (n_frames if closed else max(n_frames - 1, 1))
    return np.column_stack([np.interp(t, knots, pts[:, d]) for d in range(pts.shape[1])])


def bone_length_error(poses, parents, lengths) -> np.ndarray:
    """Mean relative bone-length error of each pose (n, J, 3) against the skeleton's lengths.
    Bones of zero length in the skeleton are left out."""
    poses = np.asarray(poses, dtype=float)
    parents = np.asarray(parents)
    child = np.flatnonzero((parents >= 0) & (np.asarray(lengths) > 0))
    got = np.linalg.norm(poses[:, child] - poses[:, parents[child]], axis=2)
    return (np.abs(got - lengths[child]) / lengths[child]).mean(axis=1)

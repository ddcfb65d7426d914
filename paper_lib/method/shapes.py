"""Shape vectors and alignment: steps 1-2 of the method (paper section 2).

One frame of J 3D points becomes one row of an N x 3J training matrix. Classic PDMs align
the shapes (translation, rotation, scale) before PCA; for motion that is a choice:

``"none"``
    world positions as captured: the walk's forward travel dominates the variance.
``"root-horizontal"`` (default)
    subtract the root joint's horizontal (X, Z; Y is up) position from every point of the
    frame. Body orientation, height changes and the vertical bounce of the gait remain, as
    they do in marker data of a subject on a treadmill or seen by a tracking camera.
``"procrustes"``
    generalised Procrustes analysis: every frame's centroid, scale and 3D rotation are
    fitted to the mean shape.

Several motions (several trials of one movement) are stacked; ``lengths`` keeps where each
sequence ends, so that transitions are later counted within sequences only.

Subjects differ in size. ``size="height"`` scales each motion about its root's first position
so that its skeleton's standing height (the vertical extent of its rest pose) equals the first
motion's; ``"auto"`` (the default) does so only when the motions' skeletons differ (several
subjects), and ``"none"`` never. The scale of each motion is kept in ``TrainingSet.size_scale``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._geometry import kabsch
from ..errors import ParameterError

ALIGNMENTS = ("none", "root-horizontal", "procrustes")
SIZES = ("auto", "height", "none")


def standing_height(motion) -> float:
    """The vertical extent of the motion's skeleton in its rest pose (every channel zero),
    end sites included: the subject's height in the file's units."""
    from ..data.bvh import forward_kinematics

    rest = forward_kinematics(motion.skeleton, np.zeros((1, motion.skeleton.n_channels)))[0]
    return float(np.ptp(rest[:, 1]))


def size_scales(motions, size: str = "auto") -> np.ndarray:
    """The factor each motion's positions are scaled by (see module docstring)."""
    if size not in SIZES:
        raise ParameterError(f"size must be one of {', '.join(SIZES)}; got {size!r}")
    same = all(np.array_equal(m.skeleton.offsets, motions[0].skeleton.offsets) for m in motions)
    if size == "none" or (size == "auto" and same):
        return np.ones(len(motions))
    heights = np.array([standing_height(m) for m in motions])
    if np.any(heights <= 0):
        raise ParameterError("a skeleton has no height in its rest pose: pass size='none'")
    return heights[0] / heights


@dataclass(frozen=True)
class TrainingSet:
    """The N x 3J training matrix and what is needed to map rows back to poses.

    ``translation`` (N, 3), ``rotation`` (N, 3, 3) and ``scale`` (N,) are the per-frame
    transform that was removed: ``aligned = scale * (world - translation) @ rotation``.
    """

    X: np.ndarray
    lengths: tuple[int, ...]
    n_points: int
    alignment: str
    size_scale: tuple[float, ...]
    translation: np.ndarray
    rotation: np.ndarray
    scale: np.ndarray

    @property
    def n_frames(self) -> int:
        return self.X.shape[0]

    def split(self, per_frame) -> list[np.ndarray]:
        """Split an array with one entry per frame into one array per sequence."""
        return np.split(np.asarray(per_frame), np.cumsum(self.lengths)[:-1])

    def to_poses(self, X, frames=None) -> np.ndarray:
        """Rows of X as (n, J, 3) poses. With ``frames`` (training frame indices, one per row)
        the removed transform of those frames is put back, giving world positions."""
        P = np.asarray(X, dtype=float).reshape(-1, self.n_points, 3)
        if frames is None:
            return P
        frames = np.asarray(frames)
        return (np.einsum("npj,nij->npi", P, self.rotation[frames]) / self.scale[frames, None, None]
                + self.translation[frames, None, :])


def shape_matrix(motions, alignment: str = "root-horizontal", root: int = 0,
                 procrustes_iterations: int = 20, size: str = "auto") -> TrainingSet:
    """Stack one or more motions into an aligned training matrix (see module docstring)."""
    from ..data.bvh import Motion

    if isinstance(motions, Motion):
        motions = [motions]
    motions = list(motions)
    if not motions:
        raise ParameterError("shape_matrix needs at least one motion")
    if alignment not in ALIGNMENTS:
        raise ParameterError(f"alignment must be one of {', '.join(ALIGNMENTS)}; got {alignment!r}")
    shapes = {m.positions.shape[1] for m in motions}
    if len(shapes) != 1:
        raise ParameterError(f"all motions must have the same points; got point counts {sorted(shapes)}")
    scales = size_scales(motions, size)
    W = np.concatenate([m.positions if s == 1 else m.positions[0, root] + s * (m.positions - m.positions[0, root])
                        for m, s in zip(motions, scales)])
    n, J, _ = W.shape
    translation = np.zeros((n, 3))
    rotation = np.broadcast_to(np.eye(3), (n, 3, 3)).copy()
    scale = np.ones(n)
    if alignment == "root-horizontal":
        translation[:, [0, 2]] = W[:, root, [0, 2]]
    elif alignment == "procrustes":
        translation = W.mean(axis=1)
        C = W - translation[:, None]
        extent = np.linalg.norm(C, axis=(1, 2))
        scale = extent.mean() / extent  # keep the data's own units: unit mean size would hide them
        C = C * scale[:, None, None]
        mean = C[0]
        for _ in range(procrustes_iterations):
            rotation = kabsch(C, mean)
            new_mean = np.einsum("npi,nij->pj", C, rotation) / n
            new_mean *= extent.mean() / np.linalg.norm(new_mean)
            if np.allclose(new_mean, mean, atol=1e-10):
                break
            mean = new_mean
    A = np.einsum("npi,nij->npj", (W - translation[:, None]) * scale[:, None, None], rotation)
    return TrainingSet(X=A.reshape(n, 3 * J), lengths=tuple(m.n_frames for m in motions), n_points=J,
                       alignment=alignment, size_scale=tuple(float(s) for s in scales), translation=translation,
                       rotation=rotation, scale=scale)

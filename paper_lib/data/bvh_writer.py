"""BVH writing: joint positions back to joint rotations on a training skeleton, the inverse of
:func:`~paper_lib.data.bvh.read_bvh`.

A synthesised motion is a sequence of joint positions; animation tools want a skeleton and
joint rotations. Every joint's world rotation is solved from where its children are:

* a joint with several children (the hips, the upper spine) takes the rotation that best maps
  their rest offsets onto the observed child directions, all together (Kabsch); a child with a
  zero offset (CMU's hip, shoulder and neck joints sit on their parent) lends its own children;
* a joint with one child takes the smallest rotation, from its rest orientation under the
  solved parent, that points the bone at the child: positions say nothing of the twist about
  a bone, so the twist is the rest pose's, and it cannot jump from frame to frame;
* a joint with no child (toes, head, finger tips) keeps its rest orientation under its parent.

The rest orientation of a joint is the mean of its local rotations in the template motion (the
training data). Local rotations are written as Euler angles in each joint's own channel order,
unwrapped over time so that no angle jumps by 360 degrees. Bone lengths are the skeleton's:
where the positions bend a bone (the linear PDM does, slightly), the written joint lies on the
bone's direction at the skeleton's length.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .._atomic import atomic_path
from .._geometry import kabsch
from ..errors import ParameterError
from .bvh import Motion, Skeleton

_EPS = 1e-9


def _swing(a, b) -> np.ndarray:
    """The smallest rotations (n, 3, 3) taking directions a (n, 3) to directions b (n, 3)."""
    a = a / np.linalg.norm(a, axis=1, keepdims=True)
    b = b / np.linalg.norm(b, axis=1, keepdims=True)
    axis = np.cross(a, b)
    sin, cos = np.linalg.norm(axis, axis=1), np.einsum("ni,ni->n", a, b)
    angle = np.arctan2(sin, cos)
    # Antiparallel: any axis perpendicular to a will do.
    flip = sin < _EPS
    other = np.where(np.abs(a[:, :1]) < 0.9, [[1.0, 0, 0]], [[0, 1.0, 0]])
    axis = np.where(flip[:, None], np.cross(a, other), axis)
    axis /= np.maximum(np.linalg.norm(axis, axis=1, keepdims=True), _EPS)
    from scipy.spatial.transform import Rotation  # half a second to import: only when a BVH is written

    return Rotation.from_rotvec(axis * angle[:, None]).as_matrix()


def _rotation_columns(skeleton: Skeleton):
    """Per point: (column indices of its rotation channels, their axis sequence)."""
    out, col = [], 0
    for chans in skeleton.channels:
        rot = [i for i, c in enumerate(chans) if c.endswith("rotation")]
        out.append(([col + i for i in rot], "".join(chans[i][0] for i in rot)))
        col += len(chans)
    return out


def rest_rotations(template: Motion) -> np.ndarray:
    """Each point's mean local rotation (J_all, 3, 3) over the template's frames (identity
    for points without rotation channels)."""
    from scipy.spatial.transform import Rotation

    out = np.broadcast_to(np.eye(3), (len(template.skeleton.names), 3, 3)).copy()
    for j, (cols, seq) in enumerate(_rotation_columns(template.skeleton)):
        if cols:
            out[j] = Rotation.from_euler(seq, template.values[:, cols], degrees=True).mean().as_matrix()
    return out


def solve_rotations(template: Motion, positions) -> np.ndarray:
    """Channel values (n, channels) on the template's skeleton that put its joints where
    ``positions`` (n, J, 3, the template's points in order) say (see module docstring)."""
    from scipy.spatial.transform import Rotation

    sk = template.skeleton
    positions = np.asarray(positions, dtype=float)
    keep = template.points
    if positions.ndim != 3 or positions.shape[1:] != (len(keep), 3):
        raise ParameterError(f"positions must be (frames, {len(keep)}, 3) for this skeleton; got {positions.shape}")
    if not np.all(np.isfinite(positions)):
        raise ParameterError("positions hold NaN or infinity")
    n, J = len(positions), len(sk.names)
    P = np.full((n, J, 3), np.nan)
    P[:, keep] = positions
    children = [np.flatnonzero((sk.parents == j) & ~sk.is_end_site) for j in range(J)]
    rest = rest_rotations(template)
    world = np.zeros((n, J, 3, 3))
    values = np.zeros((n, sk.n_channels))
    columns = _rotation_columns(sk)
    col = 0
    for j in range(J):
        if sk.is_end_site[j]:
            continue
        p = sk.parents[j]
        parent = world[:, p] if p >= 0 else np.broadcast_to(np.eye(3), (n, 3, 3))
        pairs = []
        for c in children[j]:
            if np.linalg.norm(sk.offsets[c]) > _EPS:
                pairs.append((sk.offsets[c], P[:, c] - P[:, j]))
            else:  # a joint on top of this one: its children show where this one points
                pairs += [(sk.offsets[g], P[:, g] - P[:, j]) for g in children[c]
                          if np.linalg.norm(sk.offsets[g]) > _EPS]
        reference = parent @ rest[j]
        if len(pairs) >= 2:
            world[:, j] = kabsch(np.stack([d for _, d in pairs], axis=1), np.array([o for o, _ in pairs]))
        elif len(pairs) == 1:
            o, d = pairs[0]
            world[:, j] = _swing(reference @ o, d) @ reference
        else:
            world[:, j] = reference
        local = np.transpose(parent, (0, 2, 1)) @ world[:, j]
        chans = sk.channels[j]
        cols, seq = columns[j]
        for i, c in enumerate(chans):
            if c.endswith("position"):  # the root: its position less its offset, in the parent frame
                values[:, col + i] = P[:, j, "XYZ".index(c[0])] - sk.offsets[j]["XYZ".index(c[0])]
        if cols:
            angles = Rotation.from_matrix(local).as_euler(seq, degrees=True)
            values[:, cols] = np.degrees(np.unwrap(np.radians(angles), axis=0))
        col += len(chans)
    return values


def _number(x: float) -> str:
    return f"{x:.10g}"


def bvh_text(skeleton: Skeleton, values, frame_time: float) -> str:
    """A BVH file: the skeleton's hierarchy (names, offsets, channel orders) and the values."""
    values = np.asarray(values, dtype=float)
    if values.ndim != 2 or values.shape[1] != skeleton.n_channels:
        raise ParameterError(f"values must be (frames, {skeleton.n_channels}); got {values.shape}")
    if not (np.isfinite(frame_time) and frame_time > 0):
        raise ParameterError(f"frame_time must be a positive number of seconds, got {frame_time!r}")
    children = {j: np.flatnonzero(skeleton.parents == j) for j in range(len(skeleton.names))}
    lines = ["HIERARCHY"]

    def block(j, depth):
        pad = "  " * depth
        offset = " ".join(_number(v) for v in skeleton.offsets[j])
        if skeleton.is_end_site[j]:
            lines.extend([f"{pad}End Site", pad + "{", f"{pad}  OFFSET {offset}", pad + "}"])
            return
        lines.append(f"{pad}{'ROOT' if skeleton.parents[j] < 0 else 'JOINT'} {skeleton.names[j]}")
        lines.append(pad + "{")
        lines.append(f"{pad}  OFFSET {offset}")
        chans = skeleton.channels[j]
        lines.append(f"{pad}  CHANNELS {len(chans)} {' '.join(chans)}")
        for c in children[j]:
            block(c, depth + 1)
        lines.append(pad + "}")

    block(0, 0)
    lines += ["MOTION", f"Frames: {len(values)}", f"Frame Time: {_number(frame_time)}"]
    lines += [" ".join(f"{v:.6f}" for v in row) for row in values]
    return "\n".join(lines) + "\n"


def write_bvh(path, template: Motion, positions, frame_time: float) -> Path:
    """Write joint positions (n, J, 3) as a BVH file on the template's skeleton, through a
    temporary file; returns the path."""
    path = Path(path)
    if path.suffix.lower() != ".bvh":
        raise ParameterError(f"{path}: BVH files are written as .bvh")
    text = bvh_text(template.skeleton, solve_rotations(template, positions), frame_time)
    with atomic_path(path) as tmp:
        tmp.write_text(text)
    return path

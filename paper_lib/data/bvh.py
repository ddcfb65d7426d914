"""BVH reading and forward kinematics: step 1 of the method (the shape vector).

The paper's training data are 3D marker trajectories. We use the CMU motion-capture
database in Bruce Hahne's BVH conversion and turn each frame into the world positions of
the skeleton's joints by forward kinematics, which is the same kind of data: one 3D point
per body location per frame.

Conventions, exactly as a BVH file declares them:

* each joint's channels are read in the order of its ``CHANNELS`` line;
* rotation channels compose in that order as intrinsic rotations, so
  ``Zrotation Yrotation Xrotation`` gives ``R = Rz @ Ry @ Rx`` (angles in degrees);
* a joint's world position is ``p_parent + R_parent @ (offset + translation)``, where
  ``translation`` comes from its position channels (only the root has them in CMU files).

No maintained PyPI package does vectorised BVH forward kinematics with line-numbered
errors (``bvh`` only parses; ``pymo`` is unmaintained and loops over frames in pandas), so
this module is a small one. Its rotation matrices are products of the three elementary
rotations (:func:`euler_matrices`, a few lines, tested against
:class:`scipy.spatial.transform.Rotation`), because importing scipy's rotations (scipy.spatial
and scipy.sparse with it) takes half a second, longer than reading and fitting a walk;
resampling, which needs slerp, imports them when it is asked for.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from ..errors import (
    EmptyFileError,
    FrameCountError,
    HierarchySyntaxError,
    MissingMotionError,
    MotionHeaderError,
    NonFiniteValueError,
    NonNumericValueError,
    ParameterError,
    TruncatedHierarchyError,
    UnknownChannelError,
    ValueCountError,
)

CHANNEL_NAMES = ("Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation")


@dataclass(frozen=True)
class Skeleton:
    """The HIERARCHY section: points in file order (parents before children).

    ``is_end_site`` marks ``End Site`` points, which have an offset but no channels.
    """

    names: tuple[str, ...]
    parents: np.ndarray
    offsets: np.ndarray
    channels: tuple[tuple[str, ...], ...]
    is_end_site: np.ndarray

    @property
    def n_channels(self) -> int:
        return sum(len(c) for c in self.channels)

    def bone_lengths(self) -> np.ndarray:
        """Length of the bone from each point's parent to it (0 for the root)."""
        return np.linalg.norm(self.offsets, axis=1)


@dataclass(frozen=True)
class Body:
    """The points of a motion's ``positions``, as a figure needs them: names, parent index
    of each (-1 for the root) and the skeleton's bone length from the parent (0 for the root)."""

    names: tuple[str, ...]
    parents: np.ndarray
    bone_lengths: np.ndarray


@dataclass(frozen=True)
class Motion:
    """A BVH motion: channel values, the skeleton, and the world positions they give.

    ``positions`` has shape ``(n_frames, n_points, 3)``; the points are the joints, plus
    the end sites when the file was read with ``include_end_sites=True``. ``names``,
    ``parents`` and ``offsets`` describe those same points. ``dropped_reference_pose`` says
    whether the file's first motion line was a reference pose and left out (see :func:`read_bvh`).
    """

    skeleton: Skeleton
    values: np.ndarray = field(repr=False)
    frame_time: float
    source: str
    include_end_sites: bool = False
    dropped_reference_pose: bool = False
    positions: np.ndarray = field(init=False, repr=False)

    def __post_init__(self):
        object.__setattr__(self, "positions", forward_kinematics(self.skeleton, self.values)[:, self.points])

    @property
    def points(self) -> np.ndarray:
        """The skeleton points ``positions`` holds, in order: every joint, and the end sites when
        ``include_end_sites``."""
        return np.flatnonzero(self.include_end_sites | ~self.skeleton.is_end_site)

    @property
    def n_frames(self) -> int:
        return self.values.shape[0]

    @property
    def fps(self) -> float:
        return 1.0 / self.frame_time

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.skeleton.names[i] for i in self.points)

    @property
    def parents(self) -> np.ndarray:
        """Parent index of each point within ``positions`` (-1 for the root)."""
        keep = self.points
        remap = np.full(len(self.skeleton.names), -1)
        remap[keep] = np.arange(len(keep))
        return np.where(self.skeleton.parents[keep] >= 0, remap[self.skeleton.parents[keep]], -1)

    @property
    def offsets(self) -> np.ndarray:
        return self.skeleton.offsets[self.points]

    def bone_lengths(self) -> np.ndarray:
        """The skeleton's bone lengths for the points in ``positions`` (0 for the root)."""
        return np.linalg.norm(self.offsets, axis=1)

    @property
    def body(self) -> Body:
        return Body(self.names, self.parents, self.bone_lengths())

    def resample(self, fps: float) -> "Motion":
        """The same motion at another frame rate.

        Rotations are interpolated by spherical linear interpolation (slerp) per joint and
        translations linearly, so every resampled frame is still a rigid pose of the same
        skeleton. At an integer divisor of the capture rate (120 -> 60 -> 30 fps) the
        result is every n-th original frame, up to the rounding of the file's frame time
        (CMU files say 0.0083333 s for 1/120 s: a 0.0004% drift).
        """
        if not np.isfinite(fps) or fps <= 0:
            raise ParameterError(f"fps must be a positive number, got {fps!r}")
        old_t = np.arange(self.n_frames) * self.frame_time
        new_t = np.arange(0.0, old_t[-1] + 1e-9, 1.0 / fps)
        if len(new_t) < 2:
            raise ParameterError(f"fps={fps} leaves fewer than 2 frames of {self.source}")
        from scipy.spatial.transform import Rotation, Slerp

        new = np.empty((len(new_t), self.values.shape[1]))
        col = 0
        for chans in self.skeleton.channels:
            idx = np.arange(col, col + len(chans))
            col += len(chans)
            rot = [i for i, c in zip(idx, chans) if c.endswith("rotation")]
            for i, c in zip(idx, chans):
                if c.endswith("position"):
                    new[:, i] = np.interp(new_t, old_t, self.values[:, i])
            if rot:
                seq = "".join(chans[i - idx[0]][0] for i in rot)
                r = Rotation.from_euler(seq, self.values[:, rot], degrees=True)
                new[:, rot] = Slerp(old_t, r)(new_t).as_euler(seq, degrees=True)
        return replace(self, values=new, frame_time=1.0 / fps)


def euler_matrices(seq: str, degrees) -> np.ndarray:
    """Rotation matrices (n, 3, 3) of intrinsic rotations about the axes ``seq`` in turn
    ("ZXY": ``Rz @ Rx @ Ry``), one row of angles in degrees (n, len(seq)) per matrix: scipy's
    ``Rotation.from_euler(seq, degrees, degrees=True).as_matrix()`` for an upper-case ``seq``,
    to rounding."""
    a = np.radians(np.asarray(degrees, dtype=float))
    cos, sin = np.cos(a), np.sin(a)
    out = None
    for i, axis in enumerate(seq):
        c, s = cos[:, i], sin[:, i]
        one, zero = np.ones_like(c), np.zeros_like(c)
        rows = {"X": ((one, zero, zero), (zero, c, -s), (zero, s, c)),
                "Y": ((c, zero, s), (zero, one, zero), (-s, zero, c)),
                "Z": ((c, -s, zero), (s, c, zero), (zero, zero, one))}[axis]
        r = np.stack([np.stack(row, axis=-1) for row in rows], axis=-2)
        out = r if out is None else out @ r
    return out


def forward_kinematics(skeleton: Skeleton, values: np.ndarray) -> np.ndarray:
    """World positions ``(n_frames, n_points, 3)`` of every skeleton point, end sites included."""
    n_frames = values.shape[0]
    n_points = len(skeleton.names)
    pos = np.zeros((n_frames, n_points, 3))
    rot = np.zeros((n_frames, n_points, 3, 3))
    col = 0
    for j, chans in enumerate(skeleton.channels):
        v = values[:, col:col + len(chans)]
        col += len(chans)
        local_t = np.broadcast_to(skeleton.offsets[j], (n_frames, 3)).copy()
        rot_cols = [i for i, c in enumerate(chans) if c.endswith("rotation")]
        for i, c in enumerate(chans):
            if c.endswith("position"):
                local_t[:, "XYZ".index(c[0])] += v[:, i]
        if rot_cols:
            seq = "".join(chans[i][0] for i in rot_cols)
            local_r = euler_matrices(seq, v[:, rot_cols])
        else:
            local_r = np.broadcast_to(np.eye(3), (n_frames, 3, 3))
        p = skeleton.parents[j]
        if p < 0:
            pos[:, j] = local_t
            rot[:, j] = local_r
        else:
            pos[:, j] = pos[:, p] + np.einsum("fij,fj->fi", rot[:, p], local_t)
            rot[:, j] = rot[:, p] @ local_r
    return pos


# --- parsing -----------------------------------------------------------------------------


class _Tokens:
    """The hierarchy as a stream of (line number, token)."""

    def __init__(self, path, lines):
        self.path = path
        self.items = [(n, tok) for n, line in enumerate(lines, 1) for tok in line.split()]
        self.i = 0
        self.context = "the HIERARCHY section"

    def _end(self, expected):
        last = self.items[-1][0] if self.items else 1
        raise TruncatedHierarchyError(
            self.path, last, f"file ends inside {self.context}; expected {expected}"
        )

    def next(self, expected="more tokens"):
        if self.i >= len(self.items):
            self._end(expected)
        item = self.items[self.i]
        self.i += 1
        return item

    def expect(self, word):
        line, tok = self.next(f"'{word}'")
        if tok != word:
            raise HierarchySyntaxError(self.path, line, f"expected '{word}' in {self.context}, found '{tok}'")
        return line

    def number(self, what):
        line, tok = self.next(what)
        try:
            x = float(tok)
        except ValueError:
            raise HierarchySyntaxError(self.path, line, f"expected {what} (a number), found '{tok}'") from None
        if not np.isfinite(x):
            raise HierarchySyntaxError(self.path, line, f"expected {what} (a finite number), found '{tok}'")
        return x

    def peek(self):
        return self.items[self.i] if self.i < len(self.items) else (None, None)


def _parse_hierarchy(tokens: _Tokens):
    names, parents, offsets, channels, end = [], [], [], [], []

    def point(name, parent, is_end):
        tokens.context = f"{'the end site of' if is_end else 'joint'} '{name}'"
        tokens.expect("{")
        me = len(names)
        names.append(name)
        parents.append(parent)
        channels.append(())
        end.append(is_end)
        tokens.expect("OFFSET")
        offsets.append([tokens.number(f"OFFSET {a} of '{name}'") for a in "xyz"])
        if not is_end:
            line, tok = tokens.peek()
            if tok == "CHANNELS":
                tokens.next()
                n = tokens.number(f"the channel count of '{name}'")
                if n != int(n) or not 0 <= n <= 6:
                    raise HierarchySyntaxError(tokens.path, line, f"expected a channel count 0..6 for '{name}', found {n:g}")
                chans = []
                for _ in range(int(n)):
                    cline, c = tokens.next(f"{int(n)} channel names for '{name}'")
                    if c not in CHANNEL_NAMES:
                        raise UnknownChannelError(
                            tokens.path, cline,
                            f"unknown channel '{c}' for joint '{name}'; expected one of {', '.join(CHANNEL_NAMES)}",
                        )
                    chans.append(c)
                channels[me] = tuple(chans)
        while True:
            tokens.context = f"{'the end site of' if is_end else 'joint'} '{name}'"
            line, tok = tokens.next("'}'")
            if tok == "}":
                return
            if is_end:
                raise HierarchySyntaxError(tokens.path, line, f"expected '}}' closing the end site of '{name}', found '{tok}'")
            if tok == "JOINT":
                _, child = tokens.next("a joint name")
                point(child, me, False)
            elif tok == "End":
                tokens.expect("Site")
                point(f"{name}_end", me, True)
            else:
                raise HierarchySyntaxError(
                    tokens.path, line, f"expected 'JOINT', 'End Site' or '}}' in joint '{name}', found '{tok}'"
                )

    line, tok = tokens.next("'HIERARCHY'")
    if tok != "HIERARCHY":
        raise HierarchySyntaxError(tokens.path, line, f"expected 'HIERARCHY' at the start of a BVH file, found '{tok}'")
    tokens.expect("ROOT")
    _, root = tokens.next("the root joint's name")
    point(root, -1, False)
    return Skeleton(
        names=tuple(names),
        parents=np.array(parents, dtype=int),
        offsets=np.array(offsets, dtype=float),
        channels=tuple(channels),
        is_end_site=np.array(end, dtype=bool),
    )


def _header_value(path, lines, i, label):
    """Parse a ``Frames:`` / ``Frame Time:`` line at index i; returns the number as text."""
    if i >= len(lines):
        raise MotionHeaderError(path, len(lines), f"file ends before the '{label}' line of the MOTION section")
    text = lines[i].strip()
    if not text.startswith(label):
        raise MotionHeaderError(path, i + 1, f"expected '{label} <number>', found '{text[:40]}'")
    return text[len(label):].strip()


def read_bvh(path, *, drop_reference_pose="auto", include_end_sites: bool = False) -> Motion:
    """Read a BVH file and compute the world positions of its joints.

    Accepted: any hierarchy of ROOT/JOINT/End Site blocks; any order and subset of the six
    X/Y/Z position and rotation channels per joint; values separated by spaces or tabs; LF or
    CRLF line ends; a UTF-8 byte-order mark; any positive frame time and any length unit.

    Parameters
    ----------
    path : str or Path
        The BVH file.
    drop_reference_pose : "auto", True or False, default "auto"
        Whether to leave out the first motion line. ``"auto"`` drops it only when it is a
        reference pose (:func:`is_reference_pose`) and the second line is not, as in Hahne's
        CMU conversion, whose first line is a T-pose; True always drops it, False never.
    include_end_sites : bool, default False
        Also return the ``End Site`` points (toe tips, finger tips, head top) as extra
        points after forward kinematics.

    Raises
    ------
    BVHError subclasses naming the file and line: EmptyFileError, TruncatedHierarchyError,
    HierarchySyntaxError, UnknownChannelError, MissingMotionError, MotionHeaderError,
    ValueCountError, NonNumericValueError, NonFiniteValueError, FrameCountError.
    """
    path = Path(path)
    if drop_reference_pose not in DROP_CHOICES or not isinstance(drop_reference_pose, (str, bool)):
        raise ParameterError(f"drop_reference_pose must be 'auto', True or False; got {drop_reference_pose!r}")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise EmptyFileError(path, None, f"cannot read the file: {exc.strerror}") from None
    text = raw.removeprefix(b"\xef\xbb\xbf").decode("utf-8", errors="replace")
    if not text.strip():
        raise EmptyFileError(path, 1, "file is empty; expected a BVH file starting with 'HIERARCHY'")
    lines = text.splitlines()
    try:
        motion_at = next(i for i, ln in enumerate(lines) if ln.strip() == "MOTION")
    except StopIteration:
        motion_at = None
    tokens = _Tokens(path, lines if motion_at is None else lines[:motion_at])
    skeleton = _parse_hierarchy(tokens)
    if tokens.i < len(tokens.items):
        line, tok = tokens.items[tokens.i]
        raise HierarchySyntaxError(path, line, f"expected 'MOTION' after the hierarchy, found '{tok}'")
    if motion_at is None:
        raise MissingMotionError(path, len(lines), "the hierarchy is complete but no 'MOTION' section follows")

    frames_text = _header_value(path, lines, motion_at + 1, "Frames:")
    if not frames_text.isdigit():
        raise MotionHeaderError(path, motion_at + 2, f"expected a whole number of frames after 'Frames:', found '{frames_text}'")
    n_declared = int(frames_text)
    time_text = _header_value(path, lines, motion_at + 2, "Frame Time:")
    try:
        frame_time = float(time_text)
    except ValueError:
        frame_time = float("nan")
    if not (np.isfinite(frame_time) and frame_time > 0):
        raise MotionHeaderError(path, motion_at + 3, f"expected a positive frame time in seconds, found '{time_text}'")

    n_chan = skeleton.n_channels
    first = motion_at + 3
    body = lines[first:]
    while body and not body[-1].strip():
        body.pop()
    values = np.empty((len(body), n_chan))
    for k, line in enumerate(body):
        fields = line.split()
        lineno = first + k + 1
        if len(fields) != n_chan:
            raise ValueCountError(path, lineno, f"expected {n_chan} values (one per channel), found {len(fields)}")
        try:
            row = np.array(fields, dtype=float)
        except ValueError:
            bad = next(f for f in fields if not _is_number(f))
            raise NonNumericValueError(path, lineno, f"expected a number, found '{bad}'") from None
        if not np.all(np.isfinite(row)):
            bad = fields[int(np.flatnonzero(~np.isfinite(row))[0])]
            raise NonFiniteValueError(path, lineno, f"expected a finite number, found '{bad}'")
        values[k] = row
    if len(body) != n_declared:
        raise FrameCountError(
            path, motion_at + 2,
            f"'Frames: {n_declared}' but the file holds {len(body)} motion lines (is it truncated?)",
        )
    if drop_reference_pose == "auto":
        drop = (len(values) >= 2 and is_reference_pose(skeleton, values[0])
                and not is_reference_pose(skeleton, values[1]))
    else:
        drop = drop_reference_pose and len(values) >= 1
    if drop:
        values = values[1:]
    if len(values) == 0:
        raise FrameCountError(path, motion_at + 2, "the file holds no motion frames")
    return Motion(skeleton=skeleton, values=values, frame_time=frame_time, source=str(path),
                  include_end_sites=include_end_sites, dropped_reference_pose=bool(drop))


#: Degrees within which a rotation counts as a whole number (or as zero) in a reference pose.
REFERENCE_POSE_TOLERANCE = 1e-6
DROP_CHOICES = ("auto", True, False)


def is_reference_pose(skeleton: Skeleton, row) -> bool:
    """Whether one motion line is a reference (rest, T-) pose rather than captured motion:
    every rotation channel a whole number of degrees, and at least half of them zero (within
    :data:`REFERENCE_POSE_TOLERANCE`). CMU's first line is one (86 of its 93 rotations are 0,
    the other 7 are whole angles such as -21 or 8); a captured pose has fractional angles."""
    kinds = [c for chans in skeleton.channels for c in chans]
    rot = np.asarray(row, dtype=float)[[i for i, c in enumerate(kinds) if c.endswith("rotation")]]
    if not len(rot):
        return False
    whole = np.abs(rot - np.round(rot)) <= REFERENCE_POSE_TOLERANCE
    zero = np.abs(rot) <= REFERENCE_POSE_TOLERANCE
    return bool(whole.all() and zero.mean() >= 0.5)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True

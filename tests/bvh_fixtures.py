"""BVH files in the layouts users meet, written for the tests (not copied from anywhere): a
skeleton of 21 joints or of 51 (fingers), any rotation order, tabs or runs of spaces, CRLF or
LF, a UTF-8 byte-order mark, any frame rate and length unit. Every joint angle is a sinusoid
of one period (a cyclic motion of known period), or a one-way ramp (a gesture, no cycle)."""
from dataclasses import dataclass

import numpy as np

LIMBS = {"Left": 1.0, "Right": -1.0}


@dataclass(frozen=True)
class Joint:
    name: str
    parent: int
    offset: tuple
    end: tuple | None = None  # the End Site's offset, for a joint with no children


def skeleton(fingers: bool = False) -> list[Joint]:
    """A humanoid: hips, two spine joints, neck, head; per side a shoulder, arm, forearm and
    hand (with five fingers of three joints each when ``fingers``) and a leg of four joints."""
    j = [Joint("Hips", -1, (0, 0, 0)), Joint("Spine", 0, (0, 10, 0)), Joint("Spine1", 1, (0, 10, 0)),
         Joint("Neck", 2, (0, 12, 0)), Joint("Head", 3, (0, 5, 0), end=(0, 8, 0))]
    for side, x in LIMBS.items():
        j.append(Joint(f"{side}Shoulder", 2, (3 * x, 10, 0)))
        j.append(Joint(f"{side}Arm", len(j) - 1, (6 * x, 0, 0)))
        j.append(Joint(f"{side}ForeArm", len(j) - 1, (11 * x, 0, 0)))
        hand = len(j)
        j.append(Joint(f"{side}Hand", hand - 1, (10 * x, 0, 0), end=None if fingers else (3 * x, 0, 0)))
        if fingers:
            for f in range(5):
                base = len(j)
                j.append(Joint(f"{side}Finger{f}1", hand, (2 * x, 0, 0.6 * (f - 2))))
                j.append(Joint(f"{side}Finger{f}2", base, (1.2 * x, 0, 0)))
                j.append(Joint(f"{side}Finger{f}3", base + 1, (0.8 * x, 0, 0), end=(0.6 * x, 0, 0)))
    for side, x in LIMBS.items():
        j.append(Joint(f"{side}UpLeg", 0, (4 * x, -2, 0)))
        j.append(Joint(f"{side}Leg", len(j) - 1, (0, -17, 0)))
        j.append(Joint(f"{side}Foot", len(j) - 1, (0, -16, 0)))
        j.append(Joint(f"{side}Toe", len(j) - 1, (0, -2, 5), end=(0, 0, 2)))
    return j


@dataclass(frozen=True)
class Layout:
    """How a file is written."""

    fingers: bool = False
    order: str = "ZXY"  # rotation channel order of every joint (and the root)
    root_rotation_first: bool = False
    sep: str = " "
    newline: str = "\n"
    bom: bool = False
    fps: float = 30.0
    scale: float = 1.0  # length unit: 1 = the skeleton's units, 2.54 = those in centimetres

    def channels(self, root: bool) -> list[str]:
        rot = [f"{a}rotation" for a in self.order]
        if not root:
            return rot
        pos = ["Xposition", "Yposition", "Zposition"]
        return rot + pos if self.root_rotation_first else pos + rot


def motion(layout: Layout, joints, n_frames: int, period_s: float = 1.0, gesture: bool = False, seed: int = 0):
    """Channel values (n_frames, channels): each angle a sinusoid of ``period_s`` with its own
    amplitude and phase, the root walking forward with a bounce; or, with ``gesture``, every
    angle ramping one way only and the root standing still."""
    rng = np.random.default_rng(seed)
    t = np.arange(n_frames) / layout.fps
    cols = []
    for i, _ in enumerate(joints):
        for c in layout.channels(root=i == 0):
            if c.endswith("position"):
                if gesture:
                    v = {"X": 0.0, "Y": 35.0, "Z": 0.0}[c[0]] * np.ones_like(t)
                else:
                    v = {"X": 0.3 * np.sin(2 * np.pi * t / period_s), "Y": 35 + 0.8 * np.cos(4 * np.pi * t / period_s),
                         "Z": 40.0 * t}[c[0]]
                cols.append(layout.scale * v)
            elif gesture:
                cols.append(rng.uniform(-10, 10) + rng.uniform(20, 60) * t / t[-1])
            else:
                cols.append(rng.uniform(5, 30) * np.sin(2 * np.pi * t / period_s + rng.uniform(0, 2 * np.pi)))
    return np.column_stack(cols)


def bvh_text(layout: Layout, joints, values) -> str:
    """The BVH file of ``values`` on ``joints``, written in ``layout``."""
    sep, nl = layout.sep, layout.newline
    indent = "\t" if sep == "\t" else "  "
    children = {i: [k for k, j in enumerate(joints) if j.parent == i] for i in range(len(joints))}
    lines = ["HIERARCHY"]

    def num(x):
        return f"{layout.scale * x:.6f}"

    def block(i, depth):
        j, pad = joints[i], indent * depth
        lines.append(f"{pad}{'ROOT' if j.parent < 0 else 'JOINT'} {j.name}")
        lines.append(pad + "{")
        lines.append(f"{pad}{indent}OFFSET{sep}" + sep.join(num(v) for v in j.offset))
        chans = layout.channels(root=j.parent < 0)
        lines.append(f"{pad}{indent}CHANNELS{sep}{len(chans)}{sep}" + sep.join(chans))
        for k in children[i]:
            block(k, depth + 1)
        if j.end is not None:
            lines.extend([f"{pad}{indent}End Site", f"{pad}{indent}" + "{",
                          f"{pad}{indent * 2}OFFSET{sep}" + sep.join(num(v) for v in j.end), f"{pad}{indent}" + "}"])
        lines.append(pad + "}")

    block(0, 0)
    lines += ["MOTION", f"Frames:{sep}{len(values)}", f"Frame Time:{sep}{1.0 / layout.fps:.7f}"]
    lines += [sep.join(f"{v:.6f}" for v in row) for row in values]
    text = nl.join(lines) + nl
    return ("\ufeff" if layout.bom else "") + text


def write(path, layout: Layout, n_frames: int, gesture: bool = False, period_s: float = 1.0):
    """Write a fixture file and return (joints, values) as written."""
    joints = skeleton(layout.fingers)
    values = motion(layout, joints, n_frames, period_s, gesture=gesture)
    values = np.round(values, 6)  # what the file holds
    path.write_bytes(bvh_text(layout, joints, values).encode("utf-8"))
    return joints, values


def _axis(a, deg):
    c, s = np.cos(np.radians(deg)), np.sin(np.radians(deg))
    return {"X": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "Y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "Z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[a]


def forward_kinematics(layout: Layout, joints, values) -> np.ndarray:
    """Joint positions (n, J, 3), computed frame by frame with hand-written rotation matrices:
    a joint's rotation is the product of its channels' axis rotations in file order, and its
    position is its parent's plus the parent's rotation applied to (offset + translation)."""
    out = np.zeros((len(values), len(joints), 3))
    for f, row in enumerate(values):
        col, rots = 0, []
        for i, j in enumerate(joints):
            R, t = np.eye(3), np.zeros(3)
            for c in layout.channels(root=i == 0):
                if c.endswith("rotation"):
                    R = R @ _axis(c[0], row[col])
                else:
                    t["XYZ".index(c[0])] = row[col]
                col += 1
            local = layout.scale * np.asarray(j.offset, dtype=float) + t
            if j.parent < 0:
                out[f, i], world = local, R
            else:
                out[f, i] = out[f, j.parent] + rots[j.parent] @ local
                world = rots[j.parent] @ R
            rots.append(world)
    return out

"""Motion synthesis from a fitted model: beyond the paper, which suggests it ("a new sequence
of random but related events can be produced which looks similar to the original").

``mode="cycle"`` (deterministic)
    the highest-probability cycle, key frames held for their expected dwell times and
    linearly interpolated, repeated for as long as asked.
``mode="sample"`` (stochastic)
    a label sequence sampled from the Markov chain, so that every visit to a cluster lasts a
    random, geometrically distributed number of frames, as in the training data; the visited
    patch means are interpolated with those durations.

Either way each frame is then projected to the closest allowable shape of the CSSPDM. Poses
are in the aligned frame (root-horizontal: the subject moves on the spot, as on a treadmill).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .atomic import atomic_path
from .errors import ParameterError
from .markov import runs
from .playback import through_keys
from .validation import check_range

MODES = ("cycle", "sample")


def sampled_labels(model, n_frames: int, random_state: int = 0) -> np.ndarray:
    """The label sequence behind ``mode="sample"``: the chain sampled from the cycle's first state."""
    return model.chain_.sample(n_frames, start=model.cycle_[0], random_state=random_state)


def synthesize(model, n_frames: int, mode: str = "cycle", project: bool = True, random_state: int = 0,
               kind: str = "linear"):
    """New motion from a fitted :class:`~paper_lib.model.MotionModel` as reduced coordinates
    (n_frames, t); ``model.poses(...)`` turns them into joint positions. ``kind`` is the curve
    through the key frames (see :func:`paper_lib.playback.through_keys`)."""
    check_range("n_frames", n_frames, 1, integer=True)
    if mode not in MODES:
        raise ParameterError(f"mode must be one of {', '.join(MODES)}; got {mode!r}")
    if not model.cycle_:
        raise ParameterError("the model has no cycle (every path ends in a dead end): nothing to synthesize")
    dwell = model.chain_.dwell_times()
    if mode == "cycle":
        cycle = list(model.cycle_)
        B = through_keys(model.key_frames(), dwell[cycle], np.arange(n_frames), closed=True, kind=kind)
    else:
        visited, frames = runs(sampled_labels(model, n_frames, random_state))
        keys = np.array([model.csspdm_.patches_[s].mean for s in visited])
        B = through_keys(keys, frames, np.arange(n_frames), closed=False, kind=kind)
    return model.csspdm_.closest_allowable(B)[0] if project else B


def save_positions(path, positions, names, parents, frame_time):
    """Write joint positions (n, J, 3) as .npz (with names, parents, frame_time) or .csv
    (one row per frame, columns JOINT_x, JOINT_y, JOINT_z), through a temporary file."""
    path = Path(path)
    positions = np.asarray(positions, dtype=float)
    if path.suffix not in (".npz", ".csv"):
        raise ParameterError(f"{path}: positions are written as .npz or .csv")
    with atomic_path(path) as tmp:
        if path.suffix == ".npz":
            np.savez_compressed(tmp, positions=positions, names=np.array(names), parents=np.asarray(parents),
                                frame_time=frame_time)
        elif path.suffix == ".csv":
            header = ",".join(f"{n}_{a}" for n in names for a in "xyz")
            np.savetxt(tmp, positions.reshape(len(positions), -1), delimiter=",", header=header, comments="",
                       fmt="%.5f")

"""Motion synthesis from a fitted model, evaluated and exported: beyond the paper, which
suggests it ("a new sequence of random but related events can be produced which looks
similar to the original").

The motion itself comes from :meth:`MotionModel.synthesize
<paper_lib.method.model.MotionModel.synthesize>` (``mode="cycle"``: the highest-probability
cycle at the model's timing; ``mode="sample"``: a random walk of the chain, optionally with
each patch's own variation). This module measures what it makes (:func:`evaluate`,
:func:`smoothness`, :func:`variation`) and writes it to files: joint positions
(:func:`save_positions`) or BVH on the training skeleton (:func:`save_bvh`). Poses come in the
aligned frame (root-horizontal: on the spot, as on a treadmill); :meth:`MotionModel.travel
<paper_lib.method.model.MotionModel.travel>` moves them along the ground.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .._atomic import atomic_path
from ..data.bvh_writer import write_bvh
from ..errors import ParameterError
from ..method.periods import data_period, mean_return_time, min_period_frames
from ..method.playback import CURVES, roughness


#: Seconds of synthesised motion the synthesis notebook measures (several strides of each gait).
DEMO_SECONDS = 10.0


def demo_frames(model) -> int:
    """:data:`DEMO_SECONDS` of the model's frames."""
    return int(round(DEMO_SECONDS / model.frame_time_))


@dataclass(frozen=True)
class SynthesisCheck:
    """One synthesised motion against its model: periods and deformity, raw -> projected."""

    mode: str
    data_period: int
    model_period: float
    synthesised_period: float
    bone_length_error: tuple[float, float]
    distance_to_model: tuple[float, float]


def synthesised_period(model, B, mode: str, n_frames: int, random_state: int = 0) -> float:
    """The period of synthesised motion: the autocorrelation period of B for the cycle; for
    sampled motion, whose phase drifts with the random dwell times, the mean time between
    returns to the cycle's first state over a sampled sequence of ``n_frames``."""
    if mode == "cycle":
        return float(data_period(B, min_period=min_period_frames(model.frame_time_)).frames)
    return mean_return_time(model.sample_labels(n_frames, random_state), model.cycle_[0])


def evaluate(model, n_frames: int, modes=("cycle", "sample"), return_factor: int = 6) -> list[SynthesisCheck]:
    """Synthesise ``n_frames`` in each mode and measure its period and deformity before and
    after projection. Return times of sampled motion are counted over ``return_factor`` times
    as many frames (a longer sample, a steadier mean)."""
    rows = []
    for mode in modes:
        raw = model.synthesize(n_frames, mode=mode, project=False)
        projected = model.closest_allowable(raw)[0]
        before, after = model.deformity(raw), model.deformity(projected)
        rows.append(SynthesisCheck(
            mode, model.data_period_frames_, model.cycle_period_frames_,
            synthesised_period(model, projected, mode, return_factor * n_frames),
            (before["bone_length_error"], after["bone_length_error"]),
            (before["distance_to_model"], after["distance_to_model"])))
    return rows


def smoothness(model, n_cycles: int = 2, curves=CURVES) -> dict:
    """Roughness (mean squared acceleration, reduced units per s^2) and deformity of the
    projected cycle played with each curve through the key frames, by curve."""
    n = n_cycles * int(model.cycle_period_frames_)
    out = {}
    for curve in curves:
        B = model.synthesize(n, curve=curve)
        out[curve] = {"roughness": roughness(B, model.frame_time_), **model.deformity(B)}
    return out


def training_smoothness(model) -> dict:
    """The same measures as :func:`smoothness` for the training frames in the model."""
    return {"roughness": roughness(model.reduced_, model.frame_time_), **model.deformity(model.reduced_)}


def body_height(model) -> float:
    """The first training motion's vertical extent over all its frames: the length that
    errors and spreads are given as fractions of."""
    return float(np.ptp(model.template_.positions[..., 1]))


def phase_spread(model, poses, labels) -> float:
    """How much joint positions vary at one phase of the motion: for each cluster on the cycle
    (a phase of the stride) holding two frames or more, the root-mean-square distance of its
    frames' joints from their mean; averaged over those clusters, in length units."""
    poses, labels = np.asarray(poses), np.asarray(labels)
    spreads = []
    for s in model.cycle_:
        P = poses[labels == s]
        if len(P) >= 2:
            spreads.append(float(np.sqrt(((P - P.mean(axis=0)) ** 2).sum(axis=2).mean())))
    return float(np.mean(spreads)) if spreads else float("nan")


@dataclass(frozen=True)
class VariationCheck:
    """Phase spread and deformity of the training frames or of one synthesised motion."""

    motion: str
    spread: float
    spread_of_height: float
    bone_length_error: float
    distance_to_model: float


def variation(model, n_frames: int, random_state: int = 0) -> list[VariationCheck]:
    """The training frames, the sampled chain replaying patch means, and the sampled chain
    drawing from each patch's modes (:meth:`MotionModel.synthesize`, ``variation=True``):
    how much joint positions vary at the same phase, and how far the poses are from rigid
    bodies and from the model. Synthesised frames are given the phase of their nearest patch."""
    height = body_height(model)
    train = model.training_poses()
    rows = [("training frames", train, model.labels_, model.reduced_)]
    for label, vary in (("sampled, patch means", False), ("sampled, patch variation", True)):
        B = model.synthesize(n_frames, mode="sample", random_state=random_state, variation=vary)
        rows.append((label, model.poses(B), model.closest_allowable(B)[1], B))
    out = []
    for label, poses, labels, B in rows:
        spread = phase_spread(model, poses, labels)
        d = model.deformity(B)
        out.append(VariationCheck(label, spread, spread / height, d["bone_length_error"], d["distance_to_model"]))
    return out


@dataclass(frozen=True)
class BVHRoundTrip:
    """A synthesised walk written as BVH and read back: what an animation tool would get."""

    motion: object  # the Motion read back
    error: np.ndarray  # (frames, joints) distance from the synthesised joint positions
    height: float  # the training motion's vertical extent, for relative errors
    speed: float  # the read-back root's horizontal speed, units per second

    @property
    def mean_error_of_height(self) -> float:
        return float(self.error.mean() / self.height)

    @property
    def max_error_of_height(self) -> float:
        return float(self.error.max() / self.height)


def bvh_round_trip(model, seconds: float, folder) -> BVHRoundTrip:
    """Synthesise ``seconds`` of the cycle, travelling, write it as BVH in ``folder``
    (:func:`save_bvh`), read it back with ``read_bvh`` and measure it."""
    from ..data import read_bvh

    poses = model.travel(model.poses(model.synthesize(int(seconds / model.frame_time_))))
    back = read_bvh(save_bvh(Path(folder) / "walk.bvh", model, poses))
    moved = (back.positions[-1, 0] - back.positions[0, 0])[[0, 2]]
    return BVHRoundTrip(back, np.linalg.norm(back.positions - poses, axis=2),
                        body_height(model),
                        float(np.linalg.norm(moved) / ((back.n_frames - 1) * back.frame_time)))


def save_bvh(path, model, poses):
    """Write poses (n, J, 3) as BVH on the model's training skeleton (same joint names,
    hierarchy, offsets and channel orders) at its frame time, through a temporary file."""
    return write_bvh(path, model.template_, poses, model.frame_time_)


def save_positions(path, positions, body, frame_time):
    """Write joint positions (n, J, 3) as .npz (with names, parents, frame_time) or .csv
    (one row per frame, columns JOINT_x, JOINT_y, JOINT_z), through a temporary file."""
    path = Path(path)
    positions = np.asarray(positions, dtype=float)
    if path.suffix not in (".npz", ".csv"):
        raise ParameterError(f"{path}: positions are written as .npz or .csv")
    with atomic_path(path) as tmp:
        if path.suffix == ".npz":
            np.savez_compressed(tmp, positions=positions, names=np.array(body.names),
                                parents=np.asarray(body.parents), frame_time=frame_time)
        else:
            header = ",".join(f"{n}_{a}" for n in body.names for a in "xyz")
            np.savetxt(tmp, positions.reshape(len(positions), -1), delimiter=",", header=header, comments="",
                       fmt="%.5f")
    return path


def key_frames_against_centres(model) -> float:
    """How far the key frames (means of each cycle cluster's frames) are from the fuzzy
    k-means centres the paper's "cluster means" could also mean: mean joint distance of the
    two poses over the cycle, as a fraction of body height."""
    cycle = list(model.cycle_)
    if not cycle:
        return float("nan")
    means, centres = model.poses(model.key_frames()), model.poses(model.fuzzy_centres_[cycle])
    return float(np.linalg.norm(means - centres, axis=2).mean() / body_height(model))


# --- the designs of notebook 09's figures --------------------------------------------------------

#: Figure 13: a pose every this many frames (a tenth of a second at 120 fps), this many poses.
SIDE_BY_SIDE_STEP, SIDE_BY_SIDE_POSES = 12, 11
#: The animation: this many of the data's periods, drawn at this many frames a second.
ANIMATION_PERIODS, ANIMATION_FPS = 2, 20.0
#: The BVH round trip: seconds of synthesised walk; Figure 16 draws a pose every this many seconds.
ROUND_TRIP_SECONDS, TRAVEL_POSE_SECONDS = 4.0, 0.4


def side_by_side(name: str, model) -> tuple[np.ndarray, np.ndarray]:
    """Figure 13's poses: the data set's captured walk from its gait onset and the model's
    synthesised cycle, one pose every :data:`SIDE_BY_SIDE_STEP` frames."""
    from . import study

    n = SIDE_BY_SIDE_STEP * SIDE_BY_SIDE_POSES
    return (study.steady_poses(name, n)[::SIDE_BY_SIDE_STEP],
            model.poses(model.synthesize(n))[::SIDE_BY_SIDE_STEP])


def animation_poses(name: str, model) -> list[np.ndarray]:
    """The animation's two rows, captured and synthesised, over :data:`ANIMATION_PERIODS` of the
    data's periods at :data:`ANIMATION_FPS` frames a second."""
    from . import study

    frames = ANIMATION_PERIODS * model.data_period_frames_
    every = max(1, int(round(1.0 / (ANIMATION_FPS * model.frame_time_))))
    return [study.steady_poses(name, frames)[::every], model.poses(model.synthesize(frames))[::every]]


def travel_poses(motion) -> np.ndarray:
    """Figure 16's poses of a motion read back: one every :data:`TRAVEL_POSE_SECONDS`."""
    return motion.positions[::max(1, int(round(TRAVEL_POSE_SECONDS / motion.frame_time)))]

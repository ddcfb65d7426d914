"""New motion from a fitted model as a file to use elsewhere (``python -m paper_lib synthesize``):
BVH on the training skeleton, joint positions (.npz or .csv), or an animation (.gif or .mp4)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..analysis.synthesis import save_bvh, save_positions
from ..errors import PaperLibError
from .render import render_animation

OUTPUTS = (".bvh", ".gif", ".mp4", ".npz", ".csv")
#: Frames a second of an animation unless asked otherwise.
VIDEO_FPS = {".gif": 20.0, ".mp4": 30.0}


def check_output(out: Path, video_fps: float | None = None):
    """Refuse, in one line naming it, an output the writers cannot write, before any fit."""
    if out.suffix.lower() not in OUTPUTS:
        raise PaperLibError(f"--out {out}: expected a {', '.join(OUTPUTS[:-1])} or {OUTPUTS[-1]} file name")
    if not out.parent.is_dir():
        raise PaperLibError(f"--out {out}: directory {out.parent} does not exist")
    if video_fps is not None and not video_fps > 0:
        raise PaperLibError(f"--video-fps must be positive, got {video_fps}")


def export(model, out: Path, n_frames: int, *, mode: str = "cycle", random_state: int = 0, curve: str = "linear",
           variation: bool = False, on_the_spot: bool = False, video_fps: float | None = None, say=print) -> Path:
    """Synthesise ``n_frames`` (:meth:`ModelAtK.synthesize <paper_lib.method.at_k.ModelAtK.synthesize>`)
    and write them to ``out`` by its suffix: an animation follows the body (it stays large in the
    frame); BVH and positions travel at the training motion's steady speed unless ``on_the_spot``.
    ``say`` is given one line of what was made."""
    check_output(out, video_fps)
    suffix = out.suffix.lower()
    B = model.synthesize(n_frames, mode=mode, random_state=random_state, curve=curve, variation=variation)
    say(f"model: {model.n_clusters_} clusters, cycle of {len(model.cycle_)}, period {model.cycle_period_frames_:.1f} "
        f"frames (data: {model.data_period_frames_ or 'none'}); {n_frames} frames, mode {mode}")
    poses = model.poses(B)
    if suffix in VIDEO_FPS:
        step = max(1, int(round(1.0 / ((video_fps or VIDEO_FPS[suffix]) * model.frame_time_))))
        return render_animation(out, poses[::step], model.body_, fps=1.0 / (step * model.frame_time_), progress=True)
    if not on_the_spot:
        poses = model.travel(poses)
        say(f"travelling at {float(np.linalg.norm(model.velocity_)):.2f} units/s (the training motion's steady speed)")
    if suffix == ".bvh":
        return save_bvh(out, model, poses)
    return save_positions(out, poses, model.body_, model.frame_time_)

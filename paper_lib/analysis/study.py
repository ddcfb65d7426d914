"""The replication's data sets, the paper's numbers, and cached fits for the notebooks.

Run: CMU 16_35 (a jog already under way, about 1.7 strides in 1.35 s) and, because one
short trial holds fewer than two strides, 16_35 with 16_46 (the same subject running
faster) as one two-sequence model. Walk: CMU 16_32, which starts from standing still,
like the paper's walk with its gait start-up.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..data import load_trial
from ..method import ModelAtK, ShapeSpace
from ..method.model import split

TRIALS = {"run": ("16_35",), "run_pair": ("16_35", "16_46"), "walk": ("16_32",), "run_fast": ("16_46",)}
#: The kind of motion of each data set: whose number of clusters the paper gives.
KIND = {"run": "run", "run_pair": "run", "walk": "walk", "run_fast": "run"}
LABELS = {"run": "run (16_35)", "run_pair": "run (16_35 + 16_46)", "walk": "walk (16_32)",
          "run_fast": "fast run (16_46)"}
# The data sets the paper's figures use; "run_fast" only enters the generalisation study.
PAPER_SETS = ("run", "run_pair", "walk")

@lru_cache(maxsize=None)
def motions(name: str):
    """The motions of data set ``name`` ("run", "run_pair", "walk", ...), of one trial id, or of
    several joined by "+" ("09_01+09_03+09_07")."""
    return tuple(load_trial(t) for t in TRIALS.get(name, tuple(name.split("+"))))


def space(name: str, **params) -> ShapeSpace:
    """The shape space (steps 1-4) of data set (or trial) ``name`` with ``params`` (ShapeSpace's
    documented defaults otherwise), fitted once for the kernel's lifetime: a parameter given at
    its default is the same space as one left out."""
    return _space(name, tuple(sorted({**ShapeSpace().get_params(), **params}.items())))


@lru_cache(maxsize=None)
def _space(name: str, params: tuple) -> ShapeSpace:
    return ShapeSpace(**dict(params)).fit(motions(name))


def model(name: str, **params) -> ModelAtK:
    """The model of data set (or trial) ``name``: :func:`space` with the shape-space parameters
    among ``params``, at ``n_clusters`` (None: the natural k) with the rest (MotionModel's
    parameters, each at its documented default when left out)."""
    space_params, k, at = split(params)
    return space(name, **space_params).at(k, **at)


def describe(name: str) -> str:
    """One line per trial of a data set: frames, duration, rate, gait onset; then the data period."""
    mod = model(name)
    lines = []
    for i, (t, m) in enumerate(zip(TRIALS[name], motions(name))):
        lines.append(f"{t}: {m.n_frames} frames, {m.n_frames * m.frame_time:.2f} s at {m.fps:.0f} fps, "
                     f"steady gait from frame {mod.gait_onset(i)}")
    lines.append(f"{LABELS[name]}: data period {mod.data_period_frames_} frames "
                 f"({mod.data_period_frames_ * mod.frame_time_:.3f} s)")
    return "\n".join(lines)


def startup_and_stride(name: str, n_startup: int = 4, n_stride: int = 6):
    """Frames of the first trial that show its standing start, its start-up and one whole
    stride: ``n_startup`` evenly from the first frame to the gait onset, then ``n_stride``
    evenly over one data period from the onset."""
    m = model(name)
    onset, period = m.gait_onset(), m.data_period_frames_
    startup = np.linspace(0, onset, n_startup, endpoint=False)
    stride = onset + np.arange(n_stride) * period / n_stride
    return np.round(np.r_[startup, stride]).astype(int)


def steady_poses(name: str, n_frames: int, start=None):
    """``n_frames`` training poses of the first trial from its gait onset (or ``start``), in
    the aligned frame, for side-by-side comparisons with synthesised motion."""
    m = model(name)
    s = m.gait_onset() if start is None else start
    return m.training_poses()[s:s + n_frames]

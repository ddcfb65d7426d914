"""The whole method in one estimator: the CSSPDM with temporal constraints (sections 2-3.4).

``MotionModel().fit(motions)`` runs steps 1-8: shape matrix and alignment, linear PDM,
k-means cost curve and natural k, fuzzy k-means patches, the Markov chain over clusters,
its highest-probability cycle, and the data and model periods. Every choice the paper leaves
open is a parameter here with a documented default.
"""

from __future__ import annotations

import copy

import numpy as np

from .bvh import Motion
from .clustering import cost_curve
from .csspdm import CSSPDM
from .errors import ParameterError
from .markov import MarkovChain
from .pdm import LinearPDM
from .periods import data_period
from .playback import bone_length_error, interpolate, key_frames
from .shapes import shape_matrix
from .validation import check_range


class MotionModel:
    """Learnt statistical model of a (cyclic) human motion.

    Parameters
    ----------
    alignment : "none" | "root-horizontal" | "procrustes", default "root-horizontal"
        See :mod:`paper_lib.shapes`.
    variance_kept : float in (0, 1], default 0.95
        Variance kept by the linear PDM (the paper's value is lost).
    n_clusters : int or None, default None
        Clusters of the CSSPDM; None uses the natural k of the cost curve.
    k_max : int, default 40
        The cost curve is computed for k = 1..k_max.
    rule, tol : natural-k rule and its tolerance (see :mod:`paper_lib.clustering`).
    fuzziness : float, default 2.0
        Fuzzy k-means exponent.
    bound : float, default 3.0
        +-bound sqrt(lambda) limits, in the linear PDM and in every patch.
    n_init : int, default 10
        k-means restarts (the paper does not say).
    random_state : int, default 0
        Seed of every random step.
    fps : float or None, default None
        Resample the motions to this frame rate first (None keeps the capture rate).
    progress : bool, default False
        Show a progress bar for the cost-curve sweep.

    Attributes (after fit)
    ----------------------
    training_, pdm_, reduced_ (N, t), cost_curve_, n_clusters_, csspdm_, labels_ (N,),
    chain_, cycle_, cycle_period_frames_, data_period_ (None when the reduced trajectory
    shows no period), frame_time_.
    """

    def __init__(self, alignment="root-horizontal", variance_kept=0.95, n_clusters=None, k_max=40,
                 rule="gain", tol=0.01, fuzziness=2.0, bound=3.0, n_init=10, random_state=0,
                 fps=None, progress=False):
        self.alignment = alignment
        self.variance_kept = variance_kept
        self.n_clusters = n_clusters
        self.k_max = k_max
        self.rule = rule
        self.tol = tol
        self.fuzziness = fuzziness
        self.bound = bound
        self.n_init = n_init
        self.random_state = random_state
        self.fps = fps
        self.progress = progress

    def fit(self, motions) -> "MotionModel":
        motions = [motions] if isinstance(motions, Motion) else list(motions)
        if not motions:
            raise ParameterError("MotionModel.fit needs at least one motion")
        if self.fps is not None:
            motions = [m.resample(self.fps) for m in motions]
        rates = {round(m.frame_time, 9) for m in motions}
        if len(rates) != 1:
            raise ParameterError(f"all motions must share one frame rate (pass fps=...); got frame times {sorted(rates)}")
        n_frames = sum(m.n_frames for m in motions)
        if self.n_clusters is not None:
            check_range("n_clusters", self.n_clusters, 1, integer=True)
            if self.n_clusters > n_frames:
                raise ParameterError(f"n_clusters={self.n_clusters} is larger than the number of frames ({n_frames})")
        self.motions_ = motions
        self.frame_time_ = motions[0].frame_time
        self.training_ = shape_matrix(motions, self.alignment)
        self.pdm_ = LinearPDM(self.variance_kept, self.bound).fit(self.training_.X)
        self.reduced_ = self.pdm_.project(self.training_.X)
        k_max = min(self.k_max, self.training_.n_frames)
        self.cost_curve_ = cost_curve(self.reduced_, k_max, self.n_init, self.random_state, self.rule,
                                      self.tol, self.progress)
        self.n_clusters_ = self.cost_curve_.natural_k if self.n_clusters is None else self.n_clusters
        try:
            # 0.3 s is shorter than any human stride, at whatever frame rate.
            min_period = max(2, int(round(0.3 / self.frame_time_)))
            self.data_period_ = data_period(self.training_.split(self.reduced_), min_period=min_period)
        except ParameterError:  # not periodic in shape space (e.g. unaligned travel): no period
            self.data_period_ = None
        return self._fit_clusters()

    def _fit_clusters(self) -> "MotionModel":
        """Steps 5-7 at ``n_clusters_``: patches, Markov chain, cycle and its period."""
        self.csspdm_ = CSSPDM(self.n_clusters_, self.fuzziness, self.bound, n_init=self.n_init,
                              random_state=self.random_state).fit(self.reduced_)
        self.labels_ = self.csspdm_.labels_
        self.chain_ = MarkovChain(self.n_clusters_).fit(self.training_.split(self.labels_))
        self.cycle_ = self.chain_.dominant_cycle()
        self.cycle_period_frames_ = self.chain_.cycle_period(self.cycle_)
        return self

    def with_clusters(self, k: int) -> "MotionModel":
        """A copy refitted at k clusters, reusing this fit's PDM and cost curve (steps 1-4)."""
        check_range("k", k, 1, self.training_.n_frames, integer=True)
        other = copy.copy(self)
        other.n_clusters = other.n_clusters_ = k
        return other._fit_clusters()

    def period_error(self) -> float:
        """(model cycle period - data period) / data period; NaN when the data have no period."""
        if self.data_period_ is None:
            return float("nan")
        return (self.cycle_period_frames_ - self.data_period_.frames) / self.data_period_.frames

    # --- playback ---------------------------------------------------------------------

    def key_frames(self) -> np.ndarray:
        """The cycle's key frames as reduced coordinates (len(cycle), t)."""
        return key_frames(self.csspdm_, self.cycle_)

    def poses(self, B) -> np.ndarray:
        """Reduced coordinates back to (n, J, 3) poses in the aligned frame."""
        return self.training_.to_poses(self.pdm_.reconstruct(B))

    def playback(self, n_frames=None, project=True, timed=True, kind="linear") -> np.ndarray:
        """One pass round the cycle as reduced coordinates (n_frames, t): key frames joined by
        straight lines or, with ``kind="cubic"``, a periodic spline (held for their dwell times
        when ``timed``), then, with ``project``, each frame moved to its closest allowable shape."""
        if not self.cycle_:
            raise ParameterError("the model has no cycle to play back (every path ends in a dead end)")
        durations = self.chain_.dwell_times()[list(self.cycle_)] if timed else None
        n = n_frames or int(round(self.cycle_period_frames_ if timed else 4 * len(self.cycle_)))
        B = interpolate(self.key_frames(), n, durations, kind=kind)
        return self.csspdm_.closest_allowable(B)[0] if project else B

    def deformity(self, B) -> dict:
        """Mean bone-length error (relative) and mean distance to the nearest patch of frames B."""
        m = self.motions_[0]
        return {
            "bone_length_error": float(bone_length_error(self.poses(B), m.parents, m.bone_lengths()).mean()),
            "distance_to_model": float(self.csspdm_.distance_to_model(B).mean()),
        }

    def summary(self) -> dict:
        """The key numbers, as plain Python values (for JSON)."""
        return {
            "natural_k": int(self.cost_curve_.natural_k),
            "n_clusters": int(self.n_clusters_),
            "n_frames": int(self.training_.n_frames),
            "n_modes": int(self.pdm_.n_modes_),
            "cycle": [int(s) for s in self.cycle_],
            "cycle_period_frames": round(float(self.cycle_period_frames_), 3),
            "data_period_frames": None if self.data_period_ is None else int(self.data_period_.frames),
            "frame_time": float(self.frame_time_),
        }

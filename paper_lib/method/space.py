"""The shape space: steps 1-4 of the method, everything that does not depend on k
(sections 2-3.2).

The paper's own seam: the cost curve chooses k, and the model is built at k. Steps 1-4 (the
training set of aligned shape vectors, the linear PDM, the data reduced onto its modes, the
k-means cost curve and its natural k, the data's own period, the root's travel) are fitted
once by :class:`ShapeSpace`; :meth:`ShapeSpace.at` builds steps 5-7 on it (the CSSPDM's patches,
the Markov chain, its cycle) at any k, a frozen :class:`~paper_lib.method.at_k.ModelAtK`.
Asking twice with the same parameters gives the same object; asking for another k fits steps
5-7 only. :meth:`ShapeSpace.refit` is the one way to a space like this one with some of its
parameters changed.
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from .. import paper
from ..data.bvh import Motion
from .._validation import param_names
from ..errors import ParameterError
from ._threads import one_thread
from .at_k import ModelAtK, check_at, model_at
from .clustering import cost_curve
from .kmeans import kmeans
from .pdm import LinearPDM
from .periods import data_period, gait_onset, min_period_frames
from .playback import bone_length_error, relative_bone_lengths
from .shapes import shape_matrix

#: Models kept per space by :meth:`ShapeSpace.at` (a sweep over k = 2..90 fits in).
MODELS_KEPT = 128


def _mean_velocity(motions) -> np.ndarray:
    """The root's mean horizontal velocity (3,) in length units per second, y = 0, in steady
    gait: its displacement from the gait onset to the last frame over the time taken, pooled
    over the motions (a standing start would slow a synthesised steady walk down)."""
    onsets = [min(gait_onset(m), m.n_frames - 2) for m in motions]
    moved = sum(m.positions[-1, 0] - m.positions[s, 0] for m, s in zip(motions, onsets))
    seconds = sum((m.n_frames - 1 - s) * m.frame_time for m, s in zip(motions, onsets))
    v = moved / seconds if seconds > 0 else np.zeros(3)
    return np.array([v[0], 0.0, v[2]])


class ShapeSpace:
    """Steps 1-4, fitted once; the model at any k from :meth:`at`.

    Parameters
    ----------
    alignment : "none" | "root-horizontal" | "procrustes", default "root-horizontal"
        See :mod:`paper_lib.method.shapes`.
    variance_kept : float in (0, 1], default 0.95
        Variance kept by the linear PDM (the paper's value is lost).
    size : "auto" | "height" | "none", default "auto"
        Size normalisation of several subjects: each scaled to the first one's standing height
        ("auto": only when their skeletons differ). See :mod:`paper_lib.method.shapes`.
    k_max : int, default 40
        The cost curve is computed for k = 1..k_max.
    rule, tol : "gain" | "kneedle", float, default "gain", 0.01
        The natural-k rule and its tolerance (see :mod:`paper_lib.method.clustering`).
    bound : float, default 3.0
        +-bound sqrt(lambda) limits, in the linear PDM and in every patch (the paper's 3).
    n_init : int, default 10
        k-means restarts (the paper does not say).
    random_state : int, default 0
        Seed of every random step.
    fps : float or None, default None
        Resample the motions to this frame rate first (None keeps the capture rate).
    progress : bool, default False
        Show a progress bar for the cost-curve sweep.

    Attributes (after fit, never changed): ``source_motions_`` (the motions given to fit),
    ``motions_`` (resampled when ``fps`` is set), ``frame_time_``, ``velocity_`` (the root's mean
    horizontal velocity in steady gait, units per second), ``training_``, ``pdm_``, ``reduced_``
    (N, t), ``cost_curve_``, ``natural_k_``, ``data_period_`` (the autocorrelation estimate, None
    when the reduced trajectory shows no period) and ``data_period_frames_`` (its period, or None).
    """

    def __init__(self, alignment="root-horizontal", variance_kept=0.95, size="auto", k_max=40, rule="gain",
                 tol=0.01, bound=paper.BOUND, n_init=10, random_state=0, fps=None, progress=False):
        self.alignment = alignment
        self.variance_kept = variance_kept
        self.size = size
        self.k_max = k_max
        self.rule = rule
        self.tol = tol
        self.bound = bound
        self.n_init = n_init
        self.random_state = random_state
        self.fps = fps
        self.progress = progress

    def get_params(self) -> dict:
        """The constructor's parameters, as scikit-learn's estimators give them."""
        return {name: getattr(self, name) for name in param_names(ShapeSpace)}

    def fit(self, motions) -> "ShapeSpace":
        motions = [motions] if isinstance(motions, Motion) else list(motions)
        if not motions:
            raise ParameterError("fit needs at least one motion")
        self.source_motions_ = tuple(motions)
        if self.fps is not None:
            motions = [m.resample(self.fps) for m in motions]
        rates = {round(m.frame_time, 9) for m in motions}
        if len(rates) != 1:
            raise ParameterError(f"all motions must share one frame rate (pass fps=...); got frame times {sorted(rates)}")
        with one_thread():
            self.motions_ = tuple(motions)
            self.frame_time_ = motions[0].frame_time
            self.velocity_ = _mean_velocity(motions)
            self.training_ = shape_matrix(motions, self.alignment, size=self.size)
            self.pdm_ = LinearPDM(self.variance_kept, self.bound).fit(self.training_.X)
            self.reduced_ = self.pdm_.project(self.training_.X)
            # No more clusters than distinct frames (an exactly repeating motion has fewer),
            # frames within 1e-9 of the data's extent counting as one.
            scale = np.abs(self.reduced_).max() or 1.0
            k_max = min(self.k_max, len(np.unique(np.round(self.reduced_ / scale, 9), axis=0)))
            self.cost_curve_ = cost_curve(self.reduced_, k_max, self.n_init, self.random_state, self.rule,
                                          self.tol, self.progress)
            try:
                self.data_period_ = data_period(self.reduced_sequences(), min_period=min_period_frames(self.frame_time_))
            except ParameterError:  # not periodic in shape space (e.g. unaligned travel): no period
                self.data_period_ = None
        self._models, self._onsets = OrderedDict(), {}
        return self

    def refit(self, **changes) -> "ShapeSpace":
        """A new space like this one, fitted on the same motions, with some parameters changed
        (e.g. ``variance_kept=0.99``, ``fps=30``, ``k_max=3``); this one is left as it is."""
        self._require_fit("refit")
        unknown = sorted(set(changes) - set(param_names(ShapeSpace)))
        if unknown:
            raise ParameterError(f"refit changes the shape space's parameters ({', '.join(param_names(ShapeSpace))}); "
                                 f"got {', '.join(unknown)}")
        return ShapeSpace(**{**self.get_params(), **changes}).fit(self.source_motions_)

    def at(self, k: int | None = None, *, order: int = 1, fuzziness: float = 2.0,
           patch_variance_kept: float = 1.0) -> ModelAtK:
        """The model at ``k`` clusters (None: the natural k): steps 5-7 on this space, frozen.

        Parameters
        ----------
        k : int or None, default None
            Clusters of the CSSPDM; None uses the natural k of the cost curve.
        order : 1 or 2, default 1
            Order of the chain whose highest-probability cycle is the model's cycle: 1 is the
            paper's; 2 predicts the next cluster from the last two (beyond the paper:
            :class:`~paper_lib.method.markov.SecondOrderChain`), which follows a gait loop that
            crosses itself, each cluster timed by the cluster it is entered from.
        fuzziness : float > 1, default 2.0
            The fuzzy k-means exponent (the paper does not state it; 2 is the usual choice).
        patch_variance_kept : float in (0, 1], default 1.0
            Variance each patch's local PCA keeps. The paper says only "performing further PCA
            upon its members"; 1.0 keeps every local mode with non-zero variance (a patch is then
            a box in the reduced space), a smaller value flattens patches onto their main local
            modes.

        The same parameters give the same object (the last :data:`MODELS_KEPT` are kept)."""
        self._require_fit("at")
        k = self.natural_k_ if k is None else k
        check_at(k, order, fuzziness, patch_variance_kept, self.n_frames_)
        key = (int(k), order, fuzziness, patch_variance_kept)
        if key not in self._models:
            self._models[key] = model_at(self, int(k), order=order, fuzziness=fuzziness,
                                         patch_variance_kept=patch_variance_kept)
            while len(self._models) > MODELS_KEPT:
                self._models.popitem(last=False)
        self._models.move_to_end(key)
        return self._models[key]

    def _require_fit(self, what: str):
        if not hasattr(self, "cost_curve_"):
            raise ParameterError(f"{what} needs a fitted shape space: call fit first")

    # --- what the analyses read of steps 1-4 ------------------------------------------------

    @property
    def natural_k_(self) -> int:
        """The natural number of clusters by the cost curve's rule."""
        return int(self.cost_curve_.natural_k)

    @property
    def data_period_frames_(self) -> int | None:
        """The data's own period in frames, or None when the reduced trajectory shows none."""
        return None if self.data_period_ is None else int(self.data_period_.frames)

    @property
    def n_modes_(self) -> int:
        """Modes t kept by the linear PDM."""
        return int(self.pdm_.n_modes_)

    @property
    def variance_explained_(self) -> float:
        """The fraction of the variance the linear PDM's kept modes explain."""
        return float(self.pdm_.explained_variance_ratio_)

    @property
    def spectrum_(self) -> np.ndarray:
        """The linear PDM's eigenvalues, every mode (the first ``n_modes_`` are kept)."""
        return self.pdm_.spectrum_

    @property
    def n_frames_(self) -> int:
        """Training frames, over all sequences."""
        return int(self.training_.n_frames)

    @property
    def sequence_lengths_(self) -> tuple[int, ...]:
        """Frames of each training sequence."""
        return tuple(int(n) for n in self.training_.lengths)

    @property
    def size_scale_(self) -> np.ndarray:
        """The factor each training sequence was scaled by (size normalisation)."""
        return self.training_.size_scale

    @property
    def template_(self) -> Motion:
        """The first training motion: the skeleton and rest pose of BVH exports."""
        return self.motions_[0]

    @property
    def body_(self):
        """The first training motion's joints: names, parents, bone lengths."""
        return self.motions_[0].body

    def training_poses(self) -> np.ndarray:
        """Every training frame as a pose (N, J, 3) in the aligned frame."""
        return self.training_.to_poses(self.training_.X)

    def reduced_sequences(self) -> list[np.ndarray]:
        """The reduced training frames, one array per training sequence."""
        return self.training_.split(self.reduced_)

    def sequence_periods(self) -> list[int | None]:
        """Each training sequence's own period in frames, measured as the data's period is (None
        where a sequence shows none)."""
        out = []
        for b in self.reduced_sequences():
            try:
                out.append(int(data_period(b, min_period=min_period_frames(self.frame_time_)).frames))
            except ParameterError:
                out.append(None)
        return out

    def start(self, k: int) -> np.ndarray:
        """The centres (k, t) the fuzzy k-means at ``k`` starts from: the cost curve's k-means
        fit at k, or above the curve's k_max a k-means fit of its own, with the curve's restarts
        and seed."""
        self._require_fit("start")
        centres = self.cost_curve_.centres
        if k <= len(centres):
            return centres[k - 1]
        with one_thread():
            return kmeans(self.reduced_, k, self.n_init, self.random_state).centres

    def gait_onset(self, sequence: int = 0) -> int:
        """First frame of steady gait in a training sequence (see :func:`~paper_lib.method.periods.gait_onset`),
        found once per sequence: the claims ask for it hundreds of times per model."""
        self._require_fit("gait_onset")
        if sequence not in self._onsets:
            self._onsets[sequence] = gait_onset(self.motions_[sequence])
        return self._onsets[sequence]

    def poses(self, B) -> np.ndarray:
        """Reduced coordinates back to (n, J, 3) poses in the aligned frame."""
        return self.training_.to_poses(self.pdm_.reconstruct(B))

    def bone_length_error(self, poses) -> np.ndarray:
        """Mean relative bone-length error of each pose (n, J, 3) against the training skeleton."""
        return bone_length_error(poses, self.body_.parents, self.body_.bone_lengths)

    def relative_bone_lengths(self, poses) -> np.ndarray:
        """Each bone's length in each pose (n, J, 3) over the training skeleton's (n, bones)."""
        return relative_bone_lengths(poses, self.body_.parents, self.body_.bone_lengths)

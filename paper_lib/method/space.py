"""The shape space: steps 1-4 of the method, everything that does not depend on k
(sections 2-3.2).

The paper's own seam: the cost curve chooses k, and the model is built at k. Steps 1-4 (the
training set of aligned shape vectors, the linear PDM, the data reduced onto its modes, the
k-means cost curve and its natural k, the data's own period, the root's travel) are fitted
once by :class:`ShapeSpace`; :meth:`ShapeSpace.at` builds steps 5-7 (the CSSPDM's patches, the
Markov chain, its cycle) at any k, as a fitted
:class:`~paper_lib.method.model.MotionModel` that shares the space. Asking twice with the same
parameters gives the same model; asking for another k refits steps 5-7 only.
"""

from __future__ import annotations

from collections import OrderedDict

import numpy as np

from .. import paper
from ..data.bvh import Motion
from .._validation import param_names
from ..errors import ParameterError
from ._threads import one_thread
from .clustering import cost_curve
from .pdm import LinearPDM
from .periods import data_period, gait_onset, min_period_frames
from .shapes import shape_matrix

#: Models kept per space by :meth:`ShapeSpace.at` (a sweep over k = 2..40 fits in).
MODELS_KEPT = 64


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

    Parameters are :class:`~paper_lib.method.model.MotionModel`'s for these steps (see there):
    ``alignment``, ``variance_kept``, ``size``, ``k_max``, ``rule``, ``tol``, ``bound``,
    ``n_init``, ``random_state``, ``fps``, ``progress``.

    Attributes (after fit): ``motions_``, ``frame_time_``, ``velocity_``, ``training_``,
    ``pdm_``, ``reduced_`` (N, t), ``cost_curve_``, ``data_period_`` (None when the reduced
    trajectory shows no period). They are not changed after fit.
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
                self.data_period_ = data_period(self.training_.split(self.reduced_),
                                                min_period=min_period_frames(self.frame_time_))
            except ParameterError:  # not periodic in shape space (e.g. unaligned travel): no period
                self.data_period_ = None
        self._models = OrderedDict()
        return self

    @property
    def natural_k_(self) -> int:
        """The natural number of clusters by the cost curve's rule."""
        return int(self.cost_curve_.natural_k)

    def at(self, k: int | None = None, *, order: int = 1, fuzziness: float = 2.0,
           patch_variance_kept: float = 1.0):
        """The model at ``k`` clusters (None: the natural k): steps 5-7 fitted on this space, a
        :class:`~paper_lib.method.model.MotionModel` whose parameters are this space's and
        these. The same parameters give the same (fitted) model object."""
        from .model import MotionModel

        if not hasattr(self, "cost_curve_"):
            raise ParameterError("at needs a fitted shape space: call fit first")
        key = (self.natural_k_ if k is None else k, order, fuzziness, patch_variance_kept)
        if key not in self._models:
            MotionModel(**self.get_params(), n_clusters=k, order=order, fuzziness=fuzziness,
                        patch_variance_kept=patch_variance_kept)._fit_at(self)
        self._models.move_to_end(key)
        return self._models[key]

    def _keep(self, model):
        """Remember a model fitted on this space (:meth:`at` gives it back)."""
        key = (model.n_clusters_, model.order, model.fuzziness, model.patch_variance_kept)
        self._models[key] = model
        self._models.move_to_end(key)
        while len(self._models) > MODELS_KEPT:
            self._models.popitem(last=False)


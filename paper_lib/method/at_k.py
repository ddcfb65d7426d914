"""The model at k: steps 5-7 of the method on a fitted shape space (sections 3.2-3.4).

:func:`model_at` (what :meth:`ShapeSpace.at <paper_lib.method.space.ShapeSpace.at>` calls) fits
the CSSPDM's fuzzy k-means patches at k (:mod:`.csspdm`), the Markov chain over the clusters
(:mod:`.markov`) and its highest-probability cycle with the cycle's period, and returns them as
one frozen :class:`ModelAtK`. The model is also the one face the analyses, the figures and the
command line read: its own steps 5-7, and steps 1-4 from its shape space (:data:`FROM_SPACE`),
the key frames and their dwell times, the period error, new motion (:meth:`ModelAtK.synthesize`,
step 8) and the deformity of any frames.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import check_range
from ..errors import ParameterError
from . import playback, report
from .csspdm import CSSPDM
from .markov import Chain, chain_of_order

#: Steps 1-4, read from the model's shape space (``model.reduced_`` is ``model.space_.reduced_``).
FROM_SPACE = ("motions_", "source_motions_", "frame_time_", "velocity_", "training_", "pdm_", "reduced_",
              "cost_curve_", "natural_k_", "data_period_", "data_period_frames_", "n_modes_", "variance_explained_",
              "spectrum_", "n_frames_", "sequence_lengths_", "size_scale_", "template_", "body_", "training_poses",
              "reduced_sequences", "sequence_periods", "gait_onset", "poses", "bone_length_error", "relative_bone_lengths", "alignment", "variance_kept", "size",
              "k_max", "rule", "tol", "bound", "n_init", "random_state", "fps")


def check_at(k, order, fuzziness, patch_variance_kept, n_frames: int | None = None):
    """The parameters of steps 5-7, checked before anything is fitted."""
    check_range("k", k, 1, integer=True)
    if n_frames is not None and k > n_frames:
        raise ParameterError(f"k={k} clusters is more than the number of frames ({n_frames})")
    if order not in (1, 2) or isinstance(order, bool):
        raise ParameterError(f"order must be 1 or 2; got {order!r}")
    check_range("fuzziness", fuzziness, 1, low_open=True)
    check_range("patch_variance_kept", patch_variance_kept, 0, 1, low_open=True)


@dataclass(frozen=True)
class ModelAtK:
    """The CSSPDM with its temporal constraints at ``n_clusters_`` clusters, on ``space_``.

    Attributes (all fixed): ``space_`` (the :class:`~paper_lib.method.space.ShapeSpace`, whose
    steps 1-4 the model reads: :data:`FROM_SPACE`); ``n_clusters_`` (k); ``order``, ``fuzziness``
    and ``patch_variance_kept`` (the parameters of :meth:`ShapeSpace.at
    <paper_lib.method.space.ShapeSpace.at>`); ``csspdm_`` (the fuzzy k-means patches);
    ``chain_`` (the chain of the model's order, a :class:`~paper_lib.method.markov.Chain`);
    ``cycle_`` (its highest-probability cycle, the clusters in order) and
    ``cycle_period_frames_`` (the expected frames once round it). Derived: ``labels_``,
    ``patches_``, ``patch_means_``, ``fuzzy_centres_``, ``transitions_``, ``occupancy_``,
    ``transition_counts_``, ``settings``.
    """

    space_: object
    n_clusters_: int
    order: int
    fuzziness: float
    patch_variance_kept: float
    csspdm_: CSSPDM
    chain_: Chain
    cycle_: tuple
    cycle_period_frames_: float

    def __getattr__(self, name):
        if name in FROM_SPACE:
            return getattr(self.space_, name)
        raise AttributeError(f"{type(self).__name__!r} object has no attribute {name!r}")

    def __repr__(self):
        return (f"ModelAtK(k={self.n_clusters_}, order={self.order}, cycle of {len(self.cycle_)} clusters, "
                f"period {self.cycle_period_frames_:.1f} frames)")

    @property
    def settings(self) -> dict:
        """This model's parameters of steps 5-7: ``space_.at(k, **model.settings)`` is the model
        like this one at another k."""
        return {"order": self.order, "fuzziness": self.fuzziness, "patch_variance_kept": self.patch_variance_kept}

    # --- steps 5-7 ------------------------------------------------------------------------------

    @property
    def labels_(self) -> np.ndarray:
        """Each training frame's cluster (N,): the patch of its largest membership."""
        return self.csspdm_.labels_

    @property
    def patches_(self) -> tuple:
        """The CSSPDM's patches (:class:`~paper_lib.method.csspdm.Patch`), one per cluster."""
        return self.csspdm_.patches_

    @property
    def patch_means_(self) -> np.ndarray:
        """The patch means (k, t), where the key frames are taken from."""
        return self.csspdm_.means_

    @property
    def fuzzy_centres_(self) -> np.ndarray:
        """The fuzzy k-means centres (k, t): the other reading of the paper's "cluster means"."""
        return self.csspdm_.centres_

    @property
    def transitions_(self) -> np.ndarray:
        """The frame-to-frame transition matrix p_ij (Figure 9), whatever the order."""
        return self.chain_.transitions_

    @property
    def occupancy_(self) -> np.ndarray:
        """Frames spent in each cluster."""
        return self.chain_.occupancy_

    @property
    def transition_counts_(self) -> np.ndarray:
        """Transitions counted between consecutive frames (within sequences)."""
        return self.chain_.counts_

    def sequence_labels(self) -> list[np.ndarray]:
        """The cluster label of every frame, one array per training sequence."""
        return self.space_.training_.split(self.labels_)

    def cycles(self) -> dict:
        """Every cycle of the model's chain, with the starts whose walks end on it (see
        :class:`~paper_lib.method.markov.Chain`)."""
        return self.chain_.cycles()

    def cycle_period(self, cycle) -> float:
        """Expected frames once round any cycle of the model's chain (the sum of its dwell times)."""
        return self.chain_.cycle_period(cycle)

    def paths(self) -> list:
        """The chain's argmax walk from every start."""
        return self.chain_.paths()

    def path_from(self, cluster: int):
        """The chain's highest-probability path from one cluster."""
        return self.chain_.highest_probability_path(int(cluster))

    def cycle_order(self) -> np.ndarray:
        """The clusters in the cycle's order, then every other by id: the transition matrix
        reordered so the cycle shows as a band beside the diagonal."""
        return self.chain_.cycle_order(self.cycle_)

    def cycle_dwell_times(self) -> np.ndarray:
        """Expected frames per visit of each cluster on the cycle, in order: 1 / (1 - p_ii), or
        with ``order=2`` the mean frames in a cluster entered from the one before it."""
        return self.chain_.dwell_along(self.cycle_)

    def period_error(self, period_frames: float | None = None) -> float | None:
        """(period - data period) / data period, for the cycle's period or a given one (e.g.
        another chain's); None when the data have no period or the chain no cycle."""
        period = self.cycle_period_frames_ if period_frames is None else period_frames
        data = self.space_.data_period_frames_
        if data is None or not np.isfinite(period):
            return None
        return (period - data) / data

    # --- step 8: playback, synthesis and deformity ------------------------------------------------

    def key_frames(self) -> np.ndarray:
        """The cycle's key frames (patch means, in order) as reduced coordinates (len(cycle), t)."""
        return self.patch_means_[list(self.cycle_)]

    def synthesize(self, n_frames: int | None = None, mode: str = "cycle", curve: str = "linear",
                   project: bool = True, random_state: int = 0, variation: bool = False) -> np.ndarray:
        """New motion as reduced coordinates (:func:`paper_lib.method.playback.synthesize`)."""
        return playback.synthesize(self, n_frames, mode, curve, project, random_state, variation)

    def sample_labels(self, n_frames: int, random_state: int = 0) -> np.ndarray:
        """A label sequence sampled from the model's chain (:func:`paper_lib.method.playback.sample_labels`)."""
        return playback.sample_labels(self, n_frames, random_state)

    def travel(self, poses, start=None) -> np.ndarray:
        """Poses moved forward at the training speed (:func:`paper_lib.method.playback.travel`)."""
        return playback.travel(self, poses, start)

    def closest_allowable(self, B):
        """(the closest allowable shape of each row of B, the patch it lies in) (section 3.4)."""
        return self.csspdm_.closest_allowable(B)

    def distance_to_model(self, B) -> np.ndarray:
        """Distance from each row of B to its closest allowable shape (0 inside a patch)."""
        return self.csspdm_.distance_to_model(B)

    def is_allowable(self, B, atol: float = 1e-9) -> np.ndarray:
        """Whether each row of B lies in some patch (within ``atol``)."""
        return self.csspdm_.is_allowable(B, atol)

    def deformity(self, B) -> dict:
        """Mean bone-length error (relative) and mean distance to the nearest patch of frames B."""
        return {"bone_length_error": float(self.space_.bone_length_error(self.space_.poses(B)).mean()),
                "distance_to_model": float(self.csspdm_.distance_to_model(B).mean())}

    def warnings(self) -> list[str]:
        """What this model cannot be trusted for (:func:`paper_lib.method.report.warnings`)."""
        return report.warnings(self)

    def summary(self) -> dict:
        """The key numbers as strict JSON (:func:`paper_lib.method.report.summary`)."""
        return report.summary(self)


def model_at(space, k: int, *, order: int, fuzziness: float, patch_variance_kept: float) -> ModelAtK:
    """Steps 5-7 at ``k`` on a fitted shape space: fuzzy k-means started from the space's
    k-means centres at k (:meth:`~paper_lib.method.space.ShapeSpace.start`), one patch per cluster, the chain of
    ``order`` over the clusters, its cycle and the cycle's period."""
    csspdm = CSSPDM(k, fuzziness, space.bound, patch_variance_kept, n_init=space.n_init,
                    random_state=space.random_state).fit(space.reduced_, space.start(k))
    chain = chain_of_order(order, k).fit(space.training_.split(csspdm.labels_))
    cycle = chain.dominant_cycle()
    return ModelAtK(space, k, order, fuzziness, patch_variance_kept, csspdm, chain, cycle, chain.cycle_period(cycle))

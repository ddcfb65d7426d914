"""The whole method in one estimator: the CSSPDM with temporal constraints (sections 2-3.4).

``MotionModel().fit(motions)`` runs steps 1-8: it fits the shape space (steps 1-4, which do
not depend on k: :class:`~paper_lib.method.space.ShapeSpace`) and builds the model at k on it
(steps 5-7: fuzzy k-means patches, the Markov chain over clusters, its highest-probability
cycle and its period; :meth:`ShapeSpace.at <paper_lib.method.space.ShapeSpace.at>`). Every
choice the paper leaves open is a parameter here with a documented default.

A fitted model is also the one face the analyses, figures and command line use: the
skeleton it was trained on (:attr:`~MotionModel.body_`), the linear PDM's modes, the patches,
the chain and its cycles, the key frames and their dwell times, the period error, new motion
(:meth:`~MotionModel.synthesize`) and the deformity of any frames.
"""

from __future__ import annotations

import numpy as np

from .. import paper
from .._validation import check_range, param_names
from ..data.bvh import Motion
from ..errors import ParameterError
from .csspdm import CSSPDM
from .markov import MarkovChain, chain_of_order, runs
from .periods import EQUAL_PERIOD, gait_onset
from .playback import CURVES, bone_length_error, through_keys
from .space import ShapeSpace

SYNTHESIS_MODES = ("cycle", "sample")
#: The parameters of steps 5-7 (the rest are the shape space's: steps 1-4).
STEP_5_TO_7_PARAMS = ("n_clusters", "fuzziness", "patch_variance_kept", "order")


class MotionModel:
    """Learnt statistical model of a (cyclic) human motion.

    Parameters
    ----------
    alignment : "none" | "root-horizontal" | "procrustes", default "root-horizontal"
        See :mod:`paper_lib.method.shapes`.
    variance_kept : float in (0, 1], default 0.95
        Variance kept by the linear PDM (the paper's value is lost).
    size : "auto" | "height" | "none", default "auto"
        Size normalisation of several subjects: each scaled to the first one's standing height
        ("auto": only when their skeletons differ). See :mod:`paper_lib.method.shapes`.
    n_clusters : int or None, default None
        Clusters of the CSSPDM; None uses the natural k of the cost curve.
    k_max : int, default 40
        The cost curve is computed for k = 1..k_max.
    rule, tol : natural-k rule and its tolerance (see :mod:`paper_lib.method.clustering`).
    fuzziness : float, default 2.0
        Fuzzy k-means exponent.
    bound : float, default 3.0
        +-bound sqrt(lambda) limits, in the linear PDM and in every patch (the paper's 3).
    patch_variance_kept : float in (0, 1], default 1.0
        Variance each patch's local PCA keeps. The paper says only "performing further PCA upon
        its members"; 1.0 keeps every local mode with non-zero variance (a patch is then a box
        in the reduced space), a smaller value flattens patches onto their main local modes.
    n_init : int, default 10
        k-means restarts (the paper does not say).
    random_state : int, default 0
        Seed of every random step.
    fps : float or None, default None
        Resample the motions to this frame rate first (None keeps the capture rate).
    order : 1 or 2, default 1
        Order of the chain whose highest-probability cycle is the model's cycle: 1 is the
        paper's; 2 predicts the next cluster from the last two (beyond the paper:
        :class:`~paper_lib.method.markov.SecondOrderChain`), which follows a gait loop that
        crosses itself, each cluster timed by the cluster it is entered from. ``chain_`` is
        the chain of this order; ``transitions_`` the first-order matrix p_ij either way
        (Figure 9).
    progress : bool, default False
        Show a progress bar for the cost-curve sweep.

    Attributes
    ----------
    space_ : ShapeSpace
        The shape space of steps 1-4, fitted by :meth:`fit` and shared by every model at
        another k.
    motions_, body_, template_, velocity_, training_, pdm_, reduced_, cost_curve_, natural_k_, data_period_, frame_time_
        Steps 1-4, from ``space_``: the motions; the first motion's skeleton (names,
        parents, bone lengths); the first motion itself (skeleton and rest pose of BVH
        exports); the root's mean horizontal velocity in steady gait (units per second); the
        training set; the linear PDM; the reduced data (N, t); the cost curve; the natural
        k; the data's period (None when the reduced trajectory shows none); the frame time.
    n_clusters_, csspdm_, labels_, chain_, transitions_, occupancy_, cycle_, cycle_period_frames_
        Steps 5-7: k; the CSSPDM; the frames' clusters (N,); the chain of the model's order;
        the first-order chain's matrix and occupancy over frames; the cycle; its period.
    """

    def __init__(self, alignment="root-horizontal", variance_kept=0.95, size="auto", n_clusters=None, k_max=40,
                 rule="gain", tol=0.01, fuzziness=2.0, bound=paper.BOUND, patch_variance_kept=1.0, n_init=10,
                 random_state=0, fps=None, order=1, progress=False):
        self.alignment = alignment
        self.variance_kept = variance_kept
        self.size = size
        self.n_clusters = n_clusters
        self.k_max = k_max
        self.rule = rule
        self.tol = tol
        self.fuzziness = fuzziness
        self.bound = bound
        self.patch_variance_kept = patch_variance_kept
        self.n_init = n_init
        self.random_state = random_state
        self.fps = fps
        self.order = order
        self.progress = progress

    def get_params(self) -> dict:
        """The constructor's parameters, as scikit-learn's estimators give them."""
        return {name: getattr(self, name) for name in param_names(MotionModel)}

    def _check_steps_5_to_7(self, n_frames: int | None = None):
        """The parameters of steps 5-7 that are checked before anything is fitted."""
        if self.order not in (1, 2) or isinstance(self.order, bool):
            raise ParameterError(f"order must be 1 or 2; got {self.order!r}")
        if self.n_clusters is not None:
            check_range("n_clusters", self.n_clusters, 1, integer=True)
            if n_frames is not None and self.n_clusters > n_frames:
                raise ParameterError(f"n_clusters={self.n_clusters} is larger than the number of frames ({n_frames})")

    def fit(self, motions) -> "MotionModel":
        """Steps 1-4 (a new :class:`~paper_lib.method.space.ShapeSpace`), then 5-7 on it."""
        self._check_steps_5_to_7()
        space = ShapeSpace(**{name: getattr(self, name) for name in param_names(ShapeSpace)}).fit(motions)
        return self._fit_at(space)

    def _fit_at(self, space: ShapeSpace) -> "MotionModel":
        """Steps 5-7 on a fitted shape space at ``n_clusters`` (None: the natural k): patches,
        Markov chain, cycle and its period."""
        self._check_steps_5_to_7(space.training_.n_frames)
        self.space_ = space
        self.n_clusters_ = space.natural_k_ if self.n_clusters is None else int(self.n_clusters)
        centres = space.cost_curve_.centres
        start = centres[self.n_clusters_ - 1] if self.n_clusters_ <= len(centres) else None
        self.csspdm_ = CSSPDM(self.n_clusters_, self.fuzziness, self.bound, self.patch_variance_kept,
                              n_init=self.n_init, random_state=self.random_state).fit(self.reduced_, start)
        self.labels_ = self.csspdm_.labels_
        self.chain_ = chain_of_order(self.order, self.n_clusters_).fit(self.sequence_labels())
        self._frames_chain = MarkovChain(self.n_clusters_).fit(self.sequence_labels())
        self.cycle_ = self.chain_.dominant_cycle()
        self.cycle_period_frames_ = self.chain_.cycle_period(self.cycle_)
        space._keep(self)
        return self

    def with_params(self, **params) -> "MotionModel":
        """The model with some of the parameters of steps 5-7 changed (``n_clusters``,
        ``fuzziness``, ``patch_variance_kept``, ``order``) on the same shape space
        (:meth:`ShapeSpace.at <paper_lib.method.space.ShapeSpace.at>`): steps 1-4 are not
        refitted, and this model is left as it is."""
        if not hasattr(self, "space_"):
            raise ParameterError("with_params needs a fitted model: call fit first")
        other_steps = sorted(set(params) - set(STEP_5_TO_7_PARAMS))
        if other_steps:
            raise ParameterError(f"with_params changes only {', '.join(STEP_5_TO_7_PARAMS)}; refit for "
                                 f"{', '.join(other_steps)}")
        merged = {name: getattr(self, name) for name in STEP_5_TO_7_PARAMS} | params
        return self.space_.at(merged.pop("n_clusters"), **merged)

    def with_clusters(self, k: int) -> "MotionModel":
        """The model at k clusters (:meth:`with_params` with ``n_clusters=k``)."""
        check_range("k", k, 1, integer=True)
        return self.with_params(n_clusters=int(k))

    # --- steps 1-4: the shape space ------------------------------------------------------

    motions_ = property(lambda self: self.space_.motions_, doc="The training motions (resampled when fps is set).")
    frame_time_ = property(lambda self: self.space_.frame_time_, doc="Seconds per frame.")
    velocity_ = property(lambda self: self.space_.velocity_, doc="The root's mean horizontal velocity in steady gait.")
    training_ = property(lambda self: self.space_.training_, doc="The training set of aligned shape vectors.")
    pdm_ = property(lambda self: self.space_.pdm_, doc="The linear PDM.")
    reduced_ = property(lambda self: self.space_.reduced_, doc="The training frames in the PDM's modes (N, t).")
    cost_curve_ = property(lambda self: self.space_.cost_curve_, doc="The k-means cost curve.")
    natural_k_ = property(lambda self: self.space_.natural_k_, doc="The natural k of the cost curve's rule.")
    data_period_ = property(lambda self: self.space_.data_period_, doc="The data's own period (None: none).")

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

    def training_poses(self) -> np.ndarray:
        """Every training frame as a pose (N, J, 3) in the aligned frame."""
        return self.training_.to_poses(self.training_.X)

    @property
    def template_(self) -> Motion:
        """The first training motion: the skeleton and rest pose of BVH exports."""
        return self.motions_[0]

    @property
    def body_(self):
        """The first training motion's joints: names, parents, bone lengths."""
        return self.motions_[0].body

    # --- steps 5-7: patches, chain, cycle ------------------------------------------------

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
        """The first-order transition matrix p_ij over frames (Figure 9), whatever the order."""
        return self._frames_chain.transitions_

    @property
    def occupancy_(self) -> np.ndarray:
        """Frames spent in each cluster."""
        return self._frames_chain.occupancy_

    @property
    def transition_counts_(self) -> np.ndarray:
        """Transitions counted between consecutive frames (within sequences)."""
        return self._frames_chain.counts_

    def cycles(self) -> dict:
        """Every cycle of the model's chain, with the starts whose walks end on it (see
        :class:`~paper_lib.method.markov.MarkovChain`)."""
        return self.chain_.cycles()

    def cycle_period(self, cycle) -> float:
        """Expected frames once round any cycle of the model's chain (the sum of its dwell times)."""
        return self.chain_.cycle_period(cycle)

    def paths(self) -> list:
        """The chain's argmax walk from every start."""
        return self.chain_.paths()

    def path_from(self, cluster: int):
        """The chain's argmax walk from one cluster."""
        return self.chain_.path_from(int(cluster))

    def cycle_order(self) -> np.ndarray:
        """The clusters in the cycle's order, then every other by id: the transition matrix
        reordered so the cycle shows as a band beside the diagonal."""
        return self._frames_chain.cycle_order(self.cycle_)

    def reduced_sequences(self) -> list[np.ndarray]:
        """The reduced training frames, one array per training sequence."""
        return self.training_.split(self.reduced_)

    def sequence_labels(self) -> list[np.ndarray]:
        """The cluster label of every frame, one array per training sequence."""
        return self.training_.split(self.labels_)

    def gait_onset(self, sequence: int = 0) -> int:
        """First frame of steady gait in a training sequence (see :func:`~paper_lib.method.periods.gait_onset`)."""
        return gait_onset(self.motions_[sequence])

    def cycle_dwell_times(self) -> np.ndarray:
        """Expected frames per visit of each cluster on the cycle, in order: 1 / (1 - p_ii), or
        with ``order=2`` the mean frames in a cluster entered from the one before it."""
        return self.chain_.dwell_along(self.cycle_)

    def period_error(self, period_frames: float | None = None) -> float:
        """(period - data period) / data period, for the cycle's period or a given one (e.g.
        another chain's); NaN when the data have no period."""
        period = self.cycle_period_frames_ if period_frames is None else period_frames
        if self.data_period_ is None:
            return float("nan")
        return (period - self.data_period_.frames) / self.data_period_.frames

    # --- playback and synthesis ---------------------------------------------------------

    def key_frames(self) -> np.ndarray:
        """The cycle's key frames (patch means, in order) as reduced coordinates (len(cycle), t)."""
        return self.patch_means_[list(self.cycle_)]

    def poses(self, B) -> np.ndarray:
        """Reduced coordinates back to (n, J, 3) poses in the aligned frame."""
        return self.training_.to_poses(self.pdm_.reconstruct(B))

    def sample_labels(self, n_frames: int, random_state: int = 0) -> np.ndarray:
        """A label sequence sampled from the chain, starting on the cycle's first state (or,
        when the chain has no cycle, on its most occupied state)."""
        start = self.cycle_[0] if self.cycle_ else int(np.argmax(self.occupancy_))
        return self._frames_chain.sample(n_frames, start=start, random_state=random_state)

    def synthesize(self, n_frames: int | None = None, mode: str = "cycle", curve: str = "linear",
                   project: bool = True, random_state: int = 0, variation: bool = False) -> np.ndarray:
        """New motion as reduced coordinates (n_frames, t); :meth:`poses` turns it into joints.

        ``mode="cycle"``: the highest-probability cycle, key frames held for their dwell times,
        repeated (by default one pass: the cycle's period, rounded); ``mode="sample"``: a label
        sequence sampled from the chain, the visited patch means held for the sampled
        durations. ``curve``: straight lines between key frames (the paper's playback) or a
        cubic spline (see :func:`~paper_lib.method.playback.through_keys`). ``project``: move
        each frame to its closest allowable shape (section 3.4).

        ``variation`` (sample mode): each visit to a patch draws its key shape from the patch's
        own modes, mean + sum_i z_i sqrt(lambda_i) phi_i with z_i ~ N(0, 1) clipped to the
        +-bound box (the paper: the model "represents statistically how the models can deform
        from this mean trajectory"). One draw per visit, joined by the same curve as the
        means, so the variation changes smoothly and never flickers. The cycle mode needs a cycle
        and a periodic motion; the sample mode works on any model."""
        if mode not in SYNTHESIS_MODES:
            raise ParameterError(f"mode must be one of {', '.join(SYNTHESIS_MODES)}; got {mode!r}")
        if curve not in CURVES:
            raise ParameterError(f"curve must be one of {', '.join(CURVES)}; got {curve!r}")
        if mode == "cycle":
            self._require_cycle()
        if variation and mode != "sample":
            raise ParameterError("variation needs mode='sample' (the cycle replays the patch means)")
        if n_frames is None and not np.isfinite(self.cycle_period_frames_):
            raise ParameterError("n_frames is needed: the model has no cycle period to default to")
        n = int(round(self.cycle_period_frames_)) if n_frames is None else n_frames
        check_range("n_frames", n, 1, integer=True)
        times = np.arange(n)
        if mode == "cycle":
            B = through_keys(self.key_frames(), self.cycle_dwell_times(), times, closed=True, curve=curve)
        else:
            visited, frames = runs(self.sample_labels(n, random_state))
            keys = self.csspdm_.means_[visited]
            if variation:
                keys = keys + self._patch_variation(visited, random_state)
            B = through_keys(keys, frames, times, closed=False, curve=curve)
        return self.csspdm_.closest_allowable(B)[0] if project else B

    def _patch_variation(self, visited, random_state) -> np.ndarray:
        """One draw from each visited patch's modes: (len(visited), t) offsets from the means."""
        rng = np.random.default_rng([random_state, 1])  # a stream of its own, apart from the labels'
        out = np.zeros((len(visited), self.pdm_.n_modes_))
        for i, s in enumerate(visited):
            patch = self.csspdm_.patches_[s]
            z = np.clip(rng.standard_normal(len(patch.eigenvalues)), -self.bound, self.bound)
            out[i] = (z * np.sqrt(patch.eigenvalues)) @ patch.modes
        return out

    def travel(self, poses, start=None) -> np.ndarray:
        """Poses (n, J, 3) of the aligned frame moved forward at the training motion's mean
        horizontal velocity, from ``start`` (x, z; default: where the first training motion's
        root starts): the synthesised walk walks. Needs ``alignment="root-horizontal"``, whose
        poses keep their height and facing and lose only the horizontal travel."""
        if self.alignment != "root-horizontal":
            raise ParameterError(f"travel needs alignment='root-horizontal'; this model uses {self.alignment!r}")
        poses = np.array(poses, dtype=float)
        x0, z0 = self.template_.positions[0, 0, [0, 2]] if start is None else start
        shift = np.arange(len(poses))[:, None] * self.frame_time_ * self.velocity_ + [x0, 0.0, z0]
        return poses + shift[:, None, :]

    def _require_cycle(self):
        if not self.cycle_:
            raise ParameterError("the cycle mode needs a cycle, and this model's chain has none (every path "
                                 "ends in a dead end); use mode='sample'")
        if self.data_period_ is None:
            raise ParameterError("the cycle mode needs a cyclic motion, and the training motion shows no "
                                 "period; use mode='sample'")

    # --- deformity ----------------------------------------------------------------------

    def bone_length_error(self, poses) -> np.ndarray:
        """Mean relative bone-length error of each pose (n, J, 3) against the training skeleton."""
        return bone_length_error(poses, self.body_.parents, self.body_.bone_lengths)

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
        return {
            "bone_length_error": float(self.bone_length_error(self.poses(B)).mean()),
            "distance_to_model": float(self.csspdm_.distance_to_model(B).mean()),
        }

    def warnings(self) -> list[str]:
        """One-line diagnostics of what this model cannot be trusted for, each naming what to try."""
        out = []
        if self.data_period_ is None:
            out.append("the motion is not periodic (its reduced trajectory shows no period): the model "
                       "period says nothing about the data; synthesize with mode 'sample'")
        if not self.cycle_:
            out.append("the chain has no cycle (every path ends in a dead end): no cycle period and no "
                       "cycle playback; try a smaller k")
            return out
        error = self.period_error()
        if np.isfinite(error) and abs(error) > EQUAL_PERIOD:
            out.append(f"the model's period ({self.cycle_period_frames_:.1f} frames) differs from the data's "
                       f"({self.data_period_.frames}) by {error:+.0%}: the cycle may take a short cut where the "
                       f"motion's loop crosses itself; try order 2 or a larger k")
        covered = len(set(self.cycle_))
        if covered < self.n_clusters_ / 2:
            out.append(f"the cycle covers {covered} of the {self.n_clusters_} clusters: much of the motion is "
                       f"off it; try order 2, or look at the start-up and the chain's other cycles")
        cycles = self.chain_.cycles()
        if len(cycles) > 1:
            out.append(f"the chain has {len(cycles)} cycles ({', '.join(str(list(c)) for c in sorted(cycles))}); "
                       f"the model plays the one most starts lead to; try order 2 or another k")
        return out

    def summary(self) -> dict:
        """The key numbers, as plain Python values: strict JSON (None, never NaN, with the reason
        in ``warnings``)."""
        period, error = float(self.cycle_period_frames_), self.period_error()
        return {
            "natural_k": self.natural_k_,
            "n_clusters": int(self.n_clusters_),
            "n_frames": self.n_frames_,
            "n_modes": self.n_modes_,
            "cycle": [int(s) for s in self.cycle_],
            "cycle_period_frames": round(period, 3) if np.isfinite(period) else None,
            "data_period_frames": None if self.data_period_ is None else int(self.data_period_.frames),
            "frame_time": float(self.frame_time_),
            "order": int(self.order),
            "period_error": round(float(error), 4) if np.isfinite(error) else None,
            "dropped_reference_pose": [bool(m.dropped_reference_pose) for m in self.motions_],
            "warnings": self.warnings(),
        }


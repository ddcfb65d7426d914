"""The Constrained Shape Space PDM: step 5 (paper section 3.2, Figs. 1 and 7).

Fuzzy k-means (fuzzy c-means, Bezdek 1981) at the natural k splits the reduced data into
clusters, seeded from the k-means centres and run to its fixed point
(:mod:`~paper_lib.method.fuzzy_kmeans`); every frame joins the cluster of its largest
membership, and each cluster gets its own PCA: a local linear patch with its mean, modes
and +-c sqrt(lambda) bounds, drawn as a rectangle in the paper's Figure 7.

A shape is allowable when it lies inside some patch (on the patch's subspace and within
its bounds). The closest allowable shape projects onto each patch, clips the coefficients
to the bounds, and keeps the nearest result.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from .. import paper
from .._ties import first_max, first_min
from ._threads import one_thread
from .fuzzy_kmeans import fuzzy_kmeans
from .kmeans import kmeans
from ..errors import ParameterError
from .._validation import as_data_matrix, check_range


@dataclass(frozen=True)
class Patch:
    """One local linear patch of the CSSPDM, in the reduced space of the linear PDM.

    ``modes`` (r, t) are the local eigenvectors, ``eigenvalues`` (r,) their variances,
    ``bounds`` = c sqrt(eigenvalues), ``members`` the training frames in the cluster.
    """

    mean: np.ndarray
    modes: np.ndarray
    eigenvalues: np.ndarray
    bounds: np.ndarray
    members: np.ndarray

    def coefficients(self, B) -> np.ndarray:
        return (np.atleast_2d(B) - self.mean) @ self.modes.T

    def closest(self, B) -> np.ndarray:
        """Closest point of the patch (projection onto its subspace, then clipping)."""
        c = np.clip(self.coefficients(B), -self.bounds, self.bounds)
        return self.mean + c @ self.modes

    def corners(self, dims=(0, 1)) -> np.ndarray:
        """The rectangle spanned by the first two local modes, drawn in the plane ``dims``
        of the reduced space (closed polygon, 5 x 2), as in Figure 7."""
        r = min(2, len(self.bounds))
        signs = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [-1, -1]])[:, :r]
        pts = self.mean + (signs * self.bounds[:r]) @ self.modes[:r]
        return pts[:, list(dims)]


def fit_patch(B_members, members, bound: float = paper.BOUND, variance_kept: float = 1.0, centre=None) -> Patch:
    """Local PCA of one cluster's members. A cluster of one frame is a point patch."""
    mean = B_members.mean(axis=0) if len(B_members) else np.asarray(centre, dtype=float)
    t = B_members.shape[1]
    if len(B_members) < 2:
        return Patch(mean, np.zeros((0, t)), np.zeros(0), np.zeros(0), members)
    _, s, Vt = np.linalg.svd(B_members - mean, full_matrices=False)
    lam = s ** 2 / (len(B_members) - 1)
    keep = lam > 1e-12 * lam[0]
    ratio = np.cumsum(lam[keep]) / lam[keep].sum()
    r = int(np.searchsorted(ratio, variance_kept - 1e-12) + 1)
    Vt = Vt[:r] * np.sign(Vt[:r, [0]] + (Vt[:r, [0]] == 0))  # sign convention: first entry >= 0
    return Patch(mean, Vt, lam[:r], bound * np.sqrt(lam[:r]), members)


class CSSPDM:
    """Fuzzy k-means clusters with one PCA patch each.

    Parameters
    ----------
    n_clusters : int
        Number of clusters (the natural k in the paper).
    fuzziness : float > 1, default 2.0
        The fuzzy c-means exponent m (the paper does not state it; 2 is the usual choice).
    bound : float > 0, default 3.0
        Patch bounds are +-bound sqrt(lambda) along each local mode.
    patch_variance_kept : float in (0, 1], default 1.0
        Local modes kept per patch; 1.0 keeps every mode with non-zero variance, so a patch
        is a box in the reduced space.
    n_init, random_state : k-means restarts and seed for the fuzzy k-means start.

    Attributes
    ----------
    centres_ (k, t), memberships_ (n, k), labels_ (n,), patches_ (tuple of Patch);
    fuzzy_ : :class:`~paper_lib.method.fuzzy_kmeans.FuzzyFit`, the fuzzy k-means fit (its
    objective, plain-step evaluations and whether it converged).
    """

    def __init__(self, n_clusters: int, fuzziness: float = 2.0, bound: float = paper.BOUND,
                 patch_variance_kept: float = 1.0, n_init: int = 10, random_state: int = 0):
        self.n_clusters = n_clusters
        self.fuzziness = fuzziness
        self.bound = bound
        self.patch_variance_kept = patch_variance_kept
        self.n_init = n_init
        self.random_state = random_state

    def fit(self, B, start=None) -> "CSSPDM":
        """Fit to reduced data B; ``start``: the k-means centres to begin the fuzzy k-means from,
        when already computed with this ``n_init`` and ``random_state`` (the cost curve's)."""
        B = as_data_matrix(B, name="B")
        check_range("n_clusters", self.n_clusters, 1, integer=True)
        check_range("fuzziness", self.fuzziness, 1, low_open=True)
        check_range("bound", self.bound, 0, low_open=True)
        check_range("patch_variance_kept", self.patch_variance_kept, 0, 1, low_open=True)
        if self.n_clusters > B.shape[0]:
            raise ParameterError(f"n_clusters={self.n_clusters} is larger than the number of frames ({B.shape[0]})")
        with one_thread():
            if start is None:
                start = kmeans(B, self.n_clusters, self.n_init, self.random_state).centres
            elif np.shape(start) != (self.n_clusters, B.shape[1]):
                raise ParameterError(f"start must be {self.n_clusters} centres of {B.shape[1]} values; got "
                                     f"shape {np.shape(start)}")
            self.fuzzy_ = fuzzy_kmeans(B, start, self.fuzziness)
        self.centres_, self.memberships_ = self.fuzzy_.centres, self.fuzzy_.memberships
        self.labels_ = first_max(self.memberships_, axis=1)  # a tie goes to the lower cluster
        self._B = B
        for lazy in ("patches_", "means_"):  # a refit forgets the last fit's
            self.__dict__.pop(lazy, None)
        return self

    def _members(self, k: int) -> np.ndarray:
        return self._B[self.labels_ == k]

    @cached_property
    def patches_(self) -> tuple:
        """One :class:`Patch` per cluster, fitted on first use: the claims' sweep over k reads
        only the clusters' means, and their local PCAs were a fifth of its time."""
        return tuple(fit_patch(self._members(k), np.flatnonzero(self.labels_ == k), self.bound,
                               self.patch_variance_kept, centre=self.centres_[k]) for k in range(self.n_clusters))

    @cached_property
    def means_(self) -> np.ndarray:
        """The patch means (k, t): the cluster means the key frames are taken from (an empty
        cluster's, its fuzzy centre), as :func:`fit_patch` computes them."""
        return np.array([m.mean(axis=0) if len(m) else self.centres_[k]
                         for k, m in ((k, self._members(k)) for k in range(self.n_clusters))])

    def closest_allowable(self, B):
        """(closest allowable points, index of the patch each came from) for rows of B."""
        B = as_data_matrix(B, name="B")
        candidates = np.stack([p.closest(B) for p in self.patches_])  # (k, n, t)
        dist = np.linalg.norm(candidates - B[None], axis=2)
        # A shape inside several patches is at a distance of rounding noise from each: the
        # lowest patch within 1e-9 of the shape's size wins, on every CPU.
        which = first_min(dist, axis=0, atol=1e-9 * (1.0 + np.abs(B).max(axis=1)))
        return candidates[which, np.arange(len(B))], which

    def distance_to_model(self, B) -> np.ndarray:
        """Distance from each row of B to the nearest allowable shape (0 inside a patch)."""
        B = as_data_matrix(B, name="B")
        closest, _ = self.closest_allowable(B)
        return np.linalg.norm(closest - B, axis=1)

    def is_allowable(self, B, atol: float = 1e-9) -> np.ndarray:
        """Whether each row of B lies in some patch (within ``atol`` of it)."""
        return self.distance_to_model(B) <= atol

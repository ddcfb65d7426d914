"""k-means with k-means++ seeding, the ``n_init`` restarts of one k as one computation: the
engine of step 4's cost curve (paper section 3.2, Fig. 6) and of the CSSPDM's start.

Why it exists. The cost curve fits k = 1..k_max with 10 restarts each, the claims fit
hundreds of such curves, and the claims' sweep to k = 90 fits ten restarts at each k above the
curve's k_max. On a few hundred frames of a few modes the arithmetic of one scikit-learn
``KMeans`` fit is microseconds, but each call costs milliseconds of overhead: parameter
validation, thread-pool control, and one ``euclidean_distances`` call per k-means++ centre.
Here k-means++ and Lloyd's iterations of every restart run in one compiled kernel
(``_kmeans.c``, eight frames at a time), several times faster than the same steps as numpy
arrays over restarts; a restart in which a cluster goes empty is finished in numpy
(:func:`_relocating_lloyd`), whose relocation order (numpy's ``argpartition``) is
scikit-learn's by construction.

What it computes is scikit-learn's ``KMeans(n_clusters=k, n_init=1, random_state=stream)``
fitted once per restart from one shared ``numpy.random.RandomState`` ``stream`` (scikit-learn
1.9's Lloyd algorithm, its default):

* the data are centred on their mean first, as scikit-learn does;
* k-means++ (Arthur & Vassilvitskii 2007, greedy with ``2 + int(log k)`` local trials, as
  ``sklearn.cluster._kmeans._kmeans_plusplus``; a distance is the sum of the coordinates'
  squared differences, where scikit-learn expands it as ``|x|^2 + |p|^2 - 2 x.p``): each restart draws from the stream in
  scikit-learn's order, one ``choice`` for the first centre (one uniform number), then
  ``uniform(size=n_local_trials)`` for each further centre, so that restart r draws the numbers
  right after restart r - 1's, and every restart starts where scikit-learn's would;
* Lloyd's iterations as ``sklearn.cluster._k_means_lloyd``: each frame to the nearest centre
  (scikit-learn: the least ``|c|^2 - 2 x.c``; the first on a tie); each centre the sum of its frames in frame order times
  1 / their count; a cluster left empty takes the frame farthest from its centre (scikit-learn's
  relocation); stop when no label changes, or when the summed squared centre shift is within
  ``tol`` x the data's mean variance (``tol`` = 1e-4), and then label the frames once more
  against the last centres; at most ``max_iter`` = 300 iterations;
* the cost (inertia) is the sum over frames, in frame order, of the squared distance to the
  frame's centre.

The restart kept is the first whose cost is within a relative 1e-9 of the lowest
(:func:`~paper_lib._ties.first_min`), not scikit-learn's strictly lowest, so that two restarts
reaching one partition cannot swap on a CPU that rounds differently.

How it is checked. ``tests/test_method_kmeans.py`` fits every registered trial's reduced data
at k = 1..48 both ways, this module and scikit-learn restart by restart, and requires the same
best cost (relative 1e-9), the same labels and the same centres (1e-9); and checks the seeding's
draws against scikit-learn's own ``_kmeans_plusplus``. Only the last bits can differ
(scikit-learn's distances are BLAS products, ours sums in one fixed order, the same on every
CPU); a decision that turns on them (a frame equidistant from two centres
within rounding) is the one way the two could part, and none does on these data.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._ties import first_min
from .._validation import as_data_matrix, check_range
from ..errors import ParameterError
from . import _kmeans

#: scikit-learn's defaults for Lloyd's iterations: the cap, and the tolerance on the summed
#: squared centre shift as a fraction of the data's mean variance.
MAX_ITER, TOL = 300, 1e-4
#: Frames x clusters x restarts labelled in one array; larger problems go in chunks of frames.
_BLOCK = 1 << 20


@dataclass(frozen=True)
class KMeansFit:
    """The restart kept: its centres (k, t), each frame's cluster (n,), its cost (the sum of
    squared distances to the centres), its Lloyd iterations, and which restart it was."""

    centres: np.ndarray
    labels: np.ndarray
    inertia: float
    n_iter: int
    restart: int


def n_local_trials(k: int) -> int:
    """Candidates tried for each k-means++ centre after the first (scikit-learn's default)."""
    return 2 + int(np.log(k))


def _row_norms(X) -> np.ndarray:
    return np.einsum("...i,...i->...", X, X)


def _layout(X):
    """The centred frames for the kernels: X (n, t) as rows of coordinates, padded with zero
    frames to a multiple of eight (never read as frames), and as rows (n, t); and the padded n."""
    n, t = X.shape
    npad = 8 * ((n + 7) // 8)
    XT = np.zeros((t, npad))
    XT[:, :n] = X.T
    return XT, np.ascontiguousarray(X, dtype=float), npad


def kmeans_plusplus(X, k: int, n_init: int, stream: np.random.RandomState) -> np.ndarray:
    """The indices (n_init, k) of the frames k-means++ takes as initial centres on centred data
    X, restart after restart from ``stream`` (see the module docstring)."""
    n, t = X.shape
    trials = n_local_trials(k)
    draws = stream.random_sample(n_init * (1 + (k - 1) * trials)).reshape(n_init, -1)
    cdf = np.full(n, 1.0 / n).cumsum()  # RandomState.choice(n, p=uniform weights)
    cdf /= cdf[-1]
    ids = np.empty((n_init, k), dtype=np.int64)
    ids[:, 0] = cdf.searchsorted(draws[:, 0], side="right")
    XT, X, npad = _layout(X)
    _kmeans.seed(XT, X, n, npad, t, k, n_init, trials, draws, ids)
    return ids.astype(np.intp, copy=False)


def _labels(X1, C) -> np.ndarray:
    """Each frame's centre (restarts, n) by least ``|c|^2 - 2 x.c``, the first on a tie, for
    centres C (restarts, k, t) and X1 the frames with a column of ones (n, t + 1): one matrix
    product gives the term for every frame and centre."""
    r, k, t = C.shape
    Ca = np.empty((r, t + 1, k))
    np.multiply(C.transpose(0, 2, 1), -2, out=Ca[:, :t])
    Ca[:, t] = _row_norms(C)
    step = max(1, _BLOCK // (r * k))
    out = np.empty((r, len(X1)), dtype=np.intp)
    for s in range(0, len(X1), step):
        out[:, s:s + step] = np.argmin(X1[s:s + step] @ Ca, axis=2)
    return out


def _sum_squares(diff) -> np.ndarray:
    """Squared norms along the last axis, added as scikit-learn's ``_euclidean_dense_dense``
    adds them (groups of four, then the rest), so that the costs agree to the last bit."""
    sq = diff * diff
    t = sq.shape[-1]
    out = np.zeros(sq.shape[:-1])
    for j in range(0, t - t % 4, 4):
        out += ((sq[..., j] + sq[..., j + 1]) + sq[..., j + 2]) + sq[..., j + 3]
    for j in range(t - t % 4, t):
        out += sq[..., j]
    return out


def _relocate_and_average(X, labels, old, sums, counts):
    """scikit-learn's ``_relocate_empty_clusters_dense`` then ``_average_centers`` for one
    restart with an empty cluster: each empty cluster takes the frame farthest from its own
    centre (unless every frame sits on its centre); a cluster still empty takes the largest
    cluster's centre. ``sums`` and ``counts`` are changed in place; returns the centres."""
    empty = np.flatnonzero(counts == 0)
    distances = ((X - old[labels]) ** 2).sum(axis=1)
    if np.max(distances) != 0:
        far = np.argpartition(distances, -len(empty))[:-len(empty) - 1:-1]
        for new_id, f in zip(empty, far):
            old_id = labels[f]
            sums[old_id] -= X[f]
            sums[new_id] = X[f]
            counts[new_id] = 1
            counts[old_id] -= 1
    largest = int(np.argmax(counts))
    centres = sums.copy()
    for j in range(len(counts)):  # in order: an empty cluster before the largest copies its sum
        if counts[j] > 0:
            centres[j] *= 1.0 / counts[j]
        else:
            centres[j] = centres[largest]
    return centres


def lloyd(X, C, tol: float, max_iter: int = MAX_ITER):
    """Lloyd's iterations from centres C (restarts, k, t) on centred data X, each restart
    stopping by its own test (see the module docstring). Returns (centres, labels (restarts, n),
    costs (restarts,), iterations (restarts,)). Each restart runs in the compiled kernel; one in
    which a cluster goes empty runs again in :func:`_relocating_lloyd`."""
    start = np.array(C, dtype=float)
    r, k, t = start.shape
    n = len(X)
    C = start.copy()
    labels, costs = np.empty((r, n), dtype=np.int64), np.empty(r)
    n_iter, status = np.empty(r, dtype=np.int64), np.zeros(r, dtype=np.int64)
    XT, X, npad = _layout(X)
    _kmeans.lloyd(XT, X, n, npad, t, k, r, float(tol), int(max_iter), C, labels, costs, n_iter, status)
    empty = np.flatnonzero(status)
    if len(empty):
        C[empty], labels[empty], costs[empty], n_iter[empty] = _relocating_lloyd(X, start[empty], tol, max_iter)
    return C, labels.astype(np.intp, copy=False), costs, n_iter.astype(int, copy=False)


def _relocating_lloyd(X, C, tol: float, max_iter: int = MAX_ITER):
    """:func:`lloyd` in numpy, every restart at once, with scikit-learn's relocation of empty
    clusters (whose order is numpy's ``argpartition``'s, so it stays in numpy)."""
    C = np.array(C, dtype=float)
    r, k, t = C.shape
    n = len(X)
    labels = np.empty((r, n), dtype=np.intp)
    n_iter = np.zeros(r, dtype=int)
    previous = np.full((r, n), -1, dtype=np.intp)
    X1 = np.hstack([X, np.ones((n, 1))])
    columns = [np.tile(X[:, j], r) for j in range(t)]  # each coordinate of every restart's frames, in order
    active = np.arange(r)
    final_step = np.zeros(r, dtype=bool)
    for it in range(max_iter):
        a = len(active)
        lab = _labels(X1, C[active])
        flat = (lab + (np.arange(a) * k)[:, None]).ravel()
        counts = np.bincount(flat, minlength=a * k).reshape(a, k).astype(float)
        sums = np.stack([np.bincount(flat, weights=col[:a * n], minlength=a * k) for col in columns],
                        axis=-1).reshape(a, k, t)
        with np.errstate(divide="ignore", invalid="ignore"):
            new = sums * (1.0 / counts)[..., None]
        for i in np.flatnonzero((counts == 0).any(axis=1)):
            new[i] = _relocate_and_average(X, lab[i], C[active[i]], sums[i], counts[i])
        shift = (np.sqrt(_sum_squares(new - C[active])) ** 2).sum(axis=1)
        strict = (lab == previous[active]).all(axis=1)
        done = strict | (shift <= tol) | (it == max_iter - 1)
        C[active] = new
        labels[active] = lab
        previous[active] = lab
        n_iter[active] = it + 1
        final_step[active[done & ~strict]] = True
        active = active[~done]
        if not len(active):
            break
    again = np.flatnonzero(final_step)  # labels that match the last centres
    if len(again):
        labels[again] = _labels(X1, C[again])
    costs = np.cumsum(_sum_squares(X[None] - np.take_along_axis(C, labels[..., None], axis=1)), axis=1)[:, -1]
    return C, labels, costs, n_iter


def kmeans(B, k: int, n_init: int = 10, random_state: int = 0, max_iter: int = MAX_ITER,
           tol: float = TOL) -> KMeansFit:
    """k-means of the rows of B into k clusters, k-means++ seeded, the best of ``n_init``
    restarts drawn from ``numpy.random.RandomState(random_state)`` (see the module docstring:
    the same fits as scikit-learn's ``KMeans`` restart by restart)."""
    B = as_data_matrix(B, name="B")
    check_range("k", k, 1, integer=True)
    check_range("n_init", n_init, 1, integer=True)
    check_range("max_iter", max_iter, 1, integer=True)
    check_range("tol", tol, 0)
    if k > len(B):
        raise ParameterError(f"k={k} is larger than the number of frames ({len(B)})")
    threshold = float(np.mean(np.var(B, axis=0)) * tol)
    mean = B.mean(axis=0)
    X = B - mean
    ids = kmeans_plusplus(X, k, n_init, np.random.RandomState(random_state))
    C, labels, costs, n_iter = lloyd(X, X[ids], threshold, max_iter)
    best = int(first_min(costs))
    return KMeansFit(C[best] + mean, labels[best], float(costs[best]), int(n_iter[best]), best)

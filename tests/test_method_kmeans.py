"""k-means with every restart at once (paper_lib.method.kmeans): scikit-learn's fits, restart by
restart, on every registered trial; known answers; the empty-cluster path; bad parameters."""
import numpy as np
import pytest
from sklearn.cluster import KMeans
from sklearn.cluster._kmeans import _kmeans_plusplus
from threadpoolctl import threadpool_limits

import paper_lib as pl
from paper_lib._ties import first_min
from paper_lib.errors import ParameterError
from paper_lib.method.kmeans import kmeans, kmeans_plusplus, lloyd
from paper_lib.method.space import ShapeSpace

from synthetic import loop


def scikit_learn(B, k, n_init=10, seed=0):
    """The reference: scikit-learn's KMeans, one restart at a time from one random stream, the
    first restart within 1e-9 of the lowest cost kept (as the project did before the batch)."""
    stream = np.random.RandomState(seed)
    with threadpool_limits(1):
        fits = [KMeans(n_clusters=k, n_init=1, random_state=stream).fit(B) for _ in range(n_init)]
    best = int(first_min([f.inertia_ for f in fits]))
    return fits[best], best


@pytest.mark.parametrize("trial", sorted(pl.registry()))
def test_every_restart_is_scikit_learns_on_every_trial_at_k_1_to_48(trial):
    B = ShapeSpace(k_max=3).fit(pl.load_trial(trial)).reduced_
    for k in range(1, 49):
        ours, (theirs, restart) = kmeans(B, k), scikit_learn(B, k)
        assert ours.restart == restart, (trial, k)
        assert abs(ours.inertia - theirs.inertia_) <= 1e-9 * theirs.inertia_, (trial, k)
        np.testing.assert_array_equal(ours.labels, theirs.labels_, err_msg=f"{trial} k={k}")
        np.testing.assert_allclose(ours.centres, theirs.cluster_centers_, rtol=0, atol=1e-9, err_msg=f"{trial} k={k}")


@pytest.mark.parametrize("k", [1, 2, 7, 30])
def test_the_seeding_draws_what_scikit_learns_k_means_plus_plus_draws(k):
    B = loop(seed=2)[:, :3]
    X = B - B.mean(axis=0)
    stream = np.random.RandomState(7)
    theirs = [_kmeans_plusplus(X, k, np.einsum("ij,ij->i", X, X), np.ones(len(X)), stream)[1] for _ in range(4)]
    np.testing.assert_array_equal(kmeans_plusplus(X, k, 4, np.random.RandomState(7)), theirs)


def test_an_empty_cluster_takes_the_farthest_frame_as_scikit_learn_does():
    rng = np.random.default_rng(0)
    B = np.r_[rng.normal(0, 1, (40, 2)), rng.normal(8, 1, (40, 2))]
    start = np.array([[0.0, 0.0], [8.0, 8.0], [100.0, 100.0]])  # the third centre wins no frame
    with threadpool_limits(1):
        theirs = KMeans(n_clusters=3, init=start, n_init=1).fit(B)
    mean = B.mean(axis=0)
    tol = np.mean(np.var(B, axis=0)) * 1e-4
    C, labels, costs, n_iter = lloyd(B - mean, (start - mean)[None], tol)
    np.testing.assert_array_equal(labels[0], theirs.labels_)
    np.testing.assert_allclose(C[0] + mean, theirs.cluster_centers_, rtol=0, atol=1e-9)
    assert abs(costs[0] - theirs.inertia_) <= 1e-9 * theirs.inertia_ and n_iter[0] == theirs.n_iter_
    assert len(set(labels[0])) == 3


def test_separated_blobs_give_their_means_and_cost():
    rng = np.random.default_rng(1)
    blobs = [rng.normal(c, 0.1, (30, 2)) for c in ((0, 0), (5, 0), (0, 5))]
    fit = kmeans(np.concatenate(blobs), 3)
    expected = sorted(map(tuple, np.round([b.mean(axis=0) for b in blobs], 9)))
    assert sorted(map(tuple, np.round(fit.centres, 9))) == expected
    cost = sum(((b - b.mean(axis=0)) ** 2).sum() for b in blobs)
    assert abs(fit.inertia - cost) <= 1e-9 * cost


@pytest.mark.parametrize("kwargs, message", [
    ({"k": 0}, r"k must be in \[1"),
    ({"k": 21}, "k=21 is larger than the number of frames"),
    ({"k": 2, "n_init": 0}, r"n_init must be in \[1"),
    ({"k": 2.5}, "k must be an integer"),
])
def test_bad_parameters_raise_clear_errors(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        kmeans(loop()[:20, :2], **kwargs)

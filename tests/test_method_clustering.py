"""Step 4: the k-means cost curve and the natural number of clusters."""
import numpy as np
import pytest
from sklearn.cluster import KMeans

from paper_lib.errors import ParameterError
from paper_lib.method.clustering import _chunks, cost_curve, natural_k
from paper_lib.method.pdm import LinearPDM

from synthetic import loop


def test_natural_k_gain_rule_on_a_known_curve():
    costs = np.array([100.0, 40, 20, 10, 5, 4.5, 4.2, 4.0, 3.9])
    # gains: 60, 20, 10, 5, .5, .3, .2, .1; tol 2% of 100 = 2 -> the last big gain is k=4 -> 5
    assert natural_k(np.arange(1, 10), costs, tol=0.02) == 5
    assert natural_k(np.arange(1, 10), costs, rule="kneedle") in (3, 4)


def test_same_seed_same_costs():
    B = LinearPDM(0.9).fit(loop(seed=3)).project(loop(seed=3))
    a = cost_curve(B, k_max=10, random_state=5)
    b = cost_curve(B, k_max=10, random_state=5)
    np.testing.assert_array_equal(a.costs, b.costs)


def test_parallel_sweep_is_bit_identical_to_one_process_and_matches_sklearn():
    B = LinearPDM(0.9).fit(loop(seed=1)).project(loop(seed=1))
    serial = cost_curve(B, k_max=12, n_jobs=1)
    parallel = cost_curve(B, k_max=12, n_jobs=2)
    np.testing.assert_array_equal(serial.costs, parallel.costs)
    plain = [KMeans(n_clusters=k, n_init=10, random_state=0).fit(B).inertia_ for k in range(1, 13)]
    np.testing.assert_allclose(serial.costs, plain, rtol=1e-12)
    assert serial.natural_k == parallel.natural_k


def test_chunks_deal_every_k_once_with_even_work():
    ks = np.arange(1, 41)
    chunks = _chunks(ks, 8)
    assert sorted(np.concatenate(chunks).tolist()) == ks.tolist()
    work = [c.sum() for c in chunks]
    assert max(work) - min(work) <= 8
    assert len(_chunks(ks[:3], 8)) == 3


@pytest.mark.parametrize("kwargs, message", [
    ({"k_max": 40}, "k_max=40 is larger than the number of frames"),
    ({"k_max": 5, "n_jobs": 0}, r"n_jobs must be in \[1"),
    ({"k_max": 2}, r"k_max must be in \[3"),
])
def test_bad_parameters_raise_clear_errors(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        cost_curve(loop()[:20, :2], **kwargs)


def test_restarts_are_scikit_learns_bit_for_bit_and_a_near_tie_goes_to_the_first():
    from paper_lib.method.clustering import kmeans

    B = LinearPDM(0.9).fit(loop(seed=1)).project(loop(seed=1))
    for k in (2, 5, 9):
        ours, theirs = kmeans(B, k), KMeans(n_clusters=k, n_init=10, random_state=0).fit(B)
        assert ours.inertia_ == theirs.inertia_ and np.array_equal(ours.cluster_centers_, theirs.cluster_centers_)
    # Four points on a square: two partitions of equal cost in exact arithmetic, whose costs a
    # different rounding may order either way; the first restart that reaches either is kept.
    square = np.array([[0.0, 0.0], [0.0, 1.0], [1.0, 0.0], [1.0, 1.0]]) * (1 + 1e-15 * np.arange(4))[:, None]
    costs = [KMeans(n_clusters=2, n_init=1, random_state=s).fit(square).inertia_
             for s in [np.random.RandomState(0)] * 10]
    chosen = kmeans(square, 2)
    first = int(np.argmax(np.asarray(costs) <= min(costs) * (1 + 1e-9)))
    assert chosen.inertia_ == costs[first]


def test_first_min_breaks_ties_by_index_within_the_tolerance():
    from paper_lib._ties import first_max, first_min

    assert first_min([3.0, 1.0 + 1e-12, 1.0, 2.0]) == 1  # equal within 1e-9: the first
    assert first_min([3.0, 1.0 + 1e-6, 1.0]) == 2
    assert list(first_max(np.array([[0.5, 0.5 - 1e-16], [0.2, 0.8]]), axis=1)) == [0, 1]
    assert first_min([0.0, 1e-15, 0.0], atol=1e-9) == 0

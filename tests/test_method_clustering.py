"""Step 4: the k-means cost curve and the natural number of clusters."""
import numpy as np
import pytest
from sklearn.cluster import KMeans
from threadpoolctl import threadpool_limits

from paper_lib.errors import ParameterError
from paper_lib.method.clustering import cost_curve, natural_k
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


def test_the_curve_is_scikit_learns_kmeans_at_every_k():
    B = LinearPDM(0.9).fit(loop(seed=1)).project(loop(seed=1))
    curve = cost_curve(B, k_max=12)
    with threadpool_limits(1):
        plain = [KMeans(n_clusters=k, n_init=10, random_state=0).fit(B) for k in range(1, 13)]
    np.testing.assert_allclose(curve.costs, [f.inertia_ for f in plain], rtol=1e-9)
    for centres, f in zip(curve.centres, plain):
        np.testing.assert_allclose(centres, f.cluster_centers_, rtol=0, atol=1e-9)


@pytest.mark.parametrize("kwargs, message", [
    ({"k_max": 40}, "k_max=40 is larger than the number of frames"),
    ({"k_max": 2}, r"k_max must be in \[3"),
    ({"k_max": 5, "n_init": 0}, r"n_init must be in \[1"),
])
def test_bad_parameters_raise_clear_errors(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        cost_curve(loop()[:20, :2], **kwargs)


def test_first_min_breaks_ties_by_index_within_the_tolerance():
    from paper_lib._ties import first_max, first_min

    assert first_min([3.0, 1.0 + 1e-12, 1.0, 2.0]) == 1  # equal within 1e-9: the first
    assert first_min([3.0, 1.0 + 1e-6, 1.0]) == 2
    assert list(first_max(np.array([[0.5, 0.5 - 1e-16], [0.2, 0.8]]), axis=1)) == [0, 1]
    assert first_min([0.0, 1e-15, 0.0], atol=1e-9) == 0

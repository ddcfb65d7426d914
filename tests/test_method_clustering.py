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

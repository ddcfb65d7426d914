"""Fuzzy k-means to its fixed point: the plain step is the textbook update, the stopping rule
certifies a fixed point, SQUAREM reaches the plain iteration's, the cap is reported."""
import numpy as np
import pytest

from paper_lib.errors import ParameterError
from paper_lib.method.fuzzy_kmeans import MAX_EVALUATIONS, TOL, fuzzy_kmeans, spread

from synthetic import loop


def textbook(B, C, m, iterations):
    """The textbook update, one line each (Bezdek 1981): the centres after each iteration, and
    the memberships at the last centres."""
    path = [np.asarray(C, dtype=float)]
    for _ in range(iterations + 1):
        d = np.maximum(((B[:, None, :] - path[-1][None]) ** 2).sum(axis=2), 1e-300) ** (-1 / (m - 1))
        U = d / d.sum(axis=1, keepdims=True)
        path.append((U ** m).T @ B / (U ** m).sum(axis=0)[:, None])
    return path[:-1], U


def data(seed=4):
    return loop(seed=seed)[:, :4] * [10, 5, 1, 0.5]


@pytest.mark.parametrize("m", [2.0, 1.5, 3.0])
def test_the_plain_step_is_the_textbook_update(m):
    B = data()
    start = B[::50][:8] + 0.01
    fit = fuzzy_kmeans(B, start, m, accelerate=False, max_evaluations=40, tol=0)
    path, U = textbook(B, start, m, 40)
    assert not fit.converged and fit.evaluations == 40
    np.testing.assert_allclose(fit.centres, path[-1], rtol=0, atol=1e-10)
    np.testing.assert_allclose(fit.memberships, U, rtol=0, atol=1e-10)
    np.testing.assert_allclose(fit.memberships.sum(axis=1), 1.0, rtol=0, atol=1e-12)
    J = ((U ** m) * ((B[:, None, :] - path[-1][None]) ** 2).sum(axis=2)).sum()
    assert fit.objective == pytest.approx(J, rel=1e-12)


@pytest.mark.parametrize("m", [2.0, 1.5])
def test_the_result_is_a_certified_fixed_point(m):
    B = data(seed=7)
    fit = fuzzy_kmeans(B, B[::40][:10] + 0.01, m)
    assert fit.converged and fit.shift <= TOL
    (_, after), _ = textbook(B, fit.centres, m, 1)
    moved = np.linalg.norm(after - fit.centres, axis=1).max() / spread(B)
    assert moved <= 2 * TOL  # one textbook step from the result (its own rounding aside)


@pytest.mark.parametrize("k", [3, 8, 20])
def test_squarem_reaches_the_plain_iterations_fixed_point_in_fewer_steps(k):
    B = data(seed=k)
    start = B[np.linspace(0, len(B) - 1, k).astype(int)] + 0.05
    fast = fuzzy_kmeans(B, start)
    plain = fuzzy_kmeans(B, start, accelerate=False, tol=1e-13, max_evaluations=200_000)
    assert fast.converged and plain.converged
    assert fast.evaluations < plain.evaluations
    np.testing.assert_array_equal(fast.memberships.argmax(axis=1), plain.memberships.argmax(axis=1))
    np.testing.assert_allclose(fast.centres, plain.centres, rtol=0, atol=1e-8 * spread(B))
    assert fast.objective <= plain.objective * (1 + 1e-12)


def test_scikit_fuzzy_is_an_independent_reference():
    skfuzzy = pytest.importorskip("skfuzzy")
    B = data(seed=2)
    start = B[::45][:9] + 0.02
    ours = fuzzy_kmeans(B, start)
    d = ((B[:, None, :] - start[None]) ** 2).sum(axis=2) ** -1.0
    u0 = (d / d.sum(axis=1, keepdims=True)).T  # scikit-fuzzy starts from memberships (k, n)
    centres, u, *_ = skfuzzy.cmeans(B.T, 9, 2.0, error=1e-14, maxiter=100_000, init=u0)
    # scikit-fuzzy's first step takes the centres from u0: our start, one step on
    np.testing.assert_array_equal(u.argmax(axis=0), ours.memberships.argmax(axis=1))
    np.testing.assert_allclose(centres, ours.centres, rtol=0, atol=1e-7 * spread(B))


def test_a_fit_that_reaches_the_cap_says_so():
    B = data()
    fit = fuzzy_kmeans(B, B[::50][:8] + 0.01, max_evaluations=5)
    assert not fit.converged and fit.evaluations == 5 and fit.shift > TOL
    assert MAX_EVALUATIONS >= 10_000


def test_a_frame_on_a_centre_gets_full_membership():
    B = loop(seed=4)[:, :3]
    fit = fuzzy_kmeans(B, B[[0, 100, 200]], tol=1e6)  # any step passes: the memberships at the start
    np.testing.assert_array_equal(fit.centres, B[[0, 100, 200]])
    np.testing.assert_allclose(fit.memberships[[0, 100, 200]], np.eye(3), rtol=0, atol=1e-12)
    assert np.isfinite(fit.memberships).all()


def test_the_same_start_gives_the_same_bits():
    B = data()
    a, b = (fuzzy_kmeans(B, B[::30][:12] + 0.01) for _ in range(2))
    assert a.evaluations == b.evaluations
    np.testing.assert_array_equal(a.centres, b.centres)


@pytest.mark.parametrize("call, message", [
    (lambda B: fuzzy_kmeans(B, B[:3, :2]), "centres must be k >= 1 rows of 4 values"),
    (lambda B: fuzzy_kmeans(B, np.full((2, 4), np.nan)), "centres must be finite"),
    (lambda B: fuzzy_kmeans(B, B[:3], 1.0), r"m must be in \(1"),
    (lambda B: fuzzy_kmeans(B, B[:3], max_evaluations=0), "max_evaluations must be"),
    (lambda B: fuzzy_kmeans(B, B[:3], tol=-1), "tol must be"),
])
def test_bad_input_raises_clear_errors(call, message):
    with pytest.raises(ParameterError, match=message):
        call(data())


@pytest.mark.parametrize("trial", ["16_32", "16_35", "09_01"])
def test_on_real_trials_squarem_reaches_the_plain_fixed_point_or_one_as_low(trial):
    """Every k from 2 to 3 x the paper's k on a walk and two runs (all eleven trials:
    ``python -m paper_lib.repro.fuzzy_reference``, in the module docstring's counts): SQUAREM
    converges on every fit, reaches the plain iteration's labels on most, and where it finds
    another fixed point its objective is within 0.5% of the reference's (observed at most 0.23%,
    as often below as above)."""
    from paper_lib.repro.fuzzy_reference import compare, counts

    rows = compare(trial)
    c = counts(rows)
    assert c["unconverged"] == 0, "a SQUAREM fit reached the safety net"
    assert c["same"] >= 0.9 * c["fits"], c
    worst = max(r.objective / r.objective_plain - 1 for r in rows)
    assert worst <= 5e-3, (trial, worst)
    assert c["evaluations"] * 4 < c["evaluations_plain"], c

"""Step 5: fuzzy k-means and one PCA patch per cluster (the CSSPDM)."""
import numpy as np
import pytest

from paper_lib.errors import ParameterError
from paper_lib.method.csspdm import CSSPDM, fuzzy_c_means

from synthetic import fit_chain, loop


def test_patch_projection_is_idempotent_and_respects_bounds():
    _, B, cs, _ = fit_chain(loop(), 8)
    c1, which = cs.closest_allowable(2.5 * B[:50])
    c2, _ = cs.closest_allowable(c1)
    np.testing.assert_allclose(c2, c1, atol=1e-9)
    assert cs.is_allowable(c1).all()
    for i, w in enumerate(which):
        assert np.all(np.abs(cs.patches_[w].coefficients(c1[i])) <= cs.patches_[w].bounds + 1e-9)


def test_same_seed_same_labels_and_means():
    _, _, cs1, _ = fit_chain(loop(seed=3), 8, seed=2)
    _, _, cs2, _ = fit_chain(loop(seed=3), 8, seed=2)
    np.testing.assert_array_equal(cs1.labels_, cs2.labels_)
    np.testing.assert_array_equal(cs1.means_, np.array([p.mean for p in cs1.patches_]))


def test_fuzzy_c_means_finds_two_separated_blobs():
    rng = np.random.default_rng(0)
    B = np.r_[rng.normal(0, 0.1, (50, 2)), rng.normal(5, 0.1, (50, 2))]
    centres, U, _ = fuzzy_c_means(B, [[1.0, 1.0], [4.0, 4.0]])
    np.testing.assert_allclose(centres, [[0, 0], [5, 5]], atol=0.1)
    np.testing.assert_allclose(U.sum(axis=1), 1)
    assert (U.argmax(axis=1) == np.r_[np.zeros(50), np.ones(50)]).all()


@pytest.mark.parametrize("make, message", [
    (lambda B: CSSPDM(1000).fit(B), "n_clusters=1000 is larger than the number of frames"),
    (lambda B: CSSPDM(3, fuzziness=1.0).fit(B), r"fuzziness must be in \(1"),
])
def test_bad_parameters_raise_clear_errors(make, message):
    with pytest.raises(ParameterError, match=message):
        make(loop()[:, :2])


def plain_fuzzy_c_means(B, C, m, iterations):
    """The textbook update, one line each (Bezdek 1981): the centres before the first iteration
    and after each, and the last memberships."""
    path = [C]
    for _ in range(iterations):
        d = np.maximum(((B[:, None, :] - C[None]) ** 2).sum(axis=2), 1e-300) ** (-1 / (m - 1))
        U = d / d.sum(axis=1, keepdims=True)
        C = (U ** m).T @ B / (U ** m).sum(axis=0)[:, None]
        path.append(C)
    return path, U


@pytest.mark.parametrize("m", [2.0, 1.5, 3.0])
def test_fuzzy_c_means_is_the_textbook_update_and_stops_by_its_rule(m):
    B = loop(seed=4)[:, :4] * [10, 5, 1, 0.5]
    start = B[::50][:8] + 0.01
    centres, U, it = fuzzy_c_means(B, start, m, max_iter=40, tol=0)
    assert it == 40  # tol 0: the cap
    path, ref_U = plain_fuzzy_c_means(B, start, m, 40)
    np.testing.assert_allclose(centres, path[-1], rtol=0, atol=1e-10)
    np.testing.assert_allclose(U, ref_U, rtol=0, atol=1e-10)
    np.testing.assert_allclose(U.sum(axis=1), 1.0, rtol=0, atol=1e-12)
    # stopping: the first iteration in which no coordinate of a centre moves by tol
    _, _, first = fuzzy_c_means(B, start, m, max_iter=1000, tol=1e-3)
    path, _ = plain_fuzzy_c_means(B, start, m, first)
    moved = [np.abs(b - a).max() for a, b in zip(path, path[1:])]
    assert first < 1000 and moved[-1] < 1e-3 and min(moved[:-1]) >= 1e-3


def test_a_frame_on_a_centre_gets_full_membership():
    B = loop(seed=4)[:, :3]
    _, U, _ = fuzzy_c_means(B, B[[0, 100, 200]], max_iter=1)
    np.testing.assert_allclose(U[[0, 100, 200]], np.eye(3), rtol=0, atol=1e-12)
    assert np.isfinite(U).all()


def test_a_shape_inside_two_patches_goes_to_the_lower_one_whatever_the_rounding():
    _, B, cs, _ = fit_chain(loop(), 8)
    dist = np.linalg.norm(np.stack([p.closest(B) for p in cs.patches_]) - B[None], axis=2)  # (patches, frames)
    shared = np.flatnonzero((dist < 1e-9).sum(axis=0) >= 2)
    assert len(shared) > 0  # training frames where two patches overlap
    for frame in shared:
        lowest = np.flatnonzero(dist[:, frame] < 1e-9)[0]
        for noise in (0.0, 1e-15, -1e-15):  # another CPU's last bits
            _, which = cs.closest_allowable((B[frame] * (1 + noise))[None])
            assert which[0] == lowest

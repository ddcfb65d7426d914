"""Step 5: fuzzy k-means and one PCA patch per cluster (the CSSPDM)."""
import numpy as np
import pytest

from paper_lib.errors import ParameterError
from paper_lib.method.csspdm import CSSPDM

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


def test_fuzzy_k_means_finds_two_separated_blobs():
    rng = np.random.default_rng(0)
    B = np.r_[rng.normal(0, 0.1, (50, 2)), rng.normal(5, 0.1, (50, 2))]
    cs = CSSPDM(2).fit(B, start=[[1.0, 1.0], [4.0, 4.0]])
    np.testing.assert_allclose(cs.centres_, [[0, 0], [5, 5]], atol=0.1)
    np.testing.assert_allclose(cs.memberships_.sum(axis=1), 1)
    assert (cs.labels_ == np.r_[np.zeros(50), np.ones(50)]).all() and cs.fuzzy_.converged


@pytest.mark.parametrize("make, message", [
    (lambda B: CSSPDM(1000).fit(B), "n_clusters=1000 is larger than the number of frames"),
    (lambda B: CSSPDM(3, fuzziness=1.0).fit(B), r"fuzziness must be in \(1"),
])
def test_bad_parameters_raise_clear_errors(make, message):
    with pytest.raises(ParameterError, match=message):
        make(loop()[:, :2])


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


def test_patches_fitted_on_first_use_are_the_last_fits_and_share_its_means():
    B = loop(seed=3)[:, :3]
    model = CSSPDM(6).fit(B)
    means = model.means_
    assert len(model.patches_) == 6
    np.testing.assert_array_equal(means, [p.mean for p in model.patches_])
    model.n_clusters = 4
    model.fit(B)  # a refit forgets the patches and means of the last one
    assert len(model.patches_) == 4 and model.means_.shape == (4, 3)
    np.testing.assert_array_equal(model.means_, [B[model.labels_ == k].mean(axis=0) for k in range(4)])

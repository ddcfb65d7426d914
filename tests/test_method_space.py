"""Steps 1-4 as one fitted shape space (paper_lib.method.space): fitted once, the model at any k
from it, refitted with changes."""
import numpy as np
import pytest

import paper_lib as pl
from paper_lib.errors import ParameterError


@pytest.fixture(scope="module")
def run():
    return pl.load_trial("16_35")


@pytest.fixture(scope="module")
def space(run):
    return pl.ShapeSpace().fit(run)


def test_the_model_at_k_is_asked_once_and_is_a_fresh_fit_at_k_bit_for_bit(run, space):
    assert space.at(15) is space.at(15) and space.at() is space.at(space.natural_k_)
    assert space.at(15) is not space.at(15, order=2)
    for k, order in ((15, 1), (25, 1), (12, 2)):
        at = space.at(k, order=order)
        fresh = pl.ShapeSpace().fit(run).at(k, order=order)
        assert at.space_ is space and fresh.space_ is not space
        for name in ("labels_", "cycle_", "cycle_period_frames_", "transitions_", "patch_means_", "fuzzy_centres_"):
            np.testing.assert_array_equal(getattr(at, name), getattr(fresh, name), err_msg=name)


def test_the_model_at_k_reads_steps_1_to_4_from_the_space(space):
    m = space.at(12)
    for name in ("motions_", "training_", "pdm_", "reduced_", "cost_curve_", "data_period_", "velocity_", "template_"):
        assert getattr(m, name) is getattr(space, name), name
    for name in ("natural_k_", "data_period_frames_", "n_modes_", "n_frames_"):
        assert getattr(m, name) == getattr(space, name), name
    assert m.bound == space.bound and m.poses(m.key_frames()).shape[1:] == (len(space.body_.names), 3)


def test_refit_is_a_space_like_this_one_with_the_changes(run, space):
    other = space.refit(variance_kept=0.99, k_max=3)
    assert other is not space and other.get_params() == {**space.get_params(), "variance_kept": 0.99, "k_max": 3}
    assert other.n_modes_ > space.n_modes_ and len(other.cost_curve_.ks) == 3
    assert space.n_modes_ == pl.ShapeSpace().fit(run).n_modes_  # this one is left as it is
    slow = space.refit(fps=30)
    assert slow.source_motions_ == space.source_motions_ and slow.frame_time_ == pytest.approx(1 / 30)
    assert slow.refit(fps=60).frame_time_ == pytest.approx(1 / 60)  # from the captured motions, not the resampled
    with pytest.raises(ParameterError, match="refit changes the shape space's parameters"):
        space.refit(order=2)


def test_a_motion_without_a_period_has_none(gesture_bvh):
    s = pl.ShapeSpace(k_max=5).fit(pl.read_bvh(gesture_bvh))
    assert s.data_period_ is None and s.data_period_frames_ is None and s.at(3).period_error() is None


def test_bad_requests_are_named(space):
    with pytest.raises(ParameterError, match="call fit first"):
        pl.ShapeSpace().at(3)
    with pytest.raises(ParameterError, match="k must be in"):
        space.at(0)
    with pytest.raises(ParameterError, match="more than the number of frames"):
        space.at(space.n_frames_ + 1)
    with pytest.raises(ParameterError, match="order must be 1 or 2"):
        space.at(5, order=3)


def test_the_fuzzy_k_means_starts_from_the_cost_curves_fit_or_one_of_its_own_above_it(space):
    from paper_lib.method.kmeans import kmeans

    top = len(space.cost_curve_.centres)
    np.testing.assert_array_equal(space.start(3), space.cost_curve_.centres[2])
    above = kmeans(space.reduced_, top + 1, space.n_init, space.random_state).centres
    np.testing.assert_array_equal(space.start(top + 1), above)
    np.testing.assert_array_equal(space.at(3).fuzzy_centres_, pl.method.csspdm.CSSPDM(3).fit(
        space.reduced_, space.start(3)).centres_)

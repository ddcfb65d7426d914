"""MotionModel: steps 1-8 in one estimator, and the face the analyses use."""
import numpy as np
import pytest

import paper_lib as pl
from paper_lib.errors import ParameterError
from paper_lib.method.periods import data_period


@pytest.fixture(scope="module")
def run():
    return pl.load_trial("16_35")


@pytest.fixture(scope="module")
def run_model(run):
    return pl.MotionModel().fit(run)


def test_package_exports_the_model():
    from paper_lib.method import MotionModel

    assert pl.MotionModel is MotionModel and "MotionModel" in pl.__all__


def test_fit_is_bit_identical_run_to_run(run, run_model):
    again = pl.MotionModel().fit(run)
    np.testing.assert_array_equal(again.cost_curve_.costs, run_model.cost_curve_.costs)
    np.testing.assert_array_equal(again.labels_, run_model.labels_)
    np.testing.assert_array_equal(again.csspdm_.means_, run_model.csspdm_.means_)


def test_with_clusters_refits_steps_5_to_7_and_leaves_the_model_alone(run_model):
    before = (run_model.n_clusters_, run_model.cycle_, run_model.labels_.copy())
    other = run_model.with_clusters(15)
    assert other is not run_model and other.n_clusters == other.n_clusters_ == 15
    assert (run_model.n_clusters_, run_model.cycle_) == before[:2] and run_model.n_clusters is None
    np.testing.assert_array_equal(run_model.labels_, before[2])
    assert other.pdm_ is run_model.pdm_ and other.cost_curve_ is run_model.cost_curve_
    assert other.csspdm_ is not run_model.csspdm_ and len(other.csspdm_.patches_) == 15
    fresh = pl.MotionModel(n_clusters=15).fit(run_model.motions_)
    np.testing.assert_array_equal(fresh.labels_, other.labels_)
    with pytest.raises(ParameterError, match="k must be in"):
        run_model.with_clusters(0)
    with pytest.raises(ParameterError, match="fitted model"):
        pl.MotionModel().with_clusters(3)


def test_face_skeleton_key_frames_dwell_and_period(run, run_model):
    m = run_model
    assert m.body_.names == run.names and np.array_equal(m.body_.parents, run.parents)
    np.testing.assert_array_equal(m.body_.bone_lengths, run.bone_lengths())
    np.testing.assert_array_equal(m.key_frames(), m.csspdm_.means_[list(m.cycle_)])
    assert m.cycle_dwell_times().sum() == pytest.approx(m.cycle_period_frames_)
    data = m.data_period_.frames
    assert m.period_error() == pytest.approx((m.cycle_period_frames_ - data) / data)
    assert m.period_error(2 * data) == pytest.approx(1.0)
    assert m.sequence_labels()[0].shape == (run.n_frames,)


def test_bone_length_error_is_zero_on_the_captured_poses(run, run_model):
    assert run_model.bone_length_error(run.positions).max() < 1e-9
    stretched = run.positions * 1.1
    np.testing.assert_allclose(run_model.bone_length_error(stretched), 0.1, rtol=1e-6)


def test_cycle_synthesis_repeats_with_the_model_period(run_model):
    B = run_model.synthesize(1000)
    assert B.shape == (1000, run_model.pdm_.n_modes_)
    assert abs(data_period(B).frames - run_model.cycle_period_frames_) <= 2
    assert run_model.csspdm_.is_allowable(B).all()
    assert len(run_model.synthesize()) == round(run_model.cycle_period_frames_)  # one pass by default


def test_sampled_synthesis_is_seeded_and_allowable(run_model):
    a = run_model.synthesize(500, mode="sample", random_state=3)
    np.testing.assert_array_equal(a, run_model.synthesize(500, mode="sample", random_state=3))
    assert not np.array_equal(a, run_model.synthesize(500, mode="sample", random_state=4))
    assert run_model.csspdm_.is_allowable(a).all()


@pytest.mark.parametrize("kwargs, message", [
    ({"mode": "dance"}, "mode must be one of"),
    ({"curve": "quintic"}, "curve must be one of"),
    ({"n_frames": 0}, "n_frames"),
])
def test_bad_synthesis_arguments(run_model, kwargs, message):
    with pytest.raises(ParameterError, match=message):
        run_model.synthesize(**kwargs)


def test_bad_fit_arguments(run):
    with pytest.raises(ParameterError, match="at least one motion"):
        pl.MotionModel().fit([])
    with pytest.raises(ParameterError, match="larger than the number of frames"):
        pl.MotionModel(n_clusters=10_000).fit(run)
    with pytest.raises(ParameterError, match="one frame rate"):
        pl.MotionModel().fit([run, run.resample(60)])


def test_variation_draws_from_each_patch_and_is_seeded(run_model):
    a = run_model.synthesize(400, mode="sample", random_state=2, variation=True)
    np.testing.assert_array_equal(a, run_model.synthesize(400, mode="sample", random_state=2, variation=True))
    plain = run_model.synthesize(400, mode="sample", random_state=2)
    assert not np.allclose(a, plain)
    assert run_model.csspdm_.is_allowable(a).all()
    # one draw per visit, joined by the curve: as smooth as the means, unlike a draw per frame
    from paper_lib.method.playback import roughness

    offsets = a - plain
    flicker = plain + np.random.default_rng(0).permutation(offsets)
    assert roughness(a, 1) < 3 * roughness(plain, 1) < roughness(flicker, 1)
    with pytest.raises(ParameterError, match="variation needs mode='sample'"):
        run_model.synthesize(10, variation=True)


def test_travel_moves_the_root_at_the_steady_speed(run, run_model):
    poses = run_model.travel(run_model.poses(run_model.synthesize(241)))
    speed = np.linalg.norm(poses[-1, 0] - poses[0, 0]) / (240 * run_model.frame_time_)
    steady = np.linalg.norm((run.positions[-1, 0] - run.positions[0, 0])[[0, 2]]) / ((run.n_frames - 1) * run.frame_time)
    assert speed == pytest.approx(steady)  # the run is steady from its first frame
    np.testing.assert_allclose(poses[0, 0, [0, 2]], run.positions[0, 0, [0, 2]])
    with pytest.raises(ParameterError, match="travel needs alignment='root-horizontal'"):
        pl.MotionModel(alignment="procrustes", n_clusters=5, k_max=5).fit(run).travel(poses)


def test_order_2_model_uses_the_second_order_cycle_and_its_timing(run, run_model):
    two = pl.MotionModel(order=2).fit(run)
    assert two.chain_.cycle_period(two.cycle_) == pytest.approx(two.cycle_period_frames_)
    assert two.cycle_dwell_times().sum() == pytest.approx(two.cycle_period_frames_)
    np.testing.assert_array_equal(two.transitions_, run_model.transitions_)  # Figure 9's matrix either way
    assert two.synthesize().shape[0] == round(two.cycle_period_frames_)
    assert two.with_clusters(12).order == 2
    with pytest.raises(ParameterError, match="order must be 1 or 2"):
        pl.MotionModel(order=3).fit(run)


def test_patch_variance_kept_flattens_the_patches(run, run_model):
    flat = pl.MotionModel(patch_variance_kept=0.5).fit(run)
    assert max(len(p.eigenvalues) for p in flat.csspdm_.patches_) < max(
        len(p.eigenvalues) for p in run_model.csspdm_.patches_)
    np.testing.assert_array_equal(flat.labels_, run_model.labels_)  # the clusters are the same
    assert flat.with_clusters(12).patch_variance_kept == 0.5
    with pytest.raises(ParameterError, match="patch_variance_kept"):
        pl.MotionModel(patch_variance_kept=0).fit(run)


def test_with_params_refits_steps_5_to_7_only(run, run_model):
    flat = run_model.with_params(patch_variance_kept=0.5)
    assert flat.pdm_ is run_model.pdm_ and flat.n_clusters_ == run_model.n_clusters_
    fresh = pl.MotionModel(patch_variance_kept=0.5).fit(run)
    np.testing.assert_array_equal(flat.csspdm_.means_, fresh.csspdm_.means_)
    assert [len(p.eigenvalues) for p in flat.csspdm_.patches_] == [len(p.eigenvalues) for p in fresh.csspdm_.patches_]
    with pytest.raises(ParameterError, match="refit for variance_kept"):
        run_model.with_params(variance_kept=0.9)
    with pytest.raises(ParameterError, match="order must be 1 or 2"):  # checked as fit checks it
        run_model.with_params(order=3)
    with pytest.raises(ParameterError, match="larger than the number of frames"):
        run_model.with_clusters(run_model.n_frames_ + 1)


def test_the_cost_curves_k_means_centres_start_the_fuzzy_k_means(run_model):
    from paper_lib.method.csspdm import CSSPDM

    k = run_model.n_clusters_
    own = CSSPDM(k, n_init=run_model.n_init, random_state=run_model.random_state).fit(run_model.reduced_)
    np.testing.assert_array_equal(own.centres_, run_model.csspdm_.centres_)  # the same fit, not redone
    with pytest.raises(ParameterError, match="start must be"):
        CSSPDM(k).fit(run_model.reduced_, start=np.zeros((k + 1, 2)))


def test_the_shape_space_at_k_is_a_fresh_fit_at_k_bit_for_bit(run, run_model):
    space = run_model.space_
    for k, order in ((15, 1), (25, 1), (12, 2)):
        at = space.at(k, order=order)
        fresh = pl.MotionModel(n_clusters=k, order=order).fit(run)
        assert at.space_ is space and fresh.space_ is not space
        for name in ("labels_", "cycle_", "cycle_period_frames_", "transitions_", "patch_means_", "fuzzy_centres_"):
            np.testing.assert_array_equal(getattr(at, name), getattr(fresh, name), err_msg=name)
        assert at.get_params() == fresh.get_params()
    assert space.at(15) is space.at(15) is run_model.with_clusters(15)  # asked again: the same model
    assert space.at() is run_model  # the natural k


def test_steps_1_to_4_are_the_spaces(run_model):
    space = run_model.space_
    for name in ("motions_", "training_", "pdm_", "reduced_", "cost_curve_", "data_period_", "velocity_"):
        assert getattr(run_model, name) is getattr(space, name)
    assert run_model.with_clusters(12).space_ is space and space.natural_k_ == run_model.natural_k_
    assert set(space.get_params()) < set(run_model.get_params())

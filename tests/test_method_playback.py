"""Step 8: curves through the key frames, roughness, bone-length error, and new motion from a
model (cycle and sampled playback, patch variation, travel)."""
import numpy as np
import pytest

import paper_lib as pl
from paper_lib.errors import ParameterError
from paper_lib.method.periods import data_period
from paper_lib.method.playback import bone_length_error, roughness, through_keys


@pytest.fixture(scope="module")
def run():
    return pl.load_trial("16_35")


@pytest.fixture(scope="module")
def run_model(run):
    return pl.ShapeSpace().fit(run).at()


def test_linear_curve_hits_the_key_frames_at_their_times():
    keys = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])
    out = through_keys(keys, np.full(4, 2.0), np.arange(8))
    np.testing.assert_allclose(out[::2], keys)
    np.testing.assert_allclose(out[1], [0.5, 0])
    timed = through_keys(keys, [2, 1, 1, 1], np.arange(6))
    np.testing.assert_allclose(timed[1], [0.5, 0])
    np.testing.assert_allclose(timed[4], keys[3])
    np.testing.assert_allclose(timed[5], keys[0])  # closed: time wraps round to the first key
    held = through_keys(keys, [1, 1, 1, 1], [10], closed=False)
    np.testing.assert_allclose(held[0], keys[-1])
    with pytest.raises(ParameterError, match="one positive finite number per key frame"):
        through_keys(keys, [1, 0, 1, 1], [0])


def test_cubic_curve_passes_through_the_keys_and_is_smoother():
    angles = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    keys = np.c_[np.cos(angles), np.sin(angles)]
    durations = np.full(8, 10.0)
    t = np.arange(200)
    linear = through_keys(keys, durations, t)
    cubic = through_keys(keys, durations, t, curve="cubic")
    np.testing.assert_allclose(cubic[::10][:8], keys, atol=1e-12)
    np.testing.assert_allclose(cubic[:80], cubic[80:160], atol=1e-12)  # periodic
    assert roughness(cubic, 1.0) < 0.2 * roughness(linear, 1.0)
    radius = np.linalg.norm(cubic, axis=1)
    assert np.abs(radius - 1).max() < np.abs(np.linalg.norm(linear, axis=1) - 1).max()
    with pytest.raises(ParameterError, match="curve must be one of"):
        through_keys(keys, durations, t, curve="quintic")


def test_bone_length_error_of_a_stretched_bone():
    parents = np.array([-1, 0, 1])
    lengths = np.array([0.0, 1.0, 2.0])
    pose = np.array([[[0, 0, 0], [1, 0, 0], [1, 2, 0]], [[0, 0, 0], [1.1, 0, 0], [1.1, 2.2, 0]]], dtype=float)
    np.testing.assert_allclose(bone_length_error(pose, parents, lengths), [0.0, 0.1])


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


def test_variation_draws_from_each_patch_and_is_seeded(run_model):
    a = run_model.synthesize(400, mode="sample", random_state=2, variation=True)
    np.testing.assert_array_equal(a, run_model.synthesize(400, mode="sample", random_state=2, variation=True))
    plain = run_model.synthesize(400, mode="sample", random_state=2)
    assert not np.allclose(a, plain)
    assert run_model.csspdm_.is_allowable(a).all()
    # one draw per visit, joined by the curve: as smooth as the means, unlike a draw per frame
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
        pl.ShapeSpace(alignment="procrustes", k_max=5).fit(run).at(5).travel(poses)

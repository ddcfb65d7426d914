"""The model at k (paper_lib.method.at_k): steps 5-7 on a shape space, frozen, and its face."""
import dataclasses

import numpy as np
import pytest

import paper_lib as pl
from paper_lib.method.markov import runs


@pytest.fixture(scope="module")
def run():
    return pl.load_trial("16_35")


@pytest.fixture(scope="module")
def model(run):
    return pl.ShapeSpace().fit(run).at()


def test_the_model_is_frozen_and_has_no_fit(model):
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.n_clusters_ = 3
    with pytest.raises(dataclasses.FrozenInstanceError):
        model.reduced_ = None
    assert not hasattr(model, "fit") and not hasattr(model, "get_params") and not hasattr(model, "with_clusters")
    assert model.settings == {"order": 1, "fuzziness": 2.0, "patch_variance_kept": 1.0}
    assert model.space_.at(model.n_clusters_, **model.settings) is model


def test_face_skeleton_key_frames_dwell_and_period(run, model):
    assert model.body_.names == run.names and np.array_equal(model.body_.parents, run.parents)
    np.testing.assert_array_equal(model.body_.bone_lengths, run.bone_lengths())
    np.testing.assert_array_equal(model.key_frames(), model.csspdm_.means_[list(model.cycle_)])
    assert model.cycle_dwell_times().sum() == pytest.approx(model.cycle_period_frames_)
    data = model.data_period_frames_
    assert model.period_error() == pytest.approx((model.cycle_period_frames_ - data) / data)
    assert model.period_error(2 * data) == pytest.approx(1.0)
    assert model.sequence_labels()[0].shape == (run.n_frames,)
    assert model.path_from(model.cycle_[0]).cycle


def test_bone_length_error_is_zero_on_the_captured_poses(run, model):
    assert model.bone_length_error(run.positions).max() < 1e-9
    np.testing.assert_allclose(model.bone_length_error(run.positions * 1.1), 0.1, rtol=1e-6)


def test_order_2_model_uses_the_second_order_cycle_and_its_timing(model):
    two = model.space_.at(model.n_clusters_, order=2)
    assert two.chain_.cycle_period(two.cycle_) == pytest.approx(two.cycle_period_frames_)
    assert two.cycle_dwell_times().sum() == pytest.approx(two.cycle_period_frames_)
    np.testing.assert_array_equal(two.transitions_, model.transitions_)  # Figure 9's matrix either way
    assert two.synthesize().shape[0] == round(two.cycle_period_frames_)


def test_order_2_sampling_samples_the_order_2_chain():
    walk = pl.ShapeSpace().fit(pl.load_trial("16_32")).at(30, order=2)
    visited, _ = runs(walk.sample_labels(20_000, random_state=1))
    triples = list(zip(visited[:-2], visited[1:-1], visited[2:]))
    assert len(triples) > 200
    assert all(walk.chain_.triples_.get((int(a), int(b)), {}).get(int(c), 0) > 0 for a, b, c in triples)
    B = walk.synthesize(2000, mode="sample", random_state=1, project=False)  # the same labels, held as patch means
    np.testing.assert_allclose(B[0], walk.patch_means_[walk.sample_labels(2000, random_state=1)[0]])


def test_patch_variance_kept_flattens_the_patches_on_the_same_clusters(model):
    flat = model.space_.at(model.n_clusters_, patch_variance_kept=0.5)
    assert max(len(p.eigenvalues) for p in flat.patches_) < max(len(p.eigenvalues) for p in model.patches_)
    np.testing.assert_array_equal(flat.labels_, model.labels_)
    assert flat.pdm_ is model.pdm_


def test_the_cost_curves_k_means_centres_start_the_fuzzy_k_means(model):
    from paper_lib.errors import ParameterError
    from paper_lib.method.csspdm import CSSPDM

    k = model.n_clusters_
    own = CSSPDM(k, n_init=model.n_init, random_state=model.random_state).fit(model.reduced_)
    np.testing.assert_array_equal(own.centres_, model.csspdm_.centres_)  # the same fit, not redone
    with pytest.raises(ParameterError, match="start must be"):
        CSSPDM(k).fit(model.reduced_, start=np.zeros((k + 1, 2)))

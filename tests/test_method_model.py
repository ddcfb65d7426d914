"""MotionModel: the shape space and its model at k as one scikit-learn-style estimator."""
import inspect

import numpy as np
import pytest

import paper_lib as pl
from paper_lib.errors import ParameterError
from paper_lib.method.model import PARAMETERS, SPACE_PARAMETERS, split


@pytest.fixture(scope="module")
def run():
    return pl.load_trial("16_35")


@pytest.fixture(scope="module")
def run_model(run):
    return pl.MotionModel().fit(run)


def test_package_exports_the_estimator_the_space_and_the_model():
    from paper_lib.method import ModelAtK, MotionModel, ShapeSpace

    assert (pl.MotionModel, pl.ShapeSpace, pl.ModelAtK) == (MotionModel, ShapeSpace, ModelAtK)
    assert {"MotionModel", "ShapeSpace", "ModelAtK"} <= set(pl.__all__)


def test_the_parameters_are_the_spaces_and_ats_written_once():
    space = inspect.signature(pl.ShapeSpace.__init__).parameters
    at = inspect.signature(pl.ShapeSpace.at).parameters
    mine = inspect.signature(pl.MotionModel).parameters
    for name, p in space.items():
        if name != "self":
            assert mine[name].default == p.default
    assert mine["n_clusters"].default is at["k"].default is None
    for name in ("order", "fuzziness", "patch_variance_kept"):
        assert mine[name].default == at[name].default
    assert list(mine) == list(PARAMETERS) and set(SPACE_PARAMETERS) < set(PARAMETERS)
    assert pl.MotionModel(order=2).get_params() == {**PARAMETERS, "order": 2}
    with pytest.raises(ParameterError, match="no parameter 'n_jobs'"):
        pl.MotionModel(n_jobs=2)
    assert split({"variance_kept": 0.9, "n_clusters": 7, "order": 2}) == ({"variance_kept": 0.9}, 7, {"order": 2})


def test_fit_is_a_space_and_its_model_at_k_and_reads_as_the_model(run, run_model):
    assert isinstance(run_model.space_, pl.ShapeSpace) and run_model.model_ is run_model.space_.at()
    for name in ("cycle_", "labels_", "transitions_", "reduced_", "cost_curve_", "n_clusters_"):
        assert getattr(run_model, name) is getattr(run_model.model_, name)
    assert run_model.key_frames().shape == (len(run_model.cycle_), run_model.n_modes_)
    again = pl.MotionModel().fit(run)
    np.testing.assert_array_equal(again.cost_curve_.costs, run_model.cost_curve_.costs)
    np.testing.assert_array_equal(again.labels_, run_model.labels_)
    k15 = pl.MotionModel(n_clusters=15, order=2).fit(run)
    assert (k15.n_clusters_, k15.order) == (15, 2)
    np.testing.assert_array_equal(k15.labels_, run_model.space_.at(15, order=2).labels_)
    with pytest.raises(AttributeError, match="before fit"):
        pl.MotionModel().cycle_


def test_bad_fit_arguments(run):
    with pytest.raises(ParameterError, match="at least one motion"):
        pl.MotionModel().fit([])
    with pytest.raises(ParameterError, match="more than the number of frames"):
        pl.MotionModel(n_clusters=10_000).fit(run)
    with pytest.raises(ParameterError, match="one frame rate"):
        pl.MotionModel().fit([run, run.resample(60)])
    with pytest.raises(ParameterError, match="order must be 1 or 2"):
        pl.MotionModel(order=3).fit(run)
    with pytest.raises(ParameterError, match="patch_variance_kept"):
        pl.MotionModel(patch_variance_kept=0).fit(run)

import numpy as np
import pytest

from paper_lib.errors import ParameterError
from paper_lib.model import MotionModel
from paper_lib.periods import data_period
from paper_lib.synthesis import save_positions, synthesize


@pytest.fixture(scope="module")
def run_model():
    import paper_lib as pl

    return MotionModel().fit(pl.load_trial("16_35"))


def test_cycle_synthesis_repeats_with_the_model_period(run_model):
    B = synthesize(run_model, 1000)
    assert B.shape == (1000, run_model.pdm_.n_modes_)
    assert abs(data_period(B).frames - run_model.cycle_period_frames_) <= 2
    assert run_model.csspdm_.is_allowable(B).all()


def test_sampled_synthesis_is_seeded_and_allowable(run_model):
    a = synthesize(run_model, 500, mode="sample", random_state=3)
    b = synthesize(run_model, 500, mode="sample", random_state=3)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, synthesize(run_model, 500, mode="sample", random_state=4))
    assert run_model.csspdm_.is_allowable(a).all()


def test_bad_synthesis_arguments(run_model, tmp_path):
    with pytest.raises(ParameterError, match="mode must be one of"):
        synthesize(run_model, 10, mode="dance")
    with pytest.raises(ParameterError, match="n_frames"):
        synthesize(run_model, 0)
    with pytest.raises(ParameterError, match=r"\.npz or \.csv"):
        save_positions(tmp_path / "x.txt", np.zeros((2, 1, 3)), ["a"], [-1], 0.1)
    assert list(tmp_path.iterdir()) == []


def test_positions_round_trip_csv(tmp_path):
    P = np.arange(2 * 2 * 3, dtype=float).reshape(2, 2, 3)
    save_positions(tmp_path / "p.csv", P, ["Hips", "Spine"], [-1, 0], 0.01)
    lines = (tmp_path / "p.csv").read_text().splitlines()
    assert lines[0] == "Hips_x,Hips_y,Hips_z,Spine_x,Spine_y,Spine_z"
    np.testing.assert_allclose(np.loadtxt(tmp_path / "p.csv", delimiter=",", skiprows=1).reshape(2, 2, 3), P)

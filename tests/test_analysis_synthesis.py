"""Synthesis evaluated and exported (paper_lib.analysis.synthesis)."""
import numpy as np
import pytest

import paper_lib as pl
from paper_lib.analysis.synthesis import evaluate, save_positions, smoothness
from paper_lib.data import Body
from paper_lib.errors import ParameterError

BODY = Body(("Hips", "Spine"), np.array([-1, 0]), np.array([0.0, 1.0]))


@pytest.fixture(scope="module")
def run_model():
    return pl.MotionModel().fit(pl.load_trial("16_35"))


def test_evaluate_reports_periods_and_projection(run_model):
    cycle, sample = evaluate(run_model, 600)
    assert (cycle.mode, sample.mode) == ("cycle", "sample")
    assert abs(cycle.synthesised_period - run_model.cycle_period_frames_) <= 2
    assert abs(sample.synthesised_period - run_model.cycle_period_frames_) < 0.2 * run_model.cycle_period_frames_
    for row in (cycle, sample):
        assert row.distance_to_model[1] < 1e-9 <= row.distance_to_model[0]


def test_cubic_playback_is_smoother(run_model):
    s = smoothness(run_model)
    assert s["cubic"]["roughness"] < s["linear"]["roughness"]


def test_positions_round_trip_csv(tmp_path):
    P = np.arange(2 * 2 * 3, dtype=float).reshape(2, 2, 3)
    save_positions(tmp_path / "p.csv", P, BODY, 0.01)
    lines = (tmp_path / "p.csv").read_text().splitlines()
    assert lines[0] == "Hips_x,Hips_y,Hips_z,Spine_x,Spine_y,Spine_z"
    np.testing.assert_allclose(np.loadtxt(tmp_path / "p.csv", delimiter=",", skiprows=1).reshape(2, 2, 3), P)


def test_bad_file_type_writes_nothing(tmp_path):
    with pytest.raises(ParameterError, match=r"\.npz or \.csv"):
        save_positions(tmp_path / "x.txt", np.zeros((2, 2, 3)), BODY, 0.1)
    assert list(tmp_path.iterdir()) == []


def test_bvh_round_trip_measures_the_written_walk(run_model, tmp_path):
    from paper_lib.analysis.synthesis import body_height, bvh_round_trip

    trip = bvh_round_trip(run_model, 1.0, tmp_path)
    assert trip.motion.n_frames == 120 and (tmp_path / "walk.bvh").exists()
    assert trip.height == body_height(run_model) and 0 < trip.mean_error_of_height < 0.02
    assert trip.max_error_of_height >= trip.mean_error_of_height
    assert trip.speed == pytest.approx(np.linalg.norm(run_model.velocity_), rel=0.1)

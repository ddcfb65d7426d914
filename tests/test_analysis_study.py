"""The replication's data sets and their fits (paper_lib.analysis.study): one shape space per data
set and parameters, the model at any k from it."""
import pytest

from paper_lib.analysis import study
from paper_lib.errors import ParameterError


def test_a_model_is_its_spaces_model_at_k_and_the_space_is_fitted_once():
    walk = study.model("walk", n_clusters=30)
    assert walk is study.space("walk").at(30) is study.model("walk", n_clusters=30, order=1)
    assert study.space("walk") is study.space("walk", variance_kept=0.95)  # a default given is the default
    assert study.model("walk").n_clusters_ == study.space("walk").natural_k_
    assert study.model("walk", variance_kept=0.99).space_ is not study.space("walk")
    with pytest.raises(ParameterError, match="no parameter 'n_jobs'"):
        study.model("walk", n_jobs=2)


def test_data_sets_and_trials_joined_by_plus():
    assert [m.n_frames for m in study.motions("run_pair")] == [162, 136]
    assert len(study.motions("09_01+09_03+09_07")) == 3
    assert study.KIND["run_pair"] == "run" and set(study.PAPER_SETS) <= set(study.TRIALS)


def test_the_walks_start_up_and_steady_poses():
    frames = study.startup_and_stride("walk")
    m = study.model("walk")
    assert frames[0] == 0 and frames[-1] < m.gait_onset() + m.data_period_frames_
    assert study.steady_poses("walk", 10).shape == (10, len(m.body_.names), 3)
    assert "data period 131 frames" in study.describe("walk")

"""What a model says of itself (paper_lib.method.report): its warnings and its strict-JSON summary."""
import json

import pytest

import paper_lib as pl


@pytest.fixture(scope="module")
def walk_space():
    return pl.ShapeSpace().fit(pl.load_trial("16_32"))


def test_a_short_cut_period_and_several_cycles_are_warned_about(walk_space):
    natural = walk_space.at()  # the walk at k = 9: the cycle cuts the figure-eight short
    said = " ".join(natural.warnings())
    assert "differs from the data's" in said and "-34%" in said and "cycles" in said


def test_the_summary_is_strict_json_with_the_periods(walk_space):
    s = walk_space.at(30).summary()
    assert json.loads(json.dumps(s, allow_nan=False)) == s
    assert s["n_clusters"] == 30 and s["data_period_frames"] == walk_space.data_period_frames_
    assert s["cycle_period_frames"] == pytest.approx(walk_space.at(30).cycle_period_frames_, abs=1e-3)


def test_a_motion_without_a_period_says_so_and_summarises_with_nulls(gesture_bvh):
    m = pl.ShapeSpace(k_max=5).fit(pl.read_bvh(gesture_bvh)).at(3)
    assert any("not periodic" in w for w in m.warnings())
    s = m.summary()
    assert s["data_period_frames"] is None and s["period_error"] is None
    json.dumps(s, allow_nan=False)

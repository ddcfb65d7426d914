"""The pipeline on every trial and on several trials as one model (paper_lib.analysis.generalisation)."""
from paper_lib import paper
from paper_lib.analysis import generalisation


def test_every_trial_at_both_k():
    rows = generalisation.trial_outcomes(["16_35"])
    assert [r.setting for r in rows] == ["16_35 (run), natural k", "16_35 (run), the paper's k"]
    assert rows[1].k == paper.CLUSTERS["run"] and rows[0].k == rows[0].natural_k


def test_several_subjects_are_one_model_counted_within_each_trial():
    c = generalisation.combined(["16_35", "09_01"])
    assert c.n_sequences == 2 and c.none_across_joins
    assert c.size_scale[0] == 1.0 and c.size_scale[1] != 1.0  # the second subject scaled to the first's height
    assert len(c.part_periods) == 2

"""Sensitivity to the choices the paper leaves open (paper_lib.analysis.sensitivity)."""
import numpy as np

from paper_lib import paper
from paper_lib.analysis import sensitivity, study


def test_a_sweep_fits_once_per_value_and_keeps_the_value():
    rows = sensitivity.sweep(study.motions("run"), "variance_kept", (0.9, 0.99), k_max=10)
    assert [r.value for r in rows] == [0.9, 0.99] and rows[0].setting == "variance_kept=0.9"
    assert rows[0].n_modes < rows[1].n_modes and all(r.data_period for r in rows)


def test_the_order_comparison_is_on_the_models_own_space():
    walk = study.model("walk")
    (row,) = sensitivity.order_comparison(walk, [paper.CLUSTERS["walk"]])
    first = walk.space_.at(paper.CLUSTERS["walk"])
    assert row.k == paper.CLUSTERS["walk"] and row.order1_cycle == len(first.cycle_)
    assert row.order1_error == first.period_error()


def test_the_sweep_over_k_reaches_three_times_the_natural_k_or_the_papers():
    s = sensitivity.sweep_over_k("walk")
    assert s.sweep.ks[0] == sensitivity.K_FROM
    assert s.sweep.ks[-1] == max(3 * s.natural_k, paper.CLUSTERS["walk"])
    assert s.multiples.number == "5b" and (s.enter is None or s.enter in s.sweep.ks)
    assert np.isfinite(s.sweep.period_error).any()


def test_the_designs_are_named():
    assert set(sensitivity.PARAMETERS) == {"variance_kept", "alignment", "fps", "random_state"}
    assert sensitivity.ORDER_KS[-1] == paper.CLUSTERS["walk"] and sorted(sensitivity.TOLERANCES, reverse=True) == list(
        sensitivity.TOLERANCES)

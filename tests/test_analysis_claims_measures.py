"""The claims' measures (paper_lib.analysis.claims.measures): elbow strength, the gain rule's
calibration, the chain's cycles, the phase-matched error."""
import numpy as np
import pytest

from paper_lib.analysis import claims

from claims_fixtures import K, STARTUP, Toy, curve, loop


def test_elbow_strength_of_a_power_law_is_one_and_of_a_kink_is_the_slope_ratio():
    ks, e = claims.elbow_strength(curve(K ** -1.5))
    np.testing.assert_allclose(e, 1.0)
    assert ks[0] == 4 and ks[-1] == 30
    ks, e = claims.elbow_strength(curve(np.where(K <= 20, K ** -2.0, 20.0 ** -2.0 * (K / 20) ** -0.5)))
    assert e[ks == 20][0] == pytest.approx(4.0)


def test_calibration_gives_the_tolerances_of_the_gain_rule():
    from paper_lib.method.clustering import natural_k

    c = curve(100.0 * K ** -1.0)
    low, high = claims.calibration(c, 25)
    for tol in (low * 1.001, high * 0.999):
        assert natural_k(c.ks, c.costs, "gain", tol) == 25
    assert natural_k(c.ks, c.costs, "gain", high * 1.001) < 25
    bumpy = c.costs.copy()
    bumpy[30:] -= 5  # a later cluster buys more than the 25th: no tolerance gives 25
    assert claims.calibration(curve(bumpy), 25) is None


def test_claim_3_lists_every_cycle_and_finds_a_start_up_stuck_on_its_own():
    # the standing start sways between 4 and 5 (3 frames each): a 6-frame cycle of its own
    standing = np.r_[loop([4, 5], 3, repeats=5), [4] * 3]
    walk = Toy([np.r_[standing, loop(range(4), 5)]], onset=len(standing), data_period=20)
    cycles = claims.chain_cycles(walk)
    assert [c.states for c in cycles] == [(0, 1, 2, 3), (4, 5)]
    assert [c.covers_stride for c in cycles] == [True, False]


def test_phase_matched_error_is_small_in_phase_and_large_half_a_stride_out(tmp_path):
    import bvh_fixtures as fx

    import paper_lib as pl

    fx.write(tmp_path / "gait.bvh", fx.Layout(fps=30), 150)
    model = pl.MotionModel(n_clusters=8).fit(pl.read_bvh(tmp_path / "gait.bvh"))
    played = model.synthesize(project=False)
    in_phase, out_of_phase = claims.phase_matched_error(model, played, np.roll(played, len(played) // 2, axis=0))
    assert 0 < in_phase < 0.5 * out_of_phase

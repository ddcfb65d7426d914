"""Protocol v2's verdicts (paper_lib.analysis.claims.v2): the amended claims on inputs whose
verdict is known in advance, beside v1's where the amendment changed it."""
import numpy as np
import pytest

from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, PARTLY
from paper_lib.analysis.claims import v1, v2

from claims_fixtures import K48, PERIODIC, Interpolated, Toy, curve, loop, sweep


@pytest.mark.parametrize("costs, kind, verdict", [
    (K48 ** -1.0, "walk", FAILS),  # no elbow anywhere: the claim's premise fails
    (np.where(K48 <= 36, K48 ** -2.0, 36.0 ** -2.0 * (K48 / 36) ** -0.2), "walk", HOLDS),  # at 36: v1 could not see it
    (np.where(K48 <= 10, K48 ** -2.0, 10.0 ** -2.0 * (K48 / 10) ** -0.2), "walk", PARTLY),  # an elbow, elsewhere
])
def test_claim_1a_v2_scores_no_elbow_as_failing_and_sees_the_whole_band(costs, kind, verdict):
    c = v2.natural_k_of(Toy([loop([0, 1], 3)], cost_curve=curve(costs)), kind)
    assert c.verdict == verdict
    if verdict == HOLDS:
        assert 36 in c.figures["elbows at k"] and c.figures["band measured"] == [24, 36]
        assert v1.natural_k_of(Toy([loop([0, 1], 3)], cost_curve=curve(costs)), kind).verdict == PARTLY  # v1: blind


def test_claims_3b_and_6b_are_not_testable_without_a_start_up():
    steady = Toy([loop(range(4), 5)], onset=0, data_period=20)
    for c in (v2.startup_quickly(steady), v2.startup_clusters(steady)):
        assert c.verdict == NOT_TESTABLE and "no start-up" in c.figures["why not testable"]
    walk = Toy([np.r_[[4] * 60, [5] * 60, loop(range(4), 5)]], onset=120, data_period=20)  # 1 s of start-up
    assert v2.startup_quickly(walk).verdict == HOLDS
    assert v2.startup_clusters(walk).verdict == HOLDS  # both off-cycle clusters are start-up
    assert v2.settles(walk).verdict == HOLDS and v2.cycle_share(walk).verdict == HOLDS  # 4 of 6: 67%


def test_claim_4_v2_is_the_period_at_k_alone():
    class AtK(Toy):
        settings = {}

        @property
        def space_(self):
            return type("Space", (), {"at": lambda space, k, **settings: self})()

    walk = AtK([loop(range(4), 5)], data_period=20)
    assert v2.period_at(walk, sweep([0.5] * 7 + [1.02] * 31), 30).verdict == HOLDS  # not singled out: holds
    assert v2.period_at(walk, sweep([0.5] * 7 + [1.02] * 31), 5).verdict == FAILS
    assert v2.period_at(walk, sweep([1.02] * 38), 9).figures["passes each cluster once"]


def test_claim_5b_v2_is_not_testable_on_too_few_strides():
    short = Toy([loop(range(4), 5, repeats=1)], data_period=20)  # 20 frames: one period
    ratio = np.ones(39)
    ratio[20] = 2.1
    assert v1.period_multiples(short, sweep(ratio), 9).verdict == HOLDS  # v1 judges an impossible case
    c = v2.period_multiples(short, sweep(ratio), 9)
    assert c.verdict == NOT_TESTABLE and "holds 1.00 of its periods" in c.figures["why not testable"]
    assert v2.period_multiples(PERIODIC, sweep(ratio), 9).verdict == HOLDS  # 6 periods


@pytest.mark.parametrize("key, between, shrink, a, b", [
    (1.0, 1.2, 0.5, HOLDS, HOLDS),  # deforms, and projection halves it
    (1.0, 1.2, 0.99, HOLDS, FAILS),  # deforms, projection barely helps
    (1.0, 1.0, 0.5, PARTLY, NOT_TESTABLE),  # outside the model but no extra bone error: nothing for 7b to remove
])
def test_claim_7_v2_deformity_first_then_projection(monkeypatch, key, between, shrink, a, b):
    from paper_lib.analysis.claims import measures

    monkeypatch.setattr(measures, "phase_matched_error", lambda model, *Bs: [float(np.abs(B).mean()) for B in Bs])
    model = Interpolated(key, between, shrink)
    assert (v2.deformity(model).verdict, v2.projection(model).verdict) == (a, b)

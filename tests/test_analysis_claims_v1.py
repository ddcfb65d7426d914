"""Protocol v1's verdicts (paper_lib.analysis.claims.v1) on inputs whose verdict is known in
advance: for each claim a case where it holds, one where it fails, and partly / not testable
where the protocol has them."""
import numpy as np
import pytest

from paper_lib.analysis import claims
from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, PARTLY
from paper_lib.analysis.claims import v1

from claims_fixtures import K, PERIODIC, STARTUP, Played, Toy, curve, loop, sweep


# --- claim 1: an elbow at the paper's k; the walk needs more ---------------------------------

@pytest.mark.parametrize("costs, kind, verdict", [
    (K ** -1.0, "run", PARTLY),                                      # a power law: E = 1 everywhere
    (np.where(K <= 25, K ** -2.0, 25.0 ** -2.0 * (K / 25) ** -0.2), "run", HOLDS),  # slope -2 then -0.2
    (np.where(K <= 10, K ** -2.0, 10.0 ** -2.0 * (K / 10) ** -0.2), "walk", FAILS),  # an elbow at 10, not 30
])
def test_claim_1a_elbow(costs, kind, verdict):
    c = v1.natural_k_of(Toy([loop([0, 1], 3)], cost_curve=curve(costs)), kind)
    assert c.verdict == verdict


def test_claim_1b_walk_needs_more():
    assert v1.walk_needs_more({"w": 30}, {"r": 25}).verdict == HOLDS
    assert v1.walk_needs_more({"w1": 30, "w2": 8}, {"r": 10}).verdict == PARTLY
    assert v1.walk_needs_more({"w": 9}, {"r": 9}).verdict == FAILS
    assert v1.walk_needs_more({}, {"r": 9}).verdict == NOT_TESTABLE


# --- claim 2: diagonal dominance, darker for the walk -----------------------------------

def test_claim_2a_and_2b():
    assert v1.dominance(Toy([loop(range(4), 5)])).verdict == HOLDS  # p_ii 0.8
    assert v1.dominance(Toy([loop(range(4), 1)])).verdict == FAILS  # p_ii 0
    assert v1.walk_darker({"w": 0.9}, {"r1": 0.8, "r2": 0.85}).verdict == HOLDS
    assert v1.walk_darker({"w1": 0.9, "w2": 0.7}, {"r1": 0.8, "r2": 0.6}).verdict == PARTLY  # 3 of 4
    assert v1.walk_darker({"w": 0.7}, {"r": 0.8}).verdict == FAILS


def test_claim_3_holds_when_the_start_up_reaches_a_stride_cycle_quickly():
    walk = Toy([np.r_[STARTUP, loop(range(4), 5)]], onset=20, data_period=20)  # cycle 4 x 5 = 20 frames
    c = v1.self_starting(walk)
    assert c.verdict == HOLDS
    (cycle,) = c.figures["cycles"]
    assert cycle["states"] == [0, 1, 2, 3] and cycle["starts"] == [0, 1, 2, 3, 4, 5] and cycle["covers_stride"]
    assert cycle["period_ratio"] == pytest.approx(1.0, abs=0.05)


def test_claim_3_is_partly_when_the_start_up_sways_on_a_cycle_of_its_own():
    standing = np.r_[loop([4, 5], 3, repeats=5), [4] * 3]  # 4 and 5, 3 frames each: a 6-frame cycle
    walk = Toy([np.r_[standing, loop(range(4), 5)]], onset=len(standing), data_period=20)
    assert v1.self_starting(walk).verdict == PARTLY  # no dead end, a stride cycle, a slow start-up


def test_claim_3_without_a_stride_cycle_or_a_period():
    # the chain's cycle lasts 10 frames, the data's stride 40: half a stride at most
    walk = Toy([loop([0, 1], 5)], data_period=40)
    assert v1.self_starting(walk).verdict == PARTLY  # every start reaches a cycle, but no stride
    assert v1.self_starting(Toy([loop([0, 1], 5)])).verdict == NOT_TESTABLE


# --- claim 4: is the natural k singled out? ------------------------------------------------

def test_claim_4_verdicts():
    wrong_then_right = sweep([0.5] * 7 + [1.02] * 31)  # right from k = 9 on
    assert v1.period_at(PERIODIC, wrong_then_right, 9).verdict == HOLDS
    assert v1.period_at(PERIODIC, wrong_then_right, 30).verdict == PARTLY  # right, but not singled out
    assert v1.period_at(PERIODIC, wrong_then_right, 5).verdict == FAILS
    assert claims.k_enter(wrong_then_right) == 9
    gap = sweep([1.0] * 20 + [np.nan] + [1.0] * 10)  # no cycle at k = 22: stays right only from 23
    assert claims.k_enter(gap) == 23
    assert v1.period_at(PERIODIC, gap, 22).verdict == NOT_TESTABLE
    assert v1.period_at(PERIODIC, gap, 60).verdict == NOT_TESTABLE
    assert v1.period_at(Toy([loop(range(4), 5)]), gap, 9).verdict == NOT_TESTABLE  # no period


# --- claim 5: uneven spacing (5a) and multiples (5b), above k ------------------------------

def test_claim_5a_uneven_spacing_above_k():
    ks = np.arange(2, 41)
    assert v1.uneven_spacing(PERIODIC, sweep(np.ones(39), cv=ks / 100), 9).verdict == HOLDS
    assert v1.uneven_spacing(PERIODIC, sweep(np.ones(39), cv=1 / ks), 9).verdict == FAILS
    # below k the spacing rises, above it falls: only k above count
    cv = np.where(ks <= 9, ks / 10, 1 / ks)
    assert v1.uneven_spacing(PERIODIC, sweep(np.ones(39), cv=cv), 9).verdict == FAILS
    assert v1.uneven_spacing(PERIODIC, sweep(np.ones(39), cv=ks / 100), 37).verdict == NOT_TESTABLE


def test_claim_5b_multiples_above_twice_k():
    ratio = np.ones(39)
    ratio[20] = 2.1  # k = 22, in (18, 27]
    assert v1.period_multiples(PERIODIC, sweep(ratio), 9).verdict == HOLDS
    ratio[20] = 1.6  # between 1 and 2: no multiple
    assert v1.period_multiples(PERIODIC, sweep(ratio), 9).verdict == FAILS
    ratio[5] = 2.0  # k = 7 is below 2 x 9: does not count
    assert v1.period_multiples(PERIODIC, sweep(ratio), 9).verdict == FAILS
    assert v1.period_multiples(PERIODIC, sweep(ratio), 30).verdict == NOT_TESTABLE  # needs k > 60


# --- claim 6: 19 of 30 on the cycle, most others start-up --------------------------------

def test_claim_6():
    walk = Toy([np.r_[STARTUP, loop(range(4), 5)]], onset=20)  # 4 of 6 on the cycle, 2 start-up
    assert v1.walk_cycle(walk).verdict == HOLDS
    # 2 of 6 on the cycle; the other 4 come after the gait onset (a tour at the end)
    walk = Toy([np.r_[loop([0, 1], 5), [2] * 5, [3] * 5, [4] * 5, [5] * 5]], onset=0)
    assert v1.walk_cycle(walk).verdict == FAILS


# --- claim 7: projection against the captured stride ----------------------------------------

@pytest.mark.parametrize("shrink, verdict", [(0.5, HOLDS), (0.97, FAILS), (1.2, FAILS)])
def test_claim_7_needs_a_reduction_of_five_percent(monkeypatch, shrink, verdict):
    from paper_lib.analysis.claims import measures

    monkeypatch.setattr(measures, "phase_matched_error", lambda model, *Bs: [float(np.abs(B).mean()) for B in Bs])
    assert v1.projection(Played(shrink)).verdict == verdict


def test_period_claims_are_not_testable_without_a_period():
    flat = Toy([loop(range(4), 5)], n_clusters=4)
    s = sweep(np.ones(39))
    for claim in (v1.period_at(flat, s, 9), v1.uneven_spacing(flat, s, 9), v1.period_multiples(flat, s, 9),
                  v1.projection(flat)):
        assert claim.verdict == NOT_TESTABLE
        assert "no period" in claim.figures["why not testable"]

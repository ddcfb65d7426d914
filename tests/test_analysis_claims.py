"""The claims protocol on small synthetic inputs whose verdict is known in advance: for each
claim a case where it holds, one where it fails (and partly / not testable where the
protocol has them).

The models are stand-ins with the fitted-model face the claims read (chain, cycle, cost
curve, periods, key frames), built from label sequences and numbers chosen so that the
verdict follows from the protocol's documented threshold, not from a fit."""
import numpy as np
import pytest

from paper_lib.analysis import claims
from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, PARTLY, UNSTABLE
from paper_lib.method.clustering import CostCurve
from paper_lib.method.markov import MarkovChain


class Toy:
    """A fitted-model stand-in with the face the claims read (MotionModel's): its chain (a
    real MarkovChain over given label sequences) and its cycles, the transition matrix, the
    cost curve, the periods, the label sequences and the gait onset."""

    def __init__(self, sequences, n_clusters=None, onset=0, data_period=None, cost_curve=None):
        self._sequences = [np.asarray(s) for s in sequences]
        self.n_clusters_ = n_clusters or int(max(s.max() for s in self._sequences)) + 1
        self.chain_ = MarkovChain(self.n_clusters_).fit(self._sequences)
        self.cycle_ = self.chain_.dominant_cycle()
        self.cycle_period_frames_ = self.chain_.cycle_period(self.cycle_)
        self._onset = onset
        self.data_period_frames_ = data_period
        self.cost_curve_ = cost_curve

    frame_time_ = 1 / 120
    transitions_ = property(lambda self: self.chain_.transitions_)
    n_frames_ = property(lambda self: sum(len(s) for s in self._sequences))
    occupancy_ = property(lambda self: self.chain_.occupancy_)
    natural_k_ = property(lambda self: self.cost_curve_.natural_k)

    def cycles(self):
        return self.chain_.cycles()

    def paths(self):
        return self.chain_.paths()

    def path_from(self, cluster):
        return self.chain_.highest_probability_path(cluster)

    def cycle_period(self, cycle):
        return self.chain_.cycle_period(cycle)

    def sequence_labels(self):
        return self._sequences

    def gait_onset(self, sequence=0):
        return self._onset


def loop(states, dwell, repeats=6):
    return np.repeat(np.tile(np.asarray(states), repeats), dwell)


def curve(costs, natural=9):
    costs = np.asarray(costs, dtype=float)
    return CostCurve(np.arange(1, len(costs) + 1), costs, "gain", 0.01, natural)


# --- claim 1a: an elbow, and the calibration --------------------------------------------

K = np.arange(1, 41)


@pytest.mark.parametrize("costs, kind, verdict", [
    (K ** -1.0, "run", PARTLY),                                      # a power law: E = 1 everywhere
    (np.where(K <= 25, K ** -2.0, 25.0 ** -2.0 * (K / 25) ** -0.2), "run", HOLDS),  # slope -2 then -0.2
    (np.where(K <= 10, K ** -2.0, 10.0 ** -2.0 * (K / 10) ** -0.2), "walk", FAILS),  # an elbow at 10, not 30
])
def test_claim_1a_elbow(costs, kind, verdict):
    c = claims.natural_k_of(Toy([loop([0, 1], 3)], cost_curve=curve(costs)), kind)
    assert c.verdict == verdict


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


def test_claim_1b_walk_needs_more():
    assert claims.walk_needs_more({"w": 30}, {"r": 25}).verdict == HOLDS
    assert claims.walk_needs_more({"w1": 30, "w2": 8}, {"r": 10}).verdict == PARTLY
    assert claims.walk_needs_more({"w": 9}, {"r": 9}).verdict == FAILS
    assert claims.walk_needs_more({}, {"r": 9}).verdict == NOT_TESTABLE


# --- claim 2: diagonal dominance, darker for the walk -----------------------------------

def test_claim_2a_and_2b():
    assert claims.dominance(Toy([loop(range(4), 5)])).verdict == HOLDS  # p_ii 0.8
    assert claims.dominance(Toy([loop(range(4), 1)])).verdict == FAILS  # p_ii 0
    assert claims.walk_darker({"w": 0.9}, {"r1": 0.8, "r2": 0.85}).verdict == HOLDS
    assert claims.walk_darker({"w1": 0.9, "w2": 0.7}, {"r1": 0.8, "r2": 0.6}).verdict == PARTLY  # 3 of 4
    assert claims.walk_darker({"w": 0.7}, {"r": 0.8}).verdict == FAILS


# --- claim 3: every cycle, self-starting ----------------------------------------------------

STARTUP = np.r_[[4] * 10, [5] * 10]  # two start-up clusters, then the gait from frame 20


def test_claim_3_holds_when_the_start_up_reaches_a_stride_cycle_quickly():
    walk = Toy([np.r_[STARTUP, loop(range(4), 5)]], onset=20, data_period=20)  # cycle 4 x 5 = 20 frames
    c = claims.self_starting(walk)
    assert c.verdict == HOLDS
    (cycle,) = c.figures["cycles"]
    assert cycle["states"] == [0, 1, 2, 3] and cycle["starts"] == [0, 1, 2, 3, 4, 5] and cycle["covers_stride"]
    assert cycle["period_ratio"] == pytest.approx(1.0, abs=0.05)


def test_claim_3_lists_every_cycle_and_finds_a_start_up_stuck_on_its_own():
    # the standing start sways between 4 and 5 (3 frames each): a 6-frame cycle of its own
    standing = np.r_[loop([4, 5], 3, repeats=5), [4] * 3]
    walk = Toy([np.r_[standing, loop(range(4), 5)]], onset=len(standing), data_period=20)
    cycles = claims.chain_cycles(walk)
    assert [c.states for c in cycles] == [(0, 1, 2, 3), (4, 5)]
    assert [c.covers_stride for c in cycles] == [True, False]
    assert claims.self_starting(walk).verdict == PARTLY  # no dead end, a stride cycle, a slow start-up


def test_claim_3_without_a_stride_cycle_or_a_period():
    # the chain's cycle lasts 10 frames, the data's stride 40: half a stride at most
    walk = Toy([loop([0, 1], 5)], data_period=40)
    assert claims.self_starting(walk).verdict == PARTLY  # every start reaches a cycle, but no stride
    assert claims.self_starting(Toy([loop([0, 1], 5)])).verdict == NOT_TESTABLE


# --- claim 4: is the natural k singled out? ------------------------------------------------

def sweep(ratio, cv=None):
    """A sweep over k = 2, 3, ... with the given model/data period ratios."""
    ks = np.arange(2, 2 + len(ratio))
    return claims.KSweep(ks, np.asarray(ratio, dtype=float) - 1,
                         np.zeros(len(ks)) if cv is None else np.asarray(cv, dtype=float), np.full(len(ks), 4))


PERIODIC = Toy([loop(range(4), 5)], data_period=20)


def test_claim_4_verdicts():
    wrong_then_right = sweep([0.5] * 7 + [1.02] * 31)  # right from k = 9 on
    assert claims.period_at(PERIODIC, wrong_then_right, 9).verdict == HOLDS
    assert claims.period_at(PERIODIC, wrong_then_right, 30).verdict == PARTLY  # right, but not singled out
    assert claims.period_at(PERIODIC, wrong_then_right, 5).verdict == FAILS
    assert claims.k_enter(wrong_then_right) == 9
    gap = sweep([1.0] * 20 + [np.nan] + [1.0] * 10)  # no cycle at k = 22: stays right only from 23
    assert claims.k_enter(gap) == 23
    assert claims.period_at(PERIODIC, gap, 22).verdict == NOT_TESTABLE
    assert claims.period_at(PERIODIC, gap, 60).verdict == NOT_TESTABLE
    assert claims.period_at(Toy([loop(range(4), 5)]), gap, 9).verdict == NOT_TESTABLE  # no period


# --- claim 5: uneven spacing (5a) and multiples (5b), above k ------------------------------

def test_claim_5a_uneven_spacing_above_k():
    ks = np.arange(2, 41)
    assert claims.uneven_spacing(PERIODIC, sweep(np.ones(39), cv=ks / 100), 9).verdict == HOLDS
    assert claims.uneven_spacing(PERIODIC, sweep(np.ones(39), cv=1 / ks), 9).verdict == FAILS
    # below k the spacing rises, above it falls: only k above count
    cv = np.where(ks <= 9, ks / 10, 1 / ks)
    assert claims.uneven_spacing(PERIODIC, sweep(np.ones(39), cv=cv), 9).verdict == FAILS
    assert claims.uneven_spacing(PERIODIC, sweep(np.ones(39), cv=ks / 100), 37).verdict == NOT_TESTABLE


def test_claim_5b_multiples_above_twice_k():
    ratio = np.ones(39)
    ratio[20] = 2.1  # k = 22, in (18, 27]
    assert claims.period_multiples(PERIODIC, sweep(ratio), 9).verdict == HOLDS
    ratio[20] = 1.6  # between 1 and 2: no multiple
    assert claims.period_multiples(PERIODIC, sweep(ratio), 9).verdict == FAILS
    ratio[5] = 2.0  # k = 7 is below 2 x 9: does not count
    assert claims.period_multiples(PERIODIC, sweep(ratio), 9).verdict == FAILS
    assert claims.period_multiples(PERIODIC, sweep(ratio), 30).verdict == NOT_TESTABLE  # needs k > 60


# --- claim 6: 19 of 30 on the cycle, most others start-up --------------------------------

def test_claim_6():
    walk = Toy([np.r_[STARTUP, loop(range(4), 5)]], onset=20)  # 4 of 6 on the cycle, 2 start-up
    assert claims.walk_cycle(walk).verdict == HOLDS
    # 2 of 6 on the cycle; the other 4 come after the gait onset (a tour at the end)
    walk = Toy([np.r_[loop([0, 1], 5), [2] * 5, [3] * 5, [4] * 5, [5] * 5]], onset=0)
    assert claims.walk_cycle(walk).verdict == FAILS


# --- claim 7: projection against the captured stride ----------------------------------------

class Played(Toy):
    """Claim 7's face: "frames" are numbers whose size is their error; ``shrink`` is what
    projection does to them."""

    def __init__(self, shrink):
        super().__init__([loop(range(4), 5)], data_period=20)
        self._shrink = shrink
        self.patch_variance_kept = 1.0

    def closest_allowable(self, B):
        return B * self._shrink, None

    def synthesize(self, project=True):
        return np.full((10, 2), 1.0)

    def poses(self, B):
        return B

    def bone_length_error(self, poses):
        return np.abs(poses).mean(axis=1)


@pytest.mark.parametrize("shrink, verdict", [(0.5, HOLDS), (0.97, FAILS), (1.2, FAILS)])
def test_claim_7_needs_a_reduction_of_five_percent(monkeypatch, shrink, verdict):
    from paper_lib.analysis.claims import measures

    monkeypatch.setattr(measures, "phase_matched_error", lambda model, *Bs: [float(np.abs(B).mean()) for B in Bs])
    assert claims.projection(Played(shrink)).verdict == verdict


def test_phase_matched_error_is_small_in_phase_and_large_half_a_stride_out(tmp_path):
    import bvh_fixtures as fx

    import paper_lib as pl

    fx.write(tmp_path / "gait.bvh", fx.Layout(fps=30), 150)
    model = pl.MotionModel(n_clusters=8).fit(pl.read_bvh(tmp_path / "gait.bvh"))
    played = model.synthesize(project=False)
    in_phase, out_of_phase = claims.phase_matched_error(model, played, np.roll(played, len(played) // 2, axis=0))
    assert 0 < in_phase < 0.5 * out_of_phase


def test_period_claims_are_not_testable_without_a_period():
    flat = Toy([loop(range(4), 5)], n_clusters=4)
    s = sweep(np.ones(39))
    for claim in (claims.period_at(flat, s, 9), claims.uneven_spacing(flat, s, 9), claims.period_multiples(flat, s, 9),
                  claims.projection(flat)):
        assert claim.verdict == NOT_TESTABLE
        assert "no period" in claim.figures["why not testable"]


# --- seeds ------------------------------------------------------------------------------------

def judgement(verdict):
    c = claims.Claim("2a", "-", "-", "-", verdict)
    return claims.Judgement({"paper_k": 25, "natural_k": 9}, {"v2": {"2a": {"paper_k": c, "natural_k": c}}}, None, ())


def test_a_verdict_that_differs_between_seeds_is_unstable():
    stable = claims.across_seeds([judgement(HOLDS)] * 3)
    assert stable["2a"]["paper_k"] == (HOLDS, [HOLDS] * 3)
    mixed = claims.across_seeds([judgement(HOLDS), judgement(PARTLY), judgement(HOLDS)])
    assert mixed["2a"]["natural_k"] == (UNSTABLE, [HOLDS, PARTLY, HOLDS])
    row = claims.summary([judgement(HOLDS), judgement(NOT_TESTABLE)])[0]
    assert row["verdicts"] == {"paper_k": UNSTABLE, "natural_k": UNSTABLE}
    assert (row["id"], row["number"], row["part"], row["headline"]) == ("2a", 2, "a", "paper_k")


def test_every_protocol_rule_names_a_headline_k_and_v2_amends_v1_in_the_open():
    for rules in (claims.PROTOCOL_V1, claims.PROTOCOL_V2):
        assert {r.headline for r in rules} <= {"paper_k", "natural_k"}
    assert [r.claim for r in claims.PROTOCOL_V1] == ["1a", "1b", "2a", "2b", "3", "4", "5a", "5b", "6", "7"]
    assert [r.claim for r in claims.PROTOCOL_V2] == ["1a", "1b", "2a", "2b", "3a", "3b", "4", "5a", "5b", "6a", "6b",
                                                      "7a", "7b"]
    assert claims.PROTOCOL is claims.PROTOCOL_V2
    for a in claims.AMENDMENTS:  # each change says what, from which sentence of the paper, and why
        assert a.v1 and a.v2 and a.sentence.startswith('"') and a.why


@pytest.mark.parametrize("verdicts, expected", [((True, True), HOLDS), ((True, False), PARTLY), ((False, False), FAILS)])
def test_verdict_from_conditions(verdicts, expected):
    from paper_lib.analysis.claims.judge_v1 import _verdict

    assert _verdict(*verdicts) == expected


# --- protocol v2 --------------------------------------------------------------------------------

from paper_lib.analysis.claims import judge_v2  # noqa: E402

K48 = np.arange(1, 49)


@pytest.mark.parametrize("costs, kind, verdict", [
    (K48 ** -1.0, "walk", FAILS),  # no elbow anywhere: the claim's premise fails
    (np.where(K48 <= 36, K48 ** -2.0, 36.0 ** -2.0 * (K48 / 36) ** -0.2), "walk", HOLDS),  # at 36: v1 could not see it
    (np.where(K48 <= 10, K48 ** -2.0, 10.0 ** -2.0 * (K48 / 10) ** -0.2), "walk", PARTLY),  # an elbow, elsewhere
])
def test_claim_1a_v2_scores_no_elbow_as_failing_and_sees_the_whole_band(costs, kind, verdict):
    c = judge_v2.natural_k_of(Toy([loop([0, 1], 3)], cost_curve=curve(costs)), kind)
    assert c.verdict == verdict
    if verdict == HOLDS:
        assert 36 in c.figures["elbows at k"] and c.figures["band measured"] == [24, 36]
        assert claims.natural_k_of(Toy([loop([0, 1], 3)], cost_curve=curve(costs)), kind).verdict == PARTLY  # v1: blind


def test_claims_3b_and_6b_are_not_testable_without_a_start_up():
    steady = Toy([loop(range(4), 5)], onset=0, data_period=20)
    for c in (judge_v2.startup_quickly(steady), judge_v2.startup_clusters(steady)):
        assert c.verdict == NOT_TESTABLE and "no start-up" in c.figures["why not testable"]
    walk = Toy([np.r_[[4] * 60, [5] * 60, loop(range(4), 5)]], onset=120, data_period=20)  # 1 s of start-up
    assert judge_v2.startup_quickly(walk).verdict == HOLDS
    assert judge_v2.startup_clusters(walk).verdict == HOLDS  # both off-cycle clusters are start-up
    assert judge_v2.settles(walk).verdict == HOLDS and judge_v2.cycle_share(walk).verdict == HOLDS  # 4 of 6: 67%


def test_claim_4_v2_is_the_period_at_k_alone():
    class AtK(Toy):
        settings = {}

        @property
        def space_(self):
            return type("Space", (), {"at": lambda space, k, **settings: self})()

    walk = AtK([loop(range(4), 5)], data_period=20)
    assert judge_v2.period_at(walk, sweep([0.5] * 7 + [1.02] * 31), 30).verdict == HOLDS  # not singled out: holds
    assert judge_v2.period_at(walk, sweep([0.5] * 7 + [1.02] * 31), 5).verdict == FAILS
    assert judge_v2.period_at(walk, sweep([1.02] * 38), 9).figures["passes each cluster once"]


def test_claim_5b_v2_is_not_testable_on_too_few_strides():
    short = Toy([loop(range(4), 5, repeats=1)], data_period=20)  # 20 frames: one period
    ratio = np.ones(39)
    ratio[20] = 2.1
    assert claims.period_multiples(short, sweep(ratio), 9).verdict == HOLDS  # v1 judges an impossible case
    c = judge_v2.period_multiples(short, sweep(ratio), 9)
    assert c.verdict == NOT_TESTABLE and "holds 1.00 of its periods" in c.figures["why not testable"]
    assert judge_v2.period_multiples(PERIODIC, sweep(ratio), 9).verdict == HOLDS  # 6 periods


class Interpolated(Toy):
    """Claim 7's face (v2): poses are numbers whose size is their bone-length error; key frames
    have error ``key``, the frames between them ``between``; projection scales by ``shrink``."""

    def __init__(self, key, between, shrink, outside=0.01):
        super().__init__([loop(range(4), 5)], data_period=20)
        self.key, self.between, self.shrink, self.outside = key, between, shrink, outside
        self.patch_variance_kept, self.n_modes_ = 1.0, 3
        self.patches_ = (type("Patch", (), {"eigenvalues": np.ones(3)})(),)
        self.reduced_ = np.array([[0.0], [1.0]])

    def cycle_dwell_times(self):
        return np.full(4, 5.0)

    def key_frames(self):
        return np.full((4, 1), self.key)

    def synthesize(self, project=True):
        B = np.full((20, 1), self.between)
        return B * self.shrink if project else B

    def closest_allowable(self, B):
        return B * self.shrink, None

    def distance_to_model(self, B):
        return np.full(len(B), self.outside)

    def poses(self, B):
        return B

    def bone_length_error(self, poses):
        return np.abs(poses).mean(axis=1)


@pytest.mark.parametrize("key, between, shrink, a, b", [
    (1.0, 1.2, 0.5, HOLDS, HOLDS),  # deforms, and projection halves it
    (1.0, 1.2, 0.99, HOLDS, FAILS),  # deforms, projection barely helps
    (1.0, 1.0, 0.5, PARTLY, NOT_TESTABLE),  # outside the model but no extra bone error: nothing for 7b to remove
])
def test_claim_7_v2_deformity_first_then_projection(monkeypatch, key, between, shrink, a, b):
    from paper_lib.analysis.claims import measures

    monkeypatch.setattr(measures, "phase_matched_error", lambda model, *Bs: [float(np.abs(B).mean()) for B in Bs])
    model = Interpolated(key, between, shrink)
    assert (judge_v2.deformity(model).verdict, judge_v2.projection(model).verdict) == (a, b)

"""Protocol v3's verdicts (paper_lib.analysis.claims.v3) on inputs whose verdict is known in
advance: each amended claim, its tests (value, threshold, margin), its thresholds moved, and
the perturbed verdicts and margins of the JSON summary."""
import numpy as np
import pytest

from paper_lib.analysis import claims
from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, PARTLY, UNSTABLE, measures, v2, v3
from paper_lib.analysis.claims.core import scaled

from claims_fixtures import K48, PERIODIC, Blended, Toy, curve, loop, sweep

ELBOW_AT_36 = np.where(K48 <= 36, K48 ** -2.0, 36.0 ** -2.0 * (K48 / 36) ** -0.2)
ELBOW_AT_10 = np.where(K48 <= 10, K48 ** -2.0, 10.0 ** -2.0 * (K48 / 10) ** -0.2)


def elbow(costs):
    return measures.elbow_strength(curve(costs))


def test_claim_1b_v3_compares_the_elbows_and_is_not_testable_without_them():
    c = v3.walk_needs_more({"w": elbow(ELBOW_AT_36)}, {"r": elbow(ELBOW_AT_10)})
    assert c.verdict == HOLDS and c.figures == {"walks": {"w": 36}, "runs": {"r": 10}}
    assert v3.walk_needs_more({"w": elbow(ELBOW_AT_10)}, {"r": elbow(ELBOW_AT_36)}).verdict == FAILS
    power = elbow(K48 ** -1.0)  # no elbow: the natural k would be the rule's tolerance
    c = v3.walk_needs_more({"w": power}, {"r": elbow(ELBOW_AT_10)})
    assert c.verdict == NOT_TESTABLE and "no walk shows an elbow" in c.found
    assert v3.walk_needs_more({"w": elbow(ELBOW_AT_36)}, {"r": power, "r2": None}).verdict == NOT_TESTABLE


def test_stride_coverage_counts_the_phase_bins_a_set_of_clusters_holds():
    model = Toy([loop(range(4), 5)], data_period=20)  # clusters 0-3 hold a quarter of each stride each
    assert measures.stride_coverage(model, (0, 1, 2, 3)) == 1.0
    assert measures.stride_coverage(model, (0, 1)) == 0.5
    assert measures.stride_coverage(model, (0,), bins=4) == 0.25
    two = Toy([loop(range(4), 5), loop(range(4), 4)], data_period=18, periods=[20, 16])  # each take's own period
    assert measures.stride_coverage(two, (0, 1)) == 0.5


def test_a_phase_bin_is_covered_by_most_of_its_frames_not_by_one():
    # a stride of 20 frames in 10 bins of two; cluster 0 holds frames 0-10, so bin 5 holds one
    # frame of 0 and one of 1: half, not most
    labels = np.tile(np.r_[[0] * 11, [1] * 9], 4)
    model = Toy([labels], data_period=20)
    assert measures.stride_coverage(model, (0,), bins=10) == 0.5
    assert measures.stride_coverage(model, (0,), bins=10, bin_share=0.0) == pytest.approx(0.6)  # any frame: 6 bins
    assert measures.stride_coverage(model, (1,), bins=10, bin_share=0.0) == pytest.approx(0.5)


def test_claim_3a_v3_judges_the_cycle_by_the_stride_it_covers():
    c = v3.settles(PERIODIC)
    assert c.verdict == HOLDS and c.figures["cycles"][0]["stride coverage"] == 1.0
    assert c.nearest.measure.startswith("stride covered")  # "every start" has no tolerance: it is no margin
    assert (c.nearest.value, c.nearest.threshold, c.nearest.margin) == (1.0, 0.8, pytest.approx(0.2))
    assert v3.settles(PERIODIC, coverage=1.01).verdict == FAILS  # a threshold moved: the same measure, judged again


def startup_walk(cycle_states, dwell=5, startup=(60, 60)):
    """A start-up in clusters 10 and 11 (held ``startup`` frames each; gait onset after them),
    then steady gait round ``cycle_states`` clusters held ``dwell`` frames each."""
    lead = np.repeat([10, 11], startup)
    return Toy([np.r_[lead, loop(range(cycle_states), dwell)]], n_clusters=12, onset=len(lead),
               data_period=dwell * cycle_states)


@pytest.mark.parametrize("dwell, startup, b, slowest", [
    (5, (60, 60), FAILS, 6.0),  # 120 frames of start-up against a stride of 20: six strides
    (30, (30, 30), HOLDS, 0.5),  # 60 frames against a stride of 120
    (30, (30, 100), PARTLY, 130 / 120),  # from 11 within a stride (100 frames); from 10 not (130)
])
def test_claim_3b_v3_counts_the_strides_played_before_a_stride_cycle(dwell, startup, b, slowest):
    c = v3.startup_quickly(startup_walk(4, dwell, startup))
    assert c.verdict == b and c.figures["start-up clusters"] == [10, 11]
    assert c.tests[0].value == pytest.approx(slowest, rel=1e-6)
    assert c.figures["transitions before it"] == {10: 2, 11: 1}  # v2 counted these: 3 or fewer held


def test_claim_3b_v3_needs_a_start_up():
    c = v3.startup_quickly(PERIODIC)
    assert c.verdict == NOT_TESTABLE and "start-up" in c.found


def test_claim_4_v3_judges_the_period_at_k_with_half_as_many_clusters_beside_it():
    ratio = np.ones(89)  # k = 2..90
    c = v3.period_at(PERIODIC, sweep(ratio), 30)
    assert c.verdict == HOLDS and c.figures["within at both"]
    ratio[13] = 0.6  # k = 15: a period too short at half as many clusters does not decide the verdict
    c = v3.period_at(PERIODIC, sweep(ratio), 30)
    assert c.verdict == HOLDS and not c.figures["within at both"] and len(c.tests) == 1
    ratio[13] = np.nan  # no cycle at k = 15
    c = v3.period_at(PERIODIC, sweep(ratio), 30)
    assert c.verdict == HOLDS and c.figures["period error at k = 15 (diagnostic)"] is None
    ratio[28] = 1.2  # k = 30
    c = v3.period_at(PERIODIC, sweep(ratio), 30)
    assert c.verdict == FAILS and c.tests[0].value == pytest.approx(0.2)
    assert v3.period_at(PERIODIC, sweep(ratio), 30, tolerance=0.25).verdict == HOLDS
    two_speeds = Toy([loop(range(4), 5), loop(range(4), 4)], data_period=18, periods=[20, 16])
    c = v3.period_at(two_speeds, sweep(np.ones(89)), 30)
    assert c.verdict == NOT_TESTABLE and "20, 16 frames" in c.found and "fixed speed" in c.found
    close = Toy([loop(range(4), 5), loop(range(4), 5)], data_period=20, periods=[20, 19])  # 5% apart: one speed
    assert v3.period_at(close, sweep(np.ones(89)), 30).verdict == HOLDS


def test_claim_5b_v3_reads_the_sweep_to_three_times_k():
    ratio = np.ones(89)
    ratio[70] = 2.05  # k = 72, in (60, 90]
    c = v3.period_multiples(PERIODIC, sweep(ratio), 30)
    assert c.verdict == HOLDS and c.tests[0].value == pytest.approx(0.025)
    assert v3.period_multiples(PERIODIC, sweep(ratio), 30, multiple_tolerance=0.02).verdict == FAILS
    assert v3.period_multiples(PERIODIC, sweep(ratio).upto(60), 30).verdict == NOT_TESTABLE  # nothing above 2k
    assert v2.period_multiples(PERIODIC, sweep(ratio).upto(40), 30).verdict == NOT_TESTABLE  # v2's sweep ends at 40


def test_the_sweep_ends_at_three_times_k_where_the_frames_allow():
    class Frames:
        n_frames_ = 580

    assert measures.sweep_end(Frames(), 30) == 90 and measures.sweep_end(Frames(), 30, 0.8) == 72
    Frames.n_frames_ = 136  # a run of 136 frames: one cluster per two frames at most
    assert measures.sweep_end(Frames(), 25) == 68


def test_claim_6_v3_needs_a_start_up_and_some_start_up_clusters():
    steady = Toy([loop(range(4), 5)], data_period=20)
    assert v3.cycle_share(steady).verdict == NOT_TESTABLE  # the paper explains its 19 of 30 by the start-up
    assert v2.cycle_share(steady).verdict == FAILS  # v2 judged it: 4 of 4 on the cycle
    walk = startup_walk(4)
    assert v3.cycle_share(walk).verdict == FAILS  # 4 of 12 clusters: 33%
    assert v3.cycle_share(walk, share=(0.3, 0.45)).verdict == HOLDS
    assert v3.cycle_share(walk, share=scaled((0.5, 0.75), 1.2)).verdict == FAILS  # the band widened by 20%: 47.5-77.5%
    c = v3.startup_clusters(walk)  # every start-up frame off the cycle, no steady one
    assert c.verdict == HOLDS and np.isinf(c.tests[0].value) and c.figures["start-up"] == [10, 11]
    assert v2.startup_clusters(walk).verdict == PARTLY  # v2: whether most off-cycle clusters are start-up ones
    on_cycle = Toy([np.r_[[0] * 60, [1] * 60, loop(range(4), 5)]], n_clusters=12, onset=120, data_period=20)
    c = v3.startup_clusters(on_cycle)  # the start-up is played on the cycle's own clusters
    assert c.verdict == FAILS and c.tests[0].value == 0.0


@pytest.mark.parametrize("error, a", [
    (lambda v: v, FAILS),  # an error linear in the coordinates: a straight line adds none
    (np.sqrt, HOLDS),  # concave: a frame between key frames deforms more than the blend of theirs
    (np.square, FAILS),  # convex: less
])
def test_claim_7a_v3_compares_each_frame_with_the_blend_of_its_key_frames(error, a):
    model = Blended([1.0, 9.0], 10, error)
    c = v3.deformity(model)
    assert c.verdict == a
    d = measures.blended_deformity(model)
    assert d.key == pytest.approx(np.mean(error(np.array([1.0, 9.0]))))
    if error is np.sqrt:  # half way between 1 and 9: sqrt(5) against (1 + 3) / 2
        assert d.ratio > np.sqrt(5) / 2 * 0.9 and c.tests[0].threshold == pytest.approx(0.05)


def test_the_blend_weighs_each_frame_by_its_position_not_by_dwell():
    # key frames 1 (held long), 9 and 9 (short): most frames lie between 1 and 9, so v2's plain
    # mean of the key frames (6.33) is not what they are a blend of, though a linear error adds none
    model = Blended([1.0, 9.0, 9.0], 10, lambda v: v)
    model.cycle_dwell_times = lambda: np.array([16.0, 2.0, 2.0])
    d = measures.blended_deformity(model)
    assert d.ratio == pytest.approx(1.0)  # every frame equals its blend
    assert d.key == pytest.approx(19 / 3) and d.interpolated / d.key < 0.9  # v2's comparison: "less deformed"


@pytest.mark.parametrize("shrink, b", [(0.5, HOLDS), (0.99, FAILS)])
def test_claim_7b_v3_is_measured_on_its_own(monkeypatch, shrink, b):
    monkeypatch.setattr(measures, "phase_matched_error", lambda model, *Bs: [float(np.abs(B).mean()) for B in Bs])
    model = Blended([1.0, 9.0], 10, lambda v: np.abs(v), shrink)
    assert v3.deformity(model).verdict == FAILS  # no deformity added: v2 would not have judged 7b
    assert v3.projection(model).verdict == b


def test_a_threshold_moved_by_20_percent_flips_a_verdict_within_20_percent_of_it():
    walk = Toy([loop(range(4), 3)])  # p_ii = 2/3: 33% above 0.5
    judge = claims.verdict_of("2a", "v3").judge
    base = judge(walk)
    assert base.verdict == HOLDS and base.nearest.relative == pytest.approx(1 / 3)
    assert judge(walk, dominant=scaled(0.5, 1.2)).verdict == HOLDS  # 0.6: still below 2/3
    assert judge(walk, dominant=0.7).verdict == FAILS


def _judgement(verdict, perturbed, tests=()):
    c = claims.Claim("2a", "-", "-", "-", verdict, {}, tests)
    return claims.Judgement({"paper_k": 30}, {"v3": {"2a": {"paper_k": c}}}, None, (),
                            perturbed={"v3": {"2a": {"paper_k": perturbed}}})


def test_a_verdict_any_perturbation_changes_is_not_robust():
    t = (claims.Test("min p_ii", 0.55, ">", 0.5),)
    steady = [_judgement(HOLDS, {"dominant x0.8": HOLDS, "dominant x1.2": HOLDS}, t)] * 2
    alt = [_judgement(HOLDS, {})] * 2
    flip = [_judgement(HOLDS, {})] + [_judgement(PARTLY, {})]
    perturbed = claims.perturbed_verdicts(steady, alt, flip, "v3")
    assert perturbed["2a"]["paper_k"] == {"dominant x0.8": HOLDS, "dominant x1.2": HOLDS, claims.SEEDS_LABEL: HOLDS,
                                          claims.FPS_LABEL: UNSTABLE}
    row = claims.summary(steady, "v3", perturbed)[0]
    assert row["robust"] == {"paper_k": False} and row["verdicts"] == {"paper_k": HOLDS}
    assert row["margin"]["paper_k"]["relative margin"] == pytest.approx(0.1)
    row = claims.summary(steady, "v3", claims.perturbed_verdicts(steady, alt, alt, "v3"))[0]
    assert row["robust"] == {"paper_k": True}


def test_only_a_version_with_robustness_states_margins():
    c = claims.Claim("2a", "-", "-", "-", HOLDS)
    jd = claims.Judgement({"paper_k": 30}, {"v2": {"2a": {"paper_k": c}}}, None, ())
    assert "margin" not in claims.summary([jd], "v2")[0]

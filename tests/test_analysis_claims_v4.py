"""Protocol v4 (paper_lib.analysis.claims.v4): its texts, each changed verdict on stand-ins of
known verdict, and its conclusion rule (a seed split, fragility under several perturbations,
measures that disagree, a claim of risk, the runs tallied moved) on judgements made up with
known answers."""
import numpy as np
import pytest

from paper_lib.analysis import claims, verdicts
from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, PARTLY, v4
from paper_lib.analysis.claims.protocol import NOT_TESTABLE_HERE
from paper_lib.analysis.claims import measures as m
from paper_lib.analysis.claims.protocol import DOES_NOT_REPRODUCE, PARTLY_REPRODUCES, REPRODUCES, UNSTABLE

from claims_fixtures import Bones, Toy, curve, loop, sweep

K48 = np.arange(1, 49)
POWER_LAW = K48 ** -1.0  # no preferred scale: E = 1 everywhere, its knee the fitted power law's own


def elbow_at(k):
    """A cost curve falling 2% of cost(1) per cluster to k, then 0.1%."""
    return np.where(K48 <= k, 1 - 0.02 * (K48 - 1), 1 - 0.02 * (k - 1) - 0.001 * (K48 - k))


ELBOW_AT_30 = elbow_at(30)


# --- the texts ------------------------------------------------------------------------------------

def test_v4_amends_v3_in_the_open_and_answers_every_point_and_objection():
    assert [r.claim for r in v4.PROTOCOL_V4] == [r.claim for r in claims.PROTOCOL_V3]
    changed = {c for a in v4.AMENDMENTS_V4 for c in a.claims}
    for old, new in zip(claims.PROTOCOL_V3, v4.PROTOCOL_V4):
        assert old == new or new.claim in changed, new.claim
    for a in v4.AMENDMENTS_V4:
        assert a.claims and a.was and a.now and a.sentence and a.why
    points = [p for p, *_ in v4.RESPONSE_V4]
    assert points == list(range(1, 10)) + [f"O{i}" for i in range(1, len(claims.protocol.OBJECTIONS["v3"]) + 1)]
    named = {f"A{i}" for i in range(1, len(v4.AMENDMENTS_V4) + 1)}
    assert {a for *_, amendments in v4.RESPONSE_V4 for a in amendments} == named  # every amendment answers a point
    for _, found, answer, _ in v4.RESPONSE_V4:
        assert found and answer.split(":")[0] in ("accepted", "accepted, as reporting", "rejected", "answered")
    texts = [v4.FIXED_V4, v4.CONCLUSION_RULE_V4, *map(str, v4.PROTOCOL_V4), *map(str, v4.AMENDMENTS_V4),
             *map(str, v4.RESPONSE_V4)]
    assert not [t for t in texts if "session" in t.lower()]
    assert claims.protocol.CONCLUDING["v4"].seeds == 4 and claims.WRITTEN["v4"] is v4.PROTOCOL_V4


# --- 1a: two measures against a power law --------------------------------------------------------

class Curved(Toy):
    def __init__(self, costs):
        super().__init__([loop(range(4), 5)], data_period=20, cost_curve=curve(costs))


def test_1a_a_power_law_shows_no_natural_number_by_either_measure():
    got = v4.natural_number(Curved(POWER_LAW), "walk")
    assert got.verdict == FAILS and dict(got.by_measure) == {v4.ELBOW: FAILS, v4.KNEE: FAILS}
    assert got.figures["kneedle knee"] == got.figures["power law's knee"]  # the knee any power law has
    assert got.figures["power law's slope"] == pytest.approx(-1.0)


def test_1a_an_elbow_at_the_papers_k_shows_by_both_measures_and_elsewhere_partly():
    walk = v4.natural_number(Curved(ELBOW_AT_30), "walk")
    assert dict(walk.by_measure) == {v4.ELBOW: HOLDS, v4.KNEE: HOLDS} and walk.figures["kneedle knee"] == 30
    assert dict(v4.natural_number(Curved(ELBOW_AT_30), "run").by_measure) == {v4.ELBOW: HOLDS, v4.KNEE: HOLDS}
    elsewhere = v4.natural_number(Curved(elbow_at(36)), "run")  # 36 is more than 20% above the run's 25
    assert dict(elsewhere.by_measure) == {v4.ELBOW: PARTLY, v4.KNEE: PARTLY}


def test_kneedle_is_the_kneed_librarys():
    from kneed import KneeLocator

    assert m.kneedle(K48, ELBOW_AT_30) == KneeLocator(K48, ELBOW_AT_30, curve="convex", direction="decreasing").knee


# --- 1b: one common tolerance -----------------------------------------------------------------------

def gains(steps):
    """A cost curve over k = 1..48 from (last k, gain per cluster up to it) steps, then flat."""
    costs, k = [1.0], 1
    for last, gain in steps:
        while k < last:
            costs.append(costs[-1] - gain)
            k += 1
    return curve(np.r_[costs, np.full(48 - len(costs), costs[-1])])


def test_1b_compares_walks_and_runs_at_each_common_tolerance():
    # the walk gains 2% per cluster to k = 11, then 0.5% to 31; the run 2% to 16, then nothing:
    # at 1% the walk's k is 11 and the run's 16; at 0.1% the walk's 31
    walk, run = gains([(11, 0.02), (31, 0.005)]), gains([(16, 0.02)])
    assert [m.natural_k_at(walk, t) for t in v4.COMMON_TOLERANCES] == [11, 31]
    assert [m.natural_k_at(run, t) for t in v4.COMMON_TOLERANCES] == [16, 16]
    got = v4.walk_needs_more({"w": walk}, {"r": run})
    assert got.verdict == FAILS  # the first tolerance's
    assert dict(got.by_measure) == {"gain rule at 1%": FAILS, "gain rule at 0.1%": HOLDS,
                                    v4.STRONGEST_ELBOW: HOLDS}  # the curves' bends are elbows, the walk's at 31
    two = v4.walk_needs_more({"w": walk, "w2": gains([(31, 0.02)])}, {"r": run})  # walks 11 and 31 against 16
    assert two.verdict == PARTLY and two.tests[1].value == pytest.approx(5.0)  # the walks' mean 21 is above
    even = v4.walk_needs_more({"w": walk, "w2": gains([(21, 0.02)])}, {"r": run})  # a mean of 16: not above 16
    assert even.verdict == FAILS


def test_1b_without_a_run_is_not_testable():
    assert v4.walk_needs_more({"w": gains([(11, 0.02)])}, {"r": None}).verdict == NOT_TESTABLE


# --- 4: the k from which the period holds ------------------------------------------------------------

def test_4_reports_the_k_from_which_the_period_stays_within():
    model = Toy([loop(range(4), 5)], data_period=20)
    s = sweep([1.5, 1.3, 1.05, 1.0, 1.02, 0.98, 1.0])  # k = 2..8, within 10% from k = 4 on
    got = v4.period_at(model, s, 6)
    assert got.verdict == HOLDS and got.figures["within from k"] == 4 and "from k = 4 to 8" in got.ours
    assert v4.period_at(model, sweep([1.0, 1.0, 1.5]), 3).figures["within from k"] is None


# --- 7a and 7b: a one-bone body with exact geometry -------------------------------------------------

W = np.array([0.2, 0.4, 0.6, 0.8] * 2)  # the weights of the 8 frames between the two key frames


def test_7a_shortening_is_the_triangle_inequalitys_and_slight_against_the_pdms_own_bending():
    theta = 0.2  # key frames 0.2 rad apart, the captured frames' bones 1.1 and 0.9 long (bending 0.1)
    model = Bones([1.1, 0, 0], [0.9 * np.cos(theta), 0.9 * np.sin(theta), 0])
    s = m.shortening(model)
    lengths = np.hypot((1 - W) * 1.1 + W * 0.9 * np.cos(theta), W * 0.9 * np.sin(theta))
    lengths = np.r_[lengths[:4], np.hypot((1 - W[4:]) * 0.9 * np.cos(theta) + W[4:] * 1.1,
                                          (1 - W[4:]) * 0.9 * np.sin(theta))]
    blend = np.r_[(1 - W[:4]) * 1.1 + W[:4] * 0.9, (1 - W[4:]) * 0.9 + W[4:] * 1.1]
    assert s.shortening("key") == pytest.approx(np.mean(blend - lengths)) and s.shortening("key") > 0
    assert s.pdm_error == pytest.approx(0.1)
    got = v4.deformity(model)
    assert got.verdict == HOLDS and dict(got.by_measure) == {v4.AGAINST_KEY: HOLDS, v4.AGAINST_CAPTURED: HOLDS}
    far = v4.deformity(Bones([1.1, 0, 0], [0, 0.9, 0]))  # key frames at right angles: ~0.29 shortening
    assert far.verdict == PARTLY  # deformities, not slight


def test_7a_against_captured_frames_longer_than_the_key_frames_can_find_no_deformity():
    # the key frames' bones are 1.5 long, but their clusters' captured frames are 0.5 and 0.5:
    # interpolated bones are longer than what the key frames stand for
    model = Bones([1.5, 0, 0], [1.5 * np.cos(0.2), 1.5 * np.sin(0.2), 0], captured=[[0.5, 0, 0], [0.5, 0, 0]])
    got = v4.deformity(model)
    assert dict(got.by_measure)[v4.AGAINST_CAPTURED] == FAILS and got.verdict != FAILS


def _to_length(target):
    """A projection that sets each frame's bone to ``target`` (one length per frame, in order)."""
    return lambda B: B / np.linalg.norm(B, axis=1)[:, None] * np.asarray(target)[:, None]


def test_7b_two_tests_the_signed_cut_and_the_scatter():
    key = ([1.0, 0, 0], [np.cos(0.6), np.sin(0.6), 0])  # unit bones: the blend is 1 everywhere
    both = v4.projection(Bones(*key, project=_to_length(np.ones(8))))  # back to length 1: both cut
    assert both.verdict == HOLDS and both.tests[0].value == pytest.approx(1.0)
    spread = np.ones(8) + np.array([0.3, -0.3] * 4)  # the mean length right, each bone 0.3 off
    one = v4.projection(Bones(*key, project=_to_length(spread)))
    assert one.verdict == PARTLY and one.tests[0].passes and not one.tests[1].passes
    none = v4.projection(Bones(*key))  # projection leaves the frames: neither cut
    assert none.verdict == FAILS and none.tests[0].value == pytest.approx(0.0)


# --- the conclusion rule ---------------------------------------------------------------------------

SEEDS5 = (0, 1, 2, 3, 4)


def v4_judgement(verdict=None, perturbed=None, strides=2.0, by_measure=None, pii=0.9):
    """Every per-model claim of v4 judged at both k (holds unless ``verdict`` says otherwise),
    with ``perturbed`` ({claim: {perturbation: verdict}}) at the paper's k and ``by_measure``
    ({claim: ((measure, verdict), ...)})."""
    verdict, by_measure = verdict or {}, by_measure or {}
    judged = {c: {n: claims.Claim(c, "-", "-", "-", verdict.get(c, HOLDS), {"within from k": 12}, (),
                                  by_measure.get(c, ())) for n in verdicts.K_NAMES} for c in claims.per_model("v4")}
    flat = curve(np.linspace(1, 0.5, 48))
    values = {"v4": {"1b": {n: flat for n in verdicts.K_NAMES}, "2b": {n: pii for n in verdicts.K_NAMES}}}
    moved = {c: {n: dict((perturbed or {}).get(c, {})) if n == "paper_k" else {} for n in verdicts.K_NAMES}
             for c in claims.per_model("v4")}
    return claims.Judgement({"paper_k": 30, "natural_k": 9}, {"v4": judged}, None, (), values=values, perturbed={"v4": moved},
                            strides=strides)


def v4_matrix(judged, kinds, members=None):
    members = members or {s: (s,) for s in judged}
    stable = {"v4": {s: claims.across_seeds(j, "v4") for s, j in judged.items()}}
    refits = {s: (j, j) for s, j in judged.items()}
    perturbed = {"v4": {s: claims.perturbed_verdicts(judged[s], *refits[s], "v4") for s in judged}}
    return verdicts.Matrix(tuple(judged), members, kinds, SEEDS5, judged, stable, {"v4": refits}, perturbed)


def conclusions(judged, kinds, members=None):
    return {c.claim: c for c in v4_matrix(judged, kinds, members).conclusions("v4")}


def test_a_three_to_two_split_of_the_seeds_is_unstable_under_v4():
    split = [v4_judgement()] * 3 + [v4_judgement({"2a": FAILS})] * 2  # 3 seeds reproduce, 2 do not
    got = conclusions({"w": split, "v": [v4_judgement()] * 5}, {"w": "walk", "v": "walk"})
    assert got["2a"].per_seed == (REPRODUCES,) * 3 + (PARTLY_REPRODUCES,) * 2
    assert (got["2a"].label, got["2a"].agreeing) == (UNSTABLE, 3)
    four = [v4_judgement()] * 4 + [v4_judgement({"2a": FAILS})]
    assert conclusions({"w": four, "v": [v4_judgement()] * 5}, {"w": "walk", "v": "walk"})["2a"].label == REPRODUCES


def test_two_perturbations_that_change_a_conclusion_make_it_read_fragile():
    two = {"4": {"tolerance x0.8": FAILS, "tolerance x1.2": HOLDS, "speed_tolerance x0.8": FAILS}}
    one = {"4": {"tolerance x0.8": FAILS, "tolerance x1.2": HOLDS, "speed_tolerance x0.8": HOLDS}}
    got = conclusions({"w": [v4_judgement(perturbed=two)] * 5}, {"w": "walk"})["4"]
    assert (got.label, got.stated) == (v4.FRAGILE_CONCLUSION, REPRODUCES)
    assert set(got.changed_by) == {"tolerance x0.8", "speed_tolerance x0.8"}
    kept = conclusions({"w": [v4_judgement(perturbed=one)] * 5}, {"w": "walk"})["4"]
    assert (kept.label, kept.changed_by, kept.robust) == (REPRODUCES, ("tolerance x0.8",), False)


def test_measures_that_disagree_read_depends_on_the_measure():
    split = {"7a": ((v4.AGAINST_KEY, HOLDS), (v4.AGAINST_CAPTURED, FAILS))}
    got = conclusions({"w": [v4_judgement(by_measure=split)] * 5}, {"w": "walk"})["7a"]
    assert got.label == v4.DEPENDS_ON_MEASURE and got.stated == REPRODUCES
    assert got.by_measure == {v4.AGAINST_KEY: REPRODUCES, v4.AGAINST_CAPTURED: DOES_NOT_REPRODUCE}
    agree = {"7a": ((v4.AGAINST_KEY, HOLDS), (v4.AGAINST_CAPTURED, HOLDS))}
    assert conclusions({"w": [v4_judgement(by_measure=agree)] * 5}, {"w": "walk"})["7a"].label == REPRODUCES
    untested = {"7a": ((v4.AGAINST_KEY, HOLDS), (v4.AGAINST_CAPTURED, NOT_TESTABLE))}  # left out
    assert conclusions({"w": [v4_judgement(by_measure=untested)] * 5}, {"w": "walk"})["7a"].label == REPRODUCES


def test_a_claim_of_risk_reads_observed_or_not_observed():
    got = conclusions({"w": [v4_judgement({"5b": FAILS})] * 5}, {"w": "walk"})
    assert got["5b"].label == DOES_NOT_REPRODUCE and got["5b"].reads == "not observed"
    assert got["5a"].reads == got["5a"].label  # no words of its own
    assert got["4"].reported == {"w": (12, HOLDS, 30)}  # claim 4 reports the k from which it holds


def test_the_runs_tallied_are_perturbed_as_a_threshold():
    # the run "long" holds 1.9 strides, just above RUN_STRIDES (1.8): x1.2 (2.16) leaves it out,
    # and without it 2a holds on 2 of 2 models instead of 2 of 3
    judged = {"w": [v4_judgement()] * 5, "r": [v4_judgement(strides=3.0)] * 5,
              "long": [v4_judgement({"2a": FAILS, "6a": NOT_TESTABLE}, strides=1.9)] * 5}
    kinds = {"w": "walk", "r": "run", "long": "run"}
    m4 = v4_matrix(judged, kinds)
    assert m4.headline_sets("v4") == ("w", "r", "long")
    assert m4.headline_sets("v4", claims.protocol.RUN_STRIDES * 1.2) == ("w", "r")
    got = {c.claim: c for c in m4.conclusions("v4")}
    assert got["2a"].label == REPRODUCES and got["2a"].changed_by == ()  # 2 of 3 and 2 of 2: both reproduce
    # now r fails: 2 of 3 (w, long) reproduce; x1.2 leaves long out (1 of 2: partly), x0.8 takes r2
    # in (1.5 strides, failing: 2 of 4, partly): two perturbations change it, so it reads fragile
    judged["r"] = [v4_judgement({"2a": FAILS}, strides=3.0)] * 5
    judged["long"] = [v4_judgement(strides=1.9)] * 5
    judged["r2"] = [v4_judgement({"2a": FAILS}, strides=1.5)] * 5
    kinds["r2"] = "run"
    got = {c.claim: c for c in v4_matrix(judged, kinds).conclusions("v4")}["2a"]
    assert (got.label, got.stated) == (v4.FRAGILE_CONCLUSION, REPRODUCES)
    assert got.changed_by == (f"{v4.RUN_STRIDES_LABEL} x0.8", f"{v4.RUN_STRIDES_LABEL} x1.2")

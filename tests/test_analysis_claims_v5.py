"""Protocol v5 (paper_lib.analysis.claims.v5): its texts, its changed verdicts (7a at the mean and
at the 95th percentile, 7b on the whole deformity, 1b at six common tolerances) on stand-ins of
known verdict, and its conclusion rule (a seed split reads unstable, with what it spans; each
measure with the models it rests on) on judgements made up with known answers."""
import numpy as np
import pytest

from paper_lib.analysis import claims, verdicts
from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, PARTLY, v4, v5
from paper_lib.analysis.claims.protocol import DOES_NOT_REPRODUCE, PARTLY_REPRODUCES, REPRODUCES, UNSTABLE

from claims_fixtures import Bones, curve
from test_analysis_claims_v4 import gains


def test_v5_amends_v4_in_the_open_and_answers_every_objection_to_v4():
    assert [r.claim for r in v5.PROTOCOL_V5] == [r.claim for r in v4.PROTOCOL_V4]
    changed = {c for a in v5.AMENDMENTS_V5 for c in a.claims}
    for old, new in zip(v4.PROTOCOL_V4, v5.PROTOCOL_V5):
        assert old == new or new.claim in changed, new.claim
    assert [p for p, *_ in v5.RESPONSE_V5] == [f"O{i}" for i in range(1, len(claims.protocol.OBJECTIONS["v4"]) + 1)]
    named = {f"A{i}" for i in range(1, len(v5.AMENDMENTS_V5) + 1)}
    assert {a for *_, amendments in v5.RESPONSE_V5 for a in amendments} == named
    texts = [v5.FIXED_V5, v5.CONCLUSION_RULE_V5, *map(str, v5.PROTOCOL_V5), *map(str, v5.AMENDMENTS_V5)]
    assert not [t for t in texts if "session" in t.lower()]
    assert claims.protocol.CONCLUDING["v5"].unstable_first and not claims.protocol.CONCLUDING["v4"].unstable_first


def test_7a_slight_on_the_mean_and_at_the_95th_percentile():
    # key frames 0.2 rad apart, the captured frames' bones 1.1 and 0.9 long: the PDM's bending is
    # 0.1 at every frame and bone (so at its 95th percentile too), the shortening below it everywhere
    near = v5.deformity(Bones([1.1, 0, 0], [0.9 * np.cos(0.2), 0.9 * np.sin(0.2), 0]))
    assert dict(near.by_measure) == {v5.MEAN: HOLDS, v5.PEAK: HOLDS}
    assert near.figures[f"PDM's own bending, {v5.PEAK}"] == pytest.approx(0.1)
    far = v5.deformity(Bones([1.1, 0, 0], [0, 0.9, 0]))  # at right angles: shortening up to ~0.29
    assert dict(far.by_measure) == {v5.MEAN: PARTLY, v5.PEAK: PARTLY}
    # unit key frames 1 rad apart, the captured frames bent by 0.1 everywhere: the shortening is
    # 0.076 at w = 0.2, 0.8 and 0.117 at w = 0.4, 0.6, so its mean (0.097) is slight, its 95th
    # percentile (0.117) is not
    mixed = v5.deformity(Bones([1.0, 0, 0], [np.cos(1.0), np.sin(1.0), 0], captured=[[1.1, 0, 0], [0, 0.9, 0]]))
    assert dict(mixed.by_measure) == {v5.MEAN: HOLDS, v5.PEAK: PARTLY}
    assert mixed.figures[f"shortening, {v5.PEAK}"] == pytest.approx(1 - np.sqrt(0.52 + 0.48 * np.cos(1.0)), abs=1e-6)


def _to_length(target):
    return lambda B: B / np.linalg.norm(B, axis=1)[:, None] * np.asarray(target)[:, None]


def test_7b_judges_the_whole_deformity_each_bone_either_way():
    key = ([1.0, 0, 0], [np.cos(0.6), np.sin(0.6), 0])  # unit bones: the blend and the skeleton are 1 everywhere
    back = v5.projection(Bones(*key, project=_to_length(np.ones(8))))
    assert back.verdict == HOLDS and dict(back.by_measure) == {v5.FROM_BLEND: HOLDS, v5.FROM_SKELETON: HOLDS}
    spread = v5.projection(Bones(*key, project=_to_length(np.ones(8) + np.array([0.3, -0.3] * 4))))
    assert dict(spread.by_measure) == {v5.FROM_BLEND: FAILS, v5.FROM_SKELETON: FAILS}  # the mean right, bones off
    # key frames of lengths 1.2 and 0.8: projecting every frame to length 1 brings it to the skeleton
    # but away from the blend of the key frames' lengths
    apart = v5.projection(Bones([1.2, 0, 0], [0.8 * np.cos(0.6), 0.8 * np.sin(0.6), 0], project=_to_length(np.ones(8))))
    assert dict(apart.by_measure) == {v5.FROM_BLEND: FAILS, v5.FROM_SKELETON: HOLDS}


def test_1b_at_six_common_tolerances():
    walk, run = gains([(11, 0.02), (31, 0.005)]), gains([(16, 0.02)])
    got = dict(v5.walk_needs_more({"w": walk}, {"r": run}).by_measure)
    # the walk's k: 11 at 1% and 2% (2% gains are >= 2%), 31 at 0.5% and below; the run's 16 throughout
    assert [got[v5.tolerance_name(t)] for t in v5.COMMON_TOLERANCES_V5] == [FAILS, FAILS, HOLDS, HOLDS, HOLDS, HOLDS]
    assert v5.tolerance_name(0.001) == v4.tolerance_name(0.001) and v5.tolerance_name(0.0005) == "gain rule at 0.05%"


def v5_judgement(verdict=None, perturbed=None, by_measure=None):
    verdict, by_measure = verdict or {}, by_measure or {}
    judged = {c: {n: claims.Claim(c, "-", "-", "-", verdict.get(c, HOLDS), {}, (), by_measure.get(c, ()))
                  for n in verdicts.K_NAMES} for c in claims.per_model("v5")}
    flat = curve(np.linspace(1, 0.5, 48))
    values = {"v5": {"1b": {n: flat for n in verdicts.K_NAMES}, "2b": {n: 0.9 for n in verdicts.K_NAMES}}}
    moved = {c: {n: dict((perturbed or {}).get(c, {})) if n == "paper_k" else {} for n in verdicts.K_NAMES}
             for c in claims.per_model("v5")}
    return claims.Judgement({"paper_k": 30, "natural_k": 9}, {"v5": judged}, None, (), values=values, perturbed={"v5": moved},
                            strides=2.0)


def v5_conclusions(judged, kinds):
    stable = {"v5": {s: claims.across_seeds(j, "v5") for s, j in judged.items()}}
    refits = {s: (j, j) for s, j in judged.items()}
    perturbed = {"v5": {s: claims.perturbed_verdicts(judged[s], *refits[s], "v5") for s in judged}}
    m = verdicts.Matrix(tuple(judged), {s: (s,) for s in judged}, kinds, (0, 1, 2, 3, 4), judged, stable,
                        {"v5": refits}, perturbed)
    return {c.claim: c for c in m.conclusions("v5")}


def test_a_seed_split_reads_unstable_with_what_it_spans_even_when_perturbations_change_it():
    two = {"3a": {"coverage x0.8": FAILS, "coverage x1.2": FAILS}}
    split = [v5_judgement(perturbed=two)] * 3 + [v5_judgement({"3a": FAILS}, two)] * 2
    got = v5_conclusions({"w": split, "v": [v5_judgement(perturbed=two)] * 5}, {"w": "walk", "v": "walk"})["3a"]
    # seeds: reproduces and partly; the coverage moved: 0 of 2 hold, does not reproduce
    assert got.label == UNSTABLE and got.spans == (REPRODUCES, PARTLY_REPRODUCES, DOES_NOT_REPRODUCE)
    from paper_lib.present.conclusion import _reads

    assert _reads(got) == ("unstable: reproduces on 3 of 5 seeds (its seeds and perturbations span reproduces, "
                           "partly reproduces, does not reproduce)")


def test_each_measure_shows_the_models_it_rests_on():
    one = {"7a": ((v5.MEAN, FAILS), (v5.PEAK, PARTLY))}
    none = {"7a": ((v5.MEAN, FAILS), (v5.PEAK, FAILS))}
    judged = {"w": [v5_judgement({"7a": FAILS}, by_measure=one)] * 5,
              "v": [v5_judgement({"7a": FAILS}, by_measure=none)] * 5,
              "x": [v5_judgement({"7a": NOT_TESTABLE})] * 5}
    got = v5_conclusions(judged, {"w": "walk", "v": "walk", "x": "walk"})["7a"]
    assert got.label == v4.DEPENDS_ON_MEASURE and got.measure_models == {v5.MEAN: (0, 2), v5.PEAK: (1, 2)}
    from paper_lib.present.conclusion import _reads

    assert _reads(got) == ("depends on the measure: partly reproduces by 95th percentile (holds or partly on 1 of 2 "
                           "models); does not reproduce by mean (holds or partly on 0 of 2 models)")

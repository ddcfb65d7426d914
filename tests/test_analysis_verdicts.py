"""The verdict matrix: per-trial verdicts over seeds, the claims that compare trials, and the
"holds on N of M" tally, on judgements made up with known answers."""
from paper_lib.analysis import claims, verdicts
from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, UNSTABLE


def judgement(natural_k, mean_pii, verdict):
    c = lambda v: claims.Claim("2a", "-", "-", "-", v, {"mean p_ii": mean_pii})
    return claims.Judgement({"paper_k": 30, "natural_k": natural_k},
                            {"2a": {"paper_k": c(verdict), "natural_k": c(HOLDS)}}, None, ())


def matrix(judged, kinds):
    return verdicts.Matrix(tuple(judged), kinds, (0, 1), judged, {t: claims.across_seeds(j) for t, j in judged.items()})


def test_tally_counts_stable_verdicts_and_leaves_out_the_untestable():
    m = matrix({"w": [judgement(9, 0.9, HOLDS), judgement(9, 0.9, HOLDS)],
                "r": [judgement(8, 0.8, HOLDS), judgement(8, 0.8, FAILS)],
                "g": [judgement(5, 0.8, NOT_TESTABLE), judgement(5, 0.8, NOT_TESTABLE)]},
               {"w": "walk", "r": "run", "g": "walk"})
    assert m.verdict("r", "2a", "paper_k") == UNSTABLE
    t = m.tally("2a", "paper_k")
    assert (t["holds"], t["unstable"], t["not testable"], t["tested"]) == (1, 1, 1, 2)
    assert m.tally("2a", "natural_k")["holds"] == 3


def test_cross_trial_claims_per_seed():
    m = matrix({"w": [judgement(30, 0.9, HOLDS), judgement(30, 0.7, HOLDS)],
                "r": [judgement(25, 0.8, HOLDS), judgement(25, 0.8, HOLDS)]}, {"w": "walk", "r": "run"})
    cross = m.cross_trial()
    assert cross["1b"]["natural_k"][0] == HOLDS  # 30 > 25 for both seeds
    verdict, each, first = cross["2b"]["paper_k"]
    assert (verdict, each) == (UNSTABLE, [HOLDS, FAILS])  # the walk darker for seed 0 only
    assert first.figures["mean p_ii, walks"] == {"w": 0.9}

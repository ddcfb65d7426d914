"""The verdict matrix: per-model verdicts over seeds and versions, the claims that compare
models, the "holds on N of M" tally on each version's own sets, the cells that moved from v1
to v2 and the run verdicts that differ from their single takes, on judgements made up with
known answers."""
from paper_lib.analysis import claims, verdicts
from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, PARTLY, UNSTABLE


def judgement(natural_k, mean_pii, verdict, v1=None):
    def c(v):
        return claims.Claim("2a", "-", "-", "-", v, {"mean p_ii": mean_pii})

    by_version = {"v2": {"2a": {"paper_k": c(verdict), "natural_k": c(HOLDS)}},
                  "v1": {"2a": {"paper_k": c(v1 or verdict), "natural_k": c(HOLDS)}}}
    return claims.Judgement({"paper_k": 30, "natural_k": natural_k}, by_version, None, ())


def matrix(judged, kinds, members=None):
    members = members or {s: (s,) for s in judged}
    return verdicts.Matrix(tuple(judged), members, kinds, (0, 1), judged,
                           {v: {s: claims.across_seeds(j, v) for s, j in judged.items()} for v in ("v1", "v2")})


def test_tally_counts_stable_verdicts_and_leaves_out_the_untestable():
    m = matrix({"w": [judgement(9, 0.9, HOLDS), judgement(9, 0.9, HOLDS)],
                "r": [judgement(8, 0.8, HOLDS), judgement(8, 0.8, FAILS)],
                "g": [judgement(5, 0.8, NOT_TESTABLE), judgement(5, 0.8, NOT_TESTABLE)]},
               {"w": "walk", "r": "run", "g": "walk"})
    assert m.verdict("r", "2a", "paper_k") == UNSTABLE
    t = m.tally("2a", "paper_k", "v1")  # v1: every single take
    assert (t["holds"], t["unstable"], t["not testable"], t["tested"]) == (1, 1, 1, 2)
    assert m.tally("2a", "natural_k", "v1")["holds"] == 3


def test_v2_tallies_the_walks_and_the_run_models_only():
    m = matrix({"w": [judgement(30, 0.9, HOLDS)] * 2, "r1": [judgement(8, 0.8, FAILS)] * 2,
                "r2": [judgement(8, 0.8, FAILS)] * 2, "r1+r2": [judgement(9, 0.8, HOLDS)] * 2},
               {"w": "walk", "r1": "run", "r2": "run", "r1+r2": "run"},
               {"w": ("w",), "r1": ("r1",), "r2": ("r2",), "r1+r2": ("r1", "r2")})
    assert m.headline_sets("v1") == ("w", "r1", "r2") and m.headline_sets("v2") == ("w", "r1+r2")
    assert m.tally("2a", "paper_k", "v2")["holds"] == 2 and m.tally("2a", "paper_k", "v1")["holds"] == 1
    (change,) = [c for c in m.take_changes() if c[2] == "paper_k"]
    assert change == ("r1+r2", "2a", "paper_k", HOLDS, {"r1": FAILS, "r2": FAILS})


def test_cross_set_claims_per_seed():
    m = matrix({"w": [judgement(30, 0.9, HOLDS), judgement(30, 0.7, HOLDS)],
                "r": [judgement(25, 0.8, HOLDS), judgement(25, 0.8, HOLDS)]}, {"w": "walk", "r": "run"})
    cross = m.cross_set("v1")  # single takes: v1's sets
    assert cross["1b"]["natural_k"][0] == HOLDS  # 30 > 25 for both seeds
    verdict, each, first = cross["2b"]["paper_k"]
    assert (verdict, each) == (UNSTABLE, [HOLDS, FAILS])  # the walk darker for seed 0 only
    assert first.figures["mean p_ii, walks"] == {"w": 0.9}


def test_a_cell_that_moved_names_its_amendment():
    m = matrix({"w": [judgement(9, 0.9, HOLDS, v1=PARTLY)] * 2}, {"w": "walk"})
    (row,) = m.moved()
    assert row[:6] == ("w", "paper_k", "2a", PARTLY, "2a", HOLDS)
    assert row[6] == f"A{[a.claims for a in claims.AMENDMENTS].index('2a') + 1}"

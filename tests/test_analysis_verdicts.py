"""The verdict matrix: per-model verdicts over seeds and versions, the claims that compare
models, the "holds on N of M" tally on each version's own sets, the cells that moved from v1
to v2 and the run verdicts that differ from their single takes, on judgements made up with
known answers."""
import pytest
import numpy as np

from paper_lib.analysis import claims, verdicts
from paper_lib.analysis.claims.core import over_seeds
from paper_lib.analysis.claims import FAILS, HOLDS, NOT_TESTABLE, PARTLY, UNSTABLE


def judgement(natural_k, mean_pii, verdict, v1=None):
    def c(v):
        return claims.Claim("2a", "-", "-", "-", v, {"mean p_ii": mean_pii})

    by_version = {"v2": {"2a": {"paper_k": c(verdict), "natural_k": c(HOLDS)}},
                  "v1": {"2a": {"paper_k": c(v1 or verdict), "natural_k": c(HOLDS)}}}
    read = {"1b": {"paper_k": natural_k, "natural_k": natural_k}, "2b": {"paper_k": mean_pii, "natural_k": mean_pii}}
    return claims.Judgement({"paper_k": 30, "natural_k": natural_k}, by_version, None, (), values={"v1": read, "v2": read})


def matrix(judged, kinds, members=None):
    members = members or {s: (s,) for s in judged}
    return verdicts.Matrix(tuple(judged), members, kinds, (0, 1), judged,
                           {v: {s: claims.across_seeds(j, v) for s, j in judged.items()} for v in ("v1", "v2")})


def test_tally_counts_stable_verdicts_and_leaves_out_the_untestable():
    m = matrix({"w": [judgement(9, 0.9, HOLDS), judgement(9, 0.9, HOLDS)],
                "r": [judgement(8, 0.8, HOLDS), judgement(8, 0.8, FAILS)],
                "g": [judgement(5, 0.8, NOT_TESTABLE), judgement(5, 0.8, NOT_TESTABLE)]},
               {"w": "walk", "r": "run", "g": "walk"})
    assert m.verdict("r", "2a", "paper_k", "v2") == UNSTABLE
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
    (change,) = [c for c in m.take_changes("v2") if c[2] == "paper_k"]
    assert change == ("r1+r2", "2a", "paper_k", HOLDS, {"r1": FAILS, "r2": FAILS})


def test_cross_set_claims_per_seed():
    m = matrix({"w": [judgement(30, 0.9, HOLDS), judgement(30, 0.7, HOLDS)],
                "r": [judgement(25, 0.8, HOLDS), judgement(25, 0.8, HOLDS)]}, {"w": "walk", "r": "run"})
    cross = m.cross_set("v1")  # single takes: v1's sets
    assert cross["1b"]["natural_k"][0] == HOLDS  # 30 > 25 for both seeds
    verdict, each, first = cross["2b"]["paper_k"]
    assert (verdict, each) == (UNSTABLE, [HOLDS, FAILS])  # the walk darker for seed 0 only
    assert first.figures["mean p_ii, walks"] == {"w": 0.9}


def test_a_cell_that_moved_names_the_amendments_that_move_cells():
    m = matrix({"w": [judgement(9, 0.9, HOLDS, v1=PARTLY)] * 2}, {"w": "walk"})
    (move,) = m.moves("v1", "v2")
    assert (move.set, move.k_name, move.claim, move.verdict, move.claims, move.verdicts) == \
        ("w", "paper_k", "2a", PARTLY, ("2a",), (HOLDS,))
    two_a = [a for a in claims.AMENDMENTS if "2a" in a.claims]
    assert two_a and not any(a.moves_cells for a in two_a)  # a diagnostic: it moves no cell
    assert move.amendments == () and not move.into_not_testable


def split_judgement(v1_3, v2_3a, v2_3b, v1_1a=HOLDS, v2_1a=HOLDS):
    def c(number, v):
        return {n: claims.Claim(number, "-", "-", "-", v) for n in verdicts.K_NAMES}

    return claims.Judgement({"paper_k": 30, "natural_k": 9},
                            {"v1": {"1a": c("1a", v1_1a), "3": c("3", v1_3)},
                             "v2": {"1a": c("1a", v2_1a), "3a": c("3a", v2_3a), "3b": c("3b", v2_3b)}}, None, (),
                            values=judgement(9, 0.9, HOLDS).values)


def test_each_move_is_counted_once():
    m = matrix({"w": [split_judgement(HOLDS, FAILS, NOT_TESTABLE, v1_1a=FAILS)] * 2}, {"w": "walk"})
    moves = m.moves("v1", "v2")
    # claim 3 split in two: one move per k, not one per half; claim 1a is judged once: one move
    assert sorted((mv.claim, mv.k_name) for mv in moves) == [("1a", "natural_k"), ("3", "natural_k"), ("3", "paper_k")]
    three = next(mv for mv in moves if mv.claim == "3")
    assert three.claims == ("3a", "3b") and three.verdicts == (FAILS, NOT_TESTABLE) and not three.into_not_testable
    assert "A3" in three.amendments  # v2's A3 split claim 3
    m = matrix({"w": [split_judgement(HOLDS, NOT_TESTABLE, NOT_TESTABLE)] * 2}, {"w": "walk"})
    assert all(mv.into_not_testable for mv in m.moves("v1", "v2"))
    m = matrix({"w": [split_judgement(HOLDS, HOLDS, HOLDS)] * 2}, {"w": "walk"})
    assert m.moves("v1", "v2") == []


def v3_judgement(verdict=None, perturbed=None, strides=2.0, elbow_k=30, pii=0.9, tests=None):
    """Every per-model claim of v3 judged at both k (holds unless ``verdict`` says otherwise,
    {claim: verdict}; ``tests``: {claim: the Tests it applied}), with ``perturbed`` ({claim:
    {perturbation: verdict}}) at the paper's k."""
    verdict, tests = verdict or {}, tests or {}
    perturbed = perturbed or {"4": {"tolerance x0.8": verdict.get("4", HOLDS)}}  # every model is judged again alike
    judged = {c: {n: claims.Claim(c, "-", "-", "-", verdict.get(c, HOLDS), {}, tests.get(c, ())) for n in verdicts.K_NAMES}
              for c in claims.per_model("v3")}
    elbow = (np.array([elbow_k]), np.array([2.2]))
    values = {"v3": {"1b": {n: elbow for n in verdicts.K_NAMES}, "2b": {n: pii for n in verdicts.K_NAMES}}}
    moved = {c: {n: dict(perturbed.get(c, {})) if n == "paper_k" else {} for n in verdicts.K_NAMES}
             for c in claims.per_model("v3")}
    return claims.Judgement({"paper_k": 30, "natural_k": 9}, {"v3": judged}, None, (), values=values, perturbed={"v3": moved},
                            strides=strides)


def v3_matrix(judged, kinds, members, refits):
    stable = {"v3": {s: claims.across_seeds(j, "v3") for s, j in judged.items()}}
    perturbed = {"v3": {s: claims.perturbed_verdicts(judged[s], *refits[s], "v3") for s in refits}}
    return verdicts.Matrix(tuple(judged), members, kinds, (0, 1, 2), judged, stable, {"v3": refits}, perturbed)


def test_v3_tallies_a_long_single_run_and_concludes_seed_by_seed():
    label = "tolerance x0.8"
    judged = {
        "w1": [v3_judgement(perturbed={"4": {label: FAILS}})] * 3,
        "w2": [v3_judgement({"4": FAILS}, {"4": {label: FAILS}}), v3_judgement({"4": FAILS}, {"4": {label: FAILS}}),
               v3_judgement({"4": FAILS, "2a": FAILS}, {"4": {label: FAILS}})],
        "r": [v3_judgement({"2a": FAILS}, {"4": {label: HOLDS}}, elbow_k=10, pii=0.8)] * 3,
        "short": [v3_judgement(strides=1.2, elbow_k=10, pii=0.8)] * 3,
        "pooled": [v3_judgement(elbow_k=10, pii=0.8)] * 3,
        "pooled+x": [v3_judgement(elbow_k=10, pii=0.8)] * 3,
    }
    kinds = {"w1": "walk", "w2": "walk", "r": "run", "short": "run", "pooled": "run", "pooled+x": "run"}
    members = {s: (s,) for s in judged} | {"pooled+x": ("pooled", "x")}
    tallied = ("w1", "w2", "r", "pooled+x")  # not the short run, nor a run inside a run model
    at_60 = {**{s: [v3_judgement()] * 3 for s in tallied}, "r": [v3_judgement({"4": NOT_TESTABLE})] * 3}
    refits = {s: (judged[s], at_60[s]) for s in tallied}
    m = v3_matrix(judged, kinds, members, refits)
    assert m.headline_sets("v3") == tallied and m.headline_sets("v2") == ("w1", "w2", "pooled+x")

    got = {c.claim: c for c in m.conclusions("v3")}
    four = got["4"]  # holds on 3 of 4 on every seed
    assert four.holds_per_seed == ((3, 4),) * 3
    assert (four.label, four.agreeing, four.counts["holds"], four.counts["tested"]) == \
        (claims.protocol.REPRODUCES, 3, 3, 4)
    # the threshold moved: w1 fails too (2 of 4, not more than half); at 60 fps r cannot test it
    # and w1, w2 and pooled+x hold (3 of 3): unchanged
    assert four.robust is False and four.changed_by == (label,)
    assert m.fragile("w1", "4", "paper_k", "v3") == (label,)
    assert m.fragile("w2", "4", "paper_k", "v3") == (claims.FPS_LABEL,)  # fails at 120 fps, holds at 60
    assert m.tally("4", "paper_k", "v3")["fragile"] == 3  # w1, w2 and r (not testable at 60 fps)
    two = got["2a"]  # seeds 0 and 1: 3 of 4 hold; seed 2: 2 of 4, partly
    assert two.per_seed == (claims.protocol.REPRODUCES,) * 2 + (claims.protocol.PARTLY_REPRODUCES,)
    assert (two.label, two.agreeing) == (claims.protocol.REPRODUCES, 2) and two.counts["unstable"] == 1
    b = got["1b"]  # every walk's elbow at 30, every run's at 10
    assert b.label == claims.protocol.REPRODUCES and b.agreeing == 3
    # E = 2.2 is below 2 x 1.2: no elbow, not testable; at 60 fps the runs' elbows (made up) are at 30 too
    assert b.changed_by == ("elbow_ratio x1.2", claims.FPS_LABEL) and b.robust is False


def test_a_conclusion_without_a_majority_of_seeds_is_unstable():
    assert over_seeds(["reproduces", "does not reproduce", "partly reproduces"]) == (UNSTABLE, 1)
    assert over_seeds(["reproduces", "reproduces", "partly reproduces"]) == ("reproduces", 2)


def test_the_conclusion_names_each_claim_under_its_label_with_its_robustness():
    from paper_lib.present import conclusion

    judged = {"w": [v3_judgement({"7a": FAILS, "1a": FAILS})] * 3,
              "r": [v3_judgement({"7a": FAILS, "1a": FAILS}, {"4": {"tolerance x0.8": FAILS}}, elbow_k=10, pii=0.8)] * 3}
    refits = {s: (j, j) for s, j in judged.items()}
    m = v3_matrix(judged, {"w": "walk", "r": "run"}, {"w": ("w",), "r": ("r",)}, refits)
    text = conclusion.conclusion(m, "v3")
    lead = text.split("\n\n")[0]
    bullets = conclusion.conclusion_in_words(m, "v3").split("\n\n")[0]
    assert "on 2 models" in lead and "1 walks, 1 runs" in lead and "none of the 2 has an elbow" in lead
    assert "**does not reproduce** 2: 1a, 7a (disputed)" in lead  # both fail on every seed; O1 bears on 7a
    reproduces = next(b for b in bullets.splitlines() if b.startswith("* **Reproduces**"))
    assert "4 (" in reproduces and "changed by tolerance x0.8" in reproduces  # 1 of 2 holds under it: partly
    assert "7a (" in next(b for b in bullets.splitlines() if b.startswith("* **Does not reproduce**"))
    table = text.split("\n\n")[-1].splitlines()
    assert table[0].startswith("| claim | the paper says |") and len(table) == 2 + len(claims.WRITTEN["v3"])
    seven = next(r for r in table if r.startswith("| 7a |"))
    assert "| does not reproduce, 3 of 3 seeds | robust |" in seven
    details = next(r for r in conclusion.details_table(m, "v3").splitlines() if r.startswith("| 7a |"))
    assert "| 0, 0, 0 of 2 |" in details  # on each seed, the models it holds on: what the rule reads
    disputed = [f"O{i}" for i, o in enumerate(claims.protocol.OBJECTIONS["v3"], 1) if "7a" in o.claims and not o.answered]
    assert disputed and f"disputed: {', '.join(disputed)}" in bullets and f"| disputed: {', '.join(disputed)}; holds on 0, 0, 0 of 2 models" in seven
    assert "**Disputed.**" in conclusion.conclusion_in_words(m, "v3")


def test_each_conclusion_names_the_model_nearest_its_threshold():
    from paper_lib.analysis.claims import Test

    far, near = (Test("period error", 0.05, "<=", 0.1),), (Test("period error", 0.09, "<=", 0.1),)
    judged = {"w": [v3_judgement(tests={"4": far})] * 3, "v": [v3_judgement(tests={"4": near})] * 3}
    refits = {s: (j, j) for s, j in judged.items()}
    m = v3_matrix(judged, {"w": "walk", "v": "walk"}, {"w": ("w",), "v": ("v",)}, refits)
    got = {c.claim: c for c in m.conclusions("v3")}
    where, test = got["4"].edge
    assert where == "v" and test["relative margin"] == pytest.approx(0.1) and test["seed"] == 0
    assert got["6a"].edge is None  # no test with a tolerance applied

"""Running the protocol (paper_lib.analysis.claims.run): one verdict over several seeds, the
JSON summary, and judge() on a fitted model."""
import numpy as np
import pytest

import paper_lib as pl
from paper_lib.analysis import claims
from paper_lib.analysis.claims import HOLDS, NOT_TESTABLE, PARTLY, UNSTABLE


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


def test_judge_walks_every_versions_protocol_on_a_fitted_model():
    model = pl.ShapeSpace(k_max=claims.JUDGED["k_max"]).fit(pl.load_trial("16_35")).at()
    jd = claims.judge(model, "run")
    assert jd.k == {"paper_k": 25, "natural_k": model.natural_k_, "figure_10_k": 15}
    for version, rules in claims.VERSIONS.items():
        assert list(jd.claims[version]) == list(claims.per_model(version))
        for number in claims.per_model(version):
            assert set(jd.claims[version][number]) == set(jd.k)
            for c in jd.claims[version][number].values():
                assert c.number == number and c.verdict in claims.VERDICTS
    assert jd.claim("1a", "paper_k") is jd.claim("1a", "natural_k")  # judged once
    assert jd.claim("6a", "paper_k").found == "the paper states it for the walk"
    assert set(jd.diagnostics[claims.DIAGNOSTIC]) == set(jd.k)
    assert jd.sweep.ks[0] == 2 and jd.sweep.ks[-1] == claims.protocol.SWEEP_K_MAX
    unknown = claims.judge(model, None)
    assert unknown.k == {"natural_k": model.natural_k_} and "pass --kind" in unknown.claim("1a", "natural_k").found


def test_the_report_is_the_command_lines_json():
    r = claims.report(["16_35"], [pl.load_trial("16_35")], "run", [0], "v2")
    assert r["protocol"] == "v2" and r["seeds"] == [0] and r["paper_k"] == 25
    assert [c["id"] for c in r["claims"]] == list(claims.per_model("v2"))

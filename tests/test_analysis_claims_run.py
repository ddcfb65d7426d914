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
    stable = claims.across_seeds([judgement(HOLDS)] * 3, "v2")
    assert stable["2a"]["paper_k"] == (HOLDS, [HOLDS] * 3)
    mixed = claims.across_seeds([judgement(HOLDS), judgement(PARTLY), judgement(HOLDS)], "v2")
    assert mixed["2a"]["natural_k"] == (UNSTABLE, [HOLDS, PARTLY, HOLDS])
    row = claims.summary([judgement(HOLDS), judgement(NOT_TESTABLE)], "v2")[0]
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


@pytest.fixture(scope="module")
def gait(tmp_path_factory):
    """A synthetic gait (tests/bvh_fixtures.py), 4 s at 30 fps: a motion with a known period
    (not a whole number of frames, so that no two frames are the same)."""
    import bvh_fixtures as fx

    path = tmp_path_factory.mktemp("gait") / "gait.bvh"
    fx.write(path, fx.Layout(fps=30), 120, period_s=1.037)
    return pl.read_bvh(path)


def test_the_current_version_is_judged_with_its_perturbations_on_its_own_sweep(gait):
    model = pl.MotionModel(**claims.JUDGED).fit(gait).model_
    now = claims.CURRENT
    jd = claims.judge(model, "walk", versions=(now,))
    assert list(jd.claims) == [now] and list(jd.claims[now]) == list(claims.per_model(now))
    for number, by_k in jd.perturbed[now].items():
        entry = claims.verdict_of(number, now)
        for name in jd.k:
            assert list(by_k[name]) == claims.run.perturbation_labels(entry)
            assert set(by_k[name].values()) <= set(claims.VERDICTS)
    assert claims.run.SWEEP_LABEL in jd.perturbed[now]["5a"]["paper_k"]
    assert "tolerance x0.8" in jd.perturbed[now]["4"]["paper_k"]
    assert set(jd.values[now]) == {"1b", "2b"}  # what the claims across models read of this one
    seven = jd.claim("7a", "paper_k", now)
    if seven.verdict != claims.NOT_TESTABLE:
        assert seven.figures["patch_variance_kept"] == claims.protocol.PATCH_VARIANCE
    assert jd.strides == pytest.approx(model.n_frames_ / model.data_period_frames_)
    assert claims.judge(model, "walk", versions=("v2",)).perturbed == {}  # v2 states no margins


def test_the_current_report_has_margins_robustness_and_its_perturbations(gait, monkeypatch):
    # two refits in place of five, and the natural k only (a short sweep), for time
    monkeypatch.setattr(claims.run, "ROBUSTNESS_SEEDS", (5, 6))
    now = claims.CURRENT
    r = claims.report(["gait"], [gait], None, [0], now)
    assert r["protocol"] == now and r["perturbations"] == list(claims.protocol.CONCLUDING[now].perturbations)
    for row in r["claims"]:
        assert set(row["robust"]) == set(row["verdicts"]) == set(row["margin"]) == set(r["judged_at"])
        for name, robust in row["robust"].items():
            flips = [v for v in row["perturbed"][name].values() if v != row["verdicts"][name]]
            assert robust == (not flips)
            assert claims.SEEDS_LABEL in row["perturbed"][name] and claims.FPS_LABEL in row["perturbed"][name]
    quick = claims.report(["gait"], [gait], None, [0], now, robustness=False)
    assert "robust" not in quick["claims"][0] and "margin" in quick["claims"][0]

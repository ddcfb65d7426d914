"""What every protocol version shares (paper_lib.analysis.claims.core): each verdict registered
once under (version, claim id), the id and the paper's statement supplied by the registration,
"not testable" from a measure that cannot be taken, the flat names of the current version."""
import pytest

from paper_lib.analysis import claims
from paper_lib.analysis.claims import CURRENT, FAILS, HOLDS, NOT_TESTABLE, PARTLY, core
from paper_lib.analysis.claims.protocol import WRITTEN
from paper_lib.analysis.claims import v1, v2, v3

from claims_fixtures import Toy, loop


def test_every_claim_of_every_version_has_one_registered_verdict():
    for version, rules in WRITTEN.items():
        for r in rules:
            entry = claims.verdict_of(r.claim, version)
            assert entry.takes in core.TAKES and entry.version == version
    assert {v for v, _ in claims.REGISTRY} == set(WRITTEN) >= set(claims.VERSIONS)
    assert len(claims.REGISTRY) == sum(len(rules) for rules in WRITTEN.values())
    assert claims.per_model("v2") == ("1a", "2a", "3a", "3b", "4", "5a", "5b", "6a", "6b", "7a", "7b")
    assert claims.across_models("v1") == ("1b", "2b")
    with pytest.raises(KeyError, match="no verdict is registered for claim '9'"):
        claims.verdict_of("9")


def test_the_registration_supplies_the_id_and_the_statement():
    walk = Toy([loop(range(4), 5)])
    c = v1.dominance(walk)
    assert (c.number, c.statement) == ("2a", core.rule("v1", "2a").paper) and c.verdict == HOLDS
    assert claims.verdict_of("2a", "v2").judge is not v1.dominance and claims.verdict_of("2a", "v2").written is claims.verdict_of("2a", "v1").written
    assert claims.verdict_of("2a", "v2").judge(walk).statement == core.rule("v2", "2a").paper
    no_period = v1.period_at(walk, None, 9)  # a measure that cannot be taken: "not testable", with the reason
    assert no_period.verdict == NOT_TESTABLE and no_period.number == "4" and "no period" in no_period.figures["why not testable"]


def test_the_flat_names_are_the_current_versions_verdicts():
    assert CURRENT == list(claims.VERSIONS)[-1]
    assert claims.verdict_of("5b", CURRENT).written is v3.period_multiples.__wrapped__  # later versions inherit v3's
    assert claims.period_multiples is claims.verdict_of("5b", CURRENT).judge
    assert claims.natural_number is claims.verdict_of("1a", CURRENT).judge
    assert claims.verdict_of("1a", "v3").written is claims.verdict_of("1a", "v2").written  # v3 inherits v2's
    assert claims.dominance is claims.verdict_of("2a", CURRENT).judge
    with pytest.raises(AttributeError):
        claims.self_starting  # v1's claim 3 only
    assert "period_multiples" in dir(claims)


def test_successors_follow_a_claim_into_its_parts():
    assert claims.successors("3", "v1", "v2") == ("3a", "3b")
    assert claims.successors("5a", "v1", "v2") == ("5a",)
    assert claims.successors("7", "v1", "v2") == ("7a", "7b")


@pytest.mark.parametrize("conditions, expected", [((True, True), HOLDS), ((True, False), PARTLY), ((False, False), FAILS)])
def test_combine(conditions, expected):
    assert claims.combine(*conditions) == expected


def test_a_bad_registration_is_refused():
    with pytest.raises(ValueError, match="takes must be one of"):
        core.verdict("v2", "2a", takes="everything")
    with pytest.raises(ValueError, match="says what it reads"):
        core.verdict("v2", "1b", takes="sets")
    with pytest.raises(ValueError, match="sense must be one of"):
        core.Test("x", 1.0, "=>", 0.5)


@pytest.mark.parametrize("value, sense, threshold, passes, margin, relative", [
    (0.55, ">", 0.5, True, 0.05, 0.1),  # 10% above: a threshold 20% higher would fail it
    (0.45, ">", 0.5, False, -0.05, -0.1),
    (0.08, "<=", 0.1, True, 0.02, 0.2),
    (0.3, ">", 0.0, True, 0.3, None),  # no relative margin at a threshold of 0
])
def test_a_test_states_its_value_threshold_and_margin(value, sense, threshold, passes, margin, relative):
    t = core.Test("m", value, sense, threshold)
    assert t.passes is passes and t.margin == pytest.approx(margin)
    assert (t.relative is None) if relative is None else t.relative == pytest.approx(relative)
    assert t.as_json()["threshold"] == threshold


def test_a_verdicts_thresholds_are_its_keyword_only_parameters():
    assert core.thresholds_of(v1.dominance.__wrapped__) == {"dominant": 0.5}
    assert claims.verdict_of("6a", "v3").thresholds == {"share": (0.5, 0.75), "startup_seconds": 0.5}
    # a band keeps its centre: its half-width moves (claim 6a's 50-75% still holds the paper's 63%)
    assert core.scaled((0.5, 0.75), 0.8) == pytest.approx((0.525, 0.725)) and core.scaled(0.1, 0.8) == pytest.approx(0.08)
    c = claims.Claim("2a", "-", "-", "-", HOLDS, {}, (core.Test("a", 0.55, ">", 0.5), core.Test("b", 0.9, ">", 0.5),
                                                      core.Test("every", 1.0, ">=", 1.0, fixed=True),
                                                      core.Test("none", float("nan"), ">", 0.5)))
    assert c.nearest.measure == "a"  # 10% from its threshold, against 80%; a fixed or unmeasured test is no margin


def test_the_margin_shown_is_the_deciding_tests_in_comparable_units():
    rho, p = core.Test("rho", 0.12, ">", 0.0), core.Test("p", 0.2, "<", 0.05)
    failed = claims.Claim("5a", "-", "-", "-", FAILS, {}, (rho, p))
    assert failed.nearest is p  # the test that failed, not the passing rho a little above 0
    held = claims.Claim("5a", "-", "-", "-", HOLDS, {}, (core.Test("rho", 0.01, ">", 0.0), core.Test("p", 0.04, "<", 0.05)))
    assert held.nearest.measure == "p"  # 20% of its threshold; rho's 0.01 is in other units
    only_zero = claims.Claim("5a", "-", "-", "-", HOLDS, {}, (core.Test("rho", 0.3, ">", 0.0),))
    assert only_zero.nearest.measure == "rho"
    assert claims.Claim("5a", "-", "-", "-", HOLDS, {}, ()).nearest is None


@pytest.mark.parametrize("verdicts, expected", [
    ([HOLDS, HOLDS, PARTLY], "reproduces"),
    ([HOLDS, FAILS], "partly reproduces"),  # half is not more than half
    ([HOLDS, NOT_TESTABLE, NOT_TESTABLE], "reproduces"),  # over the models that can test it
    ([FAILS, FAILS, NOT_TESTABLE], "does not reproduce"),
    ([FAILS, PARTLY], "partly reproduces"),
    ([NOT_TESTABLE] * 3, "not testable here"),
    ([], "not testable here"),
])
def test_the_conclusion_rule_on_one_seed(verdicts, expected):
    assert core.conclusion(verdicts) == expected


@pytest.mark.parametrize("per_seed, expected", [
    (["reproduces"] * 4 + ["partly reproduces"], ("reproduces", 4)),  # one seed does not make it unstable
    (["reproduces", "reproduces", "partly reproduces", "partly reproduces", "does not reproduce"], ("unstable", 2)),
    (["partly reproduces"] * 3 + ["reproduces"] * 2, ("partly reproduces", 3)),
])
def test_a_claims_conclusion_is_the_majority_of_its_seeds(per_seed, expected):
    assert core.over_seeds(per_seed) == expected

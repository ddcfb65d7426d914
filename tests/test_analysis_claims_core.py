"""What every protocol version shares (paper_lib.analysis.claims.core): each verdict registered
once under (version, claim id), the id and the paper's statement supplied by the registration,
"not testable" from a measure that cannot be taken, the flat names of the current version."""
import pytest

from paper_lib.analysis import claims
from paper_lib.analysis.claims import CURRENT, FAILS, HOLDS, NOT_TESTABLE, PARTLY, VERSIONS, core
from paper_lib.analysis.claims import v1, v2

from claims_fixtures import Toy, loop


def test_every_claim_of_every_version_has_one_registered_verdict():
    for version, rules in VERSIONS.items():
        for r in rules:
            entry = claims.verdict_of(r.claim, version)
            assert entry.takes in core.TAKES
    assert {v for v, _ in claims.REGISTRY} == set(VERSIONS)
    assert len(claims.REGISTRY) == sum(len(rules) for rules in VERSIONS.values())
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
    assert CURRENT == "v2"
    assert claims.period_multiples is claims.verdict_of("5b", CURRENT).judge is v2.period_multiples
    assert claims.natural_k_of is v2.natural_k_of and claims.dominance is claims.verdict_of("2a", CURRENT).judge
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

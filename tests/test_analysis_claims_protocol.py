"""The written protocol (paper_lib.analysis.claims.protocol): its rules and amendments."""
from paper_lib.analysis import claims


def test_every_protocol_rule_names_a_headline_k_and_v2_amends_v1_in_the_open():
    for rules in (claims.PROTOCOL_V1, claims.PROTOCOL_V2):
        assert {r.headline for r in rules} <= {"paper_k", "natural_k"}
    assert [r.claim for r in claims.PROTOCOL_V1] == ["1a", "1b", "2a", "2b", "3", "4", "5a", "5b", "6", "7"]
    assert [r.claim for r in claims.PROTOCOL_V2] == ["1a", "1b", "2a", "2b", "3a", "3b", "4", "5a", "5b", "6a", "6b",
                                                      "7a", "7b"]
    assert claims.PROTOCOL is claims.PROTOCOL_V2
    for a in claims.AMENDMENTS:  # each change says what, from which sentence of the paper, and why
        assert a.v1 and a.v2 and a.sentence.startswith('"') and a.why

"""The written protocol (paper_lib.analysis.claims.protocol): its rules and amendments."""
from paper_lib.analysis import claims


def test_every_protocol_rule_names_a_headline_k_and_v2_amends_v1_in_the_open():
    for rules in (claims.PROTOCOL_V1, claims.PROTOCOL_V2):
        assert {r.headline for r in rules} <= {"paper_k", "natural_k"}
    assert [r.claim for r in claims.PROTOCOL_V1] == ["1a", "1b", "2a", "2b", "3", "4", "5a", "5b", "6", "7"]
    assert [r.claim for r in claims.PROTOCOL_V2] == ["1a", "1b", "2a", "2b", "3a", "3b", "4", "5a", "5b", "6a", "6b",
                                                      "7a", "7b"]
    assert claims.VERSIONS[claims.CURRENT] is claims.WRITTEN[claims.CURRENT]
    for a in claims.AMENDMENTS + claims.AMENDMENTS_V3:  # each says what, from which sentence of the paper, and why
        assert a.claims and a.was and a.now and a.sentence.startswith('"') and a.why


def test_v3_amends_v2_by_written_amendments_and_answers_every_point_of_the_review():
    ids = [r.claim for r in claims.PROTOCOL_V3]
    assert ids == [r.claim for r in claims.PROTOCOL_V2]
    changed = {c for a in claims.AMENDMENTS_V3 for c in a.claims}
    for old, new in zip(claims.PROTOCOL_V2, claims.PROTOCOL_V3):  # a changed row is an amended claim
        assert (old == new) or new.claim in changed, new.claim
    assert [point for point, *_ in claims.RESPONSE] == list(range(1, 14))
    named = {f"A{i}" for i in range(1, len(claims.AMENDMENTS_V3) + 1)}
    for _, found, change, amendments in claims.RESPONSE:
        assert found and change and set(amendments) <= named
    assert {a for *_, amendments in claims.RESPONSE for a in amendments} == named  # every amendment answers a point


def _top_level(module) -> tuple[set, set, list]:
    """A module's own top-level assignments: the names bound, the registry keys it sets
    (``OBJECTIONS["v3"] = ...``), and the calls of ``protocol.write``."""
    import ast
    import inspect

    tree = ast.parse(inspect.getsource(module))
    names, keys, writes = set(), set(), []
    for node in tree.body:
        if isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    names.add(t.id)
                elif isinstance(t, ast.Tuple):
                    names.update(e.id for e in t.elts if isinstance(e, ast.Name))
                elif isinstance(t, ast.Subscript) and isinstance(t.value, ast.Name):
                    keys.add((t.value.id, ast.literal_eval(t.slice)))
        elif isinstance(node, ast.Expr) and isinstance(node.value, ast.Call):
            f = node.value.func
            if isinstance(f, ast.Attribute) and f.attr == "write":
                writes.append(node.value)
    return names, keys, writes


def test_each_version_is_written_by_its_own_module():
    import ast
    import importlib

    from paper_lib.analysis.claims import protocol

    for version in protocol.IN_FORCE:  # its module defines what it writes into the registry
        module = importlib.import_module(f"paper_lib.analysis.claims.{version}")
        names, keys, writes = _top_level(module)
        assert len(writes) == 1 and ast.literal_eval(writes[0].args[0]) == version, version
        passed = [a.id for a in writes[0].args[1:] if isinstance(a, ast.Name)]
        assert passed and set(passed) <= names, (version, passed)  # its rows and amendments, not imported ones
        assert ("OBJECTIONS", version) in keys or version not in protocol.OBJECTIONS, version
        assert ("FOUND", version) in keys or version not in protocol.FOUND, version
    names, _, writes = _top_level(protocol)  # the shared module writes no version and holds no version's texts
    assert not writes
    assert not [n for n in names if n.startswith(("PROTOCOL_V", "AMENDMENTS", "FIXED", "RESPONSE", "CONCLUSION_RULE",
                                                  "ERRATA"))]
    assert [e.version for e in protocol.errata()][:7] == ["v2", "v3", "v3", "v3", "v3", "v3", "v2"]  # E1-E7, v3's


def test_no_protocol_text_speaks_of_sessions():
    from paper_lib.analysis.claims import protocol

    texts = [claims.FIXED, claims.FIXED_V2, claims.FIXED_V3] + [c.text for c in protocol.CONCLUDING.values()]
    texts += [str(x) for rules in protocol.WRITTEN.values() for x in rules]
    texts += [str(a) for amended in protocol.AMENDED.values() for a in amended]
    texts += [str(r) for response in protocol.RESPONSES.values() for r in response]
    texts += [str(e) for e in protocol.errata()] + [str(o) for os in protocol.OBJECTIONS.values() for o in os]
    texts += list(protocol.FOUND.values())
    assert not [t for t in texts if "session" in t.lower()]


def test_an_erratum_corrects_what_the_matrix_credits_an_amendment_with_and_leaves_its_text():
    from paper_lib.analysis.claims import protocol

    for e in protocol.errata():  # each names a version in force and, for an amendment, one that exists
        assert e.version in protocol.VERSIONS and e.said and e.correction
        if e.where.startswith("A") and e.where[1:].isdigit():
            assert 1 <= int(e.where[1:]) <= len(protocol.AMENDED[e.version])
    a10 = claims.AMENDMENTS_V3[9]
    assert a10.moves_cells is False and a10.claims == ("runs",)  # as committed
    fixed = protocol.amendments("v3")[9]
    assert fixed.moves_cells is True and fixed.claims == ("2b",) and fixed.now == a10.now
    a6 = claims.AMENDMENTS[5]
    assert protocol.amendments("v2")[5] == a6  # v2's erratum of A6 corrects a text only


def test_every_open_objection_names_claims_of_its_version():
    from paper_lib.analysis.claims import protocol

    for version, objections in protocol.OBJECTIONS.items():
        ids = {r.claim for r in protocol.WRITTEN[version]}
        for o in objections:
            assert o.claims and set(o.claims) <= ids and o.found and o.remedy


def test_the_conclusion_disputes_a_claim_of_an_open_objection_only(monkeypatch):
    from paper_lib.analysis.claims import protocol
    from paper_lib.present import conclusion

    monkeypatch.setitem(protocol.OBJECTIONS, "v3", (protocol.Objection(("4", "6a"), "f", "r"),
                                                    protocol.Objection(("4",), "f", "r", answered="shown")))
    assert conclusion._objections("4", "v3") == ["O1"] and conclusion._objections("6a", "v3") == ["O1"]
    assert conclusion._objections("7a", "v3") == [] and conclusion._objections("4", "v1") == []

"""Protocol v6 (paper_lib.analysis.claims.v6): its texts and its two changed verdicts, 7a by three
measures of "slight" and 7b by three measures of "reduced", on the one-bone stand-in of known
geometry."""
import numpy as np
import pytest

from paper_lib.analysis import claims
from paper_lib.analysis.claims import FAILS, HOLDS, PARTLY, v5, v6

from claims_fixtures import Bones


def test_v6_amends_v5_in_the_open_and_answers_every_objection_to_v5():
    assert [r.claim for r in v6.PROTOCOL_V6] == [r.claim for r in v5.PROTOCOL_V5]
    for old, new in zip(v5.PROTOCOL_V5, v6.PROTOCOL_V6):
        assert old == new or new.claim in ("7a", "7b"), new.claim
    assert [p for p, *_ in v6.RESPONSE_V6] == [f"O{i}" for i in range(1, len(claims.protocol.OBJECTIONS["v5"]) + 1)]
    assert {a for *_, amendments in v6.RESPONSE_V6 for a in amendments} == {"A1", "A2"}
    assert "the models v6 judges" in v6.CONCLUSION_RULE_V6 and "v4 judges" not in v6.CONCLUSION_RULE_V6
    texts = [v6.FIXED_V6, *map(str, v6.PROTOCOL_V6), *map(str, v6.AMENDMENTS_V6), *map(str, v6.RESPONSE_V6)]
    assert not [t for t in texts if "session" in t.lower()]


def test_7a_the_largest_shortening_against_the_typical_bending():
    # unit key frames 1 rad apart, the captured frames bent by 0.1: the shortening's mean (0.097) is
    # slight, its largest (0.117, at w = 0.4 and 0.6) is not, nor its 95th percentile
    got = v6.deformity(Bones([1.0, 0, 0], [np.cos(1.0), np.sin(1.0), 0], captured=[[1.1, 0, 0], [0, 0.9, 0]]))
    assert dict(got.by_measure) == {v5.MEAN: HOLDS, v5.PEAK: PARTLY, v6.LARGEST: PARTLY}
    assert got.figures["shortening, largest"] == pytest.approx(1 - np.sqrt(0.52 + 0.48 * np.cos(1.0)), abs=1e-6)
    near = v6.deformity(Bones([1.1, 0, 0], [0.9 * np.cos(0.2), 0.9 * np.sin(0.2), 0]))
    assert {v for _, v in near.by_measure} == {HOLDS}


def _to_length(target):
    return lambda B: B / np.linalg.norm(B, axis=1)[:, None] * np.asarray(target)[:, None]


def test_7b_three_measures_of_reduced():
    key = ([1.0, 0, 0], [np.cos(0.6), np.sin(0.6), 0])  # unit bones: the key frames' blend is 1 everywhere
    back = v6.projection(Bones(*key, project=_to_length(np.ones(8))))
    assert {v for _, v in back.by_measure} == {HOLDS}
    # the mean length right, each bone 0.3 off: the signed cut passes, the whole deformity does not
    spread = v6.projection(Bones(*key, project=_to_length(np.ones(8) + np.array([0.3, -0.3] * 4))))
    assert dict(spread.by_measure) == {v5.FROM_BLEND: FAILS, v6.FROM_CAPTURED: FAILS, v6.SIGNED_CUT: HOLDS}
    # the captured frames' bones 0.8 long: projecting to length 0.85 moves away from the key frames'
    # blend (1) but towards the captured frames' (0.8)
    toward = v6.projection(Bones(*key, captured=[[0.8, 0, 0], [0, 0.8, 0]], project=_to_length(np.full(8, 0.85))))
    assert dict(toward.by_measure)[v5.FROM_BLEND] == FAILS and dict(toward.by_measure)[v6.FROM_CAPTURED] == HOLDS

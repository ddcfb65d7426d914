"""Protocol v7 (paper_lib.analysis.claims.v7): its texts and its one changed verdict, 7a like
against like, on the one-bone stand-in of known geometry."""
import numpy as np

from paper_lib.analysis import claims
from paper_lib.analysis.claims import HOLDS, PARTLY, v5, v6, v7

from claims_fixtures import Bones


def test_v7_amends_v6_in_the_open_and_answers_every_objection_to_v6():
    assert [r.claim for r in v7.PROTOCOL_V7] == [r.claim for r in v6.PROTOCOL_V6]
    for old, new in zip(v6.PROTOCOL_V6, v7.PROTOCOL_V7):
        assert old == new or new.claim == "7a", new.claim
    assert [p for p, *_ in v7.RESPONSE_V7] == [f"O{i}" for i in range(1, len(claims.protocol.OBJECTIONS["v6"]) + 1)]
    assert "the models v7 judges" in v7.CONCLUSION_RULE_V7 and "largest bending" in v7.PROTOCOL_V7[11].measure
    texts = [v7.FIXED_V7, *map(str, v7.PROTOCOL_V7), *map(str, v7.AMENDMENTS_V7), *map(str, v7.RESPONSE_V7)]
    assert not [t for t in texts if "session" in t.lower()]


def test_7a_the_largest_shortening_against_the_largest_bending():
    # unit key frames 1 rad apart; the captured frames bent by 0.1 and 0.02: the PDM's bending has
    # its mean at 0.06 and its largest at 0.1. The shortening's mean (0.097) is above the mean
    # bending; its largest (0.117) is above the largest bending too
    got = v7.deformity(Bones([1.0, 0, 0], [np.cos(1.0), np.sin(1.0), 0], captured=[[1.1, 0, 0], [0, 0.98, 0]]))
    assert dict(got.by_measure)[v5.MEAN] == PARTLY and dict(got.by_measure)[v6.LARGEST] == PARTLY
    assert got.figures["PDM's own bending, largest"] == 0.1
    # bent by 0.3 at most, 0.1 on the other cluster: the largest shortening (0.117) is below the
    # largest bending (0.3), while v6 set it against the mean bending (0.2): slight by both, here
    wide = Bones([1.0, 0, 0], [np.cos(1.0), np.sin(1.0), 0], captured=[[1.3, 0, 0], [0, 0.9, 0]])
    assert dict(v7.deformity(wide).by_measure)[v6.LARGEST] == HOLDS
    # bent by 0.2 and 0.02: the mean bending 0.11, the largest 0.2; the largest shortening (0.117)
    # is above the mean bending (v6: partly) and below the largest (v7: holds)
    skew = Bones([1.0, 0, 0], [np.cos(1.0), np.sin(1.0), 0], captured=[[1.2, 0, 0], [0, 0.98, 0]])
    assert dict(v6.deformity(skew).by_measure)[v6.LARGEST] == PARTLY
    assert dict(v7.deformity(skew).by_measure)[v6.LARGEST] == HOLDS

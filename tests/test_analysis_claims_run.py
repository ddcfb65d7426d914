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

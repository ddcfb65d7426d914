"""The data's period (autocorrelation of b(t)) and the return time of a label sequence."""
import pytest

from paper_lib.errors import ParameterError
from paper_lib.method.periods import data_period, mean_return_time

from synthetic import loop


def test_max_period_caps_the_search():
    B = loop(period=100, cycles=6)
    assert data_period(B).frames == 100
    with pytest.raises(ParameterError, match="no periodicity"):
        data_period(B, max_period=80)

def test_mean_return_time():
    assert mean_return_time([0, 0, 1, 2, 0, 1, 1, 2, 2, 0, 1, 0], 0) == 3.5  # entries at 4, 9, 11
    with pytest.raises(ParameterError, match="fewer than twice"):
        mean_return_time([0, 1, 1], 0)

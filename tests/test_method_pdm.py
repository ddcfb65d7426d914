"""Step 3: the linear PDM."""
import numpy as np
import pytest

from paper_lib.errors import PaperLibError, ParameterError
from paper_lib.method.pdm import LinearPDM

from synthetic import loop


def test_pdm_keeps_modes_by_variance():
    rng = np.random.default_rng(0)
    X = rng.normal(size=(500, 3)) * [10.0, 3.0, 1.0]
    assert LinearPDM(0.5).fit(X).n_modes_ == 1
    assert LinearPDM(0.95).fit(X).n_modes_ == 2
    assert LinearPDM(1.0).fit(X).n_modes_ == 3


def test_closest_allowable_shape_is_idempotent_and_within_bounds():
    X = loop()
    pdm = LinearPDM(0.9).fit(X)
    once = pdm.closest_allowable(3 * X[:50] + 1.0)
    np.testing.assert_allclose(pdm.closest_allowable(once), once, atol=1e-9)
    assert np.all(np.abs(pdm.project(once)) <= pdm.limits_ + 1e-9)


@pytest.mark.parametrize("make, message", [
    (lambda X: LinearPDM().fit(np.where(np.arange(X.size).reshape(X.shape) == 77, np.nan, X)), "NaN"),
    (lambda X: LinearPDM(variance_kept=0).fit(X), r"variance_kept must be in \(0, 1\]"),
    (lambda X: LinearPDM(variance_kept=1.5).fit(X), r"variance_kept must be in \(0, 1\]"),
    (lambda X: LinearPDM().fit(np.ones((5, 3))), "no variance"),
])
def test_bad_parameters_raise_clear_errors(make, message):
    with pytest.raises(ParameterError, match=message) as info:
        make(loop())
    assert isinstance(info.value, PaperLibError)

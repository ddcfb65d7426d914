"""Input checks shared by the model steps, so bad parameters fail with a named, clear error."""

import inspect

import numpy as np

from .errors import ParameterError


def as_data_matrix(X, name="X", min_rows=1) -> np.ndarray:
    """X as a finite float (n, d) array with at least ``min_rows`` rows."""
    try:
        X = np.asarray(X, dtype=float)
    except (TypeError, ValueError):
        raise ParameterError(f"{name} must be a numeric array") from None
    if X.ndim != 2:
        raise ParameterError(f"{name} must be 2-D (frames x dimensions), got shape {X.shape}")
    if X.shape[0] < min_rows:
        raise ParameterError(f"{name} needs at least {min_rows} frame(s), got {X.shape[0]}")
    if not np.all(np.isfinite(X)):
        bad = np.argwhere(~np.isfinite(X))[0]
        raise ParameterError(f"{name} holds NaN or infinity (first at frame {bad[0]}, column {bad[1]})")
    return X


def check_range(name, value, low=None, high=None, *, low_open=False, high_open=False, integer=False):
    """Raise ParameterError unless low <= value <= high (or the open versions)."""
    kind = "an integer" if integer else "a number"
    if integer and (isinstance(value, bool) or not isinstance(value, (int, np.integer))):
        raise ParameterError(f"{name} must be {kind}, got {value!r}")
    if not isinstance(value, (int, float, np.integer, np.floating)) or not np.isfinite(value):
        raise ParameterError(f"{name} must be {kind}, got {value!r}")
    too_low = low is not None and (value <= low if low_open else value < low)
    too_high = high is not None and (value >= high if high_open else value > high)
    if too_low or too_high:
        lo = "" if low is None else f"{'(' if low_open else '['}{low}"
        hi = "" if high is None else f"{high}{')' if high_open else ']'}"
        raise ParameterError(f"{name} must be in {lo or '(-inf'}, {hi or 'inf)'}; got {value!r}")
    return value


def param_names(cls) -> tuple[str, ...]:
    """The parameters of ``cls.__init__`` (scikit-learn's convention: each one stored under its
    own name), read from the signature rather than listed twice."""
    return tuple(p for p in inspect.signature(cls.__init__).parameters if p != "self")

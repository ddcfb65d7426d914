"""Discrete choices that do not flip on the last bit.

The best of several candidates (the k-means restart of lowest cost, the patch nearest a
shape, the cluster of largest membership) is taken with a tolerance and a fixed tie-break:
every candidate within :data:`RTOL` (relative) or ``atol`` (absolute) of the best counts as
tied with it, and the first of them (lowest index) wins. Candidates equal in exact arithmetic
(two restarts that reach one partition, a shape inside two overlapping patches) then choose
the same on every CPU, whose BLAS and SIMD code round differently in the last bits (about
1e-15 relative here); only a difference a million times larger than that decides.
"""

from __future__ import annotations

import numpy as np

RTOL = 1e-9


def first_min(values, axis: int = 0, atol: float | np.ndarray = 0.0, rtol: float = RTOL) -> np.ndarray:
    """Index along ``axis`` of the first value within the tolerance of the smallest."""
    values = np.asarray(values, dtype=float)
    best = values.min(axis=axis, keepdims=True)
    return np.argmax(values <= best + atol + rtol * np.abs(best), axis=axis)


def first_max(values, axis: int = 0, atol: float | np.ndarray = 0.0, rtol: float = RTOL) -> np.ndarray:
    """Index along ``axis`` of the first value within the tolerance of the largest."""
    return first_min(-np.asarray(values, dtype=float), axis, atol, rtol)

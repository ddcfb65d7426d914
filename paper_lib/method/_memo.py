"""The expensive pure steps (one k-means fit of the cost curve, one fuzzy k-means), shared by
every process of one run.

A replication run fits the same models many times over: every notebook's kernel fits the walk
and the runs at their defaults, the claims protocol and the sensitivity study refit the same
trials at the same seeds. When ``$PAPER_LIB_CACHE_DIR`` names a folder (``make test`` and
``make figures`` point it at a temporary folder of their own, removed when they end), each
such step is computed once per run and read back by every later process that asks for it
with the same inputs, bit for bit (joblib's :class:`~joblib.Memory`, keyed by the function's
code and the exact bytes of its arguments). Unset, nothing is stored and every step runs.
"""

from __future__ import annotations

import functools
import os

CACHE_ENV = "PAPER_LIB_CACHE_DIR"


@functools.lru_cache(maxsize=None)
def _cached(func, location: str):
    from joblib import Memory

    return Memory(location, verbose=0).cache(func)


def shared(func):
    """``func`` computed once per run and set of arguments when ``$PAPER_LIB_CACHE_DIR`` is set."""
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        location = os.environ.get(CACHE_ENV)
        return _cached(func, location)(*args, **kwargs) if location else func(*args, **kwargs)

    return wrapper

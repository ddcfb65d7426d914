"""The expensive pure steps (one k-means fit of the cost curve, one fuzzy k-means), computed
once and read back.

A replication run fits the same models many times over: every notebook's kernel fits the walk
and the runs at their defaults, the claims protocol and the sensitivity study refit the same
trials at the same seeds, and a second ``make test`` repeats the first. When
``$PAPER_LIB_CACHE_DIR`` names a folder (``make test`` and ``make figures`` point it at
``data/cache/fits/``, git-ignored), each such step is stored there and read back by any
later call with the same inputs, bit for bit (joblib's :class:`~joblib.Memory`, keyed by the
function's code and the exact bytes of its arguments). Unset or empty, nothing is stored and
every step runs.

The store is kept apart per version of the code that computes (the sources of
``paper_lib/method/`` and of the helpers it uses, and the versions of numpy, scipy,
scikit-learn, joblib and threadpoolctl: a change to any starts afresh, and the other versions'
folders are removed) and per platform (the CPU, OpenBLAS's kernels, numpy's SIMD features):
a run under other BLAS kernels never reads what this CPU's kernels computed.
"""

from __future__ import annotations

import functools
import hashlib
import os
import platform
import shutil
from importlib.metadata import version
from pathlib import Path

CACHE_ENV = "PAPER_LIB_CACHE_DIR"
PACKAGE = Path(__file__).resolve().parents[1]
LIBRARIES = ("numpy", "scipy", "scikit-learn", "joblib", "threadpoolctl")


def default_store() -> Path:
    """Where ``make test`` and ``make figures`` keep the fits: ``fits/`` in the data cache
    (``data/cache/`` or ``$PAPER_LIB_DATA_CACHE``)."""
    from ..data.trials import cache_dir

    return cache_dir() / "fits"


def _digest(parts) -> str:
    h = hashlib.sha256()
    for part in parts:
        h.update(part if isinstance(part, bytes) else str(part).encode())
        h.update(b"\0")
    return h.hexdigest()[:16]


@functools.lru_cache(maxsize=None)
def code_version() -> str:
    """A digest of the code the stored results depend on."""
    sources = sorted((PACKAGE / "method").glob("*.py")) + [PACKAGE / "_ties.py", PACKAGE / "_validation.py"]
    return _digest([p.read_bytes() for p in sources] + [f"{lib}=={version(lib)}" for lib in LIBRARIES])


@functools.lru_cache(maxsize=None)
def platform_version() -> str:
    """A digest of what rounds differently from one machine to the next."""
    import numpy as np
    from threadpoolctl import threadpool_info

    try:
        from numpy._core._multiarray_umath import __cpu_features__ as features
    except ImportError:  # a numpy that does not say
        features = {}
    blas = sorted(f"{i.get('internal_api')}:{i.get('architecture')}" for i in threadpool_info())
    return _digest([platform.machine(), np.__version__, *blas, *sorted(k for k, on in features.items() if on)])


@functools.lru_cache(maxsize=None)
def _store(base: str) -> Path:
    """This code's and this platform's folder under ``base``; other code versions' are removed."""
    root = Path(base)
    for other in root.glob("*"):
        if other.is_dir() and other.name != code_version():
            shutil.rmtree(other, ignore_errors=True)
    return root / code_version() / platform_version()


@functools.lru_cache(maxsize=None)
def _cached(func, location: Path):
    from joblib import Memory

    return Memory(location, verbose=0).cache(func)


def shared(func):
    """``func`` computed once per set of arguments and stored when ``$PAPER_LIB_CACHE_DIR`` is set."""
    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        base = os.environ.get(CACHE_ENV)
        return _cached(func, _store(base))(*args, **kwargs) if base else func(*args, **kwargs)

    return wrapper

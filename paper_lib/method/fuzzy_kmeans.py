"""Fuzzy k-means run to its fixed point: the clustering of step 5 (paper section 3.2).

The paper clusters the reduced training set by fuzzy k-means (fuzzy c-means, Bezdek 1981),
started from the k-means centres, and states neither its exponent nor when it stops. One
iteration, the *plain step* ``F``, takes centres ``c_k`` to memberships and back::

    d_ik = |b_i - c_k|^2,   u_ik = d_ik^(-1/(m-1)) / sum_j d_ij^(-1/(m-1)),
    F(c)_k = sum_i u_ik^m b_i / sum_i u_ik^m,

and lowers the objective ``J(c) = sum_ik u_ik^m d_ik = sum_i (sum_k d_ik^(-1/(m-1)))^(1-m)``
at every step. A fuzzy k-means *solution* is a fixed point of ``F``.

**The stopping rule certifies a fixed point.** A fit stops at centres ``c`` from which one
plain step moves no centre by more than :data:`TOL` (1e-12) times the data's spread (the root
mean square distance of the frames to their mean), and returns those centres with their
memberships. Rules on the objective's change, or on the memberships' change at the usual
1e-2 to 1e-3, stop on plateaus: on the walk 16_32 at k = 5 the objective moves from 4020.70 to
4020.45 between iterations 100 and 300, then falls by 2% before iteration 1,000, and with
``max |du| < 1e-3`` as the rule the labels still differ from the converged ones on 218, 33 and 88
of 580 frames at k = 5, 30 and 60. Until 2026-12 this project stopped at a cap of 300
iterations, which most fits at k >= 5 reached with their centres still moving. Why 1e-12 and
not 1e-9: near a fixed point the plain step contracts slowly, so a step of 1e-9 can leave the
centres up to 1.7e-7 x spread from the fixed point (measured on 16_32 against the plain
iteration run to 1e-13); at 1e-12 they are within about 2e-10, for about 25% more evaluations.

**The fixed point is reached by SQUAREM** (Varadhan and Roland 2008, scheme S3): two plain
steps ``c1 = F(c0)``, ``c2 = F(c1)``, with ``r = c1 - c0`` and ``v = c2 - 2 c1 + c0`` an
extrapolated point ``c' = c0 - 2 a r + a^2 v`` at ``a = -|r| / |v|`` (at most -1; ``a = -1``
gives ``c2`` itself), and a plain step after it, ``F(c')``. The step length ``|a|`` is capped as
the authors' own SQUAREM package caps it (``step.max0 = 1``, ``mstep = 4``): the cap starts at
1, grows four-fold each time a step reaches it and is accepted, and shrinks four-fold when such
a step is refused. The safeguard keeps the iteration monotone: when ``J(c')`` is higher than
``J(c1)``, the plain result ``c2`` is kept instead. Each cycle is three plain-step evaluations.

**The reference** is the plain iteration (``accelerate=False``) run by the same rule, with
scikit-fuzzy's ``cmeans`` an independent check of the step. Started from the same k-means
centres, SQUAREM reaches the plain iteration's fixed point (the same labels) on 833 of the 864
fits of every registered trial at k = 2 .. 3 x the paper's k, for an eighth of the evaluations
(240,553 against 1,962,716); on 19 it reaches another fixed point with an objective no higher
(within 1e-9) and on 12 one with a higher objective (at most 0.23% higher), mostly at k >= 45:
a fixed point of a non-convex objective is not unique, and an extrapolated step can cross into
a neighbouring basin, down or up (``python -m paper_lib.repro.fuzzy_reference`` prints every
one; without the step cap it was 808, 34 and 22). The plain iteration itself reaches the safety net on two fits
(02_03 at k = 34 and 35, where SQUAREM converges in 2,905 and 2,030 evaluations); no SQUAREM fit
does.

**The cap is a safety net.** :data:`MAX_EVALUATIONS` plain steps; a fit that reaches it
returns ``converged=False``, which the model reports in its warnings, never silently.

**The plain step is compiled C** (``_fuzzy.c``, built by ``pip install``): the distances and
weights in one pass over the clusters x frames array, eight frames at a time, the weighted sums
of the frames in a second: about 0.85 ns per frame and cluster, where numpy's seven passes over
the same array took about 3 ns. C rather than numba: ``import numba`` costs 0.7-1.0 s and the
first call of a cached function another 0.9-1.1 s in every process, which alone would break a
fit's 1.5 s budget. The kernel never reassociates a sum and never fuses a multiply-add (built
with ``-ffp-contract=off``); every sum runs in one fixed order, so a fit gives the same bits on
every CPU, whichever of its AVX-512, AVX2 or baseline clones the CPU runs.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._validation import as_data_matrix, check_range
from ..errors import ParameterError
from . import _fuzzy

#: The stopping rule: no centre moves by more than TOL x the data's spread in one plain step.
TOL = 1e-12
#: The safety net: plain-step evaluations after which a fit stops, unconverged, and says so.
MAX_EVALUATIONS = 20_000


@dataclass(frozen=True)
class FuzzyFit:
    """A fuzzy k-means fit: its centres (k, t), memberships (n, k) at those centres, objective
    J at them, the plain-step evaluations spent, whether the stopping rule was met, and the
    largest centre move of the last plain step (from the result, when converged), as a fraction
    of the data's spread."""

    centres: np.ndarray
    memberships: np.ndarray
    objective: float
    evaluations: int
    converged: bool
    shift: float


def spread(B) -> float:
    """The data's spread: the root mean square distance of the rows of B to their mean."""
    B = np.asarray(B, dtype=float)
    return float(np.sqrt(((B - B.mean(axis=0)) ** 2).sum(axis=1).mean()))


def _padded(B, C):
    """The frames as rows of coordinates (q, n) and the centres (k, q): the t coordinates, a
    row (column) of ones, zeros to a multiple of four. The kernels' sums of the ones row are the
    means' denominators, the zeros add exactly nothing, and the padding never moves."""
    (n, t), k = B.shape, len(C)
    q = 4 * ((t + 4) // 4)
    X = np.zeros((q, n))
    X[:t] = B.T
    X[t] = 1.0
    P = np.zeros((k, q))
    P[:, :t] = C
    P[:, t] = 1.0
    return X, P


def fuzzy_kmeans(B, centres, m: float = 2.0, *, tol: float = TOL, max_evaluations: int = MAX_EVALUATIONS,
                 accelerate: bool = True) -> FuzzyFit:
    """Fuzzy k-means of the rows of B from initial ``centres`` (k, t), with exponent ``m``, to
    the fixed point the module docstring's rule certifies (``tol`` x :func:`spread` of B);
    ``accelerate=False`` runs the plain iteration instead of SQUAREM."""
    B = as_data_matrix(B, name="B")
    C = np.array(centres, dtype=float)
    if C.ndim != 2 or C.shape[1] != B.shape[1] or not len(C):
        raise ParameterError(f"centres must be k >= 1 rows of {B.shape[1]} values (the columns of B); got shape {C.shape}")
    if not np.isfinite(C).all():
        raise ParameterError("centres must be finite numbers")
    check_range("m", m, 1, low_open=True)
    check_range("tol", tol, 0)
    check_range("max_evaluations", max_evaluations, 1, integer=True)
    X, P = _padded(B, C)
    # A frame (almost) on a centre takes (almost) all its membership; the distances are floored
    # where d^(-m/(m-1)) would pass 1e300, so that no weight overflows.
    lowest = 10.0 ** (-300.0 * (m - 1.0) / m)
    s = spread(B)
    scale = s if s > 0 else 1.0
    (q, n), k, t = X.shape, len(P), B.shape[1]
    evaluations, converged, shift = _fuzzy.solve(X, n, q, t, P, k, float(m), lowest, tol * scale,
                                                 int(max_evaluations), bool(accelerate))
    U = np.empty((n, k))
    J = _fuzzy.memberships(X, n, q, t, P, k, float(m), lowest, U)
    return FuzzyFit(np.ascontiguousarray(P[:, :B.shape[1]]), U, float(J), int(evaluations), bool(converged),
                    float(shift) / scale)

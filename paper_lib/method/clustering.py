"""k-means cost curve and the natural number of clusters: step 4 (paper section 3.2, Fig. 6).

The paper runs k-means on the PCA-reduced data for increasing k, plots the cost, and reads
by eye the "natural number of clusters": the point where more clusters stop buying a
significant fall in cost (25 for its run, 30 for its walk). Here the cost is k-means'
inertia (total within-cluster squared distance), best of ``n_init`` seeded restarts, and the
natural k is picked by an explicit rule a reader can check on the plotted curve:

``rule="gain"`` (default)
    gain(k) = cost(k) - cost(k+1) is what the (k+1)-th cluster buys. The natural k is the
    smallest k from which every further gain is below ``tol`` x cost(1), i.e. no later
    cluster buys more than ``tol`` (default 1%) of the total variance.
``rule="kneedle"``
    the k of greatest vertical distance between the chord joining the curve's ends and the
    curve, both axes scaled to [0, 1] (Satopaa et al. 2011). It depends on k_max.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from joblib import Parallel, cpu_count, delayed
from sklearn.cluster import KMeans
from threadpoolctl import threadpool_limits
from tqdm import tqdm

from .._ties import first_min
from ..errors import ParameterError
from .._validation import as_data_matrix, check_range
from ._memo import shared

RULES = ("gain", "kneedle")


@dataclass(frozen=True)
class CostCurve:
    """k-means cost against k, and the natural k with the evidence the rule used."""

    ks: np.ndarray
    costs: np.ndarray
    rule: str
    tol: float
    natural_k: int
    #: k-means centres at each k (centres[k - 1] is (k, t)): the fuzzy k-means start of a CSSPDM
    #: at k, the same fit as the one that gave the cost.
    centres: tuple = ()

    @property
    def gains(self) -> np.ndarray:
        """gains[i] = cost(ks[i]) - cost(ks[i] + 1)."""
        return -np.diff(self.costs)

    def cost_at(self, k: int) -> float:
        return float(self.costs[int(np.flatnonzero(self.ks == k)[0])])


def natural_k(ks, costs, rule: str = "gain", tol: float = 0.01) -> int:
    """Natural number of clusters from a cost curve (see module docstring)."""
    ks, costs = np.asarray(ks), np.asarray(costs, dtype=float)
    if rule not in RULES:
        raise ParameterError(f"rule must be one of {', '.join(RULES)}; got {rule!r}")
    check_range("tol", tol, 0, 1, low_open=True, high_open=True)
    if len(ks) < 3:
        raise ParameterError("a natural k needs a cost curve over at least 3 values of k")
    if rule == "gain":
        big = np.flatnonzero(-np.diff(costs) >= tol * costs[0])
        return int(ks[big[-1] + 1]) if len(big) else int(ks[0])
    x = (ks - ks[0]) / (ks[-1] - ks[0])
    y = (costs - costs[-1]) / (costs[0] - costs[-1])
    return int(ks[np.argmax((1 - x) - y)])


def kmeans(B, k: int, n_init: int = 10, random_state: int = 0) -> KMeans:
    """scikit-learn k-means (k-means++ seeding, fixed seed), the best of ``n_init`` restarts.

    The restarts are scikit-learn's own, run one at a time from one random stream (the same
    fits, bit for bit, as ``KMeans(n_init=n_init)``); the best is the first whose cost is
    within a relative 1e-9 of the lowest (:func:`~paper_lib._ties.first_min`), so that two
    restarts that reach equal costs cannot swap on a CPU that rounds differently (scikit-learn
    takes any strictly lower cost of another partition). Call it under
    ``threadpool_limits(1)`` for results that do not depend on thread timing;
    :func:`cost_curve` and :class:`~paper_lib.method.csspdm.CSSPDM` do."""
    stream = np.random.RandomState(random_state)
    fits = [KMeans(n_clusters=k, n_init=1, random_state=stream).fit(B) for _ in range(n_init)]
    return fits[int(first_min([f.inertia_ for f in fits]))]


@shared
def _fit(B, k: int, n_init: int, random_state: int) -> tuple[float, np.ndarray]:
    """One point of the cost curve: the best restart's cost and centres."""
    f = kmeans(B, k, n_init, random_state)
    return float(f.inertia_), f.cluster_centers_


def _fits(B, ks, n_init, random_state) -> list[tuple[float, np.ndarray]]:
    with threadpool_limits(1):
        return [_fit(B, int(k), n_init, random_state) for k in ks]


def available_cores() -> int:
    """CPUs this process may use: joblib's count, which honours the affinity mask, cgroup
    quotas and ``LOKY_MAX_CPU_COUNT`` (set it to 1 to keep every sweep in-process)."""
    return cpu_count()


def _chunks(ks, n_chunks: int) -> list[np.ndarray]:
    """ks dealt into chunks of about equal work (a fit's time grows with k): largest first,
    in a snake order, so that the chunks that start first are the heaviest."""
    order = np.sort(ks)[::-1]
    dealt = [[] for _ in range(n_chunks)]
    for i, k in enumerate(order):
        lap, pos = divmod(i, n_chunks)
        dealt[pos if lap % 2 == 0 else n_chunks - 1 - pos].append(k)
    return [np.array(c) for c in dealt if c]


def cost_curve(B, k_max: int = 40, n_init: int = 10, random_state: int = 0, rule: str = "gain",
               tol: float = 0.01, progress: bool = False, n_jobs: int | None = None) -> CostCurve:
    """k-means cost for k = 1..k_max on the reduced data B, with the natural k.

    ``n_jobs`` worker processes share the k (None: one per available core, see
    :func:`available_cores`; 1: in this process); the costs are the same, bit for bit,
    whatever ``n_jobs`` is."""
    B = as_data_matrix(B, name="B")
    check_range("k_max", k_max, 3, integer=True)
    check_range("n_init", n_init, 1, integer=True)
    if n_jobs is not None:
        check_range("n_jobs", n_jobs, 1, integer=True)
    if k_max > B.shape[0]:
        raise ParameterError(f"k_max={k_max} is larger than the number of frames ({B.shape[0]})")
    ks = np.arange(1, k_max + 1)
    jobs = min(n_jobs or available_cores(), k_max)
    # A few chunks per worker: few round trips, yet a worker slowed by another process
    # leaves its later chunks to the others.
    chunks = _chunks(ks, 1 if jobs == 1 else 4 * jobs)
    tasks = (delayed(_fits)(B, c, n_init, random_state) for c in chunks)
    results = Parallel(n_jobs=jobs, return_as="generator")(tasks)
    fit = {}
    with tqdm(total=k_max, desc="k-means cost curve", disable=not progress, leave=False) as bar:
        for c, fits in zip(chunks, results):
            fit.update(zip(c.tolist(), fits))
            bar.update(len(c))
    costs = np.array([fit[k][0] for k in ks.tolist()])
    return CostCurve(ks=ks, costs=costs, rule=rule, tol=tol, natural_k=natural_k(ks, costs, rule, tol),
                     centres=tuple(fit[k][1] for k in ks.tolist()))

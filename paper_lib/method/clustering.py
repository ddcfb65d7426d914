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

from ..errors import ParameterError
from .._validation import as_data_matrix, check_range
from .kmeans import kmeans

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


def _fit(B, k: int, n_init: int, random_state: int) -> tuple[float, np.ndarray]:
    """One point of the cost curve: the best restart's cost and centres."""
    f = kmeans(B, k, n_init, random_state)
    return f.inertia, f.centres


def cost_curve(B, k_max: int = 40, n_init: int = 10, random_state: int = 0, rule: str = "gain",
               tol: float = 0.01, progress: bool = False) -> CostCurve:
    """k-means cost for k = 1..k_max on the reduced data B, with the natural k. Each k is
    :func:`~paper_lib.method.kmeans.kmeans` (the best of ``n_init`` restarts, all at once),
    in this process: the whole curve takes less time than starting a worker process."""
    B = as_data_matrix(B, name="B")
    check_range("k_max", k_max, 3, integer=True)
    check_range("n_init", n_init, 1, integer=True)
    if k_max > B.shape[0]:
        raise ParameterError(f"k_max={k_max} is larger than the number of frames ({B.shape[0]})")
    ks = shown = np.arange(1, k_max + 1)
    if progress:
        from tqdm import tqdm  # only when asked for: a tenth of a second to import

        shown = tqdm(ks, desc="k-means cost curve", leave=False)
    fits = [_fit(B, int(k), n_init, random_state) for k in shown]
    costs = np.array([cost for cost, _ in fits])
    return CostCurve(ks=ks, costs=costs, rule=rule, tol=tol, natural_k=natural_k(ks, costs, rule, tol),
                     centres=tuple(centres for _, centres in fits))

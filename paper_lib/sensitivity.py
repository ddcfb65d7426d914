"""Sensitivity and generalisation studies: how the results move with the choices the paper
leaves open (variance kept, alignment, frame rate, seeds, k) and across trials.

Each study returns a list of :class:`Outcome` rows, one per setting; ``table`` turns them
into Markdown and :mod:`paper_lib.figures` plots them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .model import MotionModel
from .report import table

HEADERS = ("setting", "modes t", "natural k", "k", "cycle length", "data period (fr)",
           "model period (fr)", "period error")


@dataclass(frozen=True)
class Outcome:
    setting: str
    n_modes: int
    natural_k: int
    k: int
    cycle_length: int
    data_period: float
    cycle_period: float
    frame_time: float

    @property
    def period_error(self) -> float:
        return (self.cycle_period - self.data_period) / self.data_period

    def row(self):
        def fmt(x, spec):
            return format(x, spec) if np.isfinite(x) else "n/a"
        return (self.setting, self.n_modes, self.natural_k, self.k, self.cycle_length,
                fmt(self.data_period, ".0f"), fmt(self.cycle_period, ".1f"), fmt(self.period_error, "+.1%"))


def outcome(model: MotionModel, setting: str) -> Outcome:
    data = model.data_period_.frames if model.data_period_ is not None else float("nan")
    return Outcome(setting, model.pdm_.n_modes_, model.cost_curve_.natural_k, model.n_clusters_,
                   len(model.cycle_), data, model.cycle_period_frames_, model.frame_time_)


def sweep(motions, parameter: str, values, **base) -> list[Outcome]:
    """Fit once per value of one MotionModel parameter, the others at ``base`` (defaults)."""
    return [outcome(MotionModel(**{**base, parameter: v}).fit(motions), f"{parameter}={v}") for v in values]


def sweep_k(model: MotionModel, ks) -> list[Outcome]:
    """Refit steps 5-7 at every k, keeping the model's PDM (steps 1-4)."""
    return [outcome(model.with_clusters(int(k)), f"k={k}") for k in ks]


def outcomes_table(rows) -> str:
    return table([r.row() for r in rows], headers=HEADERS)


def first_good_k(rows, tolerance: float = 0.05):
    """The smallest k whose period error is within ``tolerance``, and stays so for the next two k."""
    errs = np.array([abs(r.period_error) for r in rows])
    ok = np.isfinite(errs) & (errs <= tolerance)
    for i in range(len(rows) - 2):
        if ok[i:i + 3].all():
            return rows[i].k
    return None


ORDER_HEADERS = ("k", "order-1 cycle", "order-1 period error", "order-2 cycle",
                 "order-2 error, order-1 dwell", "order-2 error, context dwell")


def order_comparison(model: MotionModel, ks) -> list[tuple]:
    """First- against second-order chain at each k (columns ``ORDER_HEADERS``): the order-2
    cycle (which may pass a cluster twice) timed by the first-order dwell times, then by its
    own per-context dwell times."""
    from .markov import SecondOrderChain

    def pct(x):
        return f"{x:+.1%}" if np.isfinite(x) else "n/a"

    rows = []
    for k in ks:
        m = model.with_clusters(int(k))
        second = SecondOrderChain(k).fit(m.training_.split(m.labels_))
        cycle2 = second.dominant_cycle()
        data = m.data_period_.frames
        rows.append((k, len(m.cycle_), pct(m.period_error()), f"{len(cycle2)} ({len(set(cycle2))} distinct)",
                     pct((m.chain_.cycle_period(cycle2) - data) / data),
                     pct((second.cycle_period(cycle2) - data) / data)))
    return rows

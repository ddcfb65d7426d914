"""Sensitivity studies: how the results move with the choices the paper leaves open
(variance kept, alignment, frame rate, seeds), and first- against second-order chains; the sweep
over k is :func:`paper_lib.analysis.claims.k_sweep`, which the claims use too.

Each study returns a list of :class:`Outcome` rows, one per setting;
:func:`paper_lib.present.tables.outcomes_table` turns them into Markdown and
:mod:`paper_lib.present.figures` plots them.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..method import MotionModel


@dataclass(frozen=True)
class Outcome:
    """One model's key numbers under one setting (``value``: the swept parameter's value, if any);
    ``data_period`` and ``period_error`` are None where the motion shows no period."""

    setting: str
    n_modes: int
    natural_k: int
    k: int
    cycle_length: int
    data_period: int | None
    cycle_period: float
    period_error: float | None
    frame_time: float
    value: object = None


def outcome(model, setting: str, value=None) -> Outcome:
    return Outcome(setting, model.n_modes_, model.natural_k_, model.n_clusters_, len(model.cycle_),
                   model.data_period_frames_, model.cycle_period_frames_, model.period_error(), model.frame_time_,
                   value)


def sweep(motions, parameter: str, values, **base) -> list[Outcome]:
    """Fit once per value of one MotionModel parameter, the others at ``base`` (defaults)."""
    return [outcome(MotionModel(**{**base, parameter: v}).fit(motions), f"{parameter}={v}", v) for v in values]


@dataclass(frozen=True)
class OrderComparison:
    """First- against second-order chain at one k: cycle lengths and period errors, the
    order-2 cycle timed by the first-order dwell times and by its own per-context ones."""

    k: int
    order1_cycle: int
    order1_error: float
    order2_cycle: int
    order2_distinct: int
    order2_error_order1_dwell: float
    order2_error_context_dwell: float


def order_comparison(model, ks) -> list[OrderComparison]:
    """First- against second-order chain at each k (see :class:`OrderComparison`), both on the
    model's shape space."""
    rows = []
    for k in ks:
        first, second = (model.space_.at(int(k), **{**model.settings, "order": order}) for order in (1, 2))
        cycle2 = second.cycle_
        rows.append(OrderComparison(int(k), len(first.cycle_), first.period_error(), len(cycle2), len(set(cycle2)),
                                    first.period_error(first.cycle_period(cycle2)), second.period_error()))
    return rows

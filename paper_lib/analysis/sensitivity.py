"""Sensitivity studies: how the results move with the choices the paper leaves open
(variance kept, alignment, frame rate, seeds), and first- against second-order chains; the sweep
over k is :func:`paper_lib.analysis.claims.k_sweep`, which the claims use too.

Each study returns a list of :class:`Outcome` rows, one per setting;
:func:`paper_lib.present.tables.outcomes_table` turns them into Markdown and
:mod:`paper_lib.present.figures` plots them.
"""

from __future__ import annotations

from dataclasses import dataclass

from .. import paper
from ..method import MotionModel
from ..method.shapes import ALIGNMENTS
from . import claims, study

#: The choices the paper leaves open, and the values each is swept over (notebook 10): the
#: variance kept, the alignment, the frame rate (the capture's and two integer divisors) and the
#: k-means seed.
PARAMETERS = {"variance_kept": (0.8, 0.9, 0.95, 0.99), "alignment": ALIGNMENTS, "fps": (120, 60, 30),
              "random_state": claims.SEEDS}
#: The natural-k rule's tolerances shown against each other (notebook 03, the explorer).
TOLERANCES = (0.02, 0.01, 0.005, 0.002, 0.001)
#: The sweep over k of notebook 10 starts here and reaches the larger of 3x the natural k and
#: the paper's k: past twice the natural k, where the paper warns of multiples of the period.
K_FROM = 5
#: The k at which the first- and second-order chains are compared: the natural k's of the data
#: sets (6, 9), between them and the paper's, and the paper's walk.
ORDER_KS = (6, 9, 12, 17, paper.CLUSTERS["walk"])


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


def parameter_sweeps(names=("run", "walk")) -> dict:
    """Every parameter of :data:`PARAMETERS` swept on each data set: {name: {parameter: outcomes}}."""
    return {name: {p: sweep(study.motions(name), p, values) for p, values in PARAMETERS.items()} for name in names}


@dataclass(frozen=True)
class SweepOverK:
    """A data set's model swept over k (:data:`K_FROM` to the larger of 3x its natural k and the
    paper's k): the sweep, claim 5b (multiples of the period above twice the natural k) and the
    k from which the period stays within the tolerance (None: not at the sweep's end)."""

    name: str
    natural_k: int
    sweep: object
    multiples: object
    enter: int | None


def sweep_over_k(name: str) -> SweepOverK:
    m = study.model(name)
    s = claims.k_sweep(m, range(K_FROM, max(3 * m.n_clusters_, paper.CLUSTERS[study.KIND[name]]) + 1))
    return SweepOverK(name, m.n_clusters_, s, claims.period_multiples(m, s, m.n_clusters_), claims.k_enter(s))

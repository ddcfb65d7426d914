"""Generalisation: the same pipeline on every trial, and one model of several trials (the
paper's closing suggestion: "by constructing a larger training set which incorporates more
variation in subject movement a generic statistical model ... can be created")."""

from __future__ import annotations

from dataclasses import dataclass

from . import study
from .sensitivity import first_good_k, outcome, sweep_k


def trial_outcomes(names, ks=range(5, 41), tolerance: float = 0.05):
    """Per data set: its outcome at the natural k and, when another k is the first whose
    period error stays within ``tolerance``, the outcome there too."""
    rows = []
    for name in names:
        m = study.model(name)
        rows.append(outcome(m, f"{study.LABELS[name]}, natural k"))
        good = first_good_k(sweep_k(m, ks), tolerance)
        if good is not None and good != m.n_clusters_:
            rows.append(outcome(m.with_clusters(good), f"{study.LABELS[name]}, first k within {tolerance:.0%}"))
    return rows


@dataclass(frozen=True)
class CombinedModel:
    """A model of several trials against the trials' own models."""

    n_frames: int
    n_sequences: int
    transitions_counted: int
    part_periods: tuple[int, ...]
    data_period: int
    cycle_length: int
    cycle_period: float

    @property
    def none_across_joins(self) -> bool:
        """Transitions are counted within each trial only: N - (number of sequences) of them."""
        return self.transitions_counted == self.n_frames - self.n_sequences


def combined(name: str, parts) -> CombinedModel:
    """Data set ``name`` (several trials) against its ``parts`` (one data set per trial)."""
    m = study.model(name)
    return CombinedModel(m.training_.n_frames, len(m.training_.lengths), int(m.chain_.counts_.sum()),
                         tuple(study.model(p).data_period_.frames for p in parts), m.data_period_.frames,
                         len(m.cycle_), m.cycle_period_frames_)

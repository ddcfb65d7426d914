"""Generalisation: the same pipeline on every registered trial, and one model of several trials
of one or of several subjects (the paper's closing suggestion: "by constructing a larger
training set which incorporates more variation in subject movement a generic statistical
model ... can be created")."""

from __future__ import annotations

from dataclasses import dataclass

from .. import paper
from ..data import load_trial, registry
from ..method import MotionModel
from . import study
from .sensitivity import outcome


def trial_outcomes(trials) -> list:
    """Per trial (default model, its own subject's size): the outcome at our natural k and at
    the paper's k for its kind."""
    rows = []
    for t in trials:
        kind = registry()[t].kind
        m = study.model(t)
        rows.append(outcome(m, f"{t} ({kind}), natural k"))
        rows.append(outcome(m.space_.at(paper.CLUSTERS[kind], **m.settings), f"{t} ({kind}), the paper's k"))
    return rows


@dataclass(frozen=True)
class CombinedModel:
    """A model of several trials against the trials' own models."""

    trials: tuple[str, ...]
    n_frames: int
    n_sequences: int
    transitions_counted: int
    size_scale: tuple[float, ...]
    part_periods: tuple[int | None, ...]
    natural_k: int
    data_period: int | None
    cycle_length: int
    cycle_period: float
    period_error: float | None

    @property
    def none_across_joins(self) -> bool:
        """Transitions are counted within each trial only: N - (number of sequences) of them."""
        return self.transitions_counted == self.n_frames - self.n_sequences


def combined(trials, size: str = "auto") -> CombinedModel:
    """One default model of ``trials`` (several subjects scaled to the first one's standing
    height: ``size``) against each trial's own model."""
    m = MotionModel(size=size).fit([load_trial(t) for t in trials])
    parts = [study.model(t).data_period_frames_ for t in trials]
    return CombinedModel(tuple(trials), m.n_frames_, len(m.sequence_lengths_), int(m.transition_counts_.sum()),
                         tuple(round(float(s), 4) for s in m.size_scale_),
                         tuple(parts), m.n_clusters_, m.data_period_frames_, len(m.cycle_),
                         m.cycle_period_frames_, m.period_error())

"""What a fitted model says of itself: its warnings (what it cannot be trusted for, each naming
what to try) and its key numbers as strict JSON, for the command line and the notebooks."""

from __future__ import annotations

import numpy as np

from . import fuzzy_kmeans
from .periods import EQUAL_PERIOD


def warnings(model) -> list[str]:
    """One-line diagnostics of what a model (:class:`~paper_lib.method.at_k.ModelAtK`) cannot be
    trusted for, each naming what to try."""
    out = []
    fuzzy = model.csspdm_.fuzzy_
    if not fuzzy.converged:
        out.append(f"fuzzy k-means stopped at its cap of {fuzzy.evaluations} plain steps before converging (its last "
                   f"step moved a centre by {fuzzy.shift:.1e} of the data's spread, the rule asks "
                   f"{fuzzy_kmeans.TOL:g}): the clusters are not a fuzzy k-means solution; try another k or seed")
    if model.data_period_frames_ is None:
        out.append("the motion is not periodic (its reduced trajectory shows no period): the model "
                   "period says nothing about the data; synthesize with mode 'sample'")
    if not model.cycle_:
        out.append("the chain has no cycle (every path ends in a dead end): no cycle period and no "
                   "cycle playback; try a smaller k")
        return out
    error = model.period_error()
    if error is not None and abs(error) > EQUAL_PERIOD:
        out.append(f"the model's period ({model.cycle_period_frames_:.1f} frames) differs from the data's "
                   f"({model.data_period_frames_}) by {error:+.0%}: the cycle may take a short cut where the "
                   f"motion's loop crosses itself; try order 2 or a larger k")
    covered = len(set(model.cycle_))
    if covered < model.n_clusters_ / 2:
        out.append(f"the cycle covers {covered} of the {model.n_clusters_} clusters: much of the motion is "
                   f"off it; try order 2, or look at the start-up and the chain's other cycles")
    cycles = model.cycles()
    if len(cycles) > 1:
        out.append(f"the chain has {len(cycles)} cycles ({', '.join(str(list(c)) for c in sorted(cycles))}); "
                   f"the model plays the one most starts lead to; try order 2 or another k")
    return out


def summary(model) -> dict:
    """The key numbers, as plain Python values: strict JSON (None, never NaN, with the reason
    in ``warnings``)."""
    period, error = float(model.cycle_period_frames_), model.period_error()
    return {
        "natural_k": model.natural_k_,
        "n_clusters": int(model.n_clusters_),
        "n_frames": model.n_frames_,
        "n_modes": model.n_modes_,
        "cycle": [int(s) for s in model.cycle_],
        "cycle_period_frames": round(period, 3) if np.isfinite(period) else None,
        "data_period_frames": model.data_period_frames_,
        "frame_time": float(model.frame_time_),
        "order": int(model.order),
        "period_error": None if error is None else round(float(error), 4),
        "dropped_reference_pose": [bool(m.dropped_reference_pose) for m in model.motions_],
        "fuzzy_kmeans": {"converged": bool(model.csspdm_.fuzzy_.converged),
                         "evaluations": int(model.csspdm_.fuzzy_.evaluations),
                         "objective": round(float(model.csspdm_.fuzzy_.objective), 6)},
        "warnings": warnings(model),
    }

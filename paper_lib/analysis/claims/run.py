"""Running the protocol: every claim of both versions on one model at each k it is judged at,
over several k-means seeds ("unstable" when they disagree), side by side in worker processes,
and the verdicts as plain JSON for the command line.

The k: the paper's for the motion's kind (run 25, walk 30; Figure 10's 15 is shown for runs
too) and the natural k of our stated rule; a claim the paper states for a particular model is
headlined at that model's k (the protocol's ``headline``). Every model at another k comes
from the fitted model's shape space (:meth:`ShapeSpace.at
<paper_lib.method.space.ShapeSpace.at>`); v2's claim 7 and the 30 fps diagnostic of claim
2a are judged on shape spaces of their own (a PDM keeping 99%, the data resampled), at the
same k.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

from ... import paper
from ...errors import ParameterError
from . import judge_v1 as j
from . import judge_v2 as j2
from . import measures as m
from .protocol import (DEFORMITY_VARIANCE, DIAGNOSTIC_FPS, ELBOW_K_MAX, KINDS, SEEDS, SWEEP_K_MAX, UNSTABLE,
                       VERSIONS, headline, statement)

#: The version the command line and the model's defaults judge by.
CURRENT = "v2"
#: MotionModel parameters of a model judged by the protocol (claim 1a's cost curve to k = 48).
JUDGED = {"k_max": ELBOW_K_MAX}


def judged_k(model, kind: str | None) -> dict:
    """The k each claim is judged at: the paper's for the kind, our natural k, and for a run
    Figure 10's 15. A motion of unknown kind (None) is judged at our natural k only."""
    if kind is not None and kind not in KINDS:
        raise ParameterError(f"kind must be one of {', '.join(KINDS)}; got {kind!r}")
    ks = {"natural_k": model.natural_k_}
    if kind is not None:
        ks = {"paper_k": paper.CLUSTERS[kind], **ks}
    if kind == "run":
        ks["figure_10_k"] = paper.RUN_CLUSTERS_FIGURE_10
    return ks


@dataclass(frozen=True)
class Judgement:
    """Every claim on one model (one seed): ``claims[version][claim][k name]`` is a
    :class:`~.judge.Claim` (version "v1" or "v2"), ``k`` the k each name stands for,
    ``diagnostics[name][k name]`` the diagnostics (claim 2a at 30 fps), ``sweep`` the model at
    every k (claims 4 and 5), ``elbow`` the cost curve's elbow strength (ks, E) (claim 1a),
    ``warnings`` the model's own diagnostics."""

    k: dict
    claims: dict
    sweep: m.KSweep
    elbow: tuple
    warnings: tuple = ()
    diagnostics: dict = None

    def claim(self, number: str, k_name: str, version: str = CURRENT) -> j.Claim:
        return self.claims[version][number][k_name]


def _not_for(kind):
    raise m.NotTestable("the kind of motion is not known: the paper states it for the walk" if kind is None else
                        "the paper states it for the walk")


def judge(model, kind: str | None) -> Judgement:
    """Claims 1a and 2a-7 of both versions on one fitted model (one seed), at every k of
    :func:`judged_k`. One sweep over k (k <= 40) serves claims 4 and 5."""
    ks = judged_k(model, kind)
    sweep = m.k_sweep(model, range(2, min(SWEEP_K_MAX, model.n_frames_ - 1) + 1))
    largest = min(max(ks.values()), model.n_frames_)

    @functools.cache
    def space(name):
        """Claim 7's (a PDM keeping 99%) and claim 2a's diagnostic (30 fps) shape spaces, fitted when first asked."""
        # its cost curve only to k = 3 (the shortest): a model at a larger k then fits its own
        # k-means, the same fit as a cost curve's at that k, so only the k judged are fitted
        if name == "deforming":
            return model.space_.refit(variance_kept=DEFORMITY_VARIANCE, k_max=3)
        frames = int(model.n_frames_ * model.frame_time_ * DIAGNOSTIC_FPS)
        if frames < largest:
            raise m.NotTestable(f"{frames} frames at {DIAGNOSTIC_FPS:g} fps, fewer than k = {largest}")
        return model.space_.refit(fps=DIAGNOSTIC_FPS, k_max=3)

    def at(k, other=None):
        if k not in sweep.ks:
            raise m.NotTestable(f"k = {k} is outside the sweep (k = {sweep.ks[0]}..{sweep.ks[-1]}: k_max and the "
                                f"{model.n_frames_} frames allow no more)")
        return model.space_.at(k, **model.settings) if other is None else space(other).at(k)

    def deforming(k):
        m.require_period(model, cycle=True)  # before fitting a space claim 7 could not use
        return at(k, "deforming")

    walk = kind == "walk"
    per_k = {
        "v1": {
            "2a": lambda k: j.dominance(at(k)),
            "3": lambda k: j.self_starting(at(k)),
            "4": lambda k: j.period_at(model, sweep, k),
            "5a": lambda k: j.uneven_spacing(model, sweep, k),
            "5b": lambda k: j.period_multiples(model, sweep, k),
            "6": lambda k: j.walk_cycle(at(k)) if walk else _not_for(kind),
            "7": lambda k: j.projection(at(k)),
        },
        "v2": {
            "2a": lambda k: j2.dominance(at(k)),
            "3a": lambda k: j2.settles(at(k)),
            "3b": lambda k: j2.startup_quickly(at(k)),
            "4": lambda k: j2.period_at(model, sweep, k),
            "5a": lambda k: j2.uneven_spacing(model, sweep, k),
            "5b": lambda k: j2.period_multiples(model, sweep, k),
            "6a": lambda k: j2.cycle_share(at(k)) if walk else _not_for(kind),
            "6b": lambda k: j2.startup_clusters(at(k)) if walk else _not_for(kind),
            "7a": lambda k: j2.deformity(deforming(k)),
            "7b": lambda k: j2.projection(deforming(k)),
        },
    }
    once = {"v1": lambda: j.natural_k_of(model, kind) if kind else _not_for_kind("1a"),
            "v2": lambda: j2.natural_k_of(model, kind) if kind else _not_for_kind("1a")}
    claims = {}
    for version, verdicts in per_k.items():
        first = j.guarded("1a", once[version])
        claims[version] = {"1a": {name: first for name in ks}}
        for number, verdict in verdicts.items():
            claims[version][number] = {name: j.guarded(number, lambda k=k, v=verdict: v(k)) for name, k in ks.items()}
    diagnostics = {f"2a at {DIAGNOSTIC_FPS:g} fps": {name: j.guarded("2a", lambda k=k: j2.dominance(at(k, "resampled")))
                                                    for name, k in ks.items()}}
    return Judgement(ks, claims, sweep, m.elbow_strength(model.cost_curve_), tuple(model.warnings()), diagnostics)


def _not_for_kind(number):
    raise m.NotTestable("the kind of motion is not known (the paper's k is a run's or a walk's): pass --kind")


def _fit_and_judge(motions, kind, params, seed) -> Judgement:
    from ...method import MotionModel

    return judge(MotionModel(**{**JUDGED, **params, "random_state": seed}).fit(motions).model_, kind)


def judge_seeds(sets, seeds=SEEDS, n_jobs=None, **params) -> list[list[Judgement]]:
    """:func:`judge` on one model per (motions, kind) of ``sets`` and per k-means seed
    (``MotionModel(**params)`` otherwise, its cost curve to k = 48): one list of judgements
    per set, in seed order. The fits run side by side in ``n_jobs`` processes (None: one per
    core)."""
    from ..._parallel import run_tasks

    sets, seeds = list(sets), list(seeds)
    if not seeds:
        raise ParameterError("seeds must name at least one seed")
    done = run_tasks(_fit_and_judge, [(motions, kind, params, s) for motions, kind in sets for s in seeds], n_jobs)
    return [done[i * len(seeds):(i + 1) * len(seeds)] for i in range(len(sets))]


def unanimous(per_seed) -> tuple[str, list[str]]:
    """(the seeds' common verdict, or "unstable" when they differ; each seed's verdict) of a
    list of :class:`~.judge.Claim`, one per seed."""
    each = [c.verdict for c in per_seed]
    return (each[0] if len(set(each)) == 1 else UNSTABLE), each


def across_seeds(judged: list[Judgement], version: str = CURRENT) -> dict:
    """One verdict per claim and k name from several seeds' judgements (:func:`unanimous`):
    {claim: {k name: (verdict, per-seed verdicts)}}."""
    return {number: {name: unanimous([jd.claims[version][number][name] for jd in judged]) for name in by_k}
            for number, by_k in judged[0].claims[version].items()}


def summary(judged: list[Judgement], version: str = CURRENT) -> list[dict]:
    """Plain-JSON claims of several seeds: one object per claim (its halves apart) with
    ``id`` ("5a"), ``number`` (5), ``part``, ``statement``, ``headline`` (the k name the paper
    states it at), ``verdicts`` and ``per_seed`` keyed by k name, and ``figures`` (the first
    seed's numbers, or the reason the claim is not testable)."""
    stable = across_seeds(judged, version)
    rows = []
    for number, by_k in judged[0].claims[version].items():
        lead = headline(number, version)
        rows.append({"id": number, "number": int(number[0]), "part": number[1:] or None,
                     "statement": statement(number), "headline": lead if lead in by_k else "natural_k",
                     "verdicts": {name: v for name, (v, _) in stable[number].items()},
                     "per_seed": {name: each for name, (_, each) in stable[number].items()},
                     "figures": {name: c.ours if c.verdict != j.NOT_TESTABLE else c.figures["why not testable"]
                                 for name, c in by_k.items()}})
    return rows


__all__ = ["CURRENT", "JUDGED", "VERSIONS", "Judgement", "across_seeds", "judge", "judge_seeds", "judged_k", "summary",
           "unanimous"]

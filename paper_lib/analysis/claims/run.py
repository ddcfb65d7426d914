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
from ...method.model import PARAMETERS
from . import measures as m
from .core import Claim, not_testable, rule, verdict_of
from .protocol import (CURRENT, DEFORMITY_VARIANCE, DIAGNOSTIC_FPS, ELBOW_K_MAX, KINDS, SEEDS,
                       SWEEP_K_MAX, UNSTABLE, VERSIONS, headline)

#: MotionModel parameters of a model judged by the protocol (claim 1a's cost curve to k = 48).
JUDGED = {"k_max": ELBOW_K_MAX}
#: The diagnostic of claim 2a (v2): the same verdict on the data resampled to 30 fps.
DIAGNOSTIC = f"2a at {DIAGNOSTIC_FPS:g} fps"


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
    :class:`~.core.Claim`, ``k`` the k each name stands for, ``diagnostics[name][k name]`` the
    diagnostics (claim 2a at 30 fps), ``sweep`` the model at every k (claims 4 and 5),
    ``elbow`` the cost curve's elbow strength (ks, E) (claim 1a), ``warnings`` the model's own
    diagnostics."""

    k: dict
    claims: dict
    sweep: m.KSweep
    elbow: tuple
    warnings: tuple = ()
    diagnostics: dict = None

    def claim(self, number: str, k_name: str, version: str = CURRENT) -> Claim:
        return self.claims[version][number][k_name]


class _Given:
    """What the verdicts of one model are given (:data:`~.core.TAKES`), each model fitted when
    first asked: the model at a k of the sweep, the model at k on claim 7's shape space (a PDM
    keeping 99%), on the data resampled to 30 fps, the sweep itself."""

    def __init__(self, model, kind, ks):
        self.model, self.kind = model, kind
        self.sweep = m.k_sweep(model, range(2, min(SWEEP_K_MAX, model.n_frames_ - 1) + 1))
        self.largest = min(max(ks.values()), model.n_frames_)

    @functools.cached_property
    def deforming_space(self):
        # its cost curve only to k = 3 (the shortest): a model at a larger k then fits its own
        # k-means, the same fit as a cost curve's at that k, so only the k judged are fitted
        return self.model.space_.refit(variance_kept=DEFORMITY_VARIANCE, k_max=3)

    @functools.cached_property
    def resampled_space(self):
        frames = int(self.model.n_frames_ * self.model.frame_time_ * DIAGNOSTIC_FPS)
        if frames < self.largest:
            raise m.NotTestable(f"{frames} frames at {DIAGNOSTIC_FPS:g} fps, fewer than k = {self.largest}")
        return self.model.space_.refit(fps=DIAGNOSTIC_FPS, k_max=3)

    def at(self, k):
        if k not in self.sweep.ks:
            raise m.NotTestable(f"k = {k} is outside the sweep (k = {self.sweep.ks[0]}..{self.sweep.ks[-1]}: k_max and "
                                f"the {self.model.n_frames_} frames allow no more)")
        return self.model.space_.at(k, **self.model.settings)

    def deforming(self, k):
        m.require_period(self.model, cycle=True)  # before fitting a space claim 7 could not use
        self.at(k)
        return self.deforming_space.at(k)

    def resampled(self, k):
        self.at(k)
        return self.resampled_space.at(k)

    def arguments(self, entry, k) -> tuple:
        """The arguments of a registered verdict at k."""
        if entry.walk_only and self.kind != "walk":
            raise m.NotTestable("the kind of motion is not known: the paper states it for the walk" if self.kind is None
                                else "the paper states it for the walk")
        if entry.takes == "once":
            if self.kind is None:
                raise m.NotTestable("the kind of motion is not known (the paper's k is a run's or a walk's): pass --kind")
            return self.model, self.kind
        if entry.takes == "sweep":
            return self.model, self.sweep, k
        return (getattr(self, entry.takes)(k),)


def _judge_one(version: str, claim: str, given: _Given, k, model_of=None) -> Claim:
    """One registered verdict at k ("not testable" when what it is given cannot be had)."""
    entry = verdict_of(claim, version)
    try:
        arguments = (model_of(k),) if model_of else given.arguments(entry, k)
    except m.NotTestable as exc:
        return not_testable(claim, rule(version, claim).paper, str(exc))
    return entry.judge(*arguments)


def judge(model, kind: str | None) -> Judgement:
    """Every claim of every version that is judged per model, on one fitted model (one seed),
    at every k of :func:`judged_k`, as each version's protocol lists them; a claim judged once
    (claim 1a: about the natural k itself) once. One sweep over k (k <= 40) serves claims 4
    and 5."""
    ks = judged_k(model, kind)
    given = _Given(model, kind, ks)
    claims = {}
    for version, rules in VERSIONS.items():
        claims[version] = {}
        for r in rules:
            if verdict_of(r.claim, version).takes == "sets":
                continue
            if r.once:
                one = _judge_one(version, r.claim, given, None)
                claims[version][r.claim] = {name: one for name in ks}
            else:
                claims[version][r.claim] = {name: _judge_one(version, r.claim, given, k) for name, k in ks.items()}
    diagnostics = {DIAGNOSTIC: {name: _judge_one("v2", "2a", given, k, given.resampled) for name, k in ks.items()}}
    return Judgement(ks, claims, given.sweep, m.elbow_strength(model.cost_curve_), tuple(model.warnings()), diagnostics)


#: What the claims judged across models compare, read off one fitted model: claim 1b its natural
#: k, claim 2b its mean self-transition probability.
ACROSS = {"1b": lambda model: int(model.natural_k_), "2b": lambda model: float(m.self_transitions(model).mean())}


def across(claim: str, walks: dict, runs: dict, version: str = CURRENT) -> Claim:
    """A claim judged across models (1b, 2b; :data:`ACROSS`) on fitted models: ``walks`` and
    ``runs`` map a label to a model."""
    value = ACROSS[claim]
    return verdict_of(claim, version).judge({n: value(w) for n, w in walks.items()}, {n: value(r) for n, r in runs.items()})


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
    list of :class:`~.core.Claim`, one per seed."""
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
                     "statement": rule(version, number).paper, "headline": lead if lead in by_k else "natural_k",
                     "verdicts": {name: v for name, (v, _) in stable[number].items()},
                     "per_seed": {name: each for name, (_, each) in stable[number].items()},
                     "figures": {name: c.found for name, c in by_k.items()}})
    return rows


UNKNOWN_KIND = ("the kind of motion is not known (a BVH path has no description): judged at the natural k only; "
                "pass --kind run or --kind walk for the paper's k")


def report(names, motions, kind: str | None, seeds, version: str = CURRENT, **params) -> dict:
    """Every claim on one model of ``motions`` (named ``names``) per k-means seed, as the plain
    JSON of ``python -m paper_lib claims``: the kind, the k judged at, the claims of ``version``
    (:func:`summary`) and the model's warnings."""
    seeds = list(seeds)
    judged = judge_seeds([(motions, kind)], seeds, **params)[0]
    first = judged[0]
    return {"motions": list(names), "kind": kind, "protocol": version, "seeds": seeds,
            "natural_k": first.k["natural_k"], "natural_k_per_seed": [j.k["natural_k"] for j in judged],
            "paper_k": first.k.get("paper_k"), "judged_at": first.k, "order": params.get("order", PARAMETERS["order"]),
            "claims": summary(judged, version), "warnings": ([UNKNOWN_KIND] if kind is None else []) + list(first.warnings)}


__all__ = ["ACROSS", "DIAGNOSTIC", "JUDGED", "across", "Judgement", "across_seeds", "judge", "judge_seeds", "judged_k", "summary", "unanimous"]

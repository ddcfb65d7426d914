"""Running the protocol: every claim on one model at each k it is judged at, over several
k-means seeds ("unstable" when they disagree), side by side in worker processes, and the
verdicts as plain JSON for the command line.

The k: the paper's for the motion's kind (run 25, walk 30; Figure 10's 15 is shown for runs
too) and the natural k of our stated rule; a claim the paper states for a particular model is
headlined at that model's k (:data:`~.protocol.HEADLINE`). Every model at another k comes
from the fitted model's shape space (:meth:`ShapeSpace.at
<paper_lib.method.space.ShapeSpace.at>`), so steps 1-4 are fitted once per seed.
"""

from __future__ import annotations

from dataclasses import dataclass

from ... import paper
from ...errors import ParameterError
from . import judge as j
from . import measures as m
from .protocol import HEADLINE, KINDS, SEEDS, UNSTABLE, statement


def judged_k(model, kind: str) -> dict:
    """The k each claim is judged at: the paper's for the kind, our natural k, and for a run
    Figure 10's 15."""
    if kind not in KINDS:
        raise ParameterError(f"kind must be one of {', '.join(KINDS)}; got {kind!r}")
    ks = {"paper_k": paper.CLUSTERS[kind], "natural_k": model.natural_k_}
    if kind == "run":
        ks["figure_10_k"] = paper.RUN_CLUSTERS_FIGURE_10
    return ks


@dataclass(frozen=True)
class Judgement:
    """Every claim on one model (one seed): ``claims[claim][k name]`` is a
    :class:`~.judge.Claim`, ``k`` the k each name stands for, ``sweep`` the model at every k
    (claims 4 and 5), ``elbow`` the cost curve's elbow strength (ks, E) (claim 1a),
    ``warnings`` the model's own diagnostics."""

    k: dict
    claims: dict
    sweep: m.KSweep
    elbow: tuple
    warnings: tuple = ()


def judge(model, kind: str) -> Judgement:
    """Claims 1a and 2a-7 on one fitted model (one seed), at every k of :func:`judged_k`. One
    sweep over k serves claims 4 and 5."""
    ks = judged_k(model, kind)
    sweep = m.k_sweep(model)

    def at(k):
        if k not in sweep.ks:
            raise m.NotTestable(f"k = {k} is outside the sweep (k = {sweep.ks[0]}..{sweep.ks[-1]}: k_max and the "
                                f"{model.n_frames_} frames allow no more)")
        return model.with_clusters(k)

    def walk_only(k):
        if kind != "walk":
            raise m.NotTestable("the paper states it for the walk")
        return j.walk_cycle(at(k))

    per_k = {
        "2a": lambda k: j.dominance(at(k)),
        "3": lambda k: j.self_starting(at(k)),
        "4": lambda k: j.period_at(model, sweep, k),
        "5a": lambda k: j.uneven_spacing(model, sweep, k),
        "5b": lambda k: j.period_multiples(model, sweep, k),
        "6": walk_only,
        "7": lambda k: j.projection(at(k)),
    }
    once = j.natural_k_of(model, kind)
    out = {"1a": {name: once for name in ks}}
    for number, verdict in per_k.items():
        out[number] = {name: j.guarded(number, lambda k=k, v=verdict: v(k)) for name, k in ks.items()}
    return Judgement(ks, out, sweep, m.elbow_strength(model.cost_curve_), tuple(model.warnings()))


def _fit_and_judge(motions, kind, params, seed) -> Judgement:
    from ...method import MotionModel

    return judge(MotionModel(**{**params, "random_state": seed}).fit(motions), kind)


def judge_seeds(sets, seeds=SEEDS, n_jobs=None, **params) -> list[list[Judgement]]:
    """:func:`judge` on one model per (motions, kind) of ``sets`` and per k-means seed
    (``MotionModel(**params)`` otherwise): one list of judgements per set, in seed order.
    The fits run side by side in ``n_jobs`` processes (None: one per core)."""
    from joblib import Parallel, delayed

    from ...method.clustering import available_cores

    sets, seeds = list(sets), list(seeds)
    if not seeds:
        raise ParameterError("seeds must name at least one seed")
    tasks = [(motions, kind, s) for motions, kind in sets for s in seeds]
    jobs = min(n_jobs or available_cores(), len(tasks))
    done = Parallel(n_jobs=jobs)(delayed(_fit_and_judge)(mo, kind, params, s) for mo, kind, s in tasks)
    return [done[i * len(seeds):(i + 1) * len(seeds)] for i in range(len(sets))]


def unanimous(per_seed) -> tuple[str, list[str]]:
    """(the seeds' common verdict, or "unstable" when they differ; each seed's verdict) of a
    list of :class:`~.judge.Claim`, one per seed."""
    each = [c.verdict for c in per_seed]
    return (each[0] if len(set(each)) == 1 else UNSTABLE), each


def across_seeds(judged: list[Judgement]) -> dict:
    """One verdict per claim and k name from several seeds' judgements (:func:`unanimous`):
    {claim: {k name: (verdict, per-seed verdicts)}}."""
    return {number: {name: unanimous([jd.claims[number][name] for jd in judged]) for name in by_k}
            for number, by_k in judged[0].claims.items()}


def summary(judged: list[Judgement]) -> list[dict]:
    """Plain-JSON claims of several seeds: one object per claim (claim 5's halves apart) with
    ``id`` ("5a"), ``number`` (5), ``part``, ``statement``, ``headline`` (the k name the paper
    states it at), ``verdicts`` and ``per_seed`` keyed by k name, and ``figures`` (the first
    seed's numbers, or the reason the claim is not testable)."""
    stable = across_seeds(judged)
    rows = []
    for number, by_k in judged[0].claims.items():
        rows.append({"id": number, "number": int(number[0]), "part": number[1:] or None,
                     "statement": statement(number), "headline": HEADLINE[number],
                     "verdicts": {name: v for name, (v, _) in stable[number].items()},
                     "per_seed": {name: each for name, (_, each) in stable[number].items()},
                     "figures": {name: c.ours if c.verdict != j.NOT_TESTABLE else c.figures["why not testable"]
                                 for name, c in by_k.items()}})
    return rows

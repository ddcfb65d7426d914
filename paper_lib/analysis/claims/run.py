"""Running the protocol: every claim of every version on one model at each k it is judged at,
over several k-means seeds ("unstable" when they disagree), side by side in worker processes,
the current version's verdicts again under each perturbation of its robustness check, and the
verdicts as plain JSON for the command line.

The k: the paper's for the motion's kind (run 25, walk 30; Figure 10's 15 is shown for runs
too) and the natural k of our stated rule; a claim the paper states for a particular model is
headlined at that model's k (the protocol's ``headline``). Every model at another k comes
from the fitted model's shape space (:meth:`ShapeSpace.at
<paper_lib.method.space.ShapeSpace.at>`); claim 7 (v2, v3) and the 30 fps diagnostic of claim
2a are judged on shape spaces of their own (a PDM keeping 99%, the data resampled), at the
same k.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field

from ... import paper
from ...errors import ParameterError
from ...method.model import PARAMETERS
from . import measures as m
from .core import Claim, margin_order, not_testable, rule, scaled, verdict_of
from .protocol import (CONCLUDING, CURRENT, DEFORMITY_VARIANCE, DIAGNOSTIC_FPS, ELBOW_K_MAX, KINDS, MARGINS,
                       NOT_TESTABLE, PATCH_VARIANCE, ROBUSTNESS, ROBUSTNESS_FPS, ROBUSTNESS_SEEDS, SEEDS, SWEEP_END_CLAIMS,
                       SWEEP_END_FACTOR, SWEEP_K_MAX, THRESHOLD_FACTORS, UNSTABLE, VERSIONS, WRITTEN, headline)

#: MotionModel parameters of a model judged by the protocol (claim 1a's cost curve to k = 48).
JUDGED = {"k_max": ELBOW_K_MAX}
#: The diagnostic of claim 2a (v2): the same verdict on the data resampled to 30 fps.
DIAGNOSTIC = f"2a at {DIAGNOSTIC_FPS:g} fps"
#: Where the sweep of claims 4 and 5 ends in the versions that fix it (k = 2..40); a later
#: version sweeps to :func:`~.measures.sweep_end` of each reference k.
FIXED_SWEEP_END = {"v1": SWEEP_K_MAX, "v2": SWEEP_K_MAX}
#: The names of the perturbations that refit the model (robustness).
SEEDS_LABEL = f"seeds {ROBUSTNESS_SEEDS[0]}-{ROBUSTNESS_SEEDS[-1]}"
FPS_LABEL = f"{ROBUSTNESS_FPS:g} fps"
SWEEP_LABEL = f"sweep end x{SWEEP_END_FACTOR:g}"


def threshold_label(name: str, factor: float) -> str:
    return f"{name} x{factor:g}"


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
    diagnostics (claim 2a at 30 fps), ``sweep`` the model at every k to 40 (claims 4 and 5 of
    v1 and v2), ``elbow`` the cost curve's elbow strength (ks, E) (claim 1a), ``warnings`` the
    model's own diagnostics, ``values[version][claim][k name]`` what a claim judged across
    models reads of this one, ``perturbed[version][claim][k name]`` the verdicts of each version
    of :data:`~.protocol.ROBUSTNESS` with
    each threshold moved and the sweep's end shortened ({perturbation: verdict}), ``strides``
    how many of its own periods the training set holds (None without a period), ``seed`` the
    model's k-means seed."""

    k: dict
    claims: dict
    sweep: m.KSweep
    elbow: tuple
    warnings: tuple = ()
    diagnostics: dict = None
    values: dict = field(default_factory=dict)
    perturbed: dict = field(default_factory=dict)
    strides: float | None = None
    seed: int | None = None

    def claim(self, number: str, k_name: str, version: str = CURRENT) -> Claim:
        return self.claims[version][number][k_name]


class _Given:
    """What the verdicts of one model are given (:data:`~.core.TAKES`), each model fitted when
    first asked: the model at a k of the sweep, the model at k on claim 7's shape space (a PDM
    keeping 99%; v3's patches keeping 95%), on the data resampled to 30 fps, the sweep itself
    (one, to the farthest end any version judged needs; each version reads it to its own end)."""

    def __init__(self, model, kind, ks, versions):
        self.model, self.kind, self.ks = model, kind, ks
        ends = [self._end(v, k) for v in versions for k in ks.values()] + [min(max(ks.values()), model.n_frames_ - 1)]
        self.sweep = m.k_sweep(model, range(2, max(ends) + 1))
        self.largest = min(max(ks.values()), model.n_frames_)

    def _end(self, version, k, factor=1.0) -> int:
        if version in FIXED_SWEEP_END:
            return int(min(FIXED_SWEEP_END[version], self.model.n_frames_ - 1) * factor)
        return m.sweep_end(self.model, k, factor)

    def sweep_for(self, version, k, factor=1.0) -> m.KSweep:
        """The sweep a version's claims 4 and 5 read at reference k (``factor``: its end moved)."""
        return self.sweep.upto(self._end(version, k, factor))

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

    def patched(self, k):
        m.require_period(self.at(k), cycle=True)  # before fitting a space claim 7 could not use
        return self.deforming_space.at(k, **{**self.model.settings, "patch_variance_kept": PATCH_VARIANCE})

    def resampled(self, k):
        self.at(k)
        return self.resampled_space.at(k)

    def arguments(self, entry, k, end_factor=1.0) -> tuple:
        """The arguments of a registered verdict at k (``end_factor``: the sweep's end moved)."""
        if entry.walk_only and self.kind != "walk":
            raise m.NotTestable("the kind of motion is not known: the paper states it for the walk" if self.kind is None
                                else "the paper states it for the walk")
        if entry.takes == "once":
            if self.kind is None:
                raise m.NotTestable("the kind of motion is not known (the paper's k is a run's or a walk's): pass --kind")
            return self.model, self.kind
        if entry.takes == "sweep":
            return self.model, self.sweep_for(entry.version, k, end_factor), k
        return (getattr(self, entry.takes)(k),)

    def reads(self, entry, k):
        """What a claim judged across models reads of this model at k (the fitted model itself
        when k is None); None when the model at k cannot be had."""
        try:
            return entry.reads(self.model if k is None else self.at(k))
        except m.NotTestable:
            return None


def _judge_one(version: str, claim: str, given: _Given, k, model_of=None) -> Claim:
    """One registered verdict at k ("not testable" when what it is given cannot be had)."""
    entry = verdict_of(claim, version)
    try:
        arguments = (model_of(k),) if model_of else given.arguments(entry, k)
    except m.NotTestable as exc:
        return not_testable(claim, rule(version, claim).paper, str(exc))
    return entry.judge(*arguments)


def perturbation_labels(entry) -> list[str]:
    """The perturbations a verdict is judged again under in this process: each threshold moved
    by each factor, and for a claim of the sweep the sweep's end shortened."""
    labels = [threshold_label(n, f) for n in entry.thresholds for f in THRESHOLD_FACTORS]
    return labels + ([SWEEP_LABEL] if entry.claim in SWEEP_END_CLAIMS else [])


def _perturbed(version: str, claim: str, given: _Given, k) -> dict:
    """{perturbation: verdict} of one claim at k (:func:`perturbation_labels`)."""
    entry = verdict_of(claim, version)
    try:
        arguments = given.arguments(entry, k)
    except m.NotTestable:
        return {label: NOT_TESTABLE for label in perturbation_labels(entry)}
    out = {threshold_label(n, f): entry.judge(*arguments, **{n: scaled(v, f)}).verdict
           for n, v in entry.thresholds.items() for f in THRESHOLD_FACTORS}
    if entry.claim in SWEEP_END_CLAIMS:
        out[SWEEP_LABEL] = entry.judge(*given.arguments(entry, k, SWEEP_END_FACTOR)).verdict
    return out


def judge(model, kind: str | None, versions=None, perturb: bool = True) -> Judgement:
    """Every claim of ``versions`` (default: every version) that is judged per model, on one
    fitted model (one seed), at every k of :func:`judged_k`, as each version's protocol lists
    them; a claim judged once (claim 1a: about the natural k itself) once; with ``perturb``, those
    of :data:`~.protocol.ROBUSTNESS` again with each threshold moved and the sweep's end shortened. One sweep
    over k serves claims 4 and 5 of every version."""
    versions = tuple(VERSIONS) if versions is None else tuple(versions)
    ks = judged_k(model, kind)
    given = _Given(model, kind, ks, versions)
    claims, values, perturbed = {}, {}, {}
    for version in versions:
        claims[version], values[version] = {}, {}
        for r in WRITTEN[version]:
            entry = verdict_of(r.claim, version)
            if entry.takes == "sets":
                values[version][r.claim] = {name: given.reads(entry, None if r.once else k) for name, k in ks.items()}
            elif r.once:
                one = _judge_one(version, r.claim, given, None)
                claims[version][r.claim] = {name: one for name in ks}
                if perturb and version in ROBUSTNESS:
                    once = _perturbed(version, r.claim, given, None)
                    perturbed.setdefault(version, {})[r.claim] = {name: once for name in ks}
            else:
                claims[version][r.claim] = {name: _judge_one(version, r.claim, given, k) for name, k in ks.items()}
                if perturb and version in ROBUSTNESS:
                    perturbed.setdefault(version, {})[r.claim] = {name: _perturbed(version, r.claim, given, k)
                                                                  for name, k in ks.items()}
    diagnostics = ({DIAGNOSTIC: {name: _judge_one("v2", "2a", given, k, given.resampled) for name, k in ks.items()}}
                   if "v2" in versions else {})
    strides = None if model.data_period_frames_ is None else m.strides(model)
    capped = given.sweep.ks[~given.sweep.converged]
    warnings = tuple(model.warnings()) + ((f"fuzzy k-means stopped at its cap before converging at k = "
                                           f"{', '.join(map(str, capped))} of the sweep: those models are not fuzzy "
                                           f"k-means solutions",) if len(capped) else ())
    return Judgement(ks, claims, given.sweep.upto(min(SWEEP_K_MAX, model.n_frames_ - 1)), m.elbow_strength(model.cost_curve_),
                     warnings, diagnostics, values, perturbed, strides, model.space_.random_state)


def across(claim: str, walks: dict, runs: dict, version: str = CURRENT, **thresholds) -> Claim:
    """A claim judged across models (1b, 2b) on fitted models: ``walks`` and ``runs`` map a
    label to a model; each is read as the version's verdict reads it (its ``reads``)."""
    entry = verdict_of(claim, version)
    return entry.judge({n: entry.reads(w) for n, w in walks.items()}, {n: entry.reads(r) for n, r in runs.items()},
                       **thresholds)


def _fit_and_judge(motions, kind, params, seed, versions=None, perturb=True) -> Judgement:
    from ...method import MotionModel

    return judge(MotionModel(**{**JUDGED, **params, "random_state": seed}).fit(motions).model_, kind, versions, perturb)


def judge_seeds(sets, seeds=SEEDS, n_jobs=None, versions=None, perturb=True, **params) -> list[list[Judgement]]:
    """:func:`judge` on one model per (motions, kind) of ``sets`` and per k-means seed
    (``MotionModel(**params)`` otherwise, its cost curve to k = 48): one list of judgements
    per set, in seed order. The fits run side by side in ``n_jobs`` processes (None: one per
    core)."""
    return judge_batches([(sets, seeds, versions, perturb, params)], n_jobs)[0]


def judge_batches(batches, n_jobs=None, progress=None) -> list[list[list[Judgement]]]:
    """Several :func:`judge_seeds` in one pool of processes: each batch is (sets, seeds,
    versions, perturb, params); per batch, one list of judgements per set, in seed order.
    ``progress``: called with (fits judged, fits) as each finishes."""
    from ..._parallel import run_tasks

    tasks, shapes = [], []
    for sets, seeds, versions, perturb, params in batches:
        sets, seeds = list(sets), list(seeds)
        if not seeds:
            raise ParameterError("seeds must name at least one seed")
        tasks += [(motions, kind, params, s, versions, perturb) for motions, kind in sets for s in seeds]
        shapes.append((len(sets), len(seeds)))
    done, out = run_tasks(_fit_and_judge, tasks, n_jobs, progress), []
    for n_sets, n_seeds in shapes:
        out.append([done[i * n_seeds:(i + 1) * n_seeds] for i in range(n_sets)])
        done = done[n_sets * n_seeds:]
    return out


def robustness_batches(sets, versions, seeds=SEEDS, **params) -> list[tuple]:
    """The refits of the robustness check of ``versions`` (a version or several, judged on the
    same refits), as :func:`judge_batches` batches: with seeds 5-9 in place of ``seeds``, and on
    the data resampled to 60 fps with ``seeds``."""
    versions = (versions,) if isinstance(versions, str) else tuple(versions)
    return [(sets, ROBUSTNESS_SEEDS, versions, False, params),
            (sets, seeds, versions, False, {**params, "fps": ROBUSTNESS_FPS})]


def common(verdicts) -> str:
    """The seeds' common verdict, or "unstable" when they differ."""
    verdicts = list(verdicts)
    return verdicts[0] if len(set(verdicts)) == 1 else UNSTABLE


def unanimous(per_seed) -> tuple[str, list[str]]:
    """(the seeds' common verdict, or "unstable" when they differ; each seed's verdict) of a
    list of :class:`~.core.Claim`, one per seed."""
    each = [c.verdict for c in per_seed]
    return common(each), each


def across_seeds(judged: list[Judgement], version: str = CURRENT) -> dict:
    """One verdict per claim and k name from several seeds' judgements (:func:`unanimous`):
    {claim: {k name: (verdict, per-seed verdicts)}}."""
    return {number: {name: unanimous([jd.claims[version][number][name] for jd in judged]) for name in by_k}
            for number, by_k in judged[0].claims[version].items()}


def perturbed_verdicts(judged, alt_seeds=None, resampled=None, version: str = CURRENT) -> dict:
    """The current version's verdicts under every perturbation, each over its seeds:
    {claim: {k name: {perturbation: verdict}}}: the thresholds and the sweep's end from
    ``judged`` (seeds 0-4), seeds 5-9 from ``alt_seeds``, 60 fps from ``resampled`` (each a
    list of judgements, one per seed, or None when not run)."""
    out = {}
    for number, by_k in judged[0].claims[version].items():
        out[number] = {}
        for name in by_k:
            got = {label: common(jd.perturbed[version][number][name][label] for jd in judged)
                   for label in judged[0].perturbed.get(version, {}).get(number, {}).get(name, {})}
            for label, other in ((SEEDS_LABEL, alt_seeds), (FPS_LABEL, resampled)):
                if other:
                    got[label] = common(jd.claims[version][number][name].verdict for jd in other)
            out[number][name] = got
    return out


def nearest_margin(per_seed, seeds) -> dict | None:
    """The deciding test nearest its threshold (:attr:`~.core.Claim.nearest`) over several
    seeds' :class:`~.core.Claim` (``seeds`` names each one's k-means seed), as JSON with its
    seed; None when no seed applied one."""
    best = [(margin_order(t), i, t)
            for i, c in enumerate(per_seed) if c.verdict != NOT_TESTABLE for t in [c.nearest] if t is not None]
    if not best:
        return None
    _, i, t = min(best, key=lambda x: (x[0], x[1]))
    return {**t.as_json(), "seed": seeds[i]}


def summary(judged: list[Judgement], version: str = CURRENT, perturbed: dict | None = None) -> list[dict]:
    """Plain-JSON claims of several seeds: one object per claim (its halves apart) with
    ``id`` ("5a"), ``number`` (5), ``part``, ``statement``, ``headline`` (the k name the paper
    states it at), ``verdicts`` and ``per_seed`` keyed by k name, ``figures`` (the first
    seed's numbers, or the reason the claim is not testable); for a version that states its
    margins (:data:`~.protocol.MARGINS`), ``margin`` (the deciding test nearest its threshold
    over the seeds), for a claim with more than one measure ``by_measure`` (each measure's
    verdict over the seeds, by k name) and, given the ``perturbed`` verdicts
    (:func:`perturbed_verdicts`), ``robust`` (no perturbation changes the verdict) and
    ``perturbed``."""
    stable = across_seeds(judged, version)
    rows = []
    for number, by_k in judged[0].claims[version].items():
        lead = headline(number, version)
        row = {"id": number, "number": int(number[0]), "part": number[1:] or None,
               "statement": rule(version, number).paper, "headline": lead if lead in by_k else "natural_k",
               "verdicts": {name: v for name, (v, _) in stable[number].items()},
               "per_seed": {name: each for name, (_, each) in stable[number].items()},
               "figures": {name: c.found for name, c in by_k.items()}}
        measures = {name: [n for n, _ in c.by_measure] for name, c in by_k.items() if c.by_measure}
        if measures:
            row["by_measure"] = {name: {n: common(dict(jd.claims[version][number][name].by_measure).get(n, NOT_TESTABLE)
                                                  for jd in judged) for n in ns} for name, ns in measures.items()}
        if version in MARGINS:
            row["margin"] = {name: nearest_margin([jd.claims[version][number][name] for jd in judged],
                                                  [jd.seed for jd in judged]) for name in by_k}
        if perturbed is not None:
            row["robust"] = {name: all(v == row["verdicts"][name] for v in perturbed[number][name].values())
                             for name in by_k}
            row["perturbed"] = perturbed[number]
        rows.append(row)
    return rows


UNKNOWN_KIND = ("the kind of motion is not known (a BVH path has no description): judged at the natural k only; "
                "pass --kind run or --kind walk for the paper's k")


def report(names, motions, kind: str | None, seeds, version: str = CURRENT, robustness: bool = True,
           progress=None, **params) -> dict:
    """Every claim on one model of ``motions`` (named ``names``) per k-means seed, as the plain
    JSON of ``python -m paper_lib claims``: the kind, the k judged at, the claims of ``version``
    (:func:`summary`) and the model's warnings; for the current version with ``robustness``,
    each verdict judged again under the protocol's perturbations (``robust``, ``perturbed``;
    the refits, seeds 5-9 and 60 fps, in the same pool of processes). ``progress``: as
    :func:`judge_batches`'s."""
    seeds = list(seeds)
    robust = robustness and version in ROBUSTNESS
    batches = [([(motions, kind)], seeds, (version,), robust, params)]
    if robust:
        batches += robustness_batches([(motions, kind)], version, seeds, **params)
    done = judge_batches(batches, progress=progress)
    judged = done[0][0]
    perturbed = perturbed_verdicts(judged, done[1][0], done[2][0], version) if robust else None
    first = judged[0]
    return {"motions": list(names), "kind": kind, "protocol": version, "seeds": seeds,
            "natural_k": first.k["natural_k"], "natural_k_per_seed": [j.k["natural_k"] for j in judged],
            "paper_k": first.k.get("paper_k"), "judged_at": first.k, "order": params.get("order", PARAMETERS["order"]),
            **({"perturbations": list(CONCLUDING[version].perturbations)} if robust else {}),
            "claims": summary(judged, version, perturbed),
            "warnings": ([UNKNOWN_KIND] if kind is None else []) + list(first.warnings)}


__all__ = ["DIAGNOSTIC", "FIXED_SWEEP_END", "FPS_LABEL", "JUDGED", "Judgement", "SEEDS_LABEL", "SWEEP_LABEL", "across",
           "across_seeds", "common", "judge", "judge_batches", "judge_seeds", "judged_k", "nearest_margin",
           "perturbation_labels", "perturbed_verdicts", "report", "robustness_batches", "summary", "threshold_label",
           "unanimous"]

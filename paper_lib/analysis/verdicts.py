"""The claims protocol, both versions (:mod:`paper_lib.analysis.claims.protocol`), run on
every registered walk and run and on protocol v2's multi-take run models, over several k-means
seeds: the verdict matrix (model sets x claims, at each k, per version), the claims that
compare sets (1b, 2b), "holds on N of M testable sets" per claim, the cells that moved from
v1 to v2, and the run verdicts that change between single takes and their multi-take model.

Each version is tallied on the sets it judges: v1 on every registered trial as one take, v2
on the walks (single takes) and the run models (several takes of one subject); the single-take
runs are shown beside.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .. import paper
from ..data import load_trial, registry
from . import claims, study
from .claims.protocol import AMENDMENTS, DEFORMITY_VARIANCE, RUN_MODELS

#: The k names of the matrix, in order (runs are also judged at Figure 10's k).
K_NAMES = ("paper_k", "natural_k")
#: The matrix's columns per version: every claim judged per model, from the protocol.
CLAIMS = {version: claims.per_model(version) for version in claims.VERSIONS}
#: Where a v1 claim went in v2: itself, or its parts.
V2_OF = {c: claims.successors(c, "v1", "v2") for c in CLAIMS["v1"]}


def protocol_sets() -> dict:
    """{name: (trials, kind)}: every registered trial as one take, then protocol v2's run models."""
    trials = registry()
    sets = {t: ((t,), trials[t].kind) for t in sorted(trials)}
    return sets | {name: (members, "run") for name, members in RUN_MODELS.items()}


@dataclass(frozen=True)
class Matrix:
    """The protocol on several model sets: ``judged[set]`` holds one
    :class:`~paper_lib.analysis.claims.Judgement` per seed; ``stable[version][set][claim][k
    name]`` is (verdict over the seeds, per-seed verdicts); ``members[set]`` the trials of a set."""

    sets: tuple[str, ...]
    members: dict
    kinds: dict
    seeds: tuple[int, ...]
    judged: dict
    stable: dict

    def verdict(self, name: str, claim: str, k_name: str, version: str = claims.CURRENT) -> str:
        return self.stable[version][name][claim][k_name][0]

    def headline_sets(self, version: str = claims.CURRENT) -> tuple[str, ...]:
        """The sets a version is tallied on: v1 every single take, v2 the walks and the run models."""
        single = tuple(s for s in self.sets if len(self.members[s]) == 1)
        if version == "v1":
            return single
        return tuple(s for s in single if self.kinds[s] == "walk") + tuple(s for s in self.sets if len(self.members[s]) > 1)

    def single_takes(self, kind: str) -> tuple[str, ...]:
        return tuple(s for s in self.sets if len(self.members[s]) == 1 and self.kinds[s] == kind)

    def cross_set(self, version: str = claims.CURRENT) -> dict:
        """Claims 1b and 2b over the version's sets, per k name (2b) and once (1b), each judged
        per seed and "unstable" when the seeds disagree: {claim: {k name: (verdict, per-seed
        verdicts, first seed's Claim)}}."""
        sets = self.headline_sets(version)
        walks = [s for s in sets if self.kinds[s] == "walk"]
        runs = [s for s in sets if self.kinds[s] == "run"]

        def combine(per_seed):
            return (*claims.unanimous(per_seed), per_seed[0])

        needs_more, darker = (claims.verdict_of(c, version).judge for c in ("1b", "2b"))
        out = {"1b": {"natural_k": combine([needs_more(
            {s: self.judged[s][i].k["natural_k"] for s in walks},
            {s: self.judged[s][i].k["natural_k"] for s in runs}) for i in range(len(self.seeds))])}, "2b": {}}
        for name in K_NAMES:
            def mean_pii(s, i):
                return self.judged[s][i].claim("2a", name, version).figures.get("mean p_ii")

            out["2b"][name] = combine([darker(
                {s: mean_pii(s, i) for s in walks if mean_pii(s, i) is not None},
                {s: mean_pii(s, i) for s in runs if mean_pii(s, i) is not None}) for i in range(len(self.seeds))])
        return out

    def tally(self, claim: str, k_name: str, version: str = claims.CURRENT, sets=None) -> dict:
        """How many of the version's sets (or ``sets``) give each verdict for a claim at a k
        name; ``tested`` leaves out "not testable"."""
        got = [self.verdict(s, claim, k_name, version) for s in (sets or self.headline_sets(version))]
        counts = {v: got.count(v) for v in claims.VERDICTS}
        counts["tested"] = len(got) - counts[claims.NOT_TESTABLE]
        return counts

    def moved(self) -> list[tuple]:
        """The cells whose verdict moved from v1 to v2, on the single takes both versions
        judge: (set, k name, v1 claim, v1 verdict, v2 claim, v2 verdict, the amendment)."""
        out = []
        for s in self.headline_sets("v1"):
            for old in self.stable["v1"][s]:
                for new in V2_OF.get(old, (old,)):
                    for name in K_NAMES:
                        before, after = self.verdict(s, old, name, "v1"), self.verdict(s, new, name, "v2")
                        if before != after:
                            out.append((s, name, old, before, new, after, amendment_of(old, new)))
        return out

    def take_changes(self) -> list[tuple]:
        """Under v2, the verdicts of each run model against those of its single takes:
        (model, claim, k name, the model's verdict, {take: verdict}) where a take differs."""
        out = []
        for s in self.sets:
            if len(self.members[s]) < 2:
                continue
            for c in self.stable["v2"][s]:
                for name in K_NAMES:
                    mine = self.verdict(s, c, name, "v2")
                    takes = {t: self.verdict(t, c, name, "v2") for t in self.members[s] if t in self.stable["v2"]}
                    if any(v != mine for v in takes.values()):
                        out.append((s, c, name, mine, takes))
        return out


def amendment_of(old: str, new: str) -> str:
    """The amendments (A1, A2, ... in the order of the table) that bear on a v1 claim and its v2 successor."""
    hits = [f"A{i}" for i, a in enumerate(AMENDMENTS, 1) if {old, new} & set(a.claims.replace(",", " ").split())]
    return ", ".join(hits) or "-"


def run(sets=None, seeds=claims.SEEDS, n_jobs=None, **params) -> Matrix:
    """The protocol (both versions) on every set of ``sets`` ({name: (trials, kind)}, default
    :func:`protocol_sets`), one model per set and seed, with ``MotionModel(**params)``
    otherwise at the protocol's settings."""
    sets = protocol_sets() if sets is None else sets
    names = tuple(sets)
    work = [([load_trial(t) for t in sets[n][0]], sets[n][1]) for n in names]
    judged = dict(zip(names, claims.judge_seeds(work, seeds, n_jobs, **params)))
    stable = {v: {n: claims.across_seeds(judged[n], v) for n in names} for v in claims.VERSIONS}
    return Matrix(names, {n: tuple(sets[n][0]) for n in names}, {n: sets[n][1] for n in names}, tuple(seeds),
                  judged, stable)


def seed_spread(matrix: Matrix, name: str, claim: str, k_name: str, figure: str, version: str = claims.CURRENT):
    """(mean, standard deviation, seeds) of one of a claim's figures over the seeds that could
    measure it, or None when none could."""
    values = [jd.claim(claim, k_name, version).figures.get(figure) for jd in matrix.judged[name]]
    values = [v for v in values if v is not None]
    return (float(np.mean(values)), float(np.std(values)), len(values)) if values else None


@dataclass(frozen=True)
class Calibration:
    """The gain rule's tolerances that reproduce the paper's k on one set at one variance kept."""

    trial: str
    variance_kept: float
    n_modes: int
    natural_k: int
    paper_k: int
    tolerance: tuple | None  # (low, high] as fractions of cost(1); None: no tolerance gives it
    period_error: float  # at the natural k


def calibrations(matrix: Matrix, variances=(0.95, 0.99)) -> list[Calibration]:
    """Claim 1's calibration, reported and never used as a default: for each set the current
    version judges and each variance kept, the tolerances at which the gain rule gives the
    paper's k."""
    rows = []
    for s in matrix.headline_sets():
        k = paper.CLUSTERS[matrix.kinds[s]]
        for v in variances:
            m = study.model(s, variance_kept=v)
            rows.append(Calibration(s, v, m.n_modes_, m.natural_k_, k, claims.calibration(m.cost_curve_, k),
                                    m.period_error()))
    return rows


@lru_cache(maxsize=None)
def headline_model(name: str, claim: str, seed: int = 0, version: str = claims.CURRENT, **params):
    """The model of one set (k-means seed ``seed``, the protocol's settings and ``params``) at
    the k ``claim`` is headlined at in ``version``."""
    m = study.model(name, random_state=seed, **claims.JUDGED, **params)
    kind = protocol_sets()[name][1]
    return m.space_.at(claims.judged_k(m, kind)[claims.protocol.headline(claim, version)], **m.settings)


def deformity_by_patch_variance(matrix: Matrix, values=(1.0, 0.9, 0.5), seed: int = 0) -> dict:
    """Claims 7a and 7b (v2) at the paper's k on the PDM keeping 99%, for each patch variance
    kept: {set: {value: (7a Claim, 7b Claim)}}; v1's claim 7 is :func:`projection_by_patch_variance`."""
    out = {}
    for s in matrix.headline_sets("v2"):
        k = matrix.judged[s][matrix.seeds.index(seed)].k["paper_k"]
        space = study.space(s, random_state=seed, variance_kept=DEFORMITY_VARIANCE, k_max=3)  # as claim 7's
        deformity, projection = (claims.verdict_of(c, "v2").judge for c in ("7a", "7b"))
        out[s] = {v: (deformity(space.at(k, patch_variance_kept=v)), projection(space.at(k, patch_variance_kept=v)))
                  for v in values}
    return out


def projection_by_patch_variance(matrix: Matrix, values=(1.0, 0.9, 0.5), seed: int = 0) -> dict:
    """v1's claim 7 at the paper's k for each patch variance kept: {set: {value: Claim}}."""
    def at(s, v):
        m = headline_model(s, "7", seed, "v1")
        return m.space_.at(m.n_clusters_, **{**m.settings, "patch_variance_kept": v})

    projection = claims.verdict_of("7", "v1").judge
    return {s: {v: projection(at(s, v)) for v in values} for s in matrix.headline_sets("v1")}


def several_cycles(matrix: Matrix, k_name: str, version: str = claims.CURRENT) -> dict:
    """For the first seed at one k name: {set: the chain's cycles (claim 3's list, the played
    one first)} for the sets whose chain has more than one."""
    number = "3" if version == "v1" else "3a"
    out = {}
    for s in matrix.headline_sets(version):
        cycles = matrix.judged[s][0].claim(number, k_name, version).figures.get("cycles", [])
        if len(cycles) > 1:
            out[s] = cycles
    return out

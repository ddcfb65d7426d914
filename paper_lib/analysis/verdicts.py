"""The claims protocol (:data:`paper_lib.analysis.claims.PROTOCOL`) run on every registered
walk and run, over several k-means seeds: the verdict matrix (trials x claims, at each k),
the claims that compare trials (1b, 2b), and "holds on N of M trials" per claim.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from .. import paper
from ..data import load_trial, registry
from . import claims, study

#: The k names of the matrix, in order (runs are also judged at Figure 10's k).
K_NAMES = ("paper_k", "natural_k")
#: The matrix's columns: every per-trial claim.
CLAIMS = ("1a", "2a", "3", "4", "5a", "5b", "6", "7")


@dataclass(frozen=True)
class Matrix:
    """The protocol on several trials: ``judged[trial]`` holds one
    :class:`~paper_lib.analysis.claims.Judgement` per seed; ``stable[trial][claim][k name]``
    is (verdict over the seeds, per-seed verdicts)."""

    trials: tuple[str, ...]
    kinds: dict
    seeds: tuple[int, ...]
    judged: dict
    stable: dict

    def verdict(self, trial: str, claim: str, k_name: str) -> str:
        return self.stable[trial][claim][k_name][0]

    def cross_trial(self) -> dict:
        """Claims 1b and 2b over the matrix's trials, per k name (2b) and once (1b), each
        judged per seed and "unstable" when the seeds disagree: {claim: {k name: (verdict,
        per-seed verdicts, first seed's Claim)}}."""
        walks = [t for t in self.trials if self.kinds[t] == "walk"]
        runs = [t for t in self.trials if self.kinds[t] == "run"]
        out = {"1b": {}, "2b": {}}

        def combine(per_seed):
            return (*claims.unanimous(per_seed), per_seed[0])

        out["1b"]["natural_k"] = combine([claims.walk_needs_more(
            {t: self.judged[t][i].k["natural_k"] for t in walks},
            {t: self.judged[t][i].k["natural_k"] for t in runs}) for i in range(len(self.seeds))])
        for name in K_NAMES:
            def mean_pii(t, i):
                return self.judged[t][i].claims["2a"][name].figures.get("mean p_ii")

            out["2b"][name] = combine([claims.walk_darker(
                {t: mean_pii(t, i) for t in walks if mean_pii(t, i) is not None},
                {t: mean_pii(t, i) for t in runs if mean_pii(t, i) is not None}) for i in range(len(self.seeds))])
        return out

    def tally(self, claim: str, k_name: str) -> dict:
        """How many trials give each verdict for a claim at a k name; ``tested`` leaves out
        "not testable"."""
        got = [self.verdict(t, claim, k_name) for t in self.trials]
        counts = {v: got.count(v) for v in claims.VERDICTS}
        counts["tested"] = len(got) - counts[claims.NOT_TESTABLE]
        return counts


def run(trials=None, seeds=claims.SEEDS, n_jobs=None, **params) -> Matrix:
    """The protocol on every trial of ``trials`` (default: every registered one), one model
    per trial and seed, with ``MotionModel(**params)`` otherwise at its defaults."""
    trials = tuple(sorted(registry()) if trials is None else trials)
    kinds = {t: registry()[t].kind for t in trials}
    sets = [([load_trial(t)], kinds[t]) for t in trials]
    judged = dict(zip(trials, claims.judge_seeds(sets, seeds, n_jobs, **params)))
    stable = {t: claims.across_seeds(judged[t]) for t in trials}
    return Matrix(trials, kinds, tuple(seeds), judged, stable)


def seed_spread(matrix: Matrix, trial: str, claim: str, k_name: str, figure: str):
    """(mean, standard deviation, seeds) of one of a claim's figures over the seeds that could
    measure it, or None when none could."""
    values = [jd.claims[claim][k_name].figures.get(figure) for jd in matrix.judged[trial]]
    values = [v for v in values if v is not None]
    return (float(np.mean(values)), float(np.std(values)), len(values)) if values else None


@dataclass(frozen=True)
class Calibration:
    """The gain rule's tolerances that reproduce the paper's k on one trial at one variance kept."""

    trial: str
    variance_kept: float
    n_modes: int
    natural_k: int
    paper_k: int
    tolerance: tuple | None  # (low, high] as fractions of cost(1); None: no tolerance gives it
    period_error: float  # at the natural k


def calibrations(trials, variances=(0.95, 0.99)) -> list[Calibration]:
    """Claim 1's calibration, reported and never used as a default: for each trial and
    variance kept, the tolerances at which the gain rule gives the paper's k."""
    rows = []
    for t in trials:
        k = paper.CLUSTERS[registry()[t].kind]
        for v in variances:
            m = study.model(t, variance_kept=v)
            rows.append(Calibration(t, v, m.n_modes_, m.natural_k_, k,
                                    claims.calibration(m.cost_curve_, k), m.period_error()))
    return rows


@lru_cache(maxsize=None)
def headline_model(trial: str, claim: str, seed: int = 0):
    """The default model of one trial (k-means seed ``seed``) at the k ``claim`` is headlined at."""
    m = study.model(trial, random_state=seed)
    return m.with_clusters(claims.judged_k(m, registry()[trial].kind)[claims.HEADLINE[claim]])


def projection_by_patch_variance(trials, values=(1.0, 0.9, 0.5), seed: int = 0) -> dict:
    """Claim 7 at the k it is headlined at (the paper's) for each patch variance kept:
    {trial: {value: Claim}}, steps 1-4 fitted once per trial."""
    return {t: {v: claims.projection(headline_model(t, "7", seed).with_params(patch_variance_kept=v))
                for v in values} for t in trials}


def several_cycles(matrix: Matrix, k_name: str) -> dict:
    """For the first seed at one k name: {trial: the chain's cycles (claim 3's list, the played
    one first)} for the trials whose chain has more than one."""
    out = {}
    for t in matrix.trials:
        c = matrix.judged[t][0].claims["3"][k_name]
        cycles = c.figures.get("cycles", [])
        if len(cycles) > 1:
            out[t] = cycles
    return out

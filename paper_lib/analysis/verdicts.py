"""The claims protocol, every version (:mod:`paper_lib.analysis.claims.protocol`), run on
every registered walk and run and on the run models of several takes, over several k-means
seeds: the verdict matrix (model sets x claims, at each k, per version), the claims that
compare sets (1b, 2b), "holds on N of M testable sets" per claim, each verdict again under
the perturbations of the robustness check (v3: fragile when one changes it), the conclusion
per claim (each version's rule, :data:`~paper_lib.analysis.claims.protocol.CONCLUDING`), the cells that moved
from one version to the next (each counted once), and the run verdicts that change between
single takes and their multi-take model.

Each version is tallied on the sets it judges (:meth:`Matrix.headline_sets`): v1 on every
registered trial as one take; v2 on the walks (single takes) and the run models (several takes
of one subject); v3 on those and on every single-take run long enough to hold
:data:`~paper_lib.analysis.claims.protocol.RUN_STRIDES` of its periods and in no run model.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

from .. import paper
from ..data import load_trial, registry
from . import claims, study
from .claims.core import ACROSS_CONCLUSION, conclusion, over_seeds
from .claims.v4 import DEPENDS_ON_MEASURE, FRAGILE_CONCLUSION, RUN_STRIDES_LABEL

#: The perturbation a claim with measures that disagree is changed by.
MEASURE_LABEL = "the choice of measure"
from .claims.protocol import (amendments, CONCLUDING, NOT_TESTABLE_HERE, DEFORMITY_VARIANCE, PATCH_VARIANCE_CALIBRATION, ROBUSTNESS, RUN_MODELS,
                              RUN_STRIDES, THRESHOLD_FACTORS)

#: The k names of the matrix, in order (runs are also judged at Figure 10's k).
K_NAMES = ("paper_k", "natural_k")
#: The matrix's columns per version: every claim judged per model, from the protocol.
CLAIMS = {version: claims.per_model(version) for version in claims.WRITTEN}
#: Where a v1 claim went in v2: itself, or its parts.
V2_OF = {c: claims.successors(c, "v1", "v2") for c in CLAIMS["v1"]}
#: The name of the cells of a claim judged across models (1b, 2b) in :meth:`Matrix.moves`.
ACROSS_SETS = "walks against runs"


def protocol_sets() -> dict:
    """{name: (trials, kind)}: every registered trial as one take, then the run models."""
    trials = registry()
    sets = {t: ((t,), trials[t].kind) for t in sorted(trials)}
    return sets | {name: (members, "run") for name, members in RUN_MODELS.items()}


@dataclass(frozen=True)
class Move:
    """One verdict that moved from a version to the next, counted once: on a model (or
    :data:`ACROSS_SETS`) at a k name, the earlier version's claim and verdict, the later
    version's claims it became (itself or its parts) and their verdicts, and the amendments
    of the later version that bear on them ("A1", ...)."""

    set: str
    k_name: str
    claim: str
    verdict: str
    claims: tuple[str, ...]
    verdicts: tuple[str, ...]
    amendments: tuple[str, ...]

    @property
    def into_not_testable(self) -> bool:
        """Every part of the later claim is "not testable" where the earlier one was judged."""
        return all(v == claims.NOT_TESTABLE for v in self.verdicts)


@dataclass(frozen=True)
class Conclusion:
    """One claim's conclusion (by its version's rule, :data:`~paper_lib.analysis.claims.protocol.CONCLUDING`):
    at its headline k, the conclusion a majority of the seeds give (or "unstable") with how
    many give it, each seed's, on each seed the models it holds on and those that test it (what
    the rule reads; none for a claim judged across models), the tally of the verdicts over the
    seeds (:meth:`Matrix.tally`; a claim judged across models: its one verdict's), whether every
    perturbation gives the same conclusion, the perturbations that do not, and its edge."""

    claim: str
    paper: str
    k_name: str
    label: str
    agreeing: int
    per_seed: tuple[str, ...]
    holds_per_seed: tuple[tuple[int, int], ...]
    counts: dict
    robust: bool | None
    changed_by: tuple[str, ...]
    #: (the tallied model, or "across models", whose deciding test is nearest its threshold; that
    #: test as :func:`~paper_lib.analysis.claims.nearest_margin` gives it), or None when no test
    #: with a relative margin was applied
    edge: tuple[str, dict] | None = None
    #: (v4 on) the conclusion at the stated thresholds by the first measure, before "depends on
    #: the measure" or "fragile" replaced it; the conclusion by each measure, {measure: conclusion};
    #: the protocol's words for its labels ({label: reads}); the scope it states; the figure it
    #: reports, {model: (value, verdict, the k judged)} on the first seed
    stated: str = ""
    by_measure: dict = field(default_factory=dict)
    words: dict = field(default_factory=dict)
    scope: str = ""
    reported: dict = field(default_factory=dict)
    #: (v5 on) the conclusions its seeds and its perturbations give, in the rule's order; and per
    #: measure the models it rests on on the first seed, {measure: (holds or partly, tested)}
    spans: tuple = ()
    measure_models: dict = field(default_factory=dict)
    #: the fixed conditions (tests with no tolerance) its verdicts met on every model and seed
    always_met: tuple = ()

    @property
    def reads(self) -> str:
        """The label as the protocol words it for this claim (5b: "not observed")."""
        return self.words.get(self.label, self.label)


@dataclass(frozen=True)
class Matrix:
    """The protocol on several model sets: ``judged[set]`` holds one
    :class:`~paper_lib.analysis.claims.Judgement` per seed; ``stable[version][set][claim][k
    name]`` is (verdict over the seeds, per-seed verdicts); ``members[set]`` the trials of a set;
    for the versions that check robustness, ``refits[version][set]`` is (judgements with seeds
    5-9, judgements at 60 fps) and ``perturbed[version][set]`` the verdicts under every
    perturbation (:func:`~paper_lib.analysis.claims.perturbed_verdicts`), on the sets the
    version tallies."""

    sets: tuple[str, ...]
    members: dict
    kinds: dict
    seeds: tuple[int, ...]
    judged: dict
    stable: dict
    refits: dict = field(default_factory=dict)
    perturbed: dict = field(default_factory=dict)
    #: each version's conclusions once computed: the conclusion, its table, its words and its
    #: working all read them (the matrix is frozen, so they cannot go stale)
    _concluded: dict = field(default_factory=dict, repr=False, compare=False)

    def verdict(self, name: str, claim: str, k_name: str, version: str = claims.CURRENT) -> str:
        return self.stable[version][name][claim][k_name][0]

    def headline_sets(self, version: str = claims.CURRENT, run_strides: float = RUN_STRIDES) -> tuple[str, ...]:
        """The sets a version is tallied on: v1 every single take; v2 the walks and the run
        models; later versions also every single-take run that holds at least ``run_strides``
        (:data:`~paper_lib.analysis.claims.protocol.RUN_STRIDES`) of its periods and belongs to no
        run model."""
        single = tuple(s for s in self.sets if len(self.members[s]) == 1)
        if version == "v1":
            return single
        models = tuple(s for s in self.sets if len(self.members[s]) > 1)
        runs = ()
        if version != "v2":
            pooled = {t for s in models for t in self.members[s]}
            runs = tuple(s for s in single if self.kinds[s] == "run" and s not in pooled
                         and (self.judged[s][0].strides or 0) >= run_strides)
        return tuple(s for s in single if self.kinds[s] == "walk") + runs + models

    def single_takes(self, kind: str) -> tuple[str, ...]:
        return tuple(s for s in self.sets if len(self.members[s]) == 1 and self.kinds[s] == kind)

    def _cross(self, claim: str, version: str, k_name: str, judged: dict, sets=None, **thresholds) -> list:
        """A claim judged across models, one Claim per seed of ``judged`` ({set: judgements}), on
        the version's sets (or ``sets``)."""
        sets = sets or self.headline_sets(version)
        walks = [s for s in sets if self.kinds[s] == "walk"]
        runs = [s for s in sets if self.kinds[s] == "run"]
        entry = claims.verdict_of(claim, version)

        def value(s, i):
            return judged[s][i].values[version][claim][k_name]

        return [entry.judge({s: value(s, i) for s in walks}, {s: value(s, i) for s in runs}, **thresholds)
                for i in range(len(judged[sets[0]]))]

    def across_seeds(self, claim: str, version: str, k_name: str) -> list:
        """A claim judged across models (1b, 2b) on the version's sets, one Claim per seed."""
        return self._cross(claim, version, k_name, self.judged)

    def _cross_names(self, claim: str, version: str) -> tuple[str, ...]:
        r = claims.rule(version, claim)
        return (r.headline,) if r.once else K_NAMES

    def cross_set(self, version: str = claims.CURRENT) -> dict:
        """The claims that compare models (1b, 2b) over the version's sets, at their headline k
        (a claim judged once) or at each k name, each judged per seed and "unstable" when the
        seeds disagree: {claim: {k name: (verdict, per-seed verdicts, first seed's Claim)}}."""
        out = {}
        for claim in claims.across_models(version):
            out[claim] = {}
            for name in self._cross_names(claim, version):
                per_seed = self._cross(claim, version, name, self.judged)
                out[claim][name] = (*claims.unanimous(per_seed), per_seed[0])
        return out

    def cross_perturbed(self, version: str = claims.CURRENT) -> dict:
        """The claims that compare models under every perturbation that applies to them (their
        thresholds, seeds 5-9, 60 fps), each per seed: {claim: {k name: {perturbation: [verdict
        per seed]}}}."""
        out = {}
        for claim in claims.across_models(version):
            entry, out[claim] = claims.verdict_of(claim, version), {}
            for name in self._cross_names(claim, version):
                got = {claims.run.threshold_label(t, f): [c.verdict for c in self._cross(
                       claim, version, name, self.judged, **{t: claims.scaled(v, f)})]
                       for t, v in entry.thresholds.items() for f in THRESHOLD_FACTORS}
                for i, label in enumerate((claims.SEEDS_LABEL, claims.FPS_LABEL)):
                    refits = {s: r[i] for s, r in self.refits.get(version, {}).items()}
                    if refits:
                        got[label] = [c.verdict for c in self._cross(claim, version, name, refits)]
                out[claim][name] = got
        return out

    def fragile(self, name: str, claim: str, k_name: str, version: str = claims.CURRENT) -> tuple[str, ...]:
        """The perturbations that change a cell's verdict (none where robustness is not checked)."""
        got = self.perturbed.get(version, {}).get(name, {}).get(claim, {}).get(k_name, {})
        here = self.verdict(name, claim, k_name, version)
        return tuple(label for label, v in got.items() if v != here)

    def tally(self, claim: str, k_name: str, version: str = claims.CURRENT, sets=None) -> dict:
        """How many of the version's sets (or ``sets``) give each verdict for a claim at a k
        name; ``tested`` leaves out "not testable"; where robustness is checked, ``fragile``
        counts the tested cells a perturbation changes."""
        sets = sets or self.headline_sets(version)
        got = [self.verdict(s, claim, k_name, version) for s in sets]
        counts = {v: got.count(v) for v in claims.VERDICTS}
        counts["tested"] = len(got) - counts[claims.NOT_TESTABLE]
        if version in self.perturbed:
            counts["fragile"] = sum(1 for s, v in zip(sets, got) if v != claims.NOT_TESTABLE
                                    and self.fragile(s, claim, k_name, version))
        return counts

    def _seed_verdicts(self, version: str, verdict_of, sets=None) -> tuple[tuple[str, ...], ...]:
        """Per seed, the verdicts of a per-model claim on the models ``version`` tallies (or
        ``sets``); ``verdict_of(set, seed index)`` gives a cell's verdict on one seed, or None when
        that seed was not judged (then nothing)."""
        sets = sets or self.headline_sets(version)
        out = []
        for i in range(len(self.seeds)):
            verdicts = tuple(verdict_of(s, i) for s in sets)
            if any(v is None for v in verdicts):
                return ()
            out.append(verdicts)
        return tuple(out)

    def _seed_conclusions(self, version: str, verdict_of, sets=None) -> tuple[str, ...]:
        """One conclusion per seed of a per-model claim (:meth:`_seed_verdicts`)."""
        return tuple(conclusion(v) for v in self._seed_verdicts(version, verdict_of, sets))

    @staticmethod
    def _measures(judged) -> tuple[str, ...]:
        """The names of the measures of the first of ``judged`` (Claims) that has more than one
        (v4 on; the first the verdict's), or ()."""
        return next((tuple(n for n, _ in c.by_measure) for c in judged if c.by_measure), ())

    @staticmethod
    def _measure_models(first_seed, measure: str) -> tuple[int, int]:
        """(the models a measure holds or partly holds on, the models it can test), from the first
        seed's Claims of a claim on each model (a claim judged across models: its one Claim)."""
        got = [dict(c.by_measure).get(measure, claims.NOT_TESTABLE) for c in first_seed]
        return sum(v in (claims.HOLDS, claims.PARTLY) for v in got), sum(v != claims.NOT_TESTABLE for v in got)

    def _always_met(self, claim: str, version: str, k_name: str) -> tuple[str, ...]:
        """The fixed conditions of a per-model claim met wherever it was tested, on every seed."""
        tested = [c for s in self.headline_sets(version) for jd in self.judged[s]
                  for c in [jd.claims[version][claim][k_name]] if c.verdict != claims.NOT_TESTABLE]
        fixed = {(t.measure, t.sense, t.threshold) for c in tested for t in c.tests if t.fixed}
        return tuple(sorted(f"{m} {sense} {threshold:g}" for m, sense, threshold in fixed if all(
            t.passes for c in tested for t in c.tests if t.fixed and t.measure == m)))

    def conclusions(self, version: str = claims.CURRENT) -> tuple[Conclusion, ...]:
        """Every claim's conclusion at its headline k, in the protocol's order, by the version's
        rule (:data:`~paper_lib.analysis.claims.protocol.CONCLUDING`): over the seeds, over the
        measures where a claim has more than one, with its robustness where the version checks it
        (a perturbation that changes the conclusion makes it fragile)."""
        if version not in self._concluded:
            self._concluded[version] = self._conclude(version)
        return self._concluded[version]

    def _conclude(self, version: str) -> tuple[Conclusion, ...]:
        rule = CONCLUDING.get(version)
        fewest = rule.seeds if rule else None
        rows = []
        cross = self.cross_set(version)
        cross_perturbed = self.cross_perturbed(version) if version in self.perturbed else {}
        strides = {f"{RUN_STRIDES_LABEL} x{f:g}": RUN_STRIDES * f for f in (rule.run_strides if rule else ())}
        for r in claims.WRITTEN[version]:
            name = r.headline
            if r.claim in cross:
                seeds_judged = self._cross(r.claim, version, name, self.judged)
                measures, first_seed = self._measures(seeds_judged), seeds_judged[:1]

                def across_seed(sets=None, measure=None):
                    got = seeds_judged if sets is None else self._cross(r.claim, version, name, self.judged, sets)
                    return tuple(ACROSS_CONCLUSION[c.verdict if measure is None else dict(c.by_measure).get(
                        measure, claims.NOT_TESTABLE)] for c in got)

                per_seed = across_seed()
                counts = {v: int(cross[r.claim][name][0] == v) for v in claims.VERDICTS}
                holds = ()
                edges = [(ACROSS_SETS, claims.nearest_margin(seeds_judged, list(self.seeds)))]
                others = {label: tuple(ACROSS_CONCLUSION[v] for v in vs)
                          for label, vs in cross_perturbed.get(r.claim, {}).get(name, {}).items()}
                if version in self.perturbed:
                    others |= {label: across_seed(self.headline_sets(version, x)) for label, x in strides.items()}
                by_measure = {n: over_seeds(across_seed(measure=n), fewest)[0] for n in measures}
                reported = {}
            else:
                first_seed = [self.judged[s][0].claims[version][r.claim][name] for s in self.headline_sets(version)]
                measures = self._measures(c for s in self.headline_sets(version) for jd in self.judged[s]
                                          for c in [jd.claims[version][r.claim][name]])

                def cell(s, i, label=None, measure=None):
                    jd = self.judged[s][i]
                    if label is not None:
                        return jd.perturbed[version][r.claim][name][label]
                    c = jd.claims[version][r.claim][name]
                    return c.verdict if measure is None else dict(c.by_measure).get(measure, claims.NOT_TESTABLE)

                each = self._seed_verdicts(version, cell)
                per_seed = tuple(conclusion(v) for v in each)
                holds = tuple((sum(v == claims.HOLDS for v in vs), sum(v != claims.NOT_TESTABLE for v in vs))
                              for vs in each)
                counts = self.tally(r.claim, name, version)
                edges = [(s, claims.nearest_margin([jd.claim(r.claim, name, version) for jd in self.judged[s]],
                                                   list(self.seeds))) for s in self.headline_sets(version)]
                others = {}
                if version in self.perturbed:
                    first = self.headline_sets(version)[0]
                    for label in self.judged[first][0].perturbed.get(version, {}).get(r.claim, {}).get(name, {}):
                        others[label] = self._seed_conclusions(version, lambda s, i, label=label: cell(s, i, label))
                    for i, label in enumerate((claims.SEEDS_LABEL, claims.FPS_LABEL)):
                        refits = self.refits.get(version, {})
                        if refits:
                            others[label] = self._seed_conclusions(
                                version, lambda s, j, i=i: refits[s][i][j].claims[version][r.claim][name].verdict)
                    others |= {label: self._seed_conclusions(version, cell, self.headline_sets(version, x))
                               for label, x in strides.items()}
                by_measure = {n: over_seeds(self._seed_conclusions(
                    version, lambda s, i, n=n: cell(s, i, measure=n)), fewest)[0] for n in measures}
                reported = {} if not r.reports else {
                    s: (c.figures.get(r.reports), c.verdict, self.judged[s][0].k[name]) for s in self.headline_sets(version)
                    for c in [self.judged[s][0].claim(r.claim, name, version)]}
            label, agreeing = over_seeds(per_seed, fewest)
            changed = tuple(p for p, each in others.items() if each and over_seeds(each, fewest)[0] != label)
            edges = [(s, e) for s, e in edges if e is not None and e["relative margin"] is not None]
            edge = min(edges, key=lambda x: abs(x[1]["relative margin"]), default=None)
            stated = label
            tested = {c for c in by_measure.values() if c != NOT_TESTABLE_HERE}
            if len(tested) > 1:  # the choice of measure is a perturbation that changes it
                changed += (MEASURE_LABEL,)
                label = DEPENDS_ON_MEASURE
            elif rule and rule.unstable_first and label == claims.UNSTABLE:
                pass
            elif rule and rule.fragile_at is not None and len(changed) >= rule.fragile_at:
                label = FRAGILE_CONCLUSION
            spans = ()
            if rule and rule.unstable_first:
                seen = set(per_seed) | {c for each in others.values() for c in each}
                spans = tuple(c for c in claims.CONCLUSIONS if c in seen)
            measure_models = {} if not (rule and rule.unstable_first) else {
                n: self._measure_models(first_seed, n) for n in measures}
            always_met = () if r.claim in cross else self._always_met(r.claim, version, name)
            rows.append(Conclusion(r.claim, r.paper, name, label, agreeing, per_seed, holds, counts,
                                   None if version not in self.perturbed and not changed else not changed, changed, edge,
                                   stated, by_measure, dict(r.words), r.scope, reported, spans, measure_models,
                                   always_met))
        return tuple(rows)

    def moves(self, earlier: str, later: str) -> list[Move]:
        """The verdicts that moved from ``earlier`` to ``later`` on every set the matrix judges,
        each counted once: per (set, earlier claim, k name), a claim judged once at its headline
        k only, a claim split into parts compared with all its parts together; then the claims
        judged across models. Each move names the amendments of ``later`` that bear on it."""
        def credited(ids) -> tuple[str, ...]:
            return tuple(f"A{i}" for i, a in enumerate(amendments(later), 1) if a.moves_cells and set(ids) & set(a.claims))

        out = []
        for s in self.sets:
            for old in self.stable[earlier][s]:
                new = tuple(c for c in claims.successors(old, earlier, later) if c in self.stable[later][s])
                if not new:
                    continue
                once = claims.rule(earlier, old).once or any(claims.rule(later, c).once for c in new)
                for name in ((claims.rule(later, new[0]).headline,) if once else K_NAMES):
                    before = self.verdict(s, old, name, earlier)
                    after = tuple(self.verdict(s, c, name, later) for c in new)
                    if any(v != before for v in after):
                        out.append(Move(s, name, old, before, new, after, credited((old, *new))))
        cross_before, cross_after = self.cross_set(earlier), self.cross_set(later)
        for old, by_k in cross_before.items():
            if old in cross_after:
                for name in set(by_k) & set(cross_after[old]):
                    if by_k[name][0] != cross_after[old][name][0]:
                        out.append(Move(ACROSS_SETS, name, old, by_k[name][0], (old,), (cross_after[old][name][0],),
                                        credited((old,))))
        return out

    def take_changes(self, version: str = claims.CURRENT) -> list[tuple]:
        """The verdicts of each run model against those of its single takes: (model, claim,
        k name, the model's verdict, {take: verdict}) where a take differs."""
        out = []
        for s in self.sets:
            if len(self.members[s]) < 2:
                continue
            for c in self.stable[version][s]:
                for name in K_NAMES:
                    mine = self.verdict(s, c, name, version)
                    takes = {t: self.verdict(t, c, name, version) for t in self.members[s] if t in self.stable[version]}
                    if any(v != mine for v in takes.values()):
                        out.append((s, c, name, mine, takes))
        return out


def run(sets=None, seeds=claims.SEEDS, n_jobs=None, robustness: bool = True, **params) -> Matrix:
    """The protocol (every version in force) on every set of ``sets`` ({name: (trials, kind)},
    default :func:`protocol_sets`), one model per set and seed, with ``MotionModel(**params)``
    otherwise at the protocol's settings; with ``robustness``, the versions that check it
    judged again, on the sets they tally, with seeds 5-9 and at 60 fps (the thresholds and the
    sweep's end are moved in the first pass)."""
    sets = protocol_sets() if sets is None else sets
    names = tuple(sets)
    robust = tuple(v for v in claims.VERSIONS if v in ROBUSTNESS) if robustness else ()
    work = {n: ([load_trial(t) for t in sets[n][0]], sets[n][1]) for n in names}
    judged = dict(zip(names, claims.judge_seeds(list(work.values()), seeds, n_jobs, perturb=bool(robust), **params)))
    stable = {v: {n: claims.across_seeds(judged[n], v) for n in names} for v in claims.VERSIONS}
    matrix = Matrix(names, {n: tuple(sets[n][0]) for n in names}, {n: sets[n][1] for n in names}, tuple(seeds),
                    judged, stable)
    refits, perturbed = {}, {}
    if robust:  # one pass of refits over the sets any of them tallies, judged by all of them
        tallied = tuple(dict.fromkeys(n for version in robust for n in matrix.headline_sets(version)))
        done = claims.judge_batches(claims.robustness_batches([work[n] for n in tallied], robust, seeds, **params),
                                    n_jobs)
        for version in robust:
            mine = matrix.headline_sets(version)
            refits[version] = {n: (done[0][i], done[1][i]) for i, n in enumerate(tallied) if n in mine}
            perturbed[version] = {n: claims.perturbed_verdicts(judged[n], *refits[version][n], version) for n in mine}
    return Matrix(names, matrix.members, matrix.kinds, tuple(seeds), judged, stable, refits, perturbed)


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


def deformity_by_patch_variance(matrix: Matrix, values=PATCH_VARIANCE_CALIBRATION, seed: int = 0,
                                version: str = claims.CURRENT) -> dict:
    """Claims 7a and 7b of ``version`` (v2 or later) at the paper's k on the PDM keeping 99%,
    for each patch variance kept (a calibration, never a default): {set: {value: (7a Claim,
    7b Claim)}}; v1's claim 7 is :func:`projection_by_patch_variance`."""
    out = {}
    for s in matrix.headline_sets(version):
        k = matrix.judged[s][matrix.seeds.index(seed)].k["paper_k"]
        space = study.space(s, random_state=seed, variance_kept=DEFORMITY_VARIANCE, k_max=3)  # as claim 7's
        deformity, projection = (claims.verdict_of(c, version).judge for c in ("7a", "7b"))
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

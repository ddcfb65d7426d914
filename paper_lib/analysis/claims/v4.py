"""Protocol v4, in one place: its thresholds, its rows (:data:`PROTOCOL_V4`), the amendments
from v3 (:data:`AMENDMENTS_V4`), the answer to each point of the fourth review and to each open
objection to v3 (:data:`RESPONSE_V4`), its conclusion rule (:data:`CONCLUSION_RULE_V4`), what was
known when it was written (:data:`FIXED_V4`) and its verdicts.

v4 judges the converged fuzzy k-means (fuzzy k-means run to its fixed point, 2026-12-24). Its
verdicts of the claims it changes are registered here (the others are v3's, v2's or v1's,
unchanged: :func:`~.core.inherit`); every threshold is a keyword-only parameter, so that the
robustness check moves it, and a claim with more than one defensible measure returns the verdict
of each (``by_measure``, the first the verdict's): the conclusion says "depends on the measure"
where they disagree.
"""

from __future__ import annotations

import numpy as np

from ... import paper
from . import measures as m
from . import protocol
from .core import Finding, Test, inherit, rounded, verdict, verdict_of
from .protocol import (FOUND, LATER_ERRATA, OBJECTIONS, DEFORMITY_VARIANCE, DOES_NOT_REPRODUCE, ELBOW_RATIO, FAILS, HOLDS, K_TOLERANCE, PARTLY,
                       PATCH_VARIANCE, PERIOD_TOLERANCE, PERTURBATIONS, REDUCTION, REPRODUCES, ROBUSTNESS_FPS,
                       SEEDS, SPEED_TOLERANCE, THRESHOLD_FACTORS, Amendment, Concluding, Erratum, Objection, Rule)
from .v3 import PROTOCOL_V3

# --- v4's thresholds (fixed before any v4 verdict was computed; see FIXED_V4) --------------------
#: Claim 7a: a deformity is "slight" when the frames' mean shortening is at most this many times
#: the PDM's own bending of the captured frames' bones (their mean abs(length - 1)): no larger than
#: what the model already does to real frames.
SLIGHT = 1.0
#: Claim 1b: the gain rule's tolerances (fractions of cost(1)) at which walks and runs are
#: compared, one common tolerance for every model: the model's default (1%) and a tenth of it.
COMMON_TOLERANCES = (0.01, 0.001)
#: The conclusion: the fewest of the five k-means seeds that must give it ("unstable" below) ...
SEED_SUPERMAJORITY = 4
#: ... and how many perturbations changing it make it read "fragile" in place of its label.
FRAGILE_AT = 2
#: Conclusions (v4): a claim whose measures give different conclusions, and one that
#: :data:`FRAGILE_AT` perturbations change.
DEPENDS_ON_MEASURE, FRAGILE_CONCLUSION = "depends on the measure", "fragile"
#: The runs tallied are perturbed as every threshold is: RUN_STRIDES times each factor.
RUN_STRIDES_LABEL = "RUN_STRIDES"
#: The names of the measures of the claims that have more than one (the first is the verdict's).
ELBOW, KNEE = "elbow strength", "kneedle against a power law"
AGAINST_KEY, AGAINST_CAPTURED = "against the key frames", "against the captured frames"


def _percent(tol: float) -> str:
    return f"{tol:.1%}".replace(".0%", "%")


def tolerance_name(tol: float) -> str:
    """The name of claim 1b's measure at a common tolerance ("gain rule at 1%")."""
    return f"gain rule at {_percent(tol)}"


STRONGEST_ELBOW = "strongest elbow (v3)"

_SHORTENING = ("each frame of one played cycle between two key frames (straight lines), each bone's length against "
               "the blend of the two key frames' lengths of that bone at the frame's position (the line's own "
               "weights); second measure: against the blend of the mean lengths of the captured frames of the two "
               "key frames' clusters, as the PDM reconstructs them")

PROTOCOL_V4 = (
    Rule("1a", "a natural number of clusters shows on the cost curve: run 25, walk 30",
         f"two measures, each against a power law (a curve with no preferred scale): (1) v2's elbow strength E(k) "
         f"(1 on a power law); (2) the knee the kneed library finds (Kneedle, S = 1) on the cost curve, against the "
         f"knee it finds on the power law fitted to the curve on log-log axes (k = 1..48)",
         f"(1) as v2: holds an elbow (E >= {ELBOW_RATIO:g}) within {K_TOLERANCE:.0%} of the paper's k, partly elsewhere, "
         f"does not hold none; (2) holds: the knee within {K_TOLERANCE:.0%} of the paper's k and more than "
         f"{K_TOLERANCE:.0%} from the power law's knee; partly: away from the power law's knee, elsewhere; does not "
         "hold: within it (the curve's knee is a power law's)", "natural_k", once=True),
    Rule("1b", "the walk needs more clusters than the run (its start-up)",
         "the natural k of the gain rule at one tolerance common to every model, at "
         f"{' and '.join(f'{t:.1%}' for t in COMMON_TOLERANCES)} of cost(1) (the first the verdict's); third measure: "
         "v3's strongest elbow",
         "holds: every walk above every run; partly: the walks' mean above the runs'; does not hold: neither", "natural_k",
         once=True),
    Rule("2a", "the transition matrix is diagonal-dominant", PROTOCOL_V3[2].measure, PROTOCOL_V3[2].threshold, "paper_k",
         scope=f"at the capture's rate (CMU: 120 fps; the paper gives none); the {ROBUSTNESS_FPS:g} fps perturbation "
               "shows whether it needs that rate"),
    *PROTOCOL_V3[3:6],
    Rule("4", "with the natural k the cycle's period equals the motion's",
         PROTOCOL_V3[6].measure + "; reported: the smallest k from which the period stays within the tolerance to the "
         "sweep's end (3 x k), so that the conclusion says whether the match needs the paper's k",
         PROTOCOL_V3[6].threshold, "paper_k", reports="within from k"),
    PROTOCOL_V3[7],
    Rule("5b", "more than twice the natural k risks a cycle spanning a multiple of the period", PROTOCOL_V3[8].measure,
         PROTOCOL_V3[8].threshold, "paper_k", words=((REPRODUCES, "observed"), (DOES_NOT_REPRODUCE, "not observed"))),
    *PROTOCOL_V3[9:11],
    Rule("7a", "interpolating between key frames introduces slight non-linear deformities",
         f"on a linear PDM keeping {DEFORMITY_VARIANCE:.0%}: {_SHORTENING}. The mean signed shortening (baseline "
         "minus length) against the PDM's own bending of the captured frames' bones (mean |length / skeleton's - 1|). "
         "Against the key frames the shortening is >= 0 by the triangle inequality, so there only its size is tested",
         f"holds: the shortening > 0 and at most {SLIGHT:g} x the PDM's own bending (slight); partly: > 0 and larger "
         "(deformities, not slight); does not hold: <= 0 (no deformity)", "paper_k"),
    Rule("7b", "projecting the interpolated frames into the constrained space reduces the deformities",
         f"7a's frames before and after projection onto the closest allowable shape (patches keeping "
         f"{PATCH_VARIANCE:.0%}), against 7a's baselines (both measures): the signed cut, 1 - |mean shortening after| / "
         "mean shortening before, and the per-bone scatter, 1 - mean |length - baseline| after / before",
         f"holds: both cut by >= {REDUCTION:.0%}; partly: one; does not hold: neither", "paper_k"),
)

_RUN_STRIDES = f"RUN_STRIDES x {' and x '.join(f'{f:g}' for f in THRESHOLD_FACTORS)} (the single-take runs tallied)"
PERTURBATIONS_V4 = PERTURBATIONS + (_RUN_STRIDES, "the choice of measure, where a claim has more than one")

CONCLUSION_RULE_V4 = (
    "Per claim, per measure and per k-means seed, as v3: over the models v4 judges at the k the paper states the claim "
    "for, it reproduces when it holds on more than half of the models that can test it, does not reproduce when it "
    "holds, or partly holds, on none of them, partly reproduces in between, and is not testable here when none can "
    f"(a claim that compares models: its one verdict per seed). Over the seeds {SEEDS[0]}-{SEEDS[-1]}: the conclusion "
    f"at least {SEED_SUPERMAJORITY} of the {len(SEEDS)} seeds give, 'unstable' when none has that many (a 3-to-2 split "
    "is unstable). Over the measures, where a claim has more than one: 'depends on the measure' when they give "
    "different conclusions (a measure that cannot test the claim is left out), each shown. Under the perturbations "
    f"(of the first measure): robust when none changes the conclusion; when {FRAGILE_AT} or more change it, it reads "
    "'fragile', its label at the stated thresholds beside it; when one does, it keeps its label, that perturbation "
    "named. A claim of risk (5b) reads 'observed' or 'not observed' for reproduces or does not reproduce")

AMENDMENTS_V4 = (
    Amendment(("7a",), "the frames' mean unsigned bone-length error against the blend of the key frames' unsigned "
              "errors; holds when it exceeds it by >= 5%",
              f"the signed shortening against two baselines (the key frames' lengths, the captured frames' of their "
              f"clusters); holds when > 0 and at most {SLIGHT:g} x the PDM's own bending of the captured frames",
              '"This does however introduce slight non-linear deformities"',
              "the blend of unsigned errors is inflated wherever the two key frames' errors have opposite signs, so "
              "v3's ratio read the signs rather than the deformity (O1, review point 1); the shortening itself is >= 0 "
              "by construction against the key frames, so its size is what is tested: 'slight' fixed against what the "
              "model does to real frames"),
    Amendment(("7b",), "one test: projection lowers the frames' mean unsigned bone-length error by >= 5%",
              "two tests, the signed cut of the shortening and the per-bone scatter, each by >= 5%; holds both, "
              "partly one; on both of 7a's baselines",
              '"These deformities can be reduced by projecting the interpolated model into the constrained space"',
              "projection cancels the mean shortening but moves single bones either way, two effects v3's one number "
              "mixed (review point 2)"),
    Amendment(("1a",), "one measure, v2's elbow strength E(k)",
              "E(k) and the kneedle knee against the knee of the curve's fitted power law, both shown; 'depends on "
              "the measure' where they disagree",
              '"there becomes a point where increasing the number of clusters further no longer provides a '
              'significant reduction in cost, this is said to be the natural number of clusters"',
              "a knee finder returns a knee on any convex curve, a pure power law too; judged against the knee of the "
              "curve's own power law, it says whether the curve has a scale of its own (review point 6)"),
    Amendment(("1b",), "the k of each model's strongest elbow; not testable unless a walk and a run show one",
              f"the gain rule's natural k at one tolerance common to every model ("
              f"{', '.join(f'{t:.1%}' for t in COMMON_TOLERANCES)}), the strongest elbow as a third measure",
              '"The larger number for the walking model is due to the model translation introduced as the subject '
              'establishes a consistent gait"',
              "'not testable' hid that at one common tolerance the walks need no more clusters than the runs; one "
              "tolerance for every model is the paper's own procedure, whatever value it had (review point 5)"),
    Amendment(("4",), "within 10% at k; the period at half k a diagnostic",
              "the same verdict; the smallest k from which the period stays within 10% to the sweep's end reported, "
              "and the conclusion says 'holds at the paper's k, and at any k from K on'",
              '"If the natural number of clusters selected is correct then the cyclic period of the model should be '
              'equal to that of the training set"',
              "the sentence runs one way (v3's A6), but a reader must see whether the match singles out the paper's k "
              "(O3, review point 4)", moves_cells=False),
    Amendment(("5b",), "does not reproduce: no multiple of the period at k in (2k, 3k]",
              "the same verdict, read 'not observed' (and 'observed')",
              '"the model risks having a cyclic period of multiples of that of the true motion"',
              "a risk not seen is not a risk disproved (O5)", moves_cells=False),
    Amendment(("2a",), "judged at the capture's rate, fragile at 60 fps",
              "the same verdict; the conclusion states the frame rate it holds at",
              '"As both sequences were captured at the same rate, the slower movement of the walking model generates '
              'more frames in each local patch"', "the paper gives no rate (O4)", moves_cells=False),
    Amendment(("runs",), "RUN_STRIDES, the single-take runs' bar, moved by no perturbation",
              f"{_RUN_STRIDES}, as every threshold", '"the pattern of movement repeats at regular intervals"',
              "which runs are tallied is a threshold like any other (O6)", moves_cells=False),
    Amendment(("conclusion",), "the conclusion of a majority of the seeds (3 of 5), fragile beside it",
              f"the conclusion of at least {SEED_SUPERMAJORITY} of {len(SEEDS)} seeds, 'unstable' below; 'fragile' in "
              f"place of the label when {FRAGILE_AT} or more perturbations change it; 'depends on the measure'",
              "(the standards: a verdict that flips with the k-means seed is unstable)",
              "v3 read a 3-to-2 split of the seeds, fragile under three perturbations, as a plain 'reproduces' "
              "(review point 3)", moves_cells=False),
)

#: One answer per point of the fourth review (1-9) and per open objection to v3 (O1-O7): (point,
#: what it found, accepted or rejected and what v4 does, the amendments of AMENDMENTS_V4 it rests on).
RESPONSE_V4 = (
    (1, "7a is an artefact of its measure", "accepted: the signed shortening, its size against the PDM's own bending",
     ("A1",)),
    (2, "7b: projection cancels the mean shortening but adds scatter per bone; O2's mechanism false",
     "accepted: two tests (signed cut, scatter); O2's remedy (the projection floor of captured frames) rejected: the "
     "review measured that projection does not bend captured frames", ("A2",)),
    (3, "5a reproduces on a 3-to-2 split, fragile under three perturbations",
     f"accepted: at least {SEED_SUPERMAJORITY} of {len(SEEDS)} seeds, 'fragile' in place of the label from {FRAGILE_AT} "
     "perturbations", ("A9",)),
    (4, "4: the period matches at half k too, from k = 10-15 on (O3)",
     "accepted, as reporting: the verdict stays the paper's sentence, the conclusion names the k from which it holds",
     ("A5",)),
    (5, "1b 'not testable' hides a negative at common tolerances", "accepted: 1b at one common tolerance", ("A4",)),
    (6, "1a: 'no elbow at all' overstates; kneedle and the L-method find knees at 2-6, as on a power law",
     "accepted: a second measure, kneed's knee against the fitted power law's; the L-method not added (one knee "
     "finder from a maintained library; the L-method has none)", ("A3",)),
    (7, "2a depends on the frame rate; 5b's 'does not reproduce' means not observed; O6 as process",
     "accepted: 2a's conclusion states its rate, 5b reads 'not observed', RUN_STRIDES perturbed", ("A6", "A7", "A8")),
    (8, "tables lose cells at '|'", "accepted: done before v4 (table cells escape '|'; a test checks every row)", ()),
    (9, "the referee's numbers were computed on the capped fuzzy k-means",
     "accepted: v4 judges the converged model; the numbers are stated as known in FIXED_V4", ()),
    ("O1", "7a's blended baseline reads the sign of the key frames' errors", "accepted: as point 1", ("A1",)),
    ("O2", "7b fails almost by construction once patches drop modes", "rejected: the mechanism is false (point 2); 7b "
     "split into its two effects", ("A2",)),
    ("O3", "claim 4 holds at k/2 too", "accepted, as reporting: as point 4", ("A5",)),
    ("O4", "2a depends on the frame rate", "accepted: stated in the conclusion", ("A7",)),
    ("O5", "5b is a risk", "accepted: 'not observed'", ("A6",)),
    ("O6", "RUN_STRIDES unperturbed", "accepted: perturbed", ("A8",)),
    ("O7", "verdicts near their thresholds", "answered: by v3's reporting (the conclusion shows each claim's edge); kept",
     ()),
)

FIXED_V4 = (
    "v4, 2026-12-25: its rows, amendments, response, conclusion rule, the measures they need, the verdict code and its "
    "tests on synthetic data were committed together, before any v4 verdict was computed on a capture (git log -S "
    "FIXED_V4 finds the commit). Known then: every v1-v3 verdict and conclusion, on the capped fuzzy k-means and (for "
    "v3, docs/moves-converged.md) on the converged one; the fourth review's numbers, all computed on the capped model: "
    "interpolation shortens bones by 0.04-0.24% of their length on average at the paper's k (0.26-0.75% at the natural "
    "k), shorter than the reconstructed real frames between the same two clusters on 8 of 8 models; the PDM bends real "
    "frames' bones by 1.0-2.1%; projection cancels the mean shortening (within 0.02% on the walks), cuts the signed "
    "gap to the real frames by 33-65% and raises the per-bone scatter (16_32: 0.07% -> 0.12%); the period within 10% "
    "at half the paper's k wherever claim 4 holds, from k = 10-15 on; at a 1% gain tolerance walks 6-9 against runs "
    "8-9, at 0.1% walks 18-27 against runs 19-29; kneedle and L-method knees at 2-6; p_ii at 60 fps 0.14-0.57. The "
    "thresholds new in v4 (SLIGHT, COMMON_TOLERANCES, SEED_SUPERMAJORITY, FRAGILE_AT) were chosen on the paper's words "
    "and the standards, not on these numbers; on them 7a's size test and 1b's comparison at 1% could be foreseen")

protocol.write("v4", PROTOCOL_V4, AMENDMENTS_V4,
               Concluding(CONCLUSION_RULE_V4, "2026-12-25", PERTURBATIONS_V4, SEED_SUPERMAJORITY, FRAGILE_AT,
                          THRESHOLD_FACTORS),
               RESPONSE_V4)

inherit("v4", "v3", "2a", "2b", "3a", "3b", "5a", "5b", "6a", "6b")


# --- the verdicts v4 changes ------------------------------------------------------------------

@verdict("v4", "1a", takes="once")
def natural_number(model, kind: str, *, elbow_ratio=ELBOW_RATIO, k_tolerance=K_TOLERANCE) -> Finding:
    """Claim 1a (v4): v2's elbow strength, and the kneedle knee against the knee of the curve's
    fitted power law."""
    by_elbow = verdict_of("1a", "v2").written(model, kind, elbow_ratio=elbow_ratio, k_tolerance=k_tolerance)
    target = paper.CLUSTERS[kind]
    knee, null, slope = m.knee_against_power_law(model.cost_curve_)
    if knee is None:
        by_knee, off_null = FAILS, float("nan")
    else:
        off_null = float("inf") if null is None else abs(knee - null) / null
        near = abs(knee - target) <= k_tolerance * target
        by_knee = (HOLDS if near else PARTLY) if off_null > k_tolerance else FAILS
    return Finding(by_elbow.paper, f"{by_elbow.ours}; kneedle knee at k = {knee}, the fitted power law's at k = {null} "
                   f"(log-log slope {slope:.2f})", by_elbow.verdict,
                   {**by_elbow.figures, "kneedle knee": knee, "power law's knee": null,
                    "power law's slope": rounded(slope, 2),
                    "kneedle knee's distance from the power law's, of it": rounded(off_null)}, by_elbow.tests, ((ELBOW, by_elbow.verdict), (KNEE, by_knee)))


def cost_curve(model):
    """What claim 1b (v4) reads of each model: its cost curve."""
    return model.cost_curve_


def _compare(walk: dict, run: dict) -> tuple[str, tuple[Test, ...]]:
    """Holds when every walk's k is above every run's, partly when the walks' mean is above the runs'."""
    tests = (Test("smallest walk k - largest run k", min(walk.values()) - max(run.values()), ">", 0.0),
             Test("walks' mean k - runs' mean k", float(np.mean(list(walk.values())) - np.mean(list(run.values()))),
                  ">", 0.0))
    return (HOLDS if tests[0].passes else PARTLY if tests[1].passes else FAILS), tests


@verdict("v4", "1b", takes="sets", reads=cost_curve)
def walk_needs_more(walks: dict, runs: dict) -> Finding:
    """Claim 1b (v4): the natural k at one common tolerance of the gain rule, walks against
    runs; ``walks`` and ``runs`` map a model to its cost curve."""
    walks, runs = ({n: c for n, c in d.items() if c is not None} for d in (walks, runs))
    if not walks or not runs:
        raise m.NotTestable(f"no {'walk' if not walks else 'run'} model")
    found, by_measure, ks = {}, [], {}
    for tol in COMMON_TOLERANCES:
        walk_k, run_k = ({n: m.natural_k_at(c, tol) for n, c in d.items()} for d in (walks, runs))
        found[tol] = _compare(walk_k, run_k)
        by_measure.append((tolerance_name(tol), found[tol][0]))
        ks[tolerance_name(tol)] = {"walks": walk_k, "runs": run_k}
    elbow = verdict_of("1b", "v3").judge({n: m.elbow_strength(c) for n, c in walks.items()},
                                         {n: m.elbow_strength(c) for n, c in runs.items()})
    by_measure.append((STRONGEST_ELBOW, elbow.verdict))
    first = COMMON_TOLERANCES[0]
    return Finding(f"walk {paper.CLUSTERS['walk']} > run {paper.CLUSTERS['run']}",
                   "; ".join(f"at {_percent(t)}: walks k = {sorted(v['walks'].values())}, runs "
                             f"{sorted(v['runs'].values())}" for t, v in zip(COMMON_TOLERANCES, ks.values())),
                   found[first][0], {**ks, STRONGEST_ELBOW: elbow.found}, found[first][1], tuple(by_measure))


@verdict("v4", "4", takes="sweep")
def period_at(model, sweep: m.KSweep, k: int, *, tolerance=PERIOD_TOLERANCE, speed_tolerance=SPEED_TOLERANCE) -> Finding:
    """Claim 4 (v4): v3's verdict, and the smallest k from which the period stays within the
    tolerance to the sweep's end."""
    v3 = verdict_of("4", "v3").written(model, sweep, k, tolerance=tolerance, speed_tolerance=speed_tolerance)
    enter = m.k_enter(sweep, tolerance)
    where = (f"within {tolerance:.0%} from k = {enter} to {sweep.ks[-1]}" if enter is not None
             else f"not within at k = {sweep.ks[-1]}, the sweep's end")
    return Finding(v3.paper, f"{v3.ours}; {where}", v3.verdict, {**v3.figures, "within from k": enter}, v3.tests)


def _shortening_verdict(s: m.Shortening, against: str, slight: float) -> tuple[str, tuple[Test, ...]]:
    short = s.shortening(against)
    tests = (Test(f"mean shortening {against}", short, ">", 0.0, fixed=True),
             Test(f"mean shortening {against} / the PDM's own bending", short / s.pdm_error, "<=", slight))
    return (FAILS if not tests[0].passes else HOLDS if tests[1].passes else PARTLY), tests


def _shortening_figures(s: m.Shortening, model) -> dict:
    out = {"PDM's own bending of the captured frames": rounded(s.pdm_error, 5),
           "local modes per patch": rounded(s.local_modes, 2), "modes": s.n_modes,
           "patch_variance_kept": model.patch_variance_kept}
    for against in ("key", "captured"):
        out[f"shortening against the {against} frames"] = rounded(s.shortening(against), 6)
        out[f"shortening against the {against} frames, projected"] = rounded(s.shortening(against, True), 6)
        out[f"scatter against the {against} frames"] = rounded(s.scatter(against), 6)
        out[f"scatter against the {against} frames, projected"] = rounded(s.scatter(against, True), 6)
    return out


@verdict("v4", "7a", takes="patched")
def deformity(model, *, slight=SLIGHT) -> Finding:
    """Claim 7a (v4): do the frames between key frames shorten bones, and by no more than the
    PDM's own bending of real frames (slight)?"""
    s = m.shortening(model)
    key, key_tests = _shortening_verdict(s, "key", slight)
    captured, _ = _shortening_verdict(s, "captured", slight)
    return Finding("slight non-linear deformities",
                   f"bones shortened by {s.shortening('key'):.3%} of their length against the key frames, "
                   f"{s.shortening('captured'):+.3%} against the captured frames; the PDM's own bending "
                   f"{s.pdm_error:.2%}", key, _shortening_figures(s, model), key_tests,
                   ((AGAINST_KEY, key), (AGAINST_CAPTURED, captured)))


def _cut_verdict(s: m.Shortening, against: str, reduction: float) -> tuple[str, tuple[Test, ...]]:
    before, after = s.shortening(against), s.shortening(against, True)
    cut = 1 - abs(after) / before if before > 0 else float("nan")
    tests = (Test(f"signed cut of the shortening {against}", cut, ">=", reduction),
             Test(f"cut of the per-bone scatter {against}", 1 - s.scatter(against, True) / s.scatter(against), ">=",
                  reduction))
    passes = [t.passes for t in tests]
    return (HOLDS if all(passes) else PARTLY if any(passes) else FAILS), tests


@verdict("v4", "7b", takes="patched")
def projection(model, *, reduction=REDUCTION) -> Finding:
    """Claim 7b (v4): does projection cut the frames' signed shortening, and their per-bone
    scatter, each by at least 5%?"""
    s = m.shortening(model)
    key, key_tests = _cut_verdict(s, "key", reduction)
    captured, _ = _cut_verdict(s, "captured", reduction)
    return Finding("reduced by projection",
                   f"against the key frames: shortening {s.shortening('key'):.3%} -> {s.shortening('key', True):+.3%} "
                   f"projected, per-bone scatter {s.scatter('key'):.3%} -> {s.scatter('key', True):.3%}; patches "
                   f"keeping {s.local_modes:.1f} of {s.n_modes} modes", key, _shortening_figures(s, model),
                   key_tests, ((AGAINST_KEY, key), (AGAINST_CAPTURED, captured)))


# --- found after v4 was put in force ---------------------------------------------------------------
# (the text above stays as committed; these say what it got wrong, and what a later version should take up)

FOUND["v4"] = ("2026-12-25, an independent referee of v4 reading the files, the git history and notebook 08's outputs "
               "after v4 was put in force, and recomputing the verdict matrix")

LATER_ERRATA.extend((
    Erratum("v4", "A1", "against the key frames the shortening is >= 0 by the triangle inequality, so there only its "
            "size is tested (implying the second baseline, the captured frames', could fail)",
            "the key frames are their clusters' hard means, and a mean pose's bone is never longer than the mean of "
            "its lengths: the captured frames' baseline is at least the key frames', so 'shortening > 0' cannot "
            "fail on either (the referee: 0 of every frame and bone negative on the 8 models); the two baselines "
            "differ in size only"),
    Erratum("v4", "FIXED_V4", "on them 7a's size test and 1b's comparison at 1% could be foreseen",
            "also foreseeable: 7a's sign against the captured frames (8 of 8 in the review), 7b's two outcomes (the "
            "signed cut passing, the scatter rising on 8 of 8), and 1b failing at 0.1% too (the review's ranges)"),
))

OBJECTIONS["v4"] = (
    Objection(("7a",), "'slight' is tested on the mean only: the mean shortening is 0.04-0.15 of the PDM's own "
              "bending (margins +82% to +96%, beyond any x0.8/x1.2 perturbation), while the largest shortening is "
              "1.4-3.1% of a bone, 1.0-2.0 x the PDM's mean bending: a 'slight' read on the peak gives partly on 8 "
              "of 8", "judge 'slight' on the distribution too (a high percentile against the PDM's own bending at "
              "the same percentile), as a second measure; drop the captured baseline, which adds nothing to the sign"),
    Objection(("7b",), "the signed cut passes any movement of the bones that averages out: after projection the mean "
              "shortening is -0.035% to +0.018% while the per-bone scatter rises on 8 of 8 (16_32: 0.069% -> "
              "0.121%); by the total deviation, projection does not reduce the deformity",
              "judge 7b on the total per-bone deviation (and on the deviation from the skeleton's lengths)"),
    Objection(("1a",), "'depends on the measure' rests on one model: the kneedle 'partly' comes from 07_01 alone "
              "(its knee at 4, its fitted power law's at 7); no curve has a knee or an elbow within 20% of 25 or 30 "
              "by either measure", "show how many models each measure's conclusion rests on"),
    Objection(("1b",), "robust only because the common tolerance is not perturbed: at 0.2% the walks' mean k is above "
              "the runs' on 5 of 5 seeds (partly), at 0.5% and 0.15% on 4 of 5; no tolerance from 2% to 0.05% puts "
              "every walk above every run; the walks' mean exceeds the runs' by at most about 1.3 clusters, against "
              "the paper's 5", "sweep the common tolerance as a choice of measure"),
    Objection(("3b", "5a"), "'fragile (at the stated thresholds: unstable)' files a seed split under 'fragile' and hides "
              "that every seed and every perturbation gives reproduces or partly reproduces, never does not reproduce",
              "read a seed split as 'unstable' before 'fragile', with the range of conclusions it spans"),
    Objection(("6b",), "on 38_02 6b holds on an infinite ratio (no steady frame lies off the cycle); on seeds 2-4 the "
              "claim rests on 16_32 and that ratio", "a ratio with a floor, or say what an infinite ratio means",
              answered="rejected: the ratio is infinite because the off-cycle clusters hold start-up frames and no "
                       "steady ones, the claim's strongest case, not a degenerate one; its margin shows as unbounded"),
    Objection(("4",), "its note ('holds at every k from K on, K = 4-83') is false: it holds from k = 4, 7 and 16 on on "
              "three models, leaves the tolerance above the paper's k on two (back from 56 and 83), is out at the "
              "sweep's end on a third, and counted an untestable model", "word it per model",
              answered="reporting: the conclusion names, per model, where it also holds below the paper's k and "
                       "where it leaves the tolerance above it, of the models that can test it"),
)

__all__ = ["AGAINST_CAPTURED", "AGAINST_KEY", "AMENDMENTS_V4", "COMMON_TOLERANCES", "CONCLUSION_RULE_V4",
           "DEPENDS_ON_MEASURE", "ELBOW", "FIXED_V4", "FRAGILE_AT", "FRAGILE_CONCLUSION", "KNEE", "PERTURBATIONS_V4",
           "PROTOCOL_V4", "RESPONSE_V4", "RUN_STRIDES_LABEL", "SEED_SUPERMAJORITY", "SLIGHT",
           "STRONGEST_ELBOW", "cost_curve", "deformity", "natural_number", "period_at", "projection",
           "tolerance_name", "walk_needs_more"]

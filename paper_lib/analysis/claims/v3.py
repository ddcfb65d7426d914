"""Protocol v3, in one place: its rows (:data:`PROTOCOL_V3`), what was known when it was written
(:data:`FIXED_V3`), the amendments that made it from v2 after the third review
(:data:`AMENDMENTS_V3`), the answer to each point of that review (:data:`RESPONSE`), its
conclusion rule (:data:`CONCLUSION_RULE`, judged under :data:`~.protocol.PERTURBATIONS`), its
verdicts, and the errata (of v2 and v3, :data:`ERRATA`) and objections found after it was in
force. The thresholds it adds are named constants of :mod:`.protocol`.

The verdicts of the claims its amendments changed are registered under ("v3", its id); claims
1a, 2a and 5a are v2's, registered for v3 unchanged (:func:`~.core.inherit`; 5a reads v3's
longer sweep). Every verdict returns the :class:`~.core.Test` of each threshold it applied, and
takes each threshold as a keyword-only parameter (robustness moves them one at a time)."""

from __future__ import annotations

import numpy as np

from ... import paper
from . import measures as m
from . import protocol
from .core import Finding, Test, inherit, rounded, verdict
from .protocol import (Amendment, BIN_SHARE, CYCLE_SHARE, Concluding, DEFORMITY_VARIANCE, ELBOW_RATIO, Erratum, FAILS,
                       FEWER, FOUND, FRAMES_PER_CLUSTER, HOLDS, LATER_ERRATA, MULTIPLE_STRIDES, MULTIPLE_TOLERANCE,
                       OBJECTIONS, OUTSIDE, Objection, PARTLY, PATCH_VARIANCE, PATCH_VARIANCE_CALIBRATION,
                       PERIOD_TOLERANCE, PERTURBATIONS, PHASE_BINS, QUICKLY, QUICKLY_STRIDES, REDUCTION, RUN_STRIDES,
                       Rule, SEEDS, SPACING_MIN_K, SPACING_P, SPEED_TOLERANCE, STARTUP_ENRICHMENT, STARTUP_MAJORITY,
                       STARTUP_SECONDS, STRIDE_COVERAGE, STRIDE_FRACTION, SWEEP_FACTOR, SWEEP_K_MAX)
from .v2 import PROTOCOL_V2

# --- v3 as written ----------------------------------------------------------------------------
#: How the verdicts of v3 become the conclusion, and when it was fixed (before any v3 verdict).
CONCLUSION_RULE_FIXED = "2026-12-23"


CONCLUSION_RULE = (
    "Per claim and per k-means seed, over the models v3 judges at the k the paper states the claim for: it reproduces "
    "when it holds on more than half of the models that can test it; it does not reproduce when it holds, or partly "
    "holds, on none of them; it partly reproduces in between; it is not testable here when no model can test it. A "
    "claim that compares models has one verdict per seed: holds, partly and does not hold read as reproduces, partly "
    f"reproduces and does not reproduce. The claim's conclusion is the one a majority of seeds {SEEDS[0]}-{SEEDS[-1]} "
    "give, shown with their count ('unstable' when no conclusion has a majority). It is robust when every "
    "perturbation gives the same conclusion, fragile when one changes it (the perturbations are named)")


FIXED_V3 = ("v3, 2026-12-23: the amendments below, the measures they need, the verdict code, the perturbations, the "
            "conclusion rule, the matrix code that applies it, and their tests on synthetic data were committed "
            "together, before any v3 verdict was computed on a capture (git log -S FIXED_V3 finds the commit); an "
            "independent referee read the amendments, the measures and the verdict code, from the files alone, before "
            "that commit, and the draft was revised on its findings (the matrix code was written after that reading). Known then: every v1 and v2 verdict and diagnostic (among them the k from which each "
            "model's period stays within 10%, and 16_31's start-up reaching its cycle in 4 and 5 transitions), the "
            "third review, and, seen while timing the longer sweep, the period ratios of the walk 16_32 at k = "
            "41..90 (0.97-1.05), which decide its claim 5b at the paper's k (no multiple)")


def _sweep_end(k: str) -> str:
    return f"{SWEEP_FACTOR} x {k}, at most one cluster per {FRAMES_PER_CLUSTER} training frames"


_COVERS = (f"a cycle covers a stride when, of the stride's {PHASE_BINS} phase bins (each take's own period, from gait "
           f"onset on), at least {STRIDE_COVERAGE:.0%} have more than {BIN_SHARE:.0%} of their frames in the cycle's "
           "clusters")

_STARTUP = (f"start-up clusters: off the cycle, more than {STARTUP_MAJORITY:.0%} of their frames before the first "
            f"take's gait onset")


PROTOCOL_V3 = (
    PROTOCOL_V2[0],
    Rule("1b", "the walk needs more clusters than the run (its start-up)",
         f"the k of each model's strongest elbow (E >= {ELBOW_RATIO:g}, claim 1a's measure); a model without an elbow "
         "is left out",
         "holds: every walk above every run; partly: the walks' mean above the runs'; does not hold: neither; not "
         "testable: no walk or no run shows an elbow (without one the natural k is the rule's tolerance)", "natural_k",
         once=True),
    PROTOCOL_V2[2],
    PROTOCOL_V2[3],
    Rule("3a", "from any start the argmax path settles into a cycle",
         f"every cycle of the model's chain and the starts whose walks end on each; {_COVERS}",
         "holds: every walk ends on one cycle that covers a stride; partly: a cycle covers a stride, but some walks "
         "end elsewhere (another cycle or a dead end); does not hold: no cycle covers a stride", "paper_k"),
    Rule("3b", "from the walk's start-up the chain moves quickly onto the cycle",
         f"{_STARTUP}; from each, the argmax path played as the playback plays it (each cluster held for 1 / (1 - "
         "p_ii) frames) until a cycle that covers a stride (3a's)",
         f"holds: from every start-up cluster within {QUICKLY_STRIDES:g} stride (data period); partly: from some; "
         f"does not hold: from none; not testable: no start-up (gait onset before {STARTUP_SECONDS:g} s) or no "
         "start-up cluster", "paper_k"),
    Rule("4", "with the natural k the cycle's period equals the motion's",
         f"period error (sum of 1/(1-p_ii) on the cycle vs the data period) at k; diagnostic: the same at {FEWER:g} "
         "k (rounded down; no cycle there counts as not within)",
         f"holds: within {PERIOD_TOLERANCE:.0%}; does not hold: not within; not testable: no period, no cycle at k, "
         f"or a model of takes whose own periods differ by more than {SPEED_TOLERANCE:.0%} (the paper's fixed "
         "speeds)", "paper_k"),
    Rule("5a", "too many clusters give unequally spaced key frames (a jerky playback)",
         f"coefficient of variation of consecutive key-frame distances, against k, for every k above k up to "
         f"{_sweep_end('k')}",
         f"holds: Spearman rho > 0 with one-sided p < {SPACING_P:g} (at least {SPACING_MIN_K} k)", "paper_k"),
    Rule("5b", "more than twice the natural k risks a cycle spanning a multiple of the period",
         f"model/data period ratio for every k in (2k, 3k], up to {_sweep_end('k')}",
         f"holds: some ratio within {MULTIPLE_TOLERANCE:.0%} of an integer >= 2; not testable: the training set holds "
         f"fewer than {MULTIPLE_STRIDES:g} of its periods, no k of (2k, 3k] has the frames and a cycle, or the takes' "
         f"own periods differ by more than {SPEED_TOLERANCE:.0%}", "paper_k"),
    Rule("6a", "walk: 19 of its 30 clusters lie on the cycle",
         "share of the clusters that the cycle passes (distinct clusters, whatever the chain's order)",
         f"holds: share in {CYCLE_SHARE[0]:.0%}-{CYCLE_SHARE[1]:.0%}; does not hold: outside; not testable: a walk "
         f"without a start-up (gait onset before {STARTUP_SECONDS:g} s: the paper explains the other 11 by it), or no "
         "cycle", "paper_k"),
    Rule("6b", "walk: the other clusters partly model the start-up (the introductory gait acceleration)",
         "the share of the start-up frames (before gait onset) that lie in off-cycle clusters, against the share of "
         f"the steady frames that do; reported: the {_STARTUP}",
         f"holds: at least {STARTUP_ENRICHMENT:g} x; does not hold: less; not testable: no start-up (gait onset "
         f"before {STARTUP_SECONDS:g} s) or every cluster on the cycle", "paper_k"),
    Rule("7a", "interpolating between key frames introduces slight non-linear deformities",
         f"on a linear PDM keeping {DEFORMITY_VARIANCE:.0%} of the variance: each frame of one played cycle between "
         "two key frames (straight lines) against the blend of those key frames' bone-length errors at its position "
         "(the line's own weights). The key frames are cluster means, fitted before the patches, so this does not "
         "depend on the patches; and a straight line between two poses can only shorten a bone, so the question is "
         "by how much. Reported: the frames' distance to the allowable space",
         f"holds: the frames' mean bone-length error exceeds the blend's by >= {REDUCTION:.0%}; does not hold: less",
         "paper_k"),
    Rule("7b", "projecting the interpolated frames into the constrained space reduces the deformities",
         f"7a's frames' mean bone-length error before and after projection onto the closest allowable shape, the "
         f"patches keeping {PATCH_VARIANCE:.0%} of their cluster's variance; diagnostic: v1's joint error against "
         "the captured stride at the same phase (a projection that lowers bone error by moving frames away from the "
         "captured stride shows there)",
         f"holds: projection lowers it by >= {REDUCTION:.0%}; does not hold: less", "paper_k"),
)


AMENDMENTS_V3 = (
    Amendment(("7a",), "the frames between key frames against the key frames' plain mean bone-length error, and their "
              f"distance to the allowable space above {OUTSIDE:.1%} of the data's extent",
              "each frame between two key frames against the blend of their errors at its position; the distance "
              "reported, not judged",
              '"This does however introduce slight non-linear deformities"',
              "the frames between long-dwell key frames weighed more than the plain mean of the key frames, so the two "
              f"were not comparable; {OUTSIDE:.1%} decided every 'partly' at the paper's k (review points 1, 10)"),
    Amendment(("7b",), "patches keep every local mode (patch_variance_kept 1.0)",
              f"patches keep {PATCH_VARIANCE:.0%} of their cluster's variance, fixed here; claim 7 also reported at "
              f"{', '.join(f'{v:g}' for v in PATCH_VARIANCE_CALIBRATION)}",
              '"Each cluster was then modeled by performing further PCA upon its members" and "each linear patch '
              'must encode less information"',
              "a patch that keeps every mode is a box: projection onto it can only clip (review point 2); 7a does not "
              "depend on the patches"),
    Amendment(("7b",), "not testable unless interpolation raises the bone-length error (7a's first half)",
              "measured on every model with a cycle",
              '"These deformities can be reduced by projecting the interpolated model into the constrained space"',
              "the gate hid projection's effect (review point 1)"),
    Amendment(("5a", "5b"), f"k above k up to {SWEEP_K_MAX} (a cost choice)", f"up to {_sweep_end('k')}",
              '"If the cluster number is greater than twice the natural number then the model risks having a cyclic '
              'period of multiples of that of the true motion"',
              f"(2k, 3k] was empty at the paper's k, and 5a rested on the ten k from 31 to {SWEEP_K_MAX} (review point 4)"),
    Amendment(("1b",), "our rule's natural k, a tolerance choice (v2's A4)",
              "the k of each model's strongest elbow; not testable unless a walk and a run show one",
              '"The larger number for the walking model is due to the model translation introduced as the subject '
              'establishes a consistent gait"',
              "without an elbow the natural k is the tolerance's, and 1b compared tolerances (review point 6)"),
    Amendment(("4", "5b"), f"within {PERIOD_TOLERANCE:.0%} at k; the cycle's passing each cluster once reported; takes "
              "of different speeds pooled into one period",
              f"within {PERIOD_TOLERANCE:.0%} at k, the period at {FEWER:g} k beside it (a diagnostic); not testable "
              "on takes of different speeds",
              '"If the natural number of clusters selected is correct then the cyclic period of the model should be '
              'equal to that of the training set" and "the pattern of movement repeats at regular intervals for fixed '
              'speeds of motion"',
              "the sentence runs one way (a correct k gives the period), so a test that another k must give a wrong "
              "period would test more than the paper says; whether the period singles out k is reported, not judged. "
              "An order-1 argmax cycle passes each cluster once by construction; one pooled period stood for two "
              "speeds (review point 5)"),
    Amendment(("3a", "3b"), f"a cycle covers a stride when its period is >= {STRIDE_FRACTION:.0%} of the data's",
              _COVERS, '"the model should settle within a natural path through the space"',
              "3a and 4 rested on the same period ratio (review point 5)"),
    Amendment(("3b",), f"within {QUICKLY} transitions", f"within {QUICKLY_STRIDES:g} stride of playing time",
              '"the chain quickly moves the model to the circular region, where constant cyclic movement occurs"',
              "an absolute count of transitions against cycles of 20-28 clusters; the motion's own time scale is its "
              "stride (review point 10)"),
    Amendment(("6a", "6b"), "6a judged on every walk; 6b holds when most off-cycle clusters are start-up, partly some",
              f"6a not testable on a walk without a start-up; 6b: the start-up frames at least {STARTUP_ENRICHMENT:g} "
              "x as often off the cycle as the steady frames",
              '"The original model contained 30 clusters and the redundant 11 clusters partly model the introductory '
              'gait acceleration"',
              "the paper explains its 19 of 30 by the start-up; 'partly model' says some, and 'at least one start-up "
              "cluster' could hardly fail on a walk that starts standing, so 6b asks whether the off-cycle clusters "
              "hold the start-up more than the gait (review point 9)"),
    Amendment(("runs",), "runs tallied on the run models of several takes only",
              f"and on each single-take run holding at least {RUN_STRIDES:g} of its own periods and in no run model",
              '"the pattern of movement repeats at regular intervals"',
              f"02_03 holds more than {RUN_STRIDES:g} strides, v2's own bar for claim 5b, and was left out without a "
              "reason; a run that long has a whole stride and more to be judged on (review point 8)", moves_cells=False),
)

#: One answer per point of the third review: (point, what it found, what v3 does, the
#: amendments of :data:`AMENDMENTS_V3` it rests on, as "A1", ...; none for a change of
#: reporting only). The moves each amendment bears on are counted by the verdict matrix.
RESPONSE = (
    (1, "7a's baseline biased; 7b gated by 7a; findings misread", "a comparable baseline (the blend at each frame's "
        "position); 7b measured on its own; the findings replaced by the computed conclusion", ("A1", "A3")),
    (2, "claim 7's patches keep every mode (boxes)", f"patches keep {PATCH_VARIANCE:.0%} of their cluster's variance "
        "for 7b, chosen before the verdicts, with a calibration over the patch variance; 7a does not depend on the "
        "patches (the key frames are cluster means)", ("A2",)),
    (3, "the ReScience labels: rule not stated, headings, counts, 'unstable' for 2b", "the labels replaced by the "
        "conclusion rule, stated and dated in the protocol, applied seed by seed and taken by a majority of seeds, "
        "with every count beside it", ()),
    (4, "5b untestable at the paper's k by our choice", f"the sweep to {SWEEP_FACTOR} x k where the frames allow",
        ("A4",)),
    (5, "claim 4 does not single out k; 'passes once' by construction; 3a and 4 on one ratio; pooled speeds",
        "the paper's sentence runs one way, so claim 4 stays the period at k, and the period at half k is shown "
        "beside it; the 'once' figure dropped; 3a by phase coverage; takes of different speeds not testable",
        ("A6", "A7")),
    (6, "1b judged on a tolerance choice", "1b on the elbows; not testable when no walk or no run has one", ("A5",)),
    (7, "'108 cells moved' double counts", "every move counted once per (model, claim, k), a claim judged once at its "
        "headline k only, moves into 'not testable' apart, and each amendment listed with the moves that bear on its "
        "claims (a move can bear on more than one)", ()),
    (8, "A6's facts; 02_03 dropped without a word", "the strides of every run computed and shown (v2's A6 said "
        "1.7-1.9; the table of runs gives them); 02_03 tallied", ("A10",)),
    (9, "A7's 'partly' and 6a without a start-up", "6a not testable without a start-up; 6b by how much more the "
        "start-up than the gait lies off the cycle", ("A9",)),
    (10, "knife edges", f"{OUTSIDE:.1%} and the absolute 3 transitions gone; every verdict with its margin (a margin "
         "of 0, as at p_ii = 0.500, shows as 0) and re-judged under the perturbations, a fragile verdict counted apart; "
         "the calibration prints its interval's ends to the digit that separates them", ("A1", "A8")),
    (11, "README errors; thresholds typed as literals", "the README's results and findings are computed blocks whose "
         "thresholds are the protocol's constants; the gallery states no verdict", ()),
    (12, "pre-registration overstated", "v2's note says what 68aca14 held; v3's measures, verdict code, matrix code and "
         "tests committed with its amendments, before its verdicts", ()),
    (13, "no overall conclusion", "a computed conclusion leads the README and the site", ()),
)

protocol.write("v3", PROTOCOL_V3, AMENDMENTS_V3, Concluding(CONCLUSION_RULE, CONCLUSION_RULE_FIXED, PERTURBATIONS),
               RESPONSE)


inherit("v3", "v2", "1a", "2a", "5a")


def strongest_elbow(model) -> tuple:
    """What claim 1b (v3) compares: the cost curve's elbow strength (ks, E) (claim 1a's measure)."""
    return m.elbow_strength(model.cost_curve_)


@verdict("v3", "1b", takes="sets", reads=strongest_elbow)
def walk_needs_more(walks: dict, runs: dict, *, elbow_ratio=ELBOW_RATIO) -> Finding:
    """Claim 1b (v3): the k of each model's strongest elbow, walks against runs; ``walks`` and
    ``runs`` map a model to its elbow strength (ks, E)."""
    def strongest(d):
        return {n: (int(v[0][np.argmax(v[1])]), float(v[1].max())) for n, v in d.items() if v is not None and len(v[1])}

    walk, run = strongest(walks), strongest(runs)
    walk_k, run_k = ({n: k for n, (k, e) in d.items() if e >= elbow_ratio} for d in (walk, run))
    if not walk_k or not run_k:
        raise m.NotTestable(f"no {'walk' if not walk_k else 'run'} shows an elbow (E >= {elbow_ratio:g}): without one "
                            f"the natural k is the rule's tolerance")
    gate = min(max(e for _, e in walk.values()), max(e for _, e in run.values()))
    tests = (Test("strongest elbow of the kind with the weaker one", gate, ">=", elbow_ratio),
             Test("smallest walk k - largest run k", min(walk_k.values()) - max(run_k.values()), ">", 0.0),
             Test("walks' mean k - runs' mean k", float(np.mean(list(walk_k.values())) - np.mean(list(run_k.values()))),
                  ">", 0.0))
    return Finding(f"walk {paper.CLUSTERS['walk']} > run {paper.CLUSTERS['run']}",
                   f"elbows of walks at k = {sorted(walk_k.values())}, runs {sorted(run_k.values())}",
                   HOLDS if tests[1].passes else PARTLY if tests[2].passes else FAILS,
                   {"walks": walk_k, "runs": run_k}, tests)


inherit("v3", "v1", "2b")


@verdict("v3", "3a", takes="at")
def settles(model, *, coverage=STRIDE_COVERAGE, bin_share=BIN_SHARE) -> Finding:
    """Claim 3a (v3): from every start the walk settles into one cycle that covers a stride
    (by phase coverage)."""
    s = m.settling(model, bin_share)
    stride = s.stride_cycles(coverage)
    onto = sum(len(c.starts) for c in s.cycles if c.states in stride)
    best = max(s.coverage) if s.coverage else 0.0
    tests = (Test("stride covered by the best cycle", best, ">=", coverage),
             Test("share of starts ending on a stride cycle", onto / s.starts, ">=", 1.0, fixed=True))
    verdict = HOLDS if len(stride) == 1 and onto == s.starts else PARTLY if stride else FAILS
    return Finding("settles within a natural (circular) path",
                   f"{len(s.cycles)} cycle(s), {len(stride)} covering a stride (best covers {best:.0%} of its phases); "
                   f"{onto} of {s.starts} starts end on one; {len(s.dead_ends)} dead end(s)", verdict,
                   {"cycles": [{"states": list(map(int, c.states)), "starts": list(map(int, c.starts)),
                                "stride coverage": rounded(v), "period_ratio": rounded(c.period_ratio)}
                               for c, v in zip(s.cycles, s.coverage)], "dead ends": list(s.dead_ends)}, tests)


@verdict("v3", "3b", takes="at")
def startup_quickly(model, *, quickly=QUICKLY_STRIDES, coverage=STRIDE_COVERAGE, bin_share=BIN_SHARE,
                    startup_seconds=STARTUP_SECONDS, startup_majority=STARTUP_MAJORITY) -> Finding:
    """Claim 3b (v3): from each start-up cluster, played as the playback plays it, a stride
    cycle within one stride."""
    m.require_startup(model, startup_seconds)
    s = m.settling(model, bin_share, startup_majority)
    if not s.startup:
        raise m.NotTestable("no start-up cluster: every cluster holding start-up frames is on the cycle")
    stride, period = s.stride_cycles(coverage), model.data_period_frames_
    strides = {c: frames / period if cycle in stride else np.inf for c, (frames, cycle, _) in s.to_cycle.items()}
    quick = [v <= quickly for v in strides.values()]
    tests = (Test("slowest start-up cluster: strides before a stride cycle", max(strides.values()), "<=", quickly),
             Test("quickest start-up cluster: strides before a stride cycle", min(strides.values()), "<=", quickly))
    verdict = HOLDS if all(quick) else PARTLY if any(quick) else FAILS
    return Finding("quickly moves the model to the circular region",
                   f"{sum(quick)} of {len(quick)} start-up clusters reach a stride cycle within {quickly:g} stride "
                   f"({', '.join(f'{v:.2f}' for v in strides.values())} strides)", verdict,
                   {"start-up clusters": [int(c) for c in s.startup],
                    "strides before a stride cycle (inf: never)": {int(c): rounded(v) for c, v in strides.items()},
                    "transitions before it": {int(c): n for c, (_, _, n) in s.to_cycle.items()}}, tests)


@verdict("v3", "4", takes="sweep")
def period_at(model, sweep: m.KSweep, k: int, *, tolerance=PERIOD_TOLERANCE, speed_tolerance=SPEED_TOLERANCE) -> Finding:
    """Claim 4 (v3): the period within 10% of the data's at k, on a model of one fixed speed;
    the period at half as many clusters beside it."""
    m.require_period(model)
    m.require_fixed_speed(model, speed_tolerance)
    e = m.period_error_at(sweep, k)
    fewer = max(2, int(FEWER * k))
    try:
        e_fewer = m.period_error_at(sweep, fewer)
    except m.NotTestable:  # no cycle at fewer clusters: not within
        e_fewer = float("inf")
    test = Test(f"|period error| at k = {k}", abs(e), "<=", tolerance)
    return Finding("equal", f"period error {e:+.1%} at k = {k} ({e_fewer:+.1%} at k = {fewer}, a diagnostic)",
                   HOLDS if test.passes else FAILS,
                   {"period error": rounded(e), f"period error at k = {fewer} (diagnostic)": rounded(e_fewer),
                    "within at both": bool(test.passes and abs(e_fewer) <= tolerance),
                    "data period (frames)": model.data_period_frames_, "takes' own periods": m.take_periods(model)},
                   (test,))


@verdict("v3", "5b", takes="sweep")
def period_multiples(model, sweep: m.KSweep, k: int, *, multiple_tolerance=MULTIPLE_TOLERANCE,
                     speed_tolerance=SPEED_TOLERANCE) -> Finding:
    """Claim 5b (v3): a multiple of the period above twice k, on the sweep to three times k."""
    m.require_fixed_speed(model, speed_tolerance)
    strides = m.strides(model)
    if strides < 2 * (1 - multiple_tolerance):
        raise m.NotTestable(f"the training set holds {strides:.2f} of its periods: no model period can reach a multiple "
                            f"(a ratio of {2 * (1 - multiple_tolerance):g} or more)")
    factor = paper.MULTIPLE_PERIOD_FACTOR
    sel = (sweep.ks > factor * k) & (sweep.ks <= (factor + 1) * k) & np.isfinite(sweep.period_ratio)
    if not sel.any():
        raise m.NotTestable(f"no k in ({factor * k}, {(factor + 1) * k}] with a cycle: the sweep ends at k = "
                            f"{sweep.ks[-1]} (at most one cluster per {FRAMES_PER_CLUSTER} frames)")
    r = sweep.period_ratio[sel]
    off = np.abs(r / np.maximum(2, np.round(r)) - 1)  # from the nearest multiple n >= 2
    test = Test("nearest a multiple: |ratio / n - 1|, n >= 2", float(off.min()), "<=", multiple_tolerance)
    return Finding("multiples of the period above 2x",
                   f"period ratio {r.min():.2f}-{r.max():.2f} over k = {sweep.ks[sel][0]}..{sweep.ks[sel][-1]}; "
                   f"{int((off <= multiple_tolerance).sum())} multiple(s)", HOLDS if test.passes else FAILS,
                   {"k": sweep.ks[sel].tolist(), "period ratio": [rounded(x, 2) for x in r], "strides": rounded(strides, 2)},
                   (test,))


@verdict("v3", "6a", takes="at", walk_only=True)
def cycle_share(walk, *, share=CYCLE_SHARE, startup_seconds=STARTUP_SECONDS) -> Finding:
    """Claim 6a (v3): the share of distinct clusters the cycle passes, on a walk with a start-up."""
    m.require_startup(walk, startup_seconds)
    k, on = walk.n_clusters_, len(set(walk.cycle_))
    if not on:
        raise m.NotTestable("the chain has no cycle")
    tests = (Test("share of clusters on the cycle", on / k, ">=", share[0]),
             Test("share of clusters on the cycle", on / k, "<=", share[1]))
    return Finding(f"{paper.WALK_CYCLE_STATES} of {paper.WALK_CLUSTERS} on the cycle",
                   f"{on} of {k} clusters on the cycle ({on / k:.0%})", HOLDS if all(t.passes for t in tests) else FAILS,
                   {"on the cycle": on, "clusters": k, "share": rounded(on / k)}, tests)


@verdict("v3", "6b", takes="at", walk_only=True)
def startup_clusters(walk, *, enrichment=STARTUP_ENRICHMENT, startup_seconds=STARTUP_SECONDS) -> Finding:
    """Claim 6b (v3): the off-cycle clusters hold the start-up more than the steady gait."""
    m.require_startup(walk, startup_seconds)
    off = [s for s in range(walk.n_clusters_) if s not in set(walk.cycle_)]
    if not off:
        raise m.NotTestable("every cluster is on the cycle")
    startup, steady, starts = m.startup_enrichment(walk)
    ratio = startup / steady if steady > 0 else (np.inf if startup > 0 else 0.0)
    test = Test("start-up frames off the cycle / steady frames off the cycle", float(ratio), ">=", enrichment)
    return Finding("the redundant clusters partly model the start-up",
                   f"{startup:.0%} of the start-up frames and {steady:.0%} of the steady ones lie off the cycle; "
                   f"{len(starts)} of the {len(off)} off-cycle clusters are start-up clusters",
                   HOLDS if test.passes else FAILS,
                   {"start-up frames off the cycle": rounded(startup), "steady frames off the cycle": rounded(steady),
                    "off-cycle": off, "start-up": list(starts)}, (test,))


def _deformity_figures(d: m.BlendedDeformity, model) -> dict:
    return {"bone-length error, interpolated": rounded(d.interpolated, 5), "bone-length error, blend of the key frames":
            rounded(d.blend, 5), "bone-length error, projected": rounded(d.projected, 5),
            "bone-length error, key frames (plain mean)": rounded(d.key, 5),
            "distance to the model (of the extent)": rounded(d.distance, 6), "local modes per patch":
            rounded(d.local_modes, 2), "modes": d.n_modes, "patch_variance_kept": model.patch_variance_kept}


@verdict("v3", "7a", takes="patched")
def deformity(model, *, reduction=REDUCTION) -> Finding:
    """Claim 7a (v3): do the frames between key frames deform more than the blend of their key
    frames at their position?"""
    d = m.blended_deformity(model)
    test = Test("interpolated / blend of the key frames - 1", d.ratio - 1, ">=", reduction)
    return Finding("slight non-linear deformities",
                   f"bone-length error {d.interpolated:.2%} between key frames against {d.blend:.2%} for the blend of "
                   f"their key frames ({d.ratio - 1:+.1%})", HOLDS if test.passes else FAILS,
                   _deformity_figures(d, model), (test,))


@verdict("v3", "7b", takes="patched")
def projection(model, *, reduction=REDUCTION) -> Finding:
    """Claim 7b (v3): does projection reduce the bone-length error of the frames between key frames?"""
    d = m.blended_deformity(model)
    test = Test("1 - projected / interpolated", 1 - d.reduction, ">=", reduction)
    fidelity = m.phase_matched_error(model, model.synthesize(project=False), model.synthesize())
    return Finding("reduced by projection",
                   f"bone-length error between key frames {d.interpolated:.2%} -> {d.projected:.2%} projected "
                   f"({d.reduction - 1:+.1%}), patches keeping {d.local_modes:.1f} of {d.n_modes} modes; joint error "
                   f"against the captured stride {fidelity[0]:.2%} -> {fidelity[1]:.2%} of height (diagnostic)",
                   HOLDS if test.passes else FAILS,
                   {**_deformity_figures(d, model), "joint error (fraction of height)": [rounded(f, 5) for f in fidelity]},
                   (test,))


# --- found after v3 was in force: the errata (of v2 and v3) and the objections ---------------------
#: Who found the errata and the open objections below, and when.
ERRATA_FOUND = ("2026-12-23, an independent referee of v3 reading the files, the git history and notebook 08's "
                "outputs after v3 was put in force")


#: Errors in the written text of the versions in force, each numbered E1, ... .
ERRATA = (
    Erratum("v2", "A6", "on a run of 1.7-1.9 strides no ratio can reach 1.8",
            "the range is wrong (the table of runs gives each run's strides, some below 1.7) and 02_03 holds more "
            "than 1.8 strides, where a ratio of 1.8 can be reached; v3's A10 tallies it"),
    Erratum("v3", "A10", "moves no verdict of a cell (it changes only which models are tallied)",
            "2b compares the walks with the tallied runs, so adding 02_03 moves it: A10 bears on 2b and the matrix "
            "credits it with 2b's moves (1b reads the runs too, but its move is A5's: no walk has an elbow)",
            claims=("2b",), moves_cells=True),
    Erratum("v3", "FIXED_V3", "'Known then' lists what was seen before v3 was written",
            "it omits two things v2's outputs showed: no model had an elbow, so A5's 'not testable unless a walk "
            "and a run have an elbow' was foreseeable for 1b; and 6a failed on walks without a start-up, which A9 "
            "makes not testable"),
    Erratum("v3", "RESPONSE, point 10", "every verdict with its margin: the test nearest its threshold",
            "the nearest test compared relative margins with absolute ones (at a threshold of 0), so a verdict "
            "that failed could show a passing test's margin; the margin shown is now the deciding test's (see "
            "Claim.nearest); and the calibration's interval ends were printed to a fixed 3 decimals, so 38_02's "
            "narrow interval read as two equal ends: they are now printed to the digit that separates them"),
    Erratum("v3", "RESPONSE, point 11", "the gallery states no verdict",
            "it said of the order-2 chain timed per context that claim 4 'holds for the walk as well'; reworded "
            "as the measurement it is"),
    Erratum("v3", "RESPONSE, 'cells moved'", "the cells each amendment moved",
            "the column counts the moves on the claims an amendment bears on, not the moves it alone caused: a "
            "move of a claim two amendments bear on (5b: A4 and A6) is listed under both"),
    Erratum("v2", "A9", "moves no verdict of a cell (it changes only where the runs are headlined)",
            "2b compares the walks with the tallied runs, and A9 changed them (the run models in place of the "
            "single takes), so it moved 2b: the matrix credits it with 2b's moves from v1", claims=("2b",),
            moves_cells=True),
)


#: The objections to v3 (found as :data:`ERRATA_FOUND` says), numbered O1, ...
OBJECTIONS["v3"] = (
    Objection(("7a",), "the blended baseline compares unsigned bone-length errors; a straight line between two "
              "poses can only shorten a bone, so where a key frame's bone is too long interpolation cancels part "
              "of its error, and the ratio reads the sign of the key frames' errors rather than whether "
              "interpolation deforms",
              "measure the shortening itself (the blend of the key frames' bone lengths minus the frame's); it "
              "is never negative (the triangle inequality), so the test must be of its size, what 'slight' means, "
              "on a threshold fixed before it is measured"),
    Objection(("7b",), "patches that keep fewer modes than the space bend bones by projection alone (the "
              "calibration over the patch variance shows the error after projection growing as the patches keep "
              "less, on every model but the pooled 09 runs at the first step), so 7b as measured can hardly hold",
              "judge 7b against the model's own floor: captured frames projected onto their own patch"),
    Objection(("4",), "the period is also within its tolerance at half the paper's k on the models where claim 4 "
              "holds (on the first seed on every one of them; the half-k column beside it), so the verdict does "
              "not single out the paper's k",
              "contrast k with k/2 in the test, or state claim 4 as 'some k near the paper's'"),
    Objection(("2a",), "diagonal dominance depends on the frame rate: it holds at the capture's 120 fps, not at "
              "the perturbation's 60 fps (it is fragile) nor at the 30 fps diagnostic",
              "state the frame rate the paper's captures had, or judge at the paper's rate if it can be found"),
    Objection(("5b",), "the paper says more clusters 'risk' a cycle of several periods: 'does not reproduce' "
              "means no such cycle was observed, not that the risk is absent",
              "word the conclusion of a claim of risk as 'not observed'"),
    Objection(("2b",), f"which runs are tallied rests on RUN_STRIDES ({RUN_STRIDES:g} strides), a threshold no "
              "perturbation moves, and 02_03 enters just above it: every conclusion tallied on the runs counts it "
              "among its models, and 2b, which compares the walks with the runs, moves with it",
              "perturb RUN_STRIDES as every other threshold, or fix the tallied runs on another ground"),
    Objection(("4", "6a"), "a verdict robust to thresholds x0.8 and x1.2 can still sit close to them (the margins "
              "table); the conclusion counts only robust or fragile",
              "show in the conclusion each claim's smallest relative margin over the models",
              answered="the conclusion's table shows, per claim, the smallest relative margin of any tallied "
                       "model's deciding test, and that model (reporting; no verdict changes)"),
)

FOUND["v3"] = ERRATA_FOUND
LATER_ERRATA.extend(ERRATA)

"""What every version of the claims protocol shares (data, and the functions that read it): the
verdicts' and the conclusions' words, the thresholds of v1-v3 as named constants (later versions
and the measures read them; each version's module imports those it uses), the perturbations of
the robustness check (:data:`PERTURBATIONS`, v3's, which later versions extend), the shapes of a
protocol's row (:class:`Rule`), an amendment, an erratum, an objection and a conclusion rule, and
the registry every version writes itself into from its own module (:func:`write`): :data:`WRITTEN`, the
versions in force (:data:`IN_FORCE`, :data:`VERSIONS`) and the current one (:data:`CURRENT`),
with their amendments, conclusion rules, responses, errata and objections.

Each version is one module, :mod:`.v1` to :mod:`.v7`: its rows, what was known when it was
written, the amendments that made it (each says what the earlier version said, what the new one
says, the paper's sentence it follows from and why; no amendment is motivated by the verdict it
gives), its response to the review that led to it, its conclusion rule and its verdicts, then the
errata and objections found after it was in force.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from ...method.periods import EQUAL_PERIOD

HOLDS, PARTLY, FAILS, NOT_TESTABLE, UNSTABLE = "holds", "partly", "does not hold", "not testable", "unstable"
VERDICTS = (HOLDS, PARTLY, FAILS, UNSTABLE, NOT_TESTABLE)
#: The motion kinds the paper gives a number of clusters for.
KINDS = ("run", "walk")

# --- v1's thresholds (fixed before any verdict was computed; see v1.FIXED) --------------------
#: Claim 1: local log-log slope windows span k x [1/WINDOW, 1] and k x [1, WINDOW].
ELBOW_WINDOW = 4 / 3
#: Claim 1: an elbow at k when the log-log slope before k is at least this many times the slope after.
ELBOW_RATIO = 2.0
#: Claims 1 and 4: "at the paper's k" / "singles out k" means within this fraction of k.
K_TOLERANCE = 0.2
#: Claim 2: a state is dominant when p_ii exceeds the rest of its row.
DOMINANT = 0.5
#: Claim 3: a cycle covers a whole stride when its period is at least this fraction of the data's.
STRIDE_FRACTION = 0.8
#: Claim 3: "quickly" = the start-up reaches a stride cycle within this many transitions.
QUICKLY = 3
#: Claim 4: the model's period matches the data's within this fraction (the model's own
#: period warning uses the same number).
PERIOD_TOLERANCE = EQUAL_PERIOD
#: Claim 5a: more uneven key-frame spacing with k: Spearman rho > 0 with one-sided p below this.
SPACING_P = 0.05
#: Claim 5a: fewest k above the reference k for a rank correlation.
SPACING_MIN_K = 5
#: Claim 5b: a period ratio within this fraction of an integer n >= 2 is "a multiple".
MULTIPLE_TOLERANCE = 0.1
#: Claim 6: the cycle holds between these shares of the clusters (19 of 30 is 63%).
CYCLE_SHARE = (0.5, 0.75)
#: Claim 7: projection "reduces" a deviation when it lowers it by at least this fraction.
REDUCTION = 0.05
#: Seed stability: k-means seeds (MotionModel.random_state) every verdict is computed for.
SEEDS = (0, 1, 2, 3, 4)


@dataclass(frozen=True)
class Rule:
    """One row of the written protocol."""

    claim: str
    paper: str
    measure: str
    threshold: str
    headline: str  # "paper_k" or "natural_k": where the paper states the claim
    once: bool = False  # judged once, not per k: the claim is about the natural k itself
    #: (v4 on) the conclusion's own words for this claim: {conclusion: what it reads as} (a
    #: claim of risk reads "not observed" for "does not reproduce")
    words: tuple = ()
    #: (v4 on) what the conclusion states beside its label: the scope of the measure (the frame
    #: rate, say), and the figure of the models' first seed shown as its range over them
    scope: str = ""
    reports: str = ""


# --- v2's thresholds (2026-12-17), added by the amendments of the second review (v2.AMENDMENTS) ---
#: Claim 1a (v2): the cost curve is computed to this k, so that the elbow windows (k x 4/3)
#: cover the walk's band of +-20% round 30 (24..36); the sweep of claims 4-5 stays at k <= 40.
ELBOW_K_MAX = 48
SWEEP_K_MAX = 40
#: Claims 3b and 6b (v2): a motion has a start-up when its gait onset comes at least this late.
STARTUP_SECONDS = 0.5
#: Claim 5b (v2): a multiple of the period needs a period ratio of at least n (1 - tolerance)
#: with n = 2, and no model period exceeds the frames of the training set, so the training
#: set must hold at least this many of its own periods for 5b to be testable.
MULTIPLE_STRIDES = 2 * (1 - MULTIPLE_TOLERANCE)
#: Claim 7 (v2): the linear PDM of the models claim 7 is judged on keeps this much variance,
#: so that its own bending of the bones does not mask what interpolation adds.
DEFORMITY_VARIANCE = 0.99
#: Claim 7a (v2): interpolated frames lie outside the allowable space when their mean distance
#: to it exceeds this fraction of the reduced data's extent (the key frames lie in it).
OUTSIDE = 1e-3
#: Claim 2a (v2 diagnostic): the frame rate the data are also resampled to.
DIAGNOSTIC_FPS = 30.0
#: Runs (v2): one model of several takes of one subject; every registered run holds fewer
#: than two strides. Walks stay single takes (each holds more than two: 2.5 to 4.4).
RUN_MODELS = {"16_35+16_46": ("16_35", "16_46"), "09_01+09_03+09_07": ("09_01", "09_03", "09_07")}


@dataclass(frozen=True)
class Amendment:
    """One change from a version to the next: the claims it bears on (the earlier version's ids
    and the later's), what the earlier version said, what the later says, the paper's sentence
    it follows from and why."""

    claims: tuple[str, ...]
    was: str
    now: str
    sentence: str  # the paper's sentence the change follows from
    why: str
    #: False for an amendment that changes only where a claim is headlined (which k, which
    #: models are tallied) or adds a diagnostic: it moves no verdict of a cell.
    moves_cells: bool = True


# --- v3's thresholds (2026-12-23), added by the amendments of the third review (v3.AMENDMENTS_V3) -
#: Claims 5a and 5b (v3): the sweep over k reaches this many times the reference k (5b's (2k, 3k])...
SWEEP_FACTOR = 3
#: ... wherever the frames allow: at most one cluster per this many training frames on average,
#: so that each cluster can hold a direction of its own (a PCA of one frame has none).
FRAMES_PER_CLUSTER = 2
#: Claim 4 (v3, a diagnostic): the period is also reported at this fraction of k (rounded down).
FEWER = 0.5
#: Claims 4 and 5b (v3): a model of several takes is of one fixed speed when the takes' own
#: periods differ by at most this fraction.
SPEED_TOLERANCE = PERIOD_TOLERANCE
#: Claims 3a and 3b (v3): a stride is cut into this many phase bins (each take's own period) ...
PHASE_BINS = 20
#: ... a bin is covered by a cycle when more than this share of its steady frames lie in the
#: cycle's clusters ...
BIN_SHARE = 0.5
#: ... and a cycle covers a stride when it covers this share of the bins.
STRIDE_COVERAGE = 0.8
#: Claim 3b (v3): "quickly" = the played start (each cluster of the argmax path held for its
#: expected visit, 1 / (1 - p_ii), as the playback holds it) reaches a stride cycle within this
#: many strides (data periods).
QUICKLY_STRIDES = 1.0
#: Claims 3b, 6a and 6b: a start-up cluster holds more than this share of its frames before gait onset.
STARTUP_MAJORITY = 0.5
#: Claim 6b (v3): the off-cycle clusters model the start-up when the share of the start-up
#: frames (before gait onset) that lie in them is at least this many times the share of the
#: steady frames that do.
STARTUP_ENRICHMENT = 2.0
#: Claim 2b: the walk is darker in more than this share of the (walk, run) pairs (v1's "more than half").
PAIR_MAJORITY = 0.5
#: Claim 7b (v3): each patch keeps this much of its cluster's variance, the share the linear PDM
#: keeps of the whole data by default (variance_kept 0.95), fixed before any v3 verdict ...
PATCH_VARIANCE = 0.95
#: ... and the calibration reports claim 7 at these values too (never used as a default).
PATCH_VARIANCE_CALIBRATION = (1.0, 0.95, 0.9, 0.8, 0.5)
#: Runs (v3): a single-take run is tallied beside the run models when it holds at least this
#: many of its own periods (the length claim 5b needs) and belongs to no run model.
RUN_STRIDES = MULTIPLE_STRIDES

#: Robustness (v3): every verdict is judged again with each of its thresholds (its keyword
#: parameters, listed in the protocol table; the defining ones too, such as p_ii > 0.5) times
#: each of these factors, one threshold at a time (a band: its half-width, about its centre), ...
THRESHOLD_FACTORS = (0.8, 1.2)
#: ... with the sweep's end times this factor (claims 5a and 5b, which read the sweep above k), ...
SWEEP_END_FACTOR = 0.8
SWEEP_END_CLAIMS = ("5a", "5b")
#: ... on the data resampled to this frame rate (with its own natural k), ...
ROBUSTNESS_FPS = 60.0
#: ... and with these k-means seeds in place of :data:`SEEDS`.
ROBUSTNESS_SEEDS = (5, 6, 7, 8, 9)
#: A verdict or a conclusion that any perturbation changes.
FRAGILE = "fragile"
PERTURBATIONS = (f"each threshold x {' and x '.join(f'{f:g}' for f in THRESHOLD_FACTORS)}, one at a time (a band: "
                 "its half-width, about its centre)",
                 f"the sweep's end x {SWEEP_END_FACTOR:g} (claims {', '.join(SWEEP_END_CLAIMS)})",
                 f"the data resampled to {ROBUSTNESS_FPS:g} fps (with its own natural k)",
                 f"k-means seeds {ROBUSTNESS_SEEDS[0]}-{ROBUSTNESS_SEEDS[-1]} in place of {SEEDS[0]}-{SEEDS[-1]}")

REPRODUCES, PARTLY_REPRODUCES, DOES_NOT_REPRODUCE, NOT_TESTABLE_HERE = (
    "reproduces", "partly reproduces", "does not reproduce", "not testable here")
CONCLUSIONS = (REPRODUCES, PARTLY_REPRODUCES, DOES_NOT_REPRODUCE, UNSTABLE, NOT_TESTABLE_HERE)


@dataclass(frozen=True)
class Erratum:
    """A correction to a version's written text, found after its verdicts (by whom and when in
    :data:`FOUND`): the text stays as committed; the erratum says what it got wrong. For an
    amendment (``where`` "A1", ...), ``claims`` and ``moves_cells`` correct what the matrix credits
    it with (None: as written)."""

    version: str
    where: str
    said: str
    correction: str
    claims: tuple[str, ...] | None = None
    moves_cells: bool | None = None


@dataclass(frozen=True)
class Objection:
    """A finding against a version in force: the claims it bears on, what was found, what a later
    version would have to change, and ``answered``: how it was answered without changing the
    version (reporting only), or "" while it is open. The conclusion marks the claims of an open
    objection as disputed."""

    claims: tuple[str, ...]
    found: str
    remedy: str
    answered: str = ""


@dataclass(frozen=True)
class Concluding:
    """How a version turns verdicts into conclusions: the rule's text and the day it was fixed;
    ``seeds``, the fewest k-means seeds that must give a conclusion (None: a majority);
    ``fragile_at``, how many perturbations changing a conclusion make it read "fragile" in place
    of its label (None: never; it is marked fragile beside it); the perturbations as words."""

    text: str
    fixed: str
    perturbations: tuple[str, ...] = ()
    seeds: int | None = None
    fragile_at: int | None = None
    #: the factors RUN_STRIDES (which single-take runs are tallied) is moved by, as a perturbation
    run_strides: tuple = ()
    #: a seed split reads "unstable" whatever the perturbations do (v5 on)
    unstable_first: bool = False


#: Every version as written, by name: each version's module writes its own (:func:`write`).
WRITTEN: dict = {}
#: The versions in force, judged on the captures, and the current one: the version the command
#: line and the notebooks' headlines judge by (the flat names of :mod:`paper_lib.analysis.claims`
#: are its verdicts). A version is written, and committed, before it is in force.
IN_FORCE = ("v1", "v2", "v3", "v4", "v5", "v6", "v7")
CURRENT = "v7"
VERSIONS: dict = {}
#: The amendments that made each version from the one before (v2 on).
AMENDED: dict = {}
#: Each version's conclusion rule (v3 on; v1 and v2 had labels of their own, kept in their outputs).
CONCLUDING: dict = {}
#: Each version's answers to the review that led to it (v3 on): (point, found, what the version
#: does, amendments).
RESPONSES: dict = {}


def write(version: str, rules: tuple, amended: tuple = (), concluding: Concluding | None = None,
          response: tuple | None = None):
    """Write a version, from its own module: its rows, the amendments that made it from the
    version before (none for v1), its conclusion rule and its response to the review that led to
    it (none before v3); in force when :data:`IN_FORCE` names it."""
    WRITTEN[version] = rules
    if amended:
        AMENDED[version] = amended
    if concluding is not None:
        CONCLUDING[version], RESPONSES[version] = concluding, response
    if version in IN_FORCE:
        VERSIONS[version] = rules


#: The errata, found after the version they correct was in force and written beside it in its
#: module (v3's correct v2 and v3), numbered E1, ... in the order the modules write them; who
#: found each version's errata and objections, and when; and the objections to each version in
#: force, numbered O1, ... per version.
LATER_ERRATA: list = []
FOUND: dict = {}
OBJECTIONS: dict = {}


def errata() -> tuple[Erratum, ...]:
    """Every erratum, numbered E1, ... in the order the versions' modules write them."""
    return tuple(LATER_ERRATA)


def amendments(version: str) -> tuple[Amendment, ...]:
    """The amendments that made ``version``, as the errata (:func:`errata`) correct what they bear on."""
    out = list(AMENDED[version])
    for e in errata():
        if e.version == version and e.where.startswith("A") and e.where[1:].isdigit():
            a = out[int(e.where[1:]) - 1]
            out[int(e.where[1:]) - 1] = replace(a, claims=a.claims if e.claims is None else e.claims,
                                                moves_cells=a.moves_cells if e.moves_cells is None else e.moves_cells)
    return tuple(out)


#: The versions whose verdicts state their margins and are judged again under their
#: perturbations (each on the same refits), so that each one's conclusions read as it published them.
MARGINS = ("v3", "v4", "v5", "v6", "v7")
ROBUSTNESS = ("v3", "v4", "v5", "v6", "v7")


def headline(number: str, version: str = CURRENT) -> str:
    """The k name a claim is headlined at in a version."""
    return next(r.headline for r in WRITTEN[version] if r.claim == number)

"""What every version of the protocol shares: the judged :class:`Claim`, the registry of verdict
functions, and the small helpers the verdicts are written with.

Each verdict function is registered once, under (version, claim id), by its decorator
(:func:`verdict`), which also says what the function is given (:data:`TAKES`) and supplies the
claim's id and the paper's statement (from that version's protocol row): the function returns
only what it found (:class:`Finding`), with the :class:`Test` of each threshold it applied (the
measured value, the threshold, the margin between them). The thresholds a verdict applies are
its keyword-only parameters, their defaults the protocol's constants, so that robustness can
judge it again with each threshold moved (:func:`thresholds_of`). A measure that cannot be
taken on the data (it raises :class:`~.measures.NotTestable`) makes the claim "not testable",
with the reason; any other error propagates. :func:`inherit` registers an earlier version's
verdict, unchanged, for a later one.
"""

from __future__ import annotations

import inspect
import operator
from dataclasses import dataclass, field

import numpy as np

from .measures import NotTestable
from .protocol import (CURRENT, DOES_NOT_REPRODUCE, FAILS, HOLDS, NOT_TESTABLE, NOT_TESTABLE_HERE, PARTLY,
                       PARTLY_REPRODUCES, REPRODUCES, UNSTABLE, WRITTEN)

#: What a verdict function is given, per claim: ``"at"`` the model at the k judged; ``"sweep"``
#: the model at its natural k, the sweep over k (to the version's end) and the k; ``"deforming"``
#: the model at the k on the shape space of claim 7 (v2); ``"patched"`` the same with the
#: patches of claim 7 (v3); ``"once"`` the model and its kind, once per model (claim 1a);
#: ``"sets"`` the values of several models (claims 1b, 2b, judged across models; what it reads
#: of each model is the decorator's ``reads``).
TAKES = ("at", "sweep", "deforming", "patched", "once", "sets")

_SENSES = {">": operator.gt, ">=": operator.ge, "<": operator.lt, "<=": operator.le}


@dataclass(frozen=True)
class Test:
    """One threshold a verdict applied: ``value`` (measured) ``sense`` ``threshold`` passes.
    ``margin`` is how far the value is on the passing side (negative: on the failing side), in
    the value's units; ``relative`` the same as a fraction of the threshold (None at a threshold
    of 0), which is what a threshold moved by 20% can cross. A ``fixed`` test is a condition
    with no tolerance to move ("every start", "more walks than runs"): it is reported, and it is
    not a verdict's margin."""

    measure: str
    value: float
    sense: str
    threshold: float
    fixed: bool = False

    def __post_init__(self):
        if self.sense not in _SENSES:
            raise ValueError(f"sense must be one of {', '.join(_SENSES)}; got {self.sense!r}")

    @property
    def passes(self) -> bool:
        return bool(_SENSES[self.sense](self.value, self.threshold))

    @property
    def margin(self) -> float:
        return float(self.value - self.threshold if self.sense[0] == ">" else self.threshold - self.value)

    @property
    def relative(self) -> float | None:
        return None if self.threshold == 0 else self.margin / abs(self.threshold)

    def as_json(self) -> dict:
        return {"measure": self.measure, "value": rounded(self.value, 4), "sense": self.sense,
                "threshold": rounded(self.threshold, 4), "margin": rounded(self.margin, 4),
                "relative margin": rounded(self.relative, 3)}


def margin_order(test: Test) -> tuple:
    """How near its threshold a test is, comparable between tests: relative margins first
    (smallest first), then absolute ones at a threshold of 0."""
    return (test.relative is None, abs(test.margin if test.relative is None else test.relative))


@dataclass(frozen=True)
class Claim:
    """One claim judged on one model at one k."""

    number: str
    statement: str
    paper: str
    ours: str
    verdict: str
    figures: dict = field(default_factory=dict)
    tests: tuple[Test, ...] = ()
    #: (v4 on) the verdict by each defensible measure of the claim, {measure: verdict}, the
    #: first the one ``verdict`` is (the others are the choice-of-measure perturbation)
    by_measure: tuple = ()

    @property
    def found(self) -> str:
        """What was measured, or why the claim is not testable on these data."""
        return self.figures["why not testable"] if self.verdict == NOT_TESTABLE else self.ours

    @property
    def nearest(self) -> Test | None:
        """The test that decided the verdict, nearest its threshold: among the tests that failed
        when any did, else among all, of those with a tolerance and a measured value; by the
        smallest relative margin, a test at a threshold of 0 (which has none) only when no other
        is left, since margins in different units cannot be compared. None when the verdict
        applied no such test."""
        tests = [t for t in self.tests if not t.fixed and np.isfinite(t.value)]
        tests = [t for t in tests if not t.passes] or tests
        return min(tests, key=margin_order, default=None)

    def __str__(self):
        lines = [f"Claim {self.number}: {self.statement}", f"  paper:   {self.paper}", f"  ours:    {self.ours}",
                 f"  verdict: {self.verdict}"]
        return "\n".join(lines + [f"    {k}: {v}" for k, v in self.figures.items()])


@dataclass(frozen=True)
class Finding:
    """What a verdict function found: the paper's number, ours, the verdict and the figures."""

    paper: str
    ours: str
    verdict: str
    figures: dict = field(default_factory=dict)
    tests: tuple[Test, ...] = ()
    by_measure: tuple = ()  # ((measure, verdict), ...), the first the verdict's (see Claim)

    def __post_init__(self):
        if self.by_measure and self.by_measure[0][1] != self.verdict:
            raise ValueError(f"the first measure's verdict ({self.by_measure[0][1]}) is the verdict ({self.verdict})")


@dataclass(frozen=True)
class Registered:
    """A verdict function as registered: the judged function (it returns a :class:`Claim`),
    the function as written (returning a :class:`Finding`), what it takes, whether the paper
    states the claim for the walk only, the version and claim it is registered for, and for a
    claim judged across models what it reads of each fitted model."""

    judge: object
    written: object
    takes: str
    walk_only: bool
    version: str
    claim: str
    reads: object = None

    @property
    def thresholds(self) -> dict:
        """{name: the protocol's value} of the thresholds the verdict applies (:func:`thresholds_of`)."""
        return thresholds_of(self.written)


def thresholds_of(written) -> dict:
    """The keyword-only parameters of a verdict function with their defaults: the thresholds
    it applies, each a number or a (low, high) pair."""
    return {name: p.default for name, p in inspect.signature(written).parameters.items()
            if p.kind is p.KEYWORD_ONLY and p.default is not p.empty}


def scaled(value, factor: float):
    """A threshold moved by ``factor``: a number times it; a (low, high) band its half-width
    times it, about its centre (so that the band still holds its centre: claim 6a's 50-75%
    still holds the paper's 63%)."""
    if isinstance(value, tuple):
        centre, half = (value[0] + value[1]) / 2, (value[1] - value[0]) / 2
        return (centre - half * factor, centre + half * factor)
    return value * factor


REGISTRY: dict[tuple[str, str], Registered] = {}


def rule(version: str, claim: str):
    """The protocol row of a claim in a version."""
    try:
        return next(r for r in WRITTEN[version] if r.claim == claim)
    except (KeyError, StopIteration):
        raise KeyError(f"protocol {version} has no claim {claim!r}") from None


def not_testable(number: str, statement: str, reason: str) -> Claim:
    return Claim(number, statement, "-", "-", NOT_TESTABLE, {"why not testable": reason})


def _judged(version: str, claim: str, written):
    statement = rule(version, claim).paper

    def judge(*args, **kwargs) -> Claim:
        try:
            found = written(*args, **kwargs)
        except NotTestable as exc:
            return not_testable(claim, statement, str(exc))
        return Claim(claim, statement, found.paper, found.ours, found.verdict, found.figures, found.tests,
                     found.by_measure)

    judge.__name__, judge.__qualname__, judge.__doc__ = written.__name__, written.__qualname__, written.__doc__
    judge.__module__, judge.__wrapped__ = written.__module__, written
    return judge


def verdict(version: str, claim: str, takes: str = "at", walk_only: bool = False, reads=None):
    """Register the decorated function as the verdict of ``claim`` in protocol ``version``;
    ``takes`` is what :func:`~.run.judge` gives it (:data:`TAKES`), ``walk_only`` that the paper
    states the claim for the walk (another kind is not testable), ``reads`` (claims judged
    across models) the value the verdict compares, read off one fitted model."""
    if takes not in TAKES:
        raise ValueError(f"takes must be one of {TAKES}; got {takes!r}")
    if (takes == "sets") != (reads is not None):
        raise ValueError("a claim judged across models (takes='sets') says what it reads of each model, and only it")

    def register(written):
        judged = _judged(version, claim, written)
        REGISTRY[(version, claim)] = Registered(judged, written, takes, walk_only, version, claim, reads)
        return judged

    return register


def inherit(version: str, earlier: str, *claims: str):
    """Register ``earlier``'s verdicts of ``claims``, unchanged, for ``version`` (the statement
    from ``version``'s own protocol rows)."""
    for claim in claims:
        r = REGISTRY[(earlier, claim)]
        REGISTRY[(version, claim)] = Registered(_judged(version, claim, r.written), r.written, r.takes, r.walk_only,
                                                version, claim, r.reads)


def verdict_of(claim: str, version: str = CURRENT) -> Registered:
    """The registered verdict of ``claim`` in ``version`` (its ``judge`` returns a :class:`Claim`)."""
    try:
        return REGISTRY[(version, claim)]
    except KeyError:
        raise KeyError(f"no verdict is registered for claim {claim!r} of protocol {version}") from None


def per_model(version: str = CURRENT) -> tuple[str, ...]:
    """The claims of a version judged on each model, in the protocol's order."""
    return tuple(r.claim for r in WRITTEN[version] if verdict_of(r.claim, version).takes != "sets")


def across_models(version: str = CURRENT) -> tuple[str, ...]:
    """The claims of a version judged across models (claims 1b, 2b), in the protocol's order."""
    return tuple(r.claim for r in WRITTEN[version] if verdict_of(r.claim, version).takes == "sets")


def successors(claim: str, earlier: str, later: str) -> tuple[str, ...]:
    """Where a claim of ``earlier`` went in ``later``: itself, or the parts it was split into
    (v1's "3" is v2's "3a" and "3b")."""
    ids = [r.claim for r in WRITTEN[later]]
    return (claim,) if claim in ids else tuple(c for c in ids if c.rstrip("ab") == claim)


def combine(*conditions) -> str:
    """Holds when every condition does, partly when some do."""
    return HOLDS if all(conditions) else PARTLY if any(conditions) else FAILS


def rounded(x, nd=3):
    """``x`` rounded for the figures of a claim; None for a value that is not there."""
    return None if x is None or not np.isfinite(x) else float(np.round(x, nd))


def conclusion(verdicts) -> str:
    """The conclusion rule (v3's, :data:`~.v3.CONCLUSION_RULE`, which later versions keep) on one
    seed's verdicts of one claim, one per model: reproduces when it holds on more than half of the
    models that can test it, does not reproduce when it holds, or partly holds, on none of them,
    partly reproduces in between, not testable here when none can."""
    tested = [v for v in verdicts if v != NOT_TESTABLE]
    if not tested:
        return NOT_TESTABLE_HERE
    if 2 * tested.count(HOLDS) > len(tested):
        return REPRODUCES
    return PARTLY_REPRODUCES if any(v in (HOLDS, PARTLY) for v in tested) else DOES_NOT_REPRODUCE


#: The conclusion of a claim judged across models, from its one verdict (on one seed).
ACROSS_CONCLUSION = {HOLDS: REPRODUCES, PARTLY: PARTLY_REPRODUCES, FAILS: DOES_NOT_REPRODUCE,
                     NOT_TESTABLE: NOT_TESTABLE_HERE}


def over_seeds(per_seed, fewest: int | None = None) -> tuple[str, int]:
    """(the conclusion at least ``fewest`` of the seeds give (None: a majority), or "unstable"
    when none has that many; how many seeds give the most common one) from one conclusion per
    seed."""
    per_seed = list(per_seed)
    best = max(set(per_seed), key=lambda c: (per_seed.count(c), c))
    n = per_seed.count(best)
    enough = 2 * n > len(per_seed) if fewest is None else n >= fewest
    return (best if enough else UNSTABLE), n

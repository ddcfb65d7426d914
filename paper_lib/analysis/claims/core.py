"""What every version of the protocol shares: the judged :class:`Claim`, the registry of verdict
functions, and the small helpers the verdicts are written with.

Each verdict function is registered once, under (version, claim id), by its decorator
(:func:`verdict`), which also says what the function is given (:data:`TAKES`) and supplies the
claim's id and the paper's statement (from that version's protocol row): the function returns
only what it found (:class:`Finding`). A measure that cannot be taken on the data (it raises
:class:`~.measures.NotTestable`) makes the claim "not testable", with the reason; any other error
propagates. :func:`inherit` registers an earlier version's verdict, unchanged, for a later one.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .measures import NotTestable
from .protocol import CURRENT, FAILS, HOLDS, NOT_TESTABLE, PARTLY, VERSIONS

#: What a verdict function is given, per claim: ``"at"`` the model at the k judged; ``"sweep"``
#: the model at its natural k, the sweep over k and the k; ``"deforming"`` the model at the k on
#: the shape space of claim 7 (v2); ``"once"`` the model and its kind, once per model (claim 1a);
#: ``"sets"`` the values of several models (claims 1b, 2b, judged across models).
TAKES = ("at", "sweep", "deforming", "once", "sets")


@dataclass(frozen=True)
class Claim:
    """One claim judged on one model at one k."""

    number: str
    statement: str
    paper: str
    ours: str
    verdict: str
    figures: dict = field(default_factory=dict)

    @property
    def found(self) -> str:
        """What was measured, or why the claim is not testable on these data."""
        return self.figures["why not testable"] if self.verdict == NOT_TESTABLE else self.ours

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


@dataclass(frozen=True)
class Registered:
    """A verdict function as registered: the judged function (it returns a :class:`Claim`),
    the function as written (returning a :class:`Finding`), what it takes, and whether the paper
    states the claim for the walk only."""

    judge: object
    written: object
    takes: str
    walk_only: bool


REGISTRY: dict[tuple[str, str], Registered] = {}


def rule(version: str, claim: str):
    """The protocol row of a claim in a version."""
    try:
        return next(r for r in VERSIONS[version] if r.claim == claim)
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
        return Claim(claim, statement, found.paper, found.ours, found.verdict, found.figures)

    judge.__name__, judge.__qualname__, judge.__doc__ = written.__name__, written.__qualname__, written.__doc__
    judge.__module__, judge.__wrapped__ = written.__module__, written
    return judge


def verdict(version: str, claim: str, takes: str = "at", walk_only: bool = False):
    """Register the decorated function as the verdict of ``claim`` in protocol ``version``;
    ``takes`` is what :func:`~.run.judge` gives it (:data:`TAKES`), ``walk_only`` that the paper
    states the claim for the walk (another kind is not testable)."""
    if takes not in TAKES:
        raise ValueError(f"takes must be one of {TAKES}; got {takes!r}")

    def register(written):
        judged = _judged(version, claim, written)
        REGISTRY[(version, claim)] = Registered(judged, written, takes, walk_only)
        return judged

    return register


def inherit(version: str, earlier: str, *claims: str):
    """Register ``earlier``'s verdicts of ``claims``, unchanged, for ``version`` (the statement
    from ``version``'s own protocol rows)."""
    for claim in claims:
        r = REGISTRY[(earlier, claim)]
        REGISTRY[(version, claim)] = Registered(_judged(version, claim, r.written), r.written, r.takes, r.walk_only)


def verdict_of(claim: str, version: str = CURRENT) -> Registered:
    """The registered verdict of ``claim`` in ``version`` (its ``judge`` returns a :class:`Claim`)."""
    try:
        return REGISTRY[(version, claim)]
    except KeyError:
        raise KeyError(f"no verdict is registered for claim {claim!r} of protocol {version}") from None


def per_model(version: str = CURRENT) -> tuple[str, ...]:
    """The claims of a version judged on each model, in the protocol's order."""
    return tuple(r.claim for r in VERSIONS[version] if verdict_of(r.claim, version).takes != "sets")


def across_models(version: str = CURRENT) -> tuple[str, ...]:
    """The claims of a version judged across models (claims 1b, 2b), in the protocol's order."""
    return tuple(r.claim for r in VERSIONS[version] if verdict_of(r.claim, version).takes == "sets")


def successors(claim: str, earlier: str, later: str) -> tuple[str, ...]:
    """Where a claim of ``earlier`` went in ``later``: itself, or the parts it was split into
    (v1's "3" is v2's "3a" and "3b")."""
    ids = [r.claim for r in VERSIONS[later]]
    return (claim,) if claim in ids else tuple(c for c in ids if c.rstrip("ab") == claim)


def combine(*conditions) -> str:
    """Holds when every condition does, partly when some do."""
    return HOLDS if all(conditions) else PARTLY if any(conditions) else FAILS


def rounded(x, nd=3):
    """``x`` rounded for the figures of a claim; None for a value that is not there."""
    return None if x is None or not np.isfinite(x) else float(np.round(x, nd))

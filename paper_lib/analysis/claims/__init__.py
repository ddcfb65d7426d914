"""The paper's claims 1-7 as tests on fitted models, by one written protocol, in five parts:

* :mod:`.protocol`: the protocol itself, data only: per claim the measure, the threshold and
  the k it is headlined at, in every version (:data:`~.protocol.VERSIONS`, the amendments
  between them, :data:`~.protocol.CURRENT`), the thresholds as named constants;
* :mod:`.measures`: what is measured on a model for each claim; a measure the data cannot
  support raises :class:`~.measures.NotTestable`;
* :mod:`.core`: the judged :class:`~.core.Claim`, the registry of verdict functions under
  (version, claim id), and the helpers every version shares;
* :mod:`.v1` and :mod:`.v2`: one verdict function per claim of each version (v2's unchanged
  claims are v1's), applying its thresholds to the measures;
* :mod:`.run`: every claim at each k, over several k-means seeds, on every core, and as JSON.

The flat names here are the current version's verdicts (``claims.period_multiples`` is
:data:`~.protocol.CURRENT`'s claim 5b); an earlier version's are
``claims.verdict_of("5b", "v1").judge``.
"""

from . import v1, v2  # noqa: F401  (registers every version's verdicts)
from . import protocol
from .core import (Claim, Finding, REGISTRY, across_models, combine, not_testable, per_model, rounded, rule, successors,
                   verdict_of)
from .measures import (NotTestable, calibration, chain_cycles, elbow_strength, k_enter, k_sweep, KSweep,
                       phase_matched_error, self_transitions, startup_states)
from .protocol import (AMENDMENTS, CURRENT, ELBOW_RATIO, FAILS, FIXED, FIXED_V2, HOLDS, KINDS, NOT_TESTABLE, PARTLY,
                       PERIOD_TOLERANCE, PROTOCOL, PROTOCOL_V1, PROTOCOL_V2, SEEDS, UNSTABLE, VERDICTS, VERSIONS)
from .run import (ACROSS, DIAGNOSTIC, JUDGED, Judgement, across, across_seeds, judge, judge_seeds, judged_k, report,
                  summary, unanimous)


def __getattr__(name):
    """A verdict of the current version by its function's name (``claims.dominance``)."""
    for (version, _), entry in REGISTRY.items():
        if version == CURRENT and entry.judge.__name__ == name:
            return entry.judge
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    current = sorted(e.judge.__name__ for (v, _), e in REGISTRY.items() if v == CURRENT)
    return sorted(list(globals()) + current)


__all__ = ["Claim", "Finding", "REGISTRY", "across_models", "combine", "not_testable", "per_model", "rounded", "rule",
           "successors", "verdict_of", "NotTestable", "calibration", "chain_cycles", "elbow_strength", "k_enter",
           "k_sweep", "KSweep", "phase_matched_error", "self_transitions", "startup_states", "AMENDMENTS", "CURRENT",
           "ELBOW_RATIO", "FAILS", "FIXED", "FIXED_V2", "HOLDS", "KINDS", "NOT_TESTABLE", "PARTLY", "PERIOD_TOLERANCE",
           "PROTOCOL", "PROTOCOL_V1", "PROTOCOL_V2", "SEEDS", "UNSTABLE", "VERDICTS", "VERSIONS", "DIAGNOSTIC",
           "ACROSS", "JUDGED", "Judgement", "across", "across_seeds", "judge", "judge_seeds", "judged_k", "report", "summary", "unanimous", "protocol"]

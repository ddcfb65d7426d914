"""The paper's claims 1-7 as tests on fitted models, by one written protocol, in five parts:

* :mod:`.protocol`: what every version shares, data only: the verdicts' words, the thresholds of
  v1-v3 as named constants (later versions and the measures read them), the shapes of a row, an
  amendment, an erratum and an objection, and the registry each version writes itself into
  (:data:`~.protocol.WRITTEN`, :data:`~.protocol.VERSIONS`, :data:`~.protocol.CURRENT`);
* :mod:`.measures`: what is measured on a model for each claim; a measure the data cannot
  support raises :class:`~.measures.NotTestable`;
* :mod:`.core`: the judged :class:`~.core.Claim`, the registry of verdict functions under
  (version, claim id), and the helpers every version shares;
* :mod:`.v1` to :mod:`.v7`: one module per version, in one place: its rows (``PROTOCOL_V3``,
  ...), what was known when it was written, the amendments that made it, its response to the
  review that led to it, its conclusion rule, its verdicts (one function per claim it changed; a
  later version's unchanged claims are an earlier one's), and the errata and objections found
  after it was in force;
* :mod:`.run`: every claim at each k, over several k-means seeds, on every core, again under
  the perturbations of the robustness check, and as JSON.

The flat names here are the current version's verdicts (``claims.period_multiples`` is
:data:`~.protocol.CURRENT`'s claim 5b); an earlier version's are
``claims.verdict_of("5b", "v1").judge``.
"""

from . import v1, v2, v3, v4, v5, v6, v7  # noqa: F401  (registers every version's verdicts)
from . import protocol
from .core import (Claim, Finding, REGISTRY, Test, across_models, combine, not_testable, per_model, rounded, rule,
                   scaled, successors, thresholds_of, verdict_of)
from .measures import (NotTestable, calibration, chain_cycles, elbow_strength, k_enter, k_sweep, KSweep,
                       phase_matched_error, self_transitions, startup_states)
from .protocol import (AMENDED, CONCLUSIONS, CURRENT, ELBOW_RATIO, FAILS, HOLDS, KINDS, NOT_TESTABLE, PARTLY,
                       PERIOD_TOLERANCE, PERTURBATIONS, SEEDS, UNSTABLE, VERDICTS, VERSIONS, WRITTEN)
from .v1 import FIXED, PROTOCOL_V1
from .v2 import AMENDMENTS, FIXED_V2, PROTOCOL_V2
from .v3 import AMENDMENTS_V3, CONCLUSION_RULE, FIXED_V3, PROTOCOL_V3, RESPONSE
from . import run
from .run import (DIAGNOSTIC, FPS_LABEL, JUDGED, SEEDS_LABEL, Judgement, across, across_seeds, common, judge,
                  judge_batches, judge_seeds, judged_k, nearest_margin, perturbed_verdicts, report, robustness_batches,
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


__all__ = ["Claim", "Finding", "REGISTRY", "Test", "across_models", "combine", "not_testable", "per_model", "rounded",
           "rule", "scaled", "successors", "thresholds_of", "verdict_of", "NotTestable", "calibration", "chain_cycles",
           "elbow_strength", "k_enter", "k_sweep", "KSweep", "phase_matched_error", "self_transitions",
           "startup_states", "AMENDED", "AMENDMENTS", "AMENDMENTS_V3", "CONCLUSION_RULE", "CONCLUSIONS", "CURRENT",
           "ELBOW_RATIO", "FAILS", "FIXED", "FIXED_V2", "FIXED_V3", "HOLDS", "KINDS", "NOT_TESTABLE", "PARTLY",
           "PERIOD_TOLERANCE", "PERTURBATIONS", "PROTOCOL_V1", "PROTOCOL_V2", "PROTOCOL_V3", "RESPONSE",
           "SEEDS", "UNSTABLE", "VERDICTS", "VERSIONS", "WRITTEN", "DIAGNOSTIC", "FPS_LABEL", "JUDGED", "SEEDS_LABEL",
           "Judgement", "across", "across_seeds", "common", "judge", "judge_batches", "judge_seeds", "judged_k",
           "nearest_margin", "perturbed_verdicts", "report", "robustness_batches", "summary", "unanimous", "protocol"]

"""The paper's claims 1-7 as tests on fitted models, by one written protocol, in four parts:

* :mod:`.protocol`: the protocol itself, data only: per claim the measure, the threshold and
  the k it is headlined at, in two versions (:data:`~.protocol.PROTOCOL_V1`,
  :data:`~.protocol.PROTOCOL_V2` and the :data:`~.protocol.AMENDMENTS` between them), the
  thresholds as named constants;
* :mod:`.measures`: what is measured on a model for each claim; a measure the data cannot
  support raises :class:`~.measures.NotTestable`;
* :mod:`.judge_v1` (v1) and :mod:`.judge_v2` (the amended claims): one verdict function per
  claim, applying the thresholds to the measures;
* :mod:`.run`: every claim at each k, over several k-means seeds, in worker processes, and
  as JSON.

The names notebooks and the command line use are importable from here.
"""

from . import judge_v2, protocol
from .judge_v1 import (Claim, dominance, guarded, natural_k_of, not_testable, period_at, period_multiples, projection,
                    self_starting, uneven_spacing, walk_cycle, walk_darker, walk_needs_more)
from .measures import (NotTestable, calibration, chain_cycles, elbow_strength, k_enter, k_sweep, KSweep,
                       phase_matched_error, self_transitions, startup_states)
from .protocol import (ELBOW_RATIO, FAILS, FIXED, HEADLINE, HOLDS, KINDS, NOT_TESTABLE, ONCE, PARTLY,
                       PERIOD_TOLERANCE, PROTOCOL, SEEDS, UNSTABLE, VERDICTS)
from .protocol import AMENDMENTS, FIXED_V2, PROTOCOL_V1, PROTOCOL_V2
from .run import CURRENT, JUDGED, VERSIONS, Judgement, across_seeds, judge, judge_seeds, judged_k, summary, unanimous

__all__ = ["Claim", "dominance", "guarded", "natural_k_of", "not_testable", "period_at", "period_multiples", "projection",
           "self_starting", "uneven_spacing", "walk_cycle", "walk_darker", "walk_needs_more", "NotTestable",
           "calibration", "chain_cycles", "elbow_strength", "k_enter", "k_sweep", "KSweep", "phase_matched_error",
           "self_transitions", "startup_states", "ELBOW_RATIO", "FAILS", "FIXED", "HEADLINE", "HOLDS", "KINDS",
           "NOT_TESTABLE", "ONCE", "PARTLY", "PERIOD_TOLERANCE", "PROTOCOL", "SEEDS", "UNSTABLE", "VERDICTS",
           "Judgement", "across_seeds", "judge", "judge_seeds", "judged_k", "summary", "unanimous", "judge_v2",
           "protocol", "AMENDMENTS", "FIXED_V2", "PROTOCOL_V1", "PROTOCOL_V2", "CURRENT", "JUDGED", "VERSIONS"]

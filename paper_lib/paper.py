"""The paper's own numbers (Bowden 2000), in one place: every claim default, figure and
notebook takes them from here, so none is typed twice.

Sources: section 3.2 (natural number of clusters), section 3.4 and Figures 10-12 (the
extracted trajectories), as read in ``../shared/paper/READING.md``.
"""

from __future__ import annotations

#: The number of clusters the paper reads off its cost curves by eye as "natural" (section
#: 3.2, Figure 6); our own rule's answer is ``natural_k`` everywhere else.
CLUSTERS = {"run": 25, "walk": 30}
#: Clusters of the running model of Figure 10 (contradicts the 25 of section 3.2).
RUN_CLUSTERS_FIGURE_10 = 15
#: The walking model of Figure 11: key frames on the cycle, of all clusters.
WALK_CYCLE_STATES = 19
WALK_CLUSTERS = 30
#: Linear bounds of the PDM and of every patch: ``|b_i| <= 3 sqrt(lambda_i)`` (section 2).
BOUND = 3.0
#: "more than twice the natural number ... risks a cyclic period of multiples" (section 3.4).
MULTIPLE_PERIOD_FACTOR = 2

"""The accelerated fuzzy k-means against its reference, the plain iteration run to convergence.

For every registered trial (default shape space, seed 0) and every k from 2 to three times the
paper's k for its kind of motion (as the frames allow: at most half of them; the claims' sweep),
both iterations start from the same k-means centres (:meth:`~paper_lib.method.space.ShapeSpace.start`) and stop
by the same rule (:mod:`paper_lib.method.fuzzy_kmeans`). A fit *agrees* when its labels are the
reference's; otherwise it found another fixed point, *no higher* or *higher* in the objective J.

    python -m paper_lib.repro.fuzzy_reference [TRIAL ...] [--json]

prints one line per trial and the counts (about a minute for all trials, the plain iteration
taking most of it); the test suite runs the same comparison on a subset.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict, dataclass

import numpy as np

from .. import paper
from .._ties import first_max
from ..data.trials import get_trial, load_trial, registry
from ..analysis.claims.measures import sweep_end
from ..method.fuzzy_kmeans import fuzzy_kmeans
from ..method.space import ShapeSpace


@dataclass(frozen=True)
class Comparison:
    """One fit, accelerated against plain: evaluations, objectives, labels that differ (of n)."""

    trial: str
    k: int
    n: int
    evaluations: int
    evaluations_plain: int
    objective: float
    objective_plain: float
    labels_differ: int
    converged: bool
    converged_plain: bool

    @property
    def outcome(self) -> str:
        """"same": the reference's labels; "lower": another fixed point, J no higher (to 1e-9
        relative); "higher": another fixed point with a higher J."""
        if self.labels_differ == 0:
            return "same"
        return "lower" if self.objective <= self.objective_plain * (1 + 1e-9) else "higher"


def k_range(trial_id: str, space: ShapeSpace) -> range:
    """k = 2 up to where the claims' sweep ends above the paper's k for the trial's kind (3 x it,
    as the frames allow: :func:`~paper_lib.analysis.claims.measures.sweep_end`)."""
    return range(2, sweep_end(space, paper.CLUSTERS[get_trial(trial_id).kind]) + 1)


def compare(trial_id: str, ks=None, space: ShapeSpace | None = None) -> list[Comparison]:
    """The comparison at each k of ``ks`` (None: :func:`k_range`) on the trial's default space."""
    space = space or ShapeSpace().fit(load_trial(trial_id))
    B = space.reduced_
    rows = []
    for k in ks or k_range(trial_id, space):
        start = space.start(k)
        fast, plain = fuzzy_kmeans(B, start), fuzzy_kmeans(B, start, accelerate=False)
        differ = int((first_max(fast.memberships, axis=1) != first_max(plain.memberships, axis=1)).sum())
        rows.append(Comparison(trial_id, k, len(B), fast.evaluations, plain.evaluations, fast.objective,
                               plain.objective, differ, fast.converged, plain.converged))
    return rows


def counts(rows) -> dict:
    """How many fits agree, found another fixed point no higher, or a higher one; how many of
    each iteration's fits reached the safety net; and the evaluations each spent in all."""
    outcomes = [r.outcome for r in rows]
    return {"fits": len(rows), **{o: outcomes.count(o) for o in ("same", "lower", "higher")},
            "unconverged": sum(not r.converged for r in rows),
            "unconverged_plain": sum(not r.converged_plain for r in rows),
            "evaluations": sum(r.evaluations for r in rows),
            "evaluations_plain": sum(r.evaluations_plain for r in rows)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python -m paper_lib.repro.fuzzy_reference", description=__doc__.split("\n\n")[0])
    parser.add_argument("trials", nargs="*", help="trial ids (default: every registered trial)")
    parser.add_argument("--json", action="store_true", help="every fit's comparison as one JSON object")
    args = parser.parse_args(argv)
    trials = args.trials or list(registry())
    unknown = [t for t in trials if t not in registry()]
    if unknown:
        parser.error(f"not a registered trial: {', '.join(unknown)} (registered: {', '.join(registry())})")
    rows = []
    for trial in trials:
        these = compare(trial)
        rows += these
        if not args.json:
            c = counts(these)
            others = ", ".join(f"k={r.k} {r.outcome} ({r.labels_differ} labels, J {r.objective:.4f} vs "
                               f"{r.objective_plain:.4f})" for r in these if r.outcome != "same")
            print(f"{trial}: {c['fits']} fits, {c['same']} same, {c['lower']} lower, {c['higher']} higher; "
                  f"evaluations {c['evaluations']} vs {c['evaluations_plain']}" + (f"; {others}" if others else ""),
                  file=sys.stderr, flush=True)
    if args.json:
        print(json.dumps({"counts": counts(rows), "fits": [asdict(r) | {"outcome": r.outcome} for r in rows]}))
    else:
        print(json.dumps(counts(rows)))
    return 0


if __name__ == "__main__":
    sys.exit(main())

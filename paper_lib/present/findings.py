"""What we found, claim by claim, in one plain sentence with its key number: the landing
table's third column (:func:`~paper_lib.present.conclusion.conclusion`).

Each sentence is read off the first k-means seed's findings on the models the current protocol
tallies, at the claim's headline k: the numbers the claim's verdict turns on (Figure 6's elbow
strengths for claim 1a, Figure 9's self-transitions for 2a, the bones' lengths of section 4 for
7a and 7b, ...), with the models they come from where a few stand out. A sentence reports
numbers and counts only; the verdict and its label are the conclusion's column beside it.
"""

from __future__ import annotations

from typing import Callable

import numpy as np

from .. import paper
from ..analysis import claims
from ..analysis.claims.protocol import DOMINANT, ELBOW_RATIO, PERIOD_TOLERANCE, QUICKLY_STRIDES
from ..analysis.claims.v4 import KNEE

#: The versions whose findings the sentences read (their figures' names): the current one.
WRITTEN_FOR = ("v7",)
POWER_LAWS_KNEE = "power law's knee"
#: The seed every sentence is read off (the first of the matrix's seeds).
SEED_INDEX = 0


def _models(matrix, claim: str, k_name: str, version: str) -> dict:
    """{set: the first seed's finding} on the sets the version tallies, leaving out those the
    claim cannot be tested on."""
    out = {}
    for s in matrix.headline_sets(version):
        got = matrix.judged[s][SEED_INDEX].claim(claim, k_name, version)
        if got.verdict != claims.NOT_TESTABLE:
            out[s] = got
    return out


def _across(matrix, claim: str, k_name: str, version: str):
    """The first seed's finding of a claim judged across models (1b, 2b)."""
    return matrix.across_seeds(claim, version, k_name)[SEED_INDEX]


def _span(values, fmt: str = "{:.2f}") -> str:
    """The smallest and largest of ``values`` ("0.65-0.79", "67-93%", "-3.2% to +7.7%")."""
    lo, hi = fmt.format(min(values)), fmt.format(max(values))
    if lo == hi:
        return lo
    if "+" in fmt or lo.startswith("-"):
        return f"{lo} to {hi}"
    return f"{lo.removesuffix('%') if hi.endswith('%') else lo}-{hi}"


def joined(items) -> str:
    """"a", "a and b", "a, b and c"."""
    items = [str(i) for i in items]
    return items[0] if len(items) == 1 else f"{', '.join(items[:-1])} and {items[-1]}"


def _times(n: int) -> str:
    return {2: "twice", 3: "three times"}.get(n, f"{n} times")


def _of(n: int, total: int) -> str:
    """"none of the 6", "all 6", "2 of 6"."""
    return f"none of the {total}" if n == 0 else f"all {total}" if n == total > 1 else f"{n} of {total}"


def natural_number(matrix, c, version) -> str:
    """Claim 1a: the elbows on the cost curves (Figure 6), and where kneedle finds its knee."""
    got = _models(matrix, "1a", c.k_name, version)
    f = [g.figures for g in got.values()]
    elbows = sum(bool(x["elbows at k"]) for x in f)
    knees = [x for x in f if x.get("kneedle knee") is not None]
    text = ("no cost curve has an elbow" if not elbows else f"{elbows} of {len(f)} cost curves have an elbow")
    text += (f" (largest elbow strength {_span([x['largest elbow strength'] for x in f])}; an elbow needs "
            f"{ELBOW_RATIO:g})")
    if knees:
        kneedle = {s: dict(g.by_measure).get(KNEE) for s, g in got.items()}
        apart = {s: g for s, g in got.items() if kneedle[s] in (claims.HOLDS, claims.PARTLY)}
        text += (f"; the kneedle knees, at k = {_span([x['kneedle knee'] for x in knees], '{:d}')}, are at or near "
                 f"where a smooth power law puts its own on {_of(len(knees) - len(apart), len(knees))}, against the "
                 f"paper's {joined(f'{k} ({kind})' for kind, k in paper.CLUSTERS.items())}")
        if apart:  # what the measure's "partly" stands on
            counts = joined(sorted({"holding" if kneedle[s] == claims.HOLDS else "partly" for s in apart}))
            text += ("; on " + joined(f"{s} (k = {g.figures['kneedle knee']} against {g.figures[POWER_LAWS_KNEE]})"
                                    for s, g in apart.items()) + f" it stands apart, which counts as {counts}")
    return text


def walk_needs_more(matrix, c, version) -> str:
    """Claim 1b: the walks' natural k against the runs' at each common tolerance of the gain rule."""
    got = _across(matrix, "1b", c.k_name, version)
    f = got.figures
    gaps = {m: float(np.mean(list(x["walks"].values())) - np.mean(list(x["runs"].values())))
            for m, x in f.items() if isinstance(x, dict) and {"walks", "runs"} <= set(x)}
    text = (f"at {len(gaps)} common tolerances of the gain rule the walks' mean natural k minus the runs' is "
            f"{min(gaps.values()):+.1f} to {max(gaps.values()):+.1f} clusters (the paper: "
            f"{paper.CLUSTERS['walk'] - paper.CLUSTERS['run']:+d})")
    above = [m for m, v in got.by_measure if v in (claims.HOLDS, claims.PARTLY) and m in gaps]
    if above:  # what the measures' "partly" stands on
        text += ("; the walks' mean is above the runs' " + joined(f"{m.removeprefix('gain rule ')} ({gaps[m]:+.1f})"
                                                                 for m in above) + ", which counts as partly")
    return text


def dominance(matrix, c, version) -> str:
    """Claim 2a: the self-transitions of Figure 9's matrices."""
    f = [g.figures for g in _models(matrix, "2a", c.k_name, version).values()]
    above = sum(x["min p_ii"] > DOMINANT for x in f)
    return (f"on {_of(above, len(f))} models each cluster is more likely to stay than to leave: the smallest "
            f"self-transition per model is {_span([x['min p_ii'] for x in f])}, the mean "
            f"{_span([x['mean p_ii'] for x in f])} (at the capture's frame rate)")


def walk_stays_longer(matrix, c, version) -> str:
    """Claim 2b: each walk's mean self-transition against each run's."""
    f = _across(matrix, "2b", c.k_name, version).figures
    walks, runs = f["mean p_ii, walks"].values(), f["mean p_ii, runs"].values()
    higher = sum(w > r for w in walks for r in runs)
    return (f"a walk's mean self-transition is higher than a run's in {higher} of {len(walks) * len(runs)} pairs "
            f"(walks {_span(walks)}, runs {_span(runs)})")


def settles(matrix, c, version) -> str:
    """Claim 3a: where the argmax path from each start ends, and how much of a stride its cycle covers."""
    got = _models(matrix, "3a", c.k_name, version)
    held = [s for s, g in got.items() if g.verdict == claims.HOLDS]
    partly = [s for s, g in got.items() if g.verdict == claims.PARTLY]
    short = {s: max(c["stride coverage"] for c in g.figures["cycles"]) for s, g in got.items()
             if g.verdict == claims.FAILS}
    text = f"every start ends on a cycle covering a whole stride on {_of(len(held), len(got))} models"
    text += f" (on {len(partly)} more, most starts do)" if partly else ""
    if short:
        text += (f"; on {joined(short)} the best cycle covers {joined(f'{x:.0%}' for x in short.values())} of a "
                 "stride")
    return text


def reaches_cycle(matrix, c, version) -> str:
    """Claim 3b: how many strides the chain takes from each start-up cluster to the stride cycle."""
    got = _models(matrix, "3b", c.k_name, version)
    strides = [v for g in got.values() for v in g.figures["strides before a stride cycle (inf: never)"].values()]
    reached = [v for v in strides if v is not None]
    quick = sum(v <= QUICKLY_STRIDES for v in reached)
    every = sum(all(v is not None and v <= QUICKLY_STRIDES
                    for v in g.figures["strides before a stride cycle (inf: never)"].values()) for g in got.values())
    return (f"{quick} of {len(strides)} start-up clusters reach the stride cycle within {QUICKLY_STRIDES:g} stride "
            f"({len(strides) - len(reached)} never do), on the {len(got)} walks with a start-up; every one of them "
            f"does on {_of(every, len(got))} walks")


def period(matrix, c, version) -> str:
    """Claim 4: the cycle's period against the motion's (Figure 11's key frames replayed)."""
    got = _models(matrix, "4", c.k_name, version)
    held = {s: g.figures for s, g in got.items() if g.verdict == claims.HOLDS}
    off = {s: g.figures["period error"] for s, g in got.items() if g.verdict != claims.HOLDS}
    text = f"the cycle's period is within {PERIOD_TOLERANCE:.0%} of the motion's on {_of(len(held), len(got))} models"
    if held:
        text += f" (errors {_span([x['period error'] for x in held.values()], '{:+.1%}')})"
    if off:
        text += "; " + ", ".join(f"{s} {e:+.1%}" for s, e in off.items())
    below = [v for v, verdict, k in c.reported.values() if verdict == claims.HOLDS and v is not None and v <= k]
    if below:  # the objection that the match does not single out the paper's k
        text += (f"; {len(below)} of them match from k = {_span(below, '{:d}')} on, below the paper's k")
    return text


def spacing(matrix, c, version) -> str:
    """Claim 5a: whether the key frames' spacing grows more uneven as k grows (Spearman rho over k)."""
    rho = {s: g.figures["rho"] for s, g in _models(matrix, "5a", c.k_name, version).items()}
    up, down = [r for r in rho.values() if r > 0], [r for r in rho.values() if r <= 0]
    text = f"the key frames' spacing grows more uneven with k on {len(up)} of {len(rho)} models"
    text += f" (Spearman rho {_span(up, '{:+.2f}')})" if up else ""
    text += f", more even on {len(down)} (rho {_span(down, '{:+.2f}')})" if down else ""
    return text


def multiples(matrix, c, version) -> str:
    """Claim 5b: how many periods the cycles span above twice the natural k."""
    got = _models(matrix, "5b", c.k_name, version)
    ratios = [r for g in got.values() for r in g.figures["period ratio"]]
    found = sum(g.verdict == claims.HOLDS for g in got.values())
    return (f"above {_times(paper.MULTIPLE_PERIOD_FACTOR)} the natural k a cycle spans a multiple of the period on "
            f"{_of(found, len(got))} models (the cycles span {_span(ratios)} periods)")


def on_cycle(matrix, c, version) -> str:
    """Claim 6a: how many of the walk's 30 clusters lie on the cycle."""
    f = [g.figures for g in _models(matrix, "6a", c.k_name, version).values()]
    on = sorted(x["on the cycle"] for x in f)
    return (f"{joined(on)} of {f[0]['clusters']} clusters lie on the cycle "
            f"({_span([x['share'] for x in f], '{:.0%}')}) on the {len(f)} walks with a start-up "
            f"(the paper: {paper.WALK_CYCLE_STATES}, {paper.WALK_CYCLE_STATES / paper.WALK_CLUSTERS:.0%})")


def startup(matrix, c, version) -> str:
    """Claim 6b: where the start-up's frames and the off-cycle clusters lie."""
    f = [g.figures for g in _models(matrix, "6b", c.k_name, version).values()]
    off = sum(len(x["off-cycle"]) for x in f)
    theirs = sum(len(set(x["off-cycle"]) & set(x["start-up"])) for x in f)
    return (f"{_span([x['start-up frames off the cycle'] for x in f], '{:.0%}')} of the start-up's frames lie off the "
            f"cycle, {_span([x['steady frames off the cycle'] for x in f], '{:.0%}')} of the steady gait's; "
            f"{theirs} of the {off} off-cycle clusters are start-up clusters")


def deformities(matrix, c, version) -> str:
    """Claim 7a: how much a straight line between two key frames shortens the bones, against the
    PDM's own bending of the captured frames."""
    f = [g.figures for g in _models(matrix, "7a", c.k_name, version).values()]
    short = [x["shortening against the key frames"] for x in f]
    own = [x["PDM's own bending of the captured frames"] for x in f]
    return (f"interpolating shortens the bones by {_span(short, '{:.2%}')} of their length on average (the largest "
            f"{_span([x['shortening, largest'] for x in f], '{:.1%}')}), "
            f"{_span([s / o for s, o in zip(short, own)], '{:.0%}')} of the PDM's own bending of captured frames "
            f"({_span(own, '{:.1%}')})")


def projection(matrix, c, version) -> str:
    """Claim 7b: what projecting the interpolated frames into the patches does to the bones."""
    f = [g.figures for g in _models(matrix, "7b", c.k_name, version).values()]
    after = [x["shortening against the key frames, projected"] for x in f]
    wider = sum(x["scatter against the key frames, projected"] > x["scatter against the key frames"] for x in f)
    closer = sum(x["scatter against the captured frames, projected"] < x["scatter against the captured frames"]
                 for x in f)
    return (f"projecting cancels the mean shortening (after it: {_span(after, '{:+.2%}')}) but scatters the bones "
            f"more: each bone's deviation from the key frames' blend grows on {_of(wider, len(f))} models, and its "
            f"deviation from the captured frames' blend falls on {_of(closer, len(f))}")


#: Each claim's sentence, by claim id.
SENTENCES: dict[str, Callable] = {"1a": natural_number, "1b": walk_needs_more, "2a": dominance,
                                  "2b": walk_stays_longer, "3a": settles, "3b": reaches_cycle, "4": period,
                                  "5a": spacing, "5b": multiples, "6a": on_cycle, "6b": startup, "7a": deformities,
                                  "7b": projection}


def what_we_found(matrix, c, version: str = claims.CURRENT) -> str:
    """One plain sentence, with its key number, of what the first seed's findings show for the
    conclusion ``c`` (a :class:`~paper_lib.analysis.verdicts.Conclusion`)."""
    text = SENTENCES[c.claim](matrix, c, version)
    return text[0].upper() + text[1:]

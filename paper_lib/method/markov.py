"""The Markov chain over clusters and its highest-probability path: steps 6-7 (section 3.4,
Figs. 9-12).

Each training sequence becomes a sequence of cluster labels. Counting label(t) -> label(t+1)
within each sequence (never across the join of two trials) and normalising each row gives
the one-step transition matrix p_ij = P(C_j at t | C_i at t-1).

A state whose row has no counts (it occurs only as the last frame of a sequence, or not at
all) gets p_ii = 1: it is recorded as never left, so every row sums to one, and it is listed
in ``dead_ends_`` together with states that have self-transitions only. The highest-
probability path moves from state i to argmax_{j != i} p_ij (ties go to the lower index);
self-transitions are ignored, or the chain would never move. From a dead end there is no
move, and the path stops there.

Both chains of the model, :class:`MarkovChain` (the paper's, order 1) and
:class:`SecondOrderChain` (beyond the paper), are a :class:`Chain`: they answer the same
questions with the same signatures, which is all the model, the claims and the figures ask of a
chain: :meth:`~Chain.highest_probability_path` (the argmax walk from one cluster),
:meth:`~Chain.paths` (from every start), :meth:`~Chain.cycles` (every cycle and the starts whose
walks end on it), :meth:`~Chain.dominant_cycle`, :meth:`~Chain.dwell_along` (expected frames per
visit of each cluster round a cycle), :meth:`~Chain.cycle_period`, :meth:`~Chain.sample` (a
random label sequence) and the frame-to-frame ``transitions_`` of Figure 9.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections import Counter
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .._validation import check_range


@dataclass(frozen=True)
class ProbablePath:
    """The argmax (j != i) walk from ``start``: a transient part, then a cycle repeated forever.

    When the walk runs into a state it cannot leave, ``cycle`` is empty and ``dead_end`` is
    that state (also the last of ``transient``).
    """

    start: int
    transient: tuple[int, ...]
    cycle: tuple[int, ...]
    dead_end: int | None = None


def runs(labels):
    """(clusters visited in turn, frames spent in each visit) of a label sequence."""
    labels = np.asarray(labels)
    if not len(labels):
        return labels, labels
    starts = np.flatnonzero(np.r_[True, labels[1:] != labels[:-1]])
    return labels[starts], np.diff(np.r_[starts, len(labels)])


def canonical_cycle(cycle) -> tuple[int, ...]:
    """A cycle written from its lowest state, so that rotations of one cycle compare equal."""
    if not len(cycle):
        return ()
    r = int(np.argmin(cycle))
    return tuple(cycle[r:]) + tuple(cycle[:r])


def most_common_cycle(cycles) -> tuple[int, ...]:
    """The cycle that occurs most often among ``cycles`` (each rotated to start at its lowest
    state; ties: the longer, then the lower states); empty if all are empty."""
    counts = Counter()
    for cycle in cycles:
        if cycle:
            counts[canonical_cycle(cycle)] += 1
    if not counts:
        return ()
    return max(counts, key=lambda c: (counts[c], len(c), tuple(-x for x in c)))


def _frame_counts(sequences, n: int):
    """(counts (n, n) of label(t) -> label(t+1) within sequences, the row-normalised matrix p_ij
    with p_ii = 1 for a state never left, frames per state) of label sequences."""
    if isinstance(sequences, np.ndarray) and sequences.ndim == 1:
        sequences = [sequences]
    sequences = [np.asarray(s) for s in sequences]
    if not sequences or any(len(s) == 0 for s in sequences):
        raise ParameterError("every label sequence must hold at least one frame")
    counts = np.zeros((n, n))
    occupancy = np.zeros(n)
    for s in sequences:
        if not np.issubdtype(s.dtype, np.integer) or s.min() < 0 or s.max() >= n:
            raise ParameterError(f"labels must be integers in [0, {n - 1}]")
        np.add.at(counts, (s[:-1], s[1:]), 1)
        occupancy += np.bincount(s, minlength=n)
    totals = counts.sum(axis=1)
    P = np.divide(counts, totals[:, None], out=np.zeros_like(counts), where=totals[:, None] > 0)
    P[totals == 0, totals == 0] = 1.0
    return sequences, counts, P, occupancy


class Chain(ABC):
    """What a chain of either order answers (see the module docstring): fitted on label
    sequences, it gives the highest-probability path from a cluster, every start's path, the
    cycles they end on, the expected frames round a cycle, and label sequences sampled from it.

    Attributes (after fit), whatever the order: ``counts_`` (n, n), the frame-to-frame
    transitions counted within sequences; ``transitions_`` (n, n), their row-normalised matrix
    p_ij (Figure 9: what the data do from one frame to the next, whatever the order that predicts
    the cycle); ``occupancy_`` (n,), frames per state; ``dead_ends_``, the states a walk stops at.
    """

    def __init__(self, n_states: int):
        self.n_states = n_states

    @abstractmethod
    def fit(self, sequences) -> "Chain":
        """Fit on one label sequence (a 1-D array) or several (never counted across their joins)."""

    @abstractmethod
    def highest_probability_path(self, start: int) -> ProbablePath:
        """The argmax walk from cluster ``start`` (section 3.4)."""

    @abstractmethod
    def paths(self) -> list[ProbablePath]:
        """The walk from every start."""

    @abstractmethod
    def dwell_along(self, cycle) -> np.ndarray:
        """Expected frames per visit of each cluster round ``cycle``."""

    @abstractmethod
    def sample(self, n_frames: int, start: int, random_state: int = 0) -> np.ndarray:
        """A random label sequence of ``n_frames`` from the chain, from cluster ``start``."""

    def _fit_frames(self, sequences):
        check_range("n_states", self.n_states, 1, integer=True)
        sequences, self.counts_, self.transitions_, self.occupancy_ = _frame_counts(sequences, self.n_states)
        return sequences

    def cycles(self) -> dict:
        """Every cycle the walks from every start end on, written from its lowest state, with
        the starts whose walks end on it: {cycle: starts}."""
        basins = {}
        for p in self.paths():
            if p.cycle:
                basins.setdefault(canonical_cycle(p.cycle), []).append(p.start)
        return {c: tuple(dict.fromkeys(s)) for c, s in basins.items()}

    def dominant_cycle(self) -> tuple[int, ...]:
        """The cycle most starts lead to (ties: the longer cycle), written from the state of
        the lowest id. Empty when every walk ends in a dead end."""
        return most_common_cycle(p.cycle for p in self.paths())

    def cycle_period(self, cycle) -> float:
        """Expected frames to go once round the cycle: the sum of its dwell times."""
        return float(self.dwell_along(cycle).sum()) if len(cycle) else float("nan")

    def cycle_order(self, cycle) -> np.ndarray:
        """A permutation of the states: the cycle in order, then every other state by id.
        Reorders the transition matrix so the cycle shows as a band beside the diagonal."""
        first = list(dict.fromkeys(int(s) for s in cycle))  # an order-2 cycle may pass a cluster twice
        return np.array(first + [s for s in range(self.n_states) if s not in set(first)], dtype=int)


class MarkovChain(Chain):
    """First-order Markov chain over ``n_states`` cluster labels: the paper's.

    Attributes: those of :class:`Chain`; a state never left gets p_ii = 1.
    """

    def fit(self, sequences) -> "MarkovChain":
        self._fit_frames(sequences)
        return self._moves()

    def _moves(self) -> "MarkovChain":
        """Each state's argmax move, and the walk from every occupied state, found once: the
        claims read every chain's walks many times (each version, each perturbation)."""
        off = self.transitions_.copy()
        np.fill_diagonal(off, -1.0)
        best = np.argmax(off, axis=1)
        self._next = tuple(int(j) if off[i, j] > 0 else None for i, j in enumerate(best))
        self.dead_ends_ = tuple(i for i, j in enumerate(self._next) if j is None)
        self._walks = tuple(self.highest_probability_path(int(s)) for s in np.flatnonzero(self.occupancy_ > 0))
        return self

    @classmethod
    def from_transitions(cls, transitions, occupancy=None) -> "MarkovChain":
        """A chain from a given row-stochastic matrix (e.g. an HMM's), for the same analysis."""
        P = np.asarray(transitions, dtype=float)
        if P.ndim != 2 or P.shape[0] != P.shape[1] or np.any(P < 0) or not np.allclose(P.sum(axis=1), 1):
            raise ParameterError("transitions must be a square matrix of non-negative rows summing to 1")
        chain = cls(P.shape[0])
        chain.counts_, chain.transitions_ = None, P
        chain.occupancy_ = np.ones(P.shape[0]) if occupancy is None else np.asarray(occupancy, dtype=float)
        return chain._moves()

    def dwell_times(self) -> np.ndarray:
        """Expected frames per visit, 1 / (1 - p_ii) (inf for a state never left)."""
        stay = np.diag(self.transitions_)
        with np.errstate(divide="ignore"):
            return np.where(stay < 1, 1.0 / (1.0 - stay), np.inf)

    def next_state(self, i: int) -> int | None:
        """argmax_{j != i} p_ij, or None from a dead end."""
        return self._next[i]

    def highest_probability_path(self, start: int) -> ProbablePath:
        check_range("start", start, 0, self.n_states - 1, integer=True)
        seen, order = {}, []
        state = start
        while state is not None and state not in seen:
            seen[state] = len(order)
            order.append(state)
            state = self.next_state(state)
        if state is None:
            return ProbablePath(start, tuple(order), (), dead_end=order[-1])
        k = seen[state]
        return ProbablePath(start, tuple(order[:k]), tuple(order[k:]))

    def paths(self, starts=None) -> list[ProbablePath]:
        """Walks from every occupied state (found at fit), or from ``starts``."""
        if starts is None:
            return list(self._walks)
        return [self.highest_probability_path(int(s)) for s in starts]

    def dwell_along(self, cycle) -> np.ndarray:
        """Expected frames per visit, 1 / (1 - p_ii), of each cluster round ``cycle``."""
        return self.dwell_times()[list(cycle)]

    def sample(self, n_frames: int, start: int, random_state: int = 0) -> np.ndarray:
        """A random label sequence, frame by frame from p_ij; dwell times are geometric with
        mean 1 / (1 - p_ii), as in the training data."""
        check_range("n_frames", n_frames, 1, integer=True)
        check_range("start", start, 0, self.n_states - 1, integer=True)
        rng = np.random.default_rng(random_state)
        cdf = np.cumsum(self.transitions_, axis=1)
        u = rng.random(n_frames)
        out = np.empty(n_frames, dtype=int)
        out[0] = start
        for t in range(1, n_frames):
            out[t] = min(int(np.searchsorted(cdf[out[t - 1]], u[t], side="right")), self.n_states - 1)
        return out


class SecondOrderChain(Chain):
    """An order-2 chain over the jumps between clusters: beyond the paper, which defines
    order-n Markov processes (section 3.4) but uses order 1.

    Each label sequence is reduced to the clusters it visits in turn (runs collapsed, so
    dwelling in a cluster does not erase where the motion came from), and the next cluster is
    predicted from the last two. Where a trajectory crosses itself (a figure-eight, or a gait
    loop whose left and right steps share a cluster) the pair (previous, current) tells the
    branches apart, which a first-order chain cannot. Counts are within sequences only.

    Timing is learnt per context too: ``dwell_[(a, b)]`` is the mean number of frames spent
    in b when it was entered from a (the first run of a sequence has no context and the last
    is cut short, so both are left out). A cluster shared by two phases of the motion (the
    standing start and the steady walk, say) then gets the right dwell in each.

    Its walks start from every observed jump (a, b), the start being b; the walk from a
    cluster (:meth:`highest_probability_path`) starts from the jump into it seen most often.

    Attributes: those of :class:`Chain`; ``triples_``, a dict {(a, b): {c: count}} of observed
    jumps a -> b -> c; ``entries_``, a dict {(a, b): count} of the jumps a -> b; ``dwell_``, a dict
    {(a, b): mean frames in b after entering it from a}.
    """

    def fit(self, sequences) -> "SecondOrderChain":
        triples, entries, frames = {}, {}, {}
        for s in self._fit_frames(sequences):
            j, length = runs(s)
            for a, b in zip(j[:-1], j[1:]):
                entries[(int(a), int(b))] = entries.get((int(a), int(b)), 0) + 1
            for a, b, c in zip(j[:-2], j[1:-1], j[2:]):
                row = triples.setdefault((int(a), int(b)), {})
                row[int(c)] = row.get(int(c), 0) + 1
            for i in range(1, len(j) - 1):
                frames.setdefault((int(j[i - 1]), int(j[i])), []).append(int(length[i]))
        self.triples_ = triples
        self.entries_ = entries
        self.dwell_ = {pair: float(np.mean(v)) for pair, v in frames.items()}
        self.dead_ends_ = tuple(sorted({p.dead_end for p in self.paths() if p.dead_end is not None}))
        return self

    def dwell_along(self, cycle) -> np.ndarray:
        """Mean frames in each cluster round ``cycle``, timed by the cluster it is entered from."""
        return np.array([self.dwell_[(cycle[i - 1], cycle[i])] for i in range(len(cycle))])

    def next_state(self, a: int, b: int) -> int | None:
        """The most frequent c after (a, b) (ties: lowest c), or None if (a, b) was never left."""
        row = self.triples_.get((a, b))
        if not row:
            return None
        return max(sorted(row), key=lambda c: row[c])

    def _walk(self, a: int, b: int) -> ProbablePath:
        """The argmax walk from the jump a -> b, as clusters; its cycle may visit a cluster
        twice (once per branch through a crossing)."""
        seen, order = {}, []
        pair = (a, b)
        while pair not in seen:
            seen[pair] = len(order)
            order.append(pair)
            c = self.next_state(*pair)
            if c is None:
                return ProbablePath(b, tuple(p[1] for p in order), (), dead_end=pair[1])
            pair = (pair[1], c)
        k = seen[pair]
        return ProbablePath(b, tuple(p[1] for p in order[:k]), tuple(p[1] for p in order[k:]))

    def paths(self) -> list[ProbablePath]:
        """Walks from every observed jump a -> b (its start is b), in the order of the jumps."""
        return [self._walk(a, b) for a, b in sorted(self.entries_)]

    def _entry(self, state: int):
        """The cluster ``state`` is most often entered from (ties: the lowest), or None if never."""
        into = [(n, a) for (a, b), n in self.entries_.items() if b == state]
        return min(into, key=lambda x: (-x[0], x[1]))[1] if into else None

    def highest_probability_path(self, start: int) -> ProbablePath:
        """The walk from ``start``, entered by the jump into it seen most often (ties: from the
        lowest cluster); a cluster never jumped into (a sequence's first) starts from its most
        frequent jump out; one never left is a dead end."""
        check_range("start", start, 0, self.n_states - 1, integer=True)
        a = self._entry(start)
        if a is not None:
            return self._walk(a, start)
        out = [(n, c) for (b, c), n in self.entries_.items() if b == start]
        if not out:
            return ProbablePath(start, (start,), (), dead_end=start)
        p = self._walk(start, min(out, key=lambda x: (-x[0], x[1]))[1])
        return ProbablePath(start, (start,) + p.transient, p.cycle, p.dead_end)

    def sample(self, n_frames: int, start: int, random_state: int = 0) -> np.ndarray:
        """A random label sequence: each next cluster drawn from the jumps seen after the last
        two (``start`` entered the way it is most often), each visit's frames geometric with the
        mean of its context (the first-order mean 1 / (1 - p_bb) where the context was never
        timed); from a jump never left the cluster is held to the end."""
        check_range("n_frames", n_frames, 1, integer=True)
        check_range("start", start, 0, self.n_states - 1, integer=True)
        rng = np.random.default_rng(random_state)
        stay = np.diag(self.transitions_)
        out, a, b = [], self._entry(start), start
        while len(out) < n_frames:
            mean = self.dwell_.get((a, b)) or (1.0 / (1.0 - stay[b]) if stay[b] < 1 else float(n_frames))
            out += [b] * int(rng.geometric(min(1.0, 1.0 / mean)))
            # a cluster never entered (a sequence's first) goes on as its jumps out went
            after = self.triples_.get((a, b)) if a is not None else {c: n for (x, c), n in self.entries_.items()
                                                                         if x == b}
            if not after:
                break
            clusters = sorted(after)
            weights = np.array([after[c] for c in clusters], dtype=float)
            a, b = b, clusters[int(rng.choice(len(clusters), p=weights / weights.sum()))]
        out += [b] * (n_frames - len(out))
        return np.array(out[:n_frames], dtype=int)


#: The chains by order: the paper's and the one beyond it, with one interface (:class:`Chain`).
CHAINS = {1: MarkovChain, 2: SecondOrderChain}


def chain_of_order(order: int, n_states: int) -> Chain:
    """An unfitted chain of ``order`` (1 or 2) over ``n_states`` clusters."""
    if order not in CHAINS or isinstance(order, bool):
        raise ParameterError(f"order must be one of {', '.join(map(str, CHAINS))}; got {order!r}")
    return CHAINS[order](n_states)

"""Claims 1-7 on small synthetic models whose verdict is known in advance: for each claim
one model where it holds and one where it fails.

The models are stand-ins with the fitted-model face the claims read (chain, cycle, cost
curve, periods, key frames, deformity), built from label sequences and numbers chosen so
that the verdict follows from the claim's documented threshold, not from a fit."""
import numpy as np
import pytest

from paper_lib.analysis import claims
from paper_lib.method.clustering import CostCurve
from paper_lib.method.markov import MarkovChain


class Toy:
    """A fitted-model stand-in: a real MarkovChain over given label sequences, and whatever
    else a claim needs passed in (``refit(k)`` gives the model at another k)."""

    def __init__(self, sequences, n_clusters=None, onset=0, data_period=None, cost_curve=None, refit=None,
                 keys=None, deformity=None):
        self._sequences = [np.asarray(s) for s in sequences]
        self.n_clusters_ = n_clusters or int(max(s.max() for s in self._sequences)) + 1
        self.chain_ = MarkovChain(self.n_clusters_).fit(self._sequences)
        self.cycle_ = self.chain_.dominant_cycle()
        self.cycle_period_frames_ = self.chain_.cycle_period(self.cycle_)
        self._onset, self._refit, self._keys, self._deformity = onset, refit, keys, deformity
        self.data_period_ = None if data_period is None else type("P", (), {"frames": data_period})()
        self.cost_curve_ = cost_curve
        self.reduced_ = np.zeros((3, 2))
        self.csspdm_ = type("C", (), {"closest_allowable": staticmethod(lambda B: (B / 2, None))})()

    def sequence_labels(self):
        return self._sequences

    def gait_onset(self, sequence=0):
        return self._onset

    def period_error(self, period_frames=None):
        p = self.cycle_period_frames_ if period_frames is None else period_frames
        return (p - self.data_period_.frames) / self.data_period_.frames

    def with_clusters(self, k):
        return self._refit(k)

    def key_frames(self):
        return self._keys

    # claim 7: "frames" are numbers whose size is their deformity; projection halves them
    def synthesize(self, project=True):
        return np.full((10, 2), 1.0)

    def deformity(self, B):
        return self._deformity(B)

    def poses(self, B):
        return B

    def bone_length_error(self, poses):
        return np.zeros(len(poses))


def loop(states, dwell, repeats=6):
    return np.repeat(np.tile(np.asarray(states), repeats), dwell)


def curve(natural):
    return CostCurve(np.arange(1, 41), np.linspace(1.0, 0.01, 40), "gain", 0.01, natural)


# --- claim 1: natural k 25 (run) and 30 (walk) -------------------------------------------

def test_claim_1():
    run, walk = Toy([loop([0, 1], 3)], cost_curve=curve(25)), Toy([loop([0, 1], 3)], cost_curve=curve(30))
    assert claims.natural_k(run, walk).verdict == claims.HOLDS
    run, walk = Toy([loop([0, 1], 3)], cost_curve=curve(9)), Toy([loop([0, 1], 3)], cost_curve=curve(9))
    assert claims.natural_k(run, walk).verdict == claims.FAILS  # far off, and the walk not above the run


# --- claim 2: diagonal dominance, darker for the walk -----------------------------------

def test_claim_2():
    run, walk = Toy([loop(range(4), 5)]), Toy([loop(range(4), 10)])  # p_ii 0.8 and 0.9
    assert claims.diagonal_dominance(run, walk).verdict == claims.HOLDS
    run, walk = Toy([loop(range(4), 2)]), Toy([loop(range(4), 1)])  # p_ii 0.5 and 0: no diagonal
    assert claims.diagonal_dominance(run, walk).verdict == claims.FAILS


# --- claim 3: self-starting, quickly from the start-up ----------------------------------

STARTUP = np.r_[[4] * 10, [5] * 10]  # two start-up clusters, then the gait from frame 20


def test_claim_3():
    walk = Toy([np.r_[STARTUP, loop(range(4), 5)]], onset=20)
    c = claims.self_starting(walk)
    assert c.verdict == claims.HOLDS and walk.cycle_ == (0, 1, 2, 3)
    # the motion ends in a cluster it never leaves: a path from there reaches no cycle
    walk = Toy([np.r_[STARTUP, loop(range(4), 5), [6] * 10]], onset=20)
    assert walk.chain_.dead_ends_ == (6,)
    assert claims.self_starting(walk).verdict == claims.FAILS


# --- claim 4: the cycle's period is the motion's ----------------------------------------

def test_claim_4():
    def model(data):
        m = Toy([loop(range(4), 5)], data_period=data)  # cycle period 4 x 5 = 20 frames
        m._refit = lambda k: m
        return m

    assert claims.period({"a": model(20), "b": model(21)}).verdict == claims.HOLDS
    assert claims.period({"a": model(40), "b": model(10)}).verdict == claims.FAILS


# --- claim 5: too many clusters: jerky, and multiples of the period above 2x ------------

def _refits(natural, spacing_cv, ratio_above_2k):
    """Models at every k: 4 key frames on a line whose spacing grows more uneven with k
    when ``spacing_cv`` says so; the period ratio above 2x natural k as given."""
    def refit(k):
        gap = 1 + (k / 10 if spacing_cv == "rising" else 10 / k) * np.array([0, 1, 2, 3])
        keys = np.c_[np.cumsum(gap), np.zeros(4)]
        ratio = ratio_above_2k if k > 2 * natural else 1.0
        return Toy([loop(range(4), 5)], data_period=20 / ratio, keys=keys)
    return Toy([loop(range(4), 5)], n_clusters=natural, refit=refit, data_period=20)


def test_claim_5():
    assert claims.too_many_clusters(_refits(6, "rising", 2.0)).verdict == claims.HOLDS
    assert claims.too_many_clusters(_refits(6, "falling", 1.0)).verdict == claims.FAILS


# --- claim 6: 19 of 30 on the cycle, most others start-up --------------------------------

def test_claim_6():
    walk = Toy([np.r_[STARTUP, loop(range(4), 5)]], onset=20)  # 4 of 6 on the cycle, 2 start-up
    assert claims.walk_cycle(walk).verdict == claims.HOLDS
    # 2 of 6 on the cycle; the other 4 come after the gait onset (a tour at the end)
    walk = Toy([np.r_[loop([0, 1], 5), [2] * 5, [3] * 5, [4] * 5, [5] * 5]], onset=0)
    assert claims.walk_cycle(walk).verdict == claims.FAILS


# --- claim 7: projection reduces the deformity -------------------------------------------

def test_claim_7():
    size = lambda B: {"bone_length_error": float(np.abs(B).mean()), "distance_to_model": float(np.abs(B).mean())}
    keys = np.zeros((4, 2))
    walk = Toy([loop(range(4), 5)], keys=keys, deformity=size, data_period=20)
    assert claims.projection_reduces_deformity(walk).verdict == claims.HOLDS
    walk = Toy([loop(range(4), 5)], keys=keys, deformity=lambda B: {k: 1 / (1e-9 + v) for k, v in size(B).items()},
               data_period=20)
    assert claims.projection_reduces_deformity(walk).verdict == claims.FAILS


def test_period_claims_are_not_testable_without_a_period():
    flat = Toy([loop(range(4), 5)], keys=np.zeros((4, 2)), n_clusters=4)
    flat._refit = lambda k: flat
    for claim in (claims.period({"gesture": flat}), claims.too_many_clusters(flat),
                  claims.projection_reduces_deformity(flat)):
        assert claim.verdict == claims.NOT_TESTABLE
        assert "no period" in claim.evidence["why not testable"]
    walk = Toy([loop(range(4), 5)], data_period=20)
    walk._refit = lambda k: walk
    mixed = claims.period({"gesture": flat, "walk": walk})
    assert mixed.verdict == claims.HOLDS and mixed.evidence["gesture"].startswith("not testable")


@pytest.mark.parametrize("verdicts, expected", [((True, True), claims.HOLDS), ((True, False), claims.PARTLY),
                                                ((False, False), claims.FAILS)])
def test_verdict_from_conditions(verdicts, expected):
    assert claims._verdict(*verdicts) == expected

"""Stand-ins for fitted models with the face the claims read, and small inputs with known
verdicts (for the claims' tests only): models built from label sequences and numbers chosen so
that each verdict follows from the protocol's documented threshold, not from a fit."""
import numpy as np

from paper_lib.analysis import claims
from paper_lib.method.clustering import CostCurve
from paper_lib.method.markov import MarkovChain
from paper_lib.method.playback import relative_bone_lengths


class Toy:
    """A fitted-model stand-in with the face the claims read (ModelAtK's): its chain (a real
    MarkovChain over given label sequences) and its cycles, the transition matrix, the cost
    curve, the periods, the label sequences and the gait onset."""

    def __init__(self, sequences, n_clusters=None, onset=0, data_period=None, cost_curve=None, periods=None):
        self._sequences = [np.asarray(s) for s in sequences]
        self._periods = periods or [data_period] * len(self._sequences)
        self.n_clusters_ = n_clusters or int(max(s.max() for s in self._sequences)) + 1
        self.chain_ = MarkovChain(self.n_clusters_).fit(self._sequences)
        self.cycle_ = self.chain_.dominant_cycle()
        self.cycle_period_frames_ = self.chain_.cycle_period(self.cycle_)
        self._onset = onset
        self.data_period_frames_ = data_period
        self.cost_curve_ = cost_curve

    frame_time_ = 1 / 120
    transitions_ = property(lambda self: self.chain_.transitions_)
    n_frames_ = property(lambda self: sum(len(s) for s in self._sequences))
    occupancy_ = property(lambda self: self.chain_.occupancy_)
    natural_k_ = property(lambda self: self.cost_curve_.natural_k)
    labels_ = property(lambda self: np.concatenate(self._sequences))
    sequence_lengths_ = property(lambda self: tuple(len(s) for s in self._sequences))

    def sequence_periods(self):
        return list(self._periods)

    def cycles(self):
        return self.chain_.cycles()

    def paths(self):
        return self.chain_.paths()

    def path_from(self, cluster):
        return self.chain_.highest_probability_path(cluster)

    def cycle_period(self, cycle):
        return self.chain_.cycle_period(cycle)

    def sequence_labels(self):
        return self._sequences

    def gait_onset(self, sequence=0):
        return self._onset


def loop(states, dwell, repeats=6):
    return np.repeat(np.tile(np.asarray(states), repeats), dwell)


def curve(costs, natural=9):
    costs = np.asarray(costs, dtype=float)
    return CostCurve(np.arange(1, len(costs) + 1), costs, "gain", 0.01, natural)


K = np.arange(1, 41)
K48 = np.arange(1, 49)
STARTUP = np.r_[[4] * 10, [5] * 10]  # two start-up clusters, then the gait from frame 20


def sweep(ratio, cv=None):
    """A sweep over k = 2, 3, ... with the given model/data period ratios."""
    ks = np.arange(2, 2 + len(ratio))
    return claims.KSweep(ks, np.asarray(ratio, dtype=float) - 1,
                         np.zeros(len(ks)) if cv is None else np.asarray(cv, dtype=float), np.full(len(ks), 4),
                         np.ones(len(ks), dtype=bool))


PERIODIC = Toy([loop(range(4), 5)], data_period=20)


class Played(Toy):
    """Claim 7's face: "frames" are numbers whose size is their error; ``shrink`` is what
    projection does to them."""

    def __init__(self, shrink):
        super().__init__([loop(range(4), 5)], data_period=20)
        self._shrink = shrink
        self.patch_variance_kept = 1.0

    def closest_allowable(self, B):
        return B * self._shrink, None

    def synthesize(self, project=True):
        return np.full((10, 2), 1.0)

    def poses(self, B):
        return B

    def bone_length_error(self, poses):
        return np.abs(poses).mean(axis=1)


class Interpolated(Toy):
    """Claim 7's face (v2): poses are numbers whose size is their bone-length error; key frames
    have error ``key``, the frames between them ``between``; projection scales by ``shrink``."""

    def __init__(self, key, between, shrink, outside=0.01):
        super().__init__([loop(range(4), 5)], data_period=20)
        self.key, self.between, self.shrink, self.outside = key, between, shrink, outside
        self.patch_variance_kept, self.n_modes_ = 1.0, 3
        self.patches_ = (type("Patch", (), {"eigenvalues": np.ones(3)})(),)
        self.reduced_ = np.array([[0.0], [1.0]])

    def cycle_dwell_times(self):
        return np.full(4, 5.0)

    def key_frames(self):
        return np.full((4, 1), self.key)

    def synthesize(self, project=True):
        B = np.full((20, 1), self.between)
        return B * self.shrink if project else B

    def closest_allowable(self, B):
        return B * self.shrink, None

    def distance_to_model(self, B):
        return np.full(len(B), self.outside)

    def poses(self, B):
        return B

    def bone_length_error(self, poses):
        return np.abs(poses).mean(axis=1)


class Blended(Toy):
    """Claim 7's face (v3): a played cycle through key frames ``keys`` (1-D reduced coordinates)
    held ``dwell`` frames each, joined by straight lines (the real playback); a pose's
    bone-length error is ``error(value)``; projection scales by ``shrink``."""

    def __init__(self, keys, dwell, error, shrink=1.0):
        super().__init__([loop(range(len(keys)), dwell)], data_period=dwell * len(keys))
        self.keys, self.dwell, self.error, self.shrink = np.asarray(keys, dtype=float)[:, None], dwell, error, shrink
        self.patch_variance_kept, self.n_modes_ = 0.95, 1
        self.patches_ = (type("Patch", (), {"eigenvalues": np.ones(1)})(),)
        self.reduced_ = np.array([[0.0], [1.0]])

    def cycle_dwell_times(self):
        return np.full(len(self.keys), float(self.dwell))

    def key_frames(self):
        return self.keys

    def synthesize(self, project=True):
        from paper_lib.method.playback import through_keys

        B = through_keys(self.keys, self.cycle_dwell_times(), np.arange(self.dwell * len(self.keys)))
        return B * self.shrink if project else B

    def closest_allowable(self, B):
        return B * self.shrink, None

    def distance_to_model(self, B):
        return np.zeros(len(B))

    def poses(self, B):
        return B

    def bone_length_error(self, poses):
        return self.error(np.asarray(poses)[:, 0])


class Bones(Toy):
    """A body of one bone of length 1, from joint 0 at the origin to joint 1 at the reduced
    coordinates (so a pose's bone is the frame itself); two clusters, 5 frames each per visit;
    key frames ``key0`` and ``key1`` (their clusters' means), every captured frame of a cluster
    at ``captured[c]``; projection is ``project`` (frames -> frames)."""

    def __init__(self, key0, key1, captured=None, project=None):
        super().__init__([loop([0, 1], 5)], data_period=10)
        self._keys = np.array([key0, key1], dtype=float)
        frames = self._keys if captured is None else np.asarray(captured, dtype=float)
        self.reduced_ = frames[self.labels_]
        self._project = project or (lambda B: B)
        self.patch_variance_kept, self.n_modes_ = 0.95, 3
        self.patches_ = (type("Patch", (), {"eigenvalues": np.ones(2)})(),)

    def cycle_dwell_times(self):
        return np.array([5.0, 5.0])

    def key_frames(self):
        return self._keys[list(self.cycle_)]

    def synthesize(self, project=True):
        t = np.arange(10.0)
        w = np.where(t < 5, t / 5, (t - 5) / 5)[:, None]
        a, b = self.key_frames()
        return np.where(t[:, None] < 5, (1 - w) * a + w * b, (1 - w) * b + w * a)

    def poses(self, B):
        B = np.asarray(B, dtype=float)
        return np.stack([np.zeros_like(B), B], axis=1)

    def relative_bone_lengths(self, poses):
        return relative_bone_lengths(poses, np.array([-1, 0]), np.array([0.0, 1.0]))

    def closest_allowable(self, B):
        return self._project(np.asarray(B, dtype=float)), None

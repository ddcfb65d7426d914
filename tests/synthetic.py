"""Synthetic trajectories with known answers (for tests only, never for results)."""
import numpy as np

# One toy skeleton for the tests: a root (6 channels) and one joint (3, another order) with an
# end site; three frames whose joint positions are worked out by hand in test_data_bvh.py.
TOY_BVH = """HIERARCHY
ROOT Root
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT A
  {
    OFFSET 1 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 0 1
    }
  }
}
MOTION
Frames: 3
Frame Time: 0.5
0 0 0 0 0 0 0 0 0
10 0 0 0 0 0 90 90 0
10 0 0 90 0 0 90 90 0
"""


def embed(Y, dim=30, noise=0.02, seed=0):
    """Rotate a low-dimensional trajectory into ``dim`` dimensions and add Gaussian noise."""
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.normal(size=(dim, dim)))
    X = np.zeros((len(Y), dim))
    X[:, : Y.shape[1]] = Y
    return X @ Q.T + noise * rng.normal(size=X.shape)


def loop(period=100, cycles=4, seed=0):
    t = np.arange(period * cycles) * 2 * np.pi / period
    return embed(np.c_[np.cos(t), np.sin(t)], seed=seed)


def figure_eight(period=100, cycles=4, seed=0):
    t = np.arange(period * cycles) * 2 * np.pi / period
    return embed(np.c_[np.sin(t), 0.5 * np.sin(2 * t)], seed=seed)


def fit_chain(X, k, seed=0):
    """Steps 3, 5, 6 on a synthetic trajectory: PDM, CSSPDM and first-order chain."""
    from paper_lib.method.csspdm import CSSPDM
    from paper_lib.method.markov import MarkovChain
    from paper_lib.method.pdm import LinearPDM

    pdm = LinearPDM(0.9).fit(X)
    B = pdm.project(X)
    cs = CSSPDM(k, random_state=seed).fit(B)
    return pdm, B, cs, MarkovChain(k).fit(cs.labels_)

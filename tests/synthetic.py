"""Synthetic trajectories with known answers (for tests only, never for results)."""
import numpy as np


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

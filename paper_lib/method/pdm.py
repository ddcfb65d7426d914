"""The linear Point Distribution Model: step 3 (paper section 2).

PCA of the aligned training shapes: x = mean + P b. The t modes kept are the fewest whose
eigenvalues hold ``variance_kept`` of the total variance (the paper's t is lost with its
sections 3.1-3.2). The closest allowable shape to x' clips b = P^T (x' - mean) to
``|b_j| <= c sqrt(lambda_j)`` (c = ``bound``, 3 in the paper) and reconstructs it.
"""

from __future__ import annotations

import numpy as np

from .. import paper
from ..errors import ParameterError
from .._validation import as_data_matrix, check_range


def pca(X):
    """(mean, unit eigenvectors of the covariance as rows, their eigenvalues), largest first:
    scikit-learn's ``PCA(svd_solver="full")`` step by step (LAPACK's SVD of the centred data,
    each eigenvector's largest entry made positive, eigenvalues s^2 / (n - 1)), without the
    second or so of importing scikit-learn and scipy.linalg (tested against it)."""
    mean = X.mean(axis=0)
    _, s, Vt = np.linalg.svd(X - mean, full_matrices=False)
    Vt *= np.sign(Vt[np.arange(len(Vt)), np.argmax(np.abs(Vt), axis=1)])[:, None]
    return mean, Vt, s ** 2 / (len(X) - 1)


class LinearPDM:
    """Linear PDM (PCA) with modes kept by variance fraction.

    Parameters
    ----------
    variance_kept : float in (0, 1], default 0.95
        Fraction of the total variance the kept modes must explain.
    bound : float > 0, default 3.0
        Limit c of ``|b_j| <= c sqrt(lambda_j)``.

    Attributes
    ----------
    mean_ : (d,) mean shape.
    modes_ : (t, d) unit eigenvectors of the covariance, largest eigenvalue first.
    eigenvalues_ : (t,) their eigenvalues lambda_j.
    spectrum_ : all eigenvalues (for the scree plot).
    n_modes_ : t.
    """

    def __init__(self, variance_kept: float = 0.95, bound: float = paper.BOUND):
        self.variance_kept = variance_kept
        self.bound = bound

    def fit(self, X) -> "LinearPDM":
        check_range("variance_kept", self.variance_kept, 0, 1, low_open=True)
        check_range("bound", self.bound, 0, low_open=True)
        X = as_data_matrix(X, min_rows=2)
        if np.ptp(X, axis=0).max() == 0:
            raise ParameterError("X has no variance: every frame is the same shape")
        self.mean_, components, self.spectrum_ = pca(X)
        ratio = np.cumsum(self.spectrum_) / self.spectrum_.sum()
        self.n_modes_ = int(np.searchsorted(ratio, self.variance_kept - 1e-12) + 1)
        self.modes_ = components[: self.n_modes_]
        self.eigenvalues_ = self.spectrum_[: self.n_modes_]
        self.explained_variance_ratio_ = ratio[self.n_modes_ - 1]
        return self

    @property
    def limits_(self) -> np.ndarray:
        """c sqrt(lambda_j) for each kept mode."""
        return self.bound * np.sqrt(self.eigenvalues_)

    def project(self, X) -> np.ndarray:
        """b = P^T (x - mean) for each row of X."""
        X = as_data_matrix(X)
        if X.shape[1] != self.mean_.shape[0]:
            raise ParameterError(f"X has {X.shape[1]} columns; this model was fitted on {self.mean_.shape[0]}")
        return (X - self.mean_) @ self.modes_.T

    def reconstruct(self, B) -> np.ndarray:
        """x = mean + P b for each row of B."""
        B = as_data_matrix(B, name="B")
        if B.shape[1] != self.n_modes_:
            raise ParameterError(f"B has {B.shape[1]} columns; this model has {self.n_modes_} modes")
        return self.mean_ + B @ self.modes_

    def clip(self, B) -> np.ndarray:
        """Clip each coefficient to ``|b_j| <= c sqrt(lambda_j)``."""
        return np.clip(B, -self.limits_, self.limits_)

    def closest_allowable(self, X) -> np.ndarray:
        """The closest allowable shape x'' = mean + P clip(P^T (x' - mean))."""
        return self.reconstruct(self.clip(self.project(X)))

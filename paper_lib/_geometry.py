"""Geometry shared by the layers: the best rotation between two sets of vectors."""

from __future__ import annotations

import numpy as np


def kabsch(P, Q) -> np.ndarray:
    """Rotations R (n, 3, 3) minimising |P_n @ R_n - Q| (rows are vectors): P (n, m, 3), Q (m, 3).
    Equivalently R_n.T maps each row of P_n onto the matching row of Q, and R_n maps Q's rows
    onto P_n's: call it as kabsch(observed, rest) for the rotation taking rest vectors to the
    observed ones."""
    H = np.einsum("npi,pj->nij", P, Q)
    U, _, Vt = np.linalg.svd(H)
    d = np.sign(np.linalg.det(U @ Vt))
    D = np.zeros_like(H)
    D[:, 0, 0] = D[:, 1, 1] = 1
    D[:, 2, 2] = d
    return U @ D @ Vt

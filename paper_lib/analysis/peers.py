"""Peer comparison: a Gaussian hidden Markov model (hmmlearn) on the same reduced data.

The paper's chain is a hard-clustered, first-order Markov chain. A Gaussian HMM learns the
clusters (emission means and covariances) and the transitions jointly by EM. Started from
our CSSPDM (patch means and covariances) and our transition matrix, does it keep the same
cycle and dwell times? hmmlearn is a dev dependency (``make setup`` installs it); a plain
``pip install`` of the package leaves it out, and :func:`available` says whether it is installed.
"""

from __future__ import annotations

import importlib.util
import logging
from contextlib import contextmanager

import numpy as np

from ..errors import PaperLibError
from ..method.markov import MarkovChain


@contextmanager
def _quiet(logger: str):
    log = logging.getLogger(logger)
    level = log.level
    log.setLevel(logging.ERROR)
    try:
        yield
    finally:
        log.setLevel(level)


def available() -> bool:
    return importlib.util.find_spec("hmmlearn") is not None


#: EM runs until the log-likelihood gains less than TOL in one iteration (hmmlearn's rule; a fall,
#: which its covariance floor can cause near the end, stops it too); N_ITER is a safety net that a
#: fit reaching raises on. Until 2026-12-25 EM stopped after 50 iterations, before it converged
#: (about 90 on the walk at k = 30), where the walk's cycle came out 19 states or 20 as the BLAS
#: kernels rounded; converged, it is 20 on every kernel set.
TOL, N_ITER = 1e-6, 2000


def fit_hmm(model, n_iter: int = N_ITER, random_state: int = 0, ridge: float = 1e-3, tol: float = TOL):
    """A full-covariance GaussianHMM fitted to the model's reduced sequences, initialised
    from its patches and chain, by EM to convergence (:data:`TOL`). Returns (hmm, Viterbi
    labels, MarkovChain of ``hmm.transmat_``)."""
    if not available():
        raise PaperLibError("hmmlearn is not installed: pip install -c constraints.txt -e '.[dev]'")
    from hmmlearn.hmm import GaussianHMM

    B, k = model.reduced_, model.n_clusters_
    t = B.shape[1]
    covars = []
    for p in model.patches_:
        members = B[p.members]
        c = np.cov(members.T) if len(members) > t else np.zeros((t, t))
        covars.append(c + ridge * np.trace(np.cov(B.T)) / t * np.eye(t))
    hmm = GaussianHMM(n_components=k, covariance_type="full", n_iter=n_iter, tol=tol, random_state=random_state,
                      init_params="", params="stmc")
    hmm.startprob_ = np.full(k, 1.0 / k)
    # A small floor keeps every transition learnable; EM cannot revive an exact zero.
    P = model.transitions_ + 1e-3
    hmm.transmat_ = P / P.sum(axis=1, keepdims=True)
    hmm.means_ = model.patch_means_
    hmm.covars_ = np.array(covars)
    lengths = list(model.sequence_lengths_)
    with _quiet("hmmlearn"):  # its "not converging" line is the stop the docstring of TOL describes
        hmm.fit(B, lengths)
    if hmm.monitor_.iter >= n_iter:
        raise PaperLibError(f"the HMM's EM stopped at n_iter={n_iter} before converging (tol={tol}): raise n_iter")
    labels = hmm.predict(B, lengths)
    chain = MarkovChain.from_transitions(hmm.transmat_, occupancy=np.bincount(labels, minlength=k))
    return hmm, labels, chain


def compare(model, **options) -> dict:
    """Our chain against the HMM's: cycle length and period, dwell times, label agreement."""
    from sklearn.metrics import adjusted_rand_score

    hmm, labels, chain = fit_hmm(model, **options)
    cycle = chain.dominant_cycle()
    ours_dwell = model.cycle_dwell_times()
    hmm_dwell = chain.dwell_along(cycle)
    return {
        "k": model.n_clusters_,
        "ours: cycle length": len(model.cycle_),
        "HMM: cycle length": len(cycle),
        "same cycle states": sorted(cycle) == sorted(model.cycle_),
        "ours: cycle period (fr)": round(model.cycle_period_frames_, 1),
        "HMM: cycle period (fr)": round(chain.cycle_period(cycle), 1) if cycle else None,
        "data period (fr)": model.data_period_frames_,
        "ours: mean dwell on cycle (fr)": round(float(ours_dwell.mean()), 2),
        "HMM: mean dwell on cycle (fr)": round(float(hmm_dwell.mean()), 2) if cycle else None,
        "label agreement (adjusted Rand)": round(float(adjusted_rand_score(model.labels_, labels)), 3),
        "HMM: EM iterations to converge": int(hmm.monitor_.iter),
    }

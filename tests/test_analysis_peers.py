"""The peer model (paper_lib.analysis.peers): a Gaussian HMM from our patches and chain (hmmlearn
is a dev dependency)."""
import pytest

from paper_lib.analysis import peers, study
from paper_lib.errors import PaperLibError


def test_without_hmmlearn_the_peer_model_says_how_to_get_it(monkeypatch):
    monkeypatch.setattr(peers, "available", lambda: False)
    with pytest.raises(PaperLibError, match=r"hmmlearn is not installed: pip install"):
        peers.fit_hmm(study.model("run"))


def test_the_hmm_starts_from_our_model_and_keeps_its_states():
    pytest.importorskip("hmmlearn")
    model = study.model("run")
    hmm, labels, chain = peers.fit_hmm(model)
    assert hmm.monitor_.iter < peers.N_ITER
    assert hmm.n_components == model.n_clusters_ and len(labels) == model.n_frames_
    assert chain.transitions_.shape == (model.n_clusters_, model.n_clusters_)


def test_em_stopped_at_its_cap_is_an_error_not_a_result():
    pytest.importorskip("hmmlearn")
    with pytest.raises(PaperLibError, match=r"stopped at n_iter=3 before converging"):
        peers.fit_hmm(study.model("run"), n_iter=3)

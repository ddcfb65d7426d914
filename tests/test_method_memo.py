"""The store of expensive steps (paper_lib.method._memo): a stored result is the computed one,
bit for bit, and is kept apart per code version and platform."""
import numpy as np

from paper_lib.method import _memo
from paper_lib.method.clustering import cost_curve
from paper_lib.method.pdm import LinearPDM

from synthetic import loop


def test_a_stored_cost_curve_is_the_computed_one_and_lives_under_this_code_and_platform(tmp_path, monkeypatch):
    B = LinearPDM(0.9).fit(loop(seed=4)).project(loop(seed=4))
    computed = cost_curve(B, k_max=6)  # the test's own environment stores nothing (conftest)
    stale = tmp_path / "0123456789abcdef"
    stale.mkdir()  # another code version's folder
    monkeypatch.setenv(_memo.CACHE_ENV, str(tmp_path))
    first, again = cost_curve(B, k_max=6), cost_curve(B, k_max=6)
    for curve in (first, again):
        np.testing.assert_array_equal(curve.costs, computed.costs)
        assert all(np.array_equal(a, b) for a, b in zip(curve.centres, computed.centres))
    store = tmp_path / _memo.code_version() / _memo.platform_version()
    assert store.is_dir() and any(store.rglob("output.pkl")) and not stale.exists()


def test_the_code_version_follows_the_method_sources(monkeypatch, tmp_path):
    before = _memo.code_version()
    (tmp_path / "method").mkdir()
    (tmp_path / "method" / "step.py").write_text("x = 1\n")
    for helper in ("_ties.py", "_validation.py"):
        (tmp_path / helper).write_text("")
    monkeypatch.setattr(_memo, "PACKAGE", tmp_path)
    _memo.code_version.cache_clear()
    try:
        assert _memo.code_version() != before
    finally:
        _memo.code_version.cache_clear()

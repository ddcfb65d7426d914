"""Fixtures shared by the test modules; the suite's setup (data mirror, figure checks, nbval's
tolerance) is the plugin paper_lib.pytest_plugin, loaded from pyproject.toml."""
import pytest


@pytest.fixture(autouse=True)
def _compute_everything(monkeypatch):
    """Library tests never read a result another process stored (see paper_lib.method._memo):
    a test that compares two computations must compare two."""
    from paper_lib.method._memo import CACHE_ENV  # not at import: numpy loads after the plugin's setup

    monkeypatch.delenv(CACHE_ENV, raising=False)


@pytest.fixture
def toy_bvh(write):
    """The shared toy BVH (tests/synthetic.py) written to a file."""
    from synthetic import TOY_BVH

    return write(TOY_BVH, "toy.bvh")


@pytest.fixture
def gesture_bvh(tmp_path):
    """A BVH of a one-way gesture (tests/bvh_fixtures.py): a motion with no cycle."""
    import bvh_fixtures as fx

    path = tmp_path / "raise.bvh"
    fx.write(path, fx.Layout(fps=30), 60, gesture=True)
    return path


@pytest.fixture
def write(tmp_path):
    """Write text to a file in tmp_path and return its path."""
    def _write(text, name="t.bvh"):
        p = tmp_path / name
        p.write_text(text)
        return p
    return _write

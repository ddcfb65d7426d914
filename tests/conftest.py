"""Fixtures shared by the test modules; the suite's setup (data mirror, figure checks, nbval's
tolerance) is the plugin paper_lib.pytest_plugin, loaded from pyproject.toml."""
import pytest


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

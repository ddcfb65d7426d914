import os
import shutil
import tempfile
from pathlib import Path

import pytest

SHARED_MIRROR = Path(__file__).resolve().parents[2] / "shared" / "mocap" / "cmu"


FIGURES = Path(__file__).resolve().parents[1] / "figures"


def pytest_configure(config):
    if hasattr(config, "workerinput"):  # an xdist worker: the controller set the environment
        return
    # Real data come from the mirror beside the checkout when the caller set none.
    if "PAPER_LIB_DATA_MIRROR" not in os.environ and SHARED_MIRROR.is_dir():
        os.environ["PAPER_LIB_DATA_MIRROR"] = str(SHARED_MIRROR)
    # Notebooks run under nbval write their figures to a temporary folder (the kernels inherit
    # the environment) and check each against the committed figures/ as they write it
    # (paper_lib.present.reference): a changed pixel fails the cell that drew it.
    if "PAPER_LIB_FIGURES_DIR" not in os.environ:
        config.regenerated_figures = Path(tempfile.mkdtemp(prefix="paper_lib_figures_"))
        os.environ["PAPER_LIB_FIGURES_DIR"] = str(config.regenerated_figures)
    os.environ.setdefault("PAPER_LIB_FIGURES_REFERENCE", str(FIGURES))
    # Test files run side by side (pytest-xdist, -n in the Makefile): each model's k-means
    # sweep then stays in its own process, which gives the same costs bit for bit.
    if (getattr(config.option, "numprocesses", None) or 0) > 1:
        os.environ["LOKY_MAX_CPU_COUNT"] = "1"


def pytest_unconfigure(config):
    if hasattr(config, "regenerated_figures"):
        shutil.rmtree(config.regenerated_figures, ignore_errors=True)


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

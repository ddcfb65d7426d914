import os
import shutil
import tempfile
from pathlib import Path

import pytest

SHARED_MIRROR = Path(__file__).resolve().parents[2] / "shared" / "mocap" / "cmu"


def pytest_configure(config):
    # Real data come from the mirror beside the checkout when the caller set none.
    if "PAPER_LIB_DATA_MIRROR" not in os.environ and SHARED_MIRROR.is_dir():
        os.environ["PAPER_LIB_DATA_MIRROR"] = str(SHARED_MIRROR)
    # Notebooks run under nbval write their figures here (the kernels inherit the
    # environment), so tests/test_figures.py can compare them with the committed figures/.
    if "PAPER_LIB_FIGURES_DIR" not in os.environ:
        config.regenerated_figures = Path(tempfile.mkdtemp(prefix="paper_lib_figures_"))
        os.environ["PAPER_LIB_FIGURES_DIR"] = str(config.regenerated_figures)


def pytest_unconfigure(config):
    if hasattr(config, "regenerated_figures"):
        shutil.rmtree(config.regenerated_figures, ignore_errors=True)


def pytest_collection_modifyitems(session, config, items):
    # Figure comparisons need the notebooks to have run: move them to the end (stable sort).
    items.sort(key=lambda item: item.get_closest_marker("after_notebooks") is not None)


@pytest.fixture
def write(tmp_path):
    """Write text to a file in tmp_path and return its path."""
    def _write(text, name="t.bvh"):
        p = tmp_path / name
        p.write_text(text)
        return p
    return _write

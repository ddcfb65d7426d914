"""The committed figures/ match what the notebooks regenerate in this test session."""
import os
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib.image as mpimg
import numpy as np
import pytest

from paper_lib.cli import runnable_notebooks

FIGURES = Path(__file__).resolve().parents[1] / "figures"
# Same machine: identical pixels. Another Mesa/llvmpipe may shade tubes slightly differently.
MAX_RMS = 0.02


def _regenerated(request):
    ran = {Path(str(item.fspath)).name for item in request.session.items if str(item.fspath).endswith(".ipynb")}
    expected = {p.name for p in runnable_notebooks()}
    if ran != expected:
        pytest.skip("the notebooks did not all run in this session (run `make test`)")
    return Path(os.environ["PAPER_LIB_FIGURES_DIR"])


@pytest.mark.after_notebooks
def test_every_figure_is_committed_and_nothing_stale(request):
    fresh = _regenerated(request)
    made = sorted(p.name for p in fresh.iterdir() if not p.name.startswith("."))
    committed = sorted(p.name for p in FIGURES.iterdir() if p.suffix in (".png", ".svg", ".gif"))
    assert made == committed


@pytest.mark.after_notebooks
def test_figures_match_regenerated_pixels(request):
    fresh = _regenerated(request)
    for png in sorted(FIGURES.glob("*.png")):
        old, new = mpimg.imread(png), mpimg.imread(fresh / png.name)
        assert old.shape == new.shape, f"{png.name}: size {old.shape} != regenerated {new.shape}"
        rms = float(np.sqrt(np.mean((old - new) ** 2)))
        assert rms <= MAX_RMS, f"{png.name}: RMS difference {rms:.4f} from the regenerated figure"


@pytest.mark.after_notebooks
def test_animations_match_regenerated_frames(request):
    import imageio.v3 as iio

    fresh = _regenerated(request)
    for gif in sorted(FIGURES.glob("*.gif")):
        old, new = iio.imread(gif, index=None), iio.imread(fresh / gif.name, index=None)
        assert old.shape == new.shape, gif.name
        rms = float(np.sqrt(np.mean((old / 255.0 - new / 255.0) ** 2)))
        assert rms <= MAX_RMS, f"{gif.name}: RMS difference {rms:.4f}"


@pytest.mark.after_notebooks
def test_vector_figures_are_valid_svg(request):
    fresh = _regenerated(request)
    for svg in sorted(FIGURES.glob("*.svg")):
        assert ET.parse(svg).getroot().tag.endswith("svg")
        assert ET.parse(fresh / svg.name).getroot().tag.endswith("svg")

"""Figure files: every committed figure is made by a notebook and every notebook's figure is
committed; regenerated figures are compared with the committed ones as the notebooks write
them under nbval (paper_lib.present.reference), which these tests check can fail."""
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from paper_lib.present import reference

ROOT = Path(__file__).resolve().parents[1]
FIGURES = ROOT / "figures"
NAME = re.compile(r"""["']((?:fig\d\d|anim)_[A-Za-z0-9_]+)(\.gif)?["']""")


def _published():
    """File names the notebooks write: publish(fig, "figNN_...") -> .png and .svg; animations -> .gif."""
    names = set()
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        for cell in json.loads(nb.read_text())["cells"]:
            if cell["cell_type"] == "code":
                for stem, gif in NAME.findall("".join(cell["source"])):
                    names |= {f"{stem}.gif"} if gif else {f"{stem}.png", f"{stem}.svg"}
    return names


def test_every_figure_is_committed_and_nothing_stale():
    committed = {p.name for p in FIGURES.iterdir() if p.suffix in (".png", ".svg", ".gif")}
    # screenshot_*.png come from the browser test's code path (tests/browser.py), not a notebook
    assert _published() == {name for name in committed if not name.startswith("screenshot_")}


def test_committed_vector_figures_are_valid_svg():
    for svg in sorted(FIGURES.glob("*.svg")):
        assert ET.parse(svg).getroot().tag.endswith("svg"), svg.name


def test_a_changed_pixel_is_a_mismatch(tmp_path, monkeypatch):
    image = np.zeros((20, 30, 3), dtype=np.uint8)
    iio.imwrite(tmp_path / "ref.png", image)
    iio.imwrite(tmp_path / "same.png", image)
    assert reference.difference(tmp_path / "same.png", tmp_path / "ref.png") is None
    image[5, 7] = 1
    iio.imwrite(tmp_path / "new.png", image)
    assert "1 pixels differ" in reference.difference(tmp_path / "new.png", tmp_path / "ref.png")
    iio.imwrite(tmp_path / "small.png", image[:10])
    assert "size" in reference.difference(tmp_path / "small.png", tmp_path / "ref.png")
    (tmp_path / "a.svg").write_text("<svg/>")
    (tmp_path / "b.svg").write_text("<svg></svg>")
    assert "SVG text differs" in reference.difference(tmp_path / "a.svg", tmp_path / "b.svg")
    assert reference.difference(tmp_path / "a.svg", tmp_path / "a.svg") is None
    monkeypatch.setenv(reference.FIGURES_ENV, str(tmp_path))
    monkeypatch.setenv(reference.REFERENCE_ENV, str(tmp_path / "refs"))
    (tmp_path / "refs").mkdir()
    iio.imwrite(tmp_path / "refs" / "new.png", np.zeros((20, 30, 3), dtype=np.uint8))
    with pytest.raises(reference.FigureMismatchError, match="new.png: 1 pixels differ"):
        reference.check(tmp_path / "new.png")
    with pytest.raises(reference.FigureMismatchError, match="not committed"):
        reference.check(tmp_path / "same.png")


def test_publish_checks_against_the_reference(tmp_path, monkeypatch):
    import matplotlib.pyplot as plt

    from paper_lib.present.figures import publish

    monkeypatch.setenv("PAPER_LIB_FIGURES_DIR", str(tmp_path / "made"))
    monkeypatch.delenv(reference.REFERENCE_ENV, raising=False)
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [0, 1])
    publish(fig, "line")
    import shutil

    shutil.copytree(tmp_path / "made", tmp_path / "committed")
    monkeypatch.setenv(reference.REFERENCE_ENV, str(tmp_path / "committed"))
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [0, 1])
    publish(fig, "line")  # the same figure again: identical files
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [1, 0])
    with pytest.raises(reference.FigureMismatchError, match="line.png"):
        publish(fig, "line")


def test_files_outside_the_figures_directory_are_not_checked(tmp_path, monkeypatch):
    monkeypatch.setenv(reference.FIGURES_ENV, str(tmp_path / "figures"))
    monkeypatch.setenv(reference.REFERENCE_ENV, str(tmp_path / "committed"))
    iio.imwrite(tmp_path / "walk.png", np.zeros((4, 4, 3), dtype=np.uint8))
    reference.check(tmp_path / "walk.png")  # e.g. `synthesize --out walk.gif`: no reference

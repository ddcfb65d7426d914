"""Figure files: every committed figure is made by a notebook and every notebook's figure is
committed; regenerated figures are compared with the committed ones by the tolerance of
paper_lib.repro.tolerance as the notebooks write them (failing the cell under the suite,
keeping or replacing the file under make figures), which these tests check both ways, on
the real Figure 7 too."""
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest

from paper_lib.repro import tolerance as reference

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


def _line(tmp_path, name="line", y=(0, 1)):
    import matplotlib.pyplot as plt

    from paper_lib.present.figures import publish

    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], list(y))
    publish(fig, name)
    return tmp_path / f"{name}.png"


def test_under_the_suite_a_figure_beyond_tolerance_fails_the_cell(tmp_path, monkeypatch):
    monkeypatch.delenv(reference.REFERENCE_ENV, raising=False)
    monkeypatch.setenv(reference.FIGURES_ENV, str(tmp_path / "committed"))
    _line(tmp_path / "committed")
    monkeypatch.setenv(reference.FIGURES_ENV, str(tmp_path / "made"))
    monkeypatch.setenv(reference.REFERENCE_ENV, str(tmp_path / "committed"))
    _line(tmp_path / "made")  # the same figure again
    _line(tmp_path / "made", y=(0, 1 + 1e-12))  # the last bits
    with pytest.raises(reference.FigureMismatchError, match="line.png: .* beyond tolerance"):
        _line(tmp_path / "made", y=(1, 0))
    with pytest.raises(reference.FigureMismatchError, match="other.png is not committed"):
        _line(tmp_path / "made", "other")


def test_make_figures_keeps_a_committed_figure_within_tolerance_and_replaces_one_beyond(tmp_path, monkeypatch):
    monkeypatch.setenv(reference.FIGURES_ENV, str(tmp_path))
    monkeypatch.delenv(reference.REFERENCE_ENV, raising=False)
    monkeypatch.setenv(reference.CHANGES_ENV, str(tmp_path / "changes.jsonl"))
    png = _line(tmp_path)
    svg = png.with_suffix(".svg")
    svg.write_text(svg.read_text() + "<!-- as committed -->")  # tell the committed file from a rewrite
    committed = png.read_bytes(), svg.read_bytes()
    _line(tmp_path, y=(0, 1 + 1e-12))
    assert (png.read_bytes(), svg.read_bytes()) == committed
    assert [json.loads(line)["detail"] for line in (tmp_path / "changes.jsonl").read_text().splitlines()] == [
        "line.png is not committed"]
    _line(tmp_path, y=(1, 0))
    assert png.read_bytes() != committed[0] and "as committed" not in svg.read_text()
    assert "beyond tolerance" in (tmp_path / "changes.jsonl").read_text().splitlines()[-1]
    assert not list(tmp_path.glob(".line*")), "no temporary file is left behind"


def test_a_committed_figure_with_a_black_square_is_beyond(tmp_path):
    committed = FIGURES / "fig07_constraints_paper_k.png"
    pixels = iio.imread(committed)
    assert reference.compare_pixels(pixels.copy(), pixels).identical
    pixels[200:206, 300:306] = 0
    result = reference.compare_pixels(pixels, iio.imread(committed))
    assert result.beyond == 36 and "rows 200-205, columns 300-305" in result.describe("fig07")


def test_files_outside_the_figures_directory_are_not_checked(tmp_path, monkeypatch):
    monkeypatch.setenv(reference.FIGURES_ENV, str(tmp_path / "figures"))
    monkeypatch.setenv(reference.REFERENCE_ENV, str(tmp_path / "committed"))
    with reference.figure_files(tmp_path / "walk.gif") as (tmp,):  # e.g. `synthesize --out walk.gif`
        iio.imwrite(tmp, np.zeros((2, 4, 4, 3), dtype=np.uint8), extension=".gif")
    assert (tmp_path / "walk.gif").exists()


# --- the tolerance on the real Figure 7 (the paper's k: run 25, walk 30) ----------------------

def _figure_7(models):
    import io

    import matplotlib.pyplot as plt

    from paper_lib.present import figures

    fig = figures.fig07_constraints(dict(zip(("(a) run, paper's k", "(b) walk, paper's k"), models)))
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", metadata={"Software": None})
    plt.close(fig)
    return reference.decode_png(buffer.getvalue())


@pytest.fixture(scope="module")
def last_bits_models():
    """Figure 7's models fitted to motions perturbed in the last bits (every channel value of
    the BVH files one floating-point step up), as another CPU's rounding would."""
    import dataclasses

    from paper_lib import ShapeSpace, load_trial

    def perturbed(trial):
        m = load_trial(trial)
        return dataclasses.replace(m, values=np.nextafter(m.values, np.inf))

    return (ShapeSpace().fit(perturbed("16_35")).at(25), ShapeSpace().fit(perturbed("16_32")).at(30))


COMMITTED_FIGURE_7 = FIGURES / "fig07_constraints_paper_k.png"


def test_figure_7_from_models_perturbed_in_the_last_bits_is_within_tolerance(last_bits_models):
    result = reference.compare_pixels(_figure_7(last_bits_models), iio.imread(COMMITTED_FIGURE_7))
    assert result.within, result.describe("fig07")


def test_figure_7_at_k_29_instead_of_30_is_beyond(last_bits_models):
    run, walk = last_bits_models
    result = reference.compare_pixels(_figure_7((run, walk.space_.at(29))), iio.imread(COMMITTED_FIGURE_7))
    assert not result.within and result.beyond > 1000


def test_figure_7_with_one_patch_moved_is_beyond(last_bits_models):
    import copy
    import dataclasses

    run, walk = last_bits_models
    csspdm = copy.copy(walk.csspdm_)
    moved = dataclasses.replace(walk, csspdm_=csspdm)
    patches = list(walk.csspdm_.patches_)
    extent = np.ptp(walk.reduced_[:, :2], axis=0)
    patches[5] = dataclasses.replace(patches[5], mean=patches[5].mean + np.r_[0.02 * extent, np.zeros(len(
        patches[5].mean) - 2)])  # 2% of the data's extent: a few pixels
    csspdm.patches_ = tuple(patches)
    result = reference.compare_pixels(_figure_7((run, moved)), iio.imread(COMMITTED_FIGURE_7))
    assert not result.within, result.describe("fig07")
    # only round the moved patch: the rest of the figure is unchanged
    assert np.ptp(result.rows) < 100 and np.ptp(result.columns) < 100, result.describe("fig07")

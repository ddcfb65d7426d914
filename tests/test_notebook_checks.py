"""The notebook tests fail on a real change and pass rounding noise, however they are invoked:
here pytest is run on one notebook file by path (as a reader re-checks one notebook), with a
committed printed result and a committed figure each perturbed within and beyond tolerance."""
import os
import shutil
import subprocess
import sys
import uuid
from pathlib import Path

import nbformat
import pytest
from nbformat.v4 import new_code_cell, new_notebook, new_output

from paper_lib.repro import tolerance as reference

ROOT = Path(__file__).resolve().parents[1]

FIGURE = """import matplotlib.pyplot as plt
from paper_lib.present.figures import publish
fig, ax = plt.subplots(figsize=(2, 2))
ax.plot([0, 1], [0, {top}])
_ = publish(fig, "{name}")"""


def _cell(source, text=None):
    outputs = [new_output("stream", name="stdout", text=text)] if text is not None else []
    return new_code_cell(source, execution_count=1, outputs=outputs)


@pytest.fixture
def checked_notebook(tmp_path, monkeypatch):
    """A notebook in a hidden folder of notebooks/ (never collected by the suite itself), its
    committed figures in tmp_path/committed."""
    import matplotlib.pyplot as plt

    from paper_lib.present.figures import publish

    monkeypatch.delenv(reference.REFERENCE_ENV, raising=False)
    monkeypatch.setenv(reference.FIGURES_ENV, str(tmp_path / "committed"))
    for name, top in (("noise", 1.0), ("real", 1.0)):
        fig, ax = plt.subplots(figsize=(2, 2))
        ax.plot([0, 1], [0, top])
        publish(fig, name)
    folder = ROOT / "notebooks" / f".check-{uuid.uuid4().hex[:8]}"
    folder.mkdir()
    nb = new_notebook(cells=[
        _cell('print(f"{0.15849999:.3f}")', "0.159\n"),  # rounding noise in the last digit: passes
        _cell('print(f"{0.158:.3f}")', "0.161\n"),  # three units: fails
        _cell(FIGURE.format(top="1.0 + 1e-12", name="noise")),  # the last bits: passes
        _cell(FIGURE.format(top="0.8", name="real")),  # the line's end moved 30 pixels: fails
    ], metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}})
    path = folder / "check.ipynb"
    nbformat.write(nb, path)
    yield path, tmp_path
    shutil.rmtree(folder, ignore_errors=True)


def test_a_perturbed_result_or_figure_fails_the_notebook_test_and_noise_does_not(checked_notebook):
    path, tmp = checked_notebook
    env = {"PAPER_LIB_FIGURES_DIR": str(tmp / "made"), "PAPER_LIB_FIGURES_REFERENCE": str(tmp / "committed")}
    (tmp / "made").mkdir()
    out = subprocess.run([sys.executable, "-m", "pytest", "-q", "-rA", "-p", "no:xdist", str(path.relative_to(ROOT))],
                         cwd=ROOT, env={**os.environ, **env}, capture_output=True, text=True,
                         timeout=300)
    lines = out.stdout.splitlines()
    verdicts = {int(l.split("::Cell ")[1].split()[0]): l.split()[0] for l in lines if "::Cell " in l
                and l.split()[0] in ("PASSED", "FAILED")}
    assert verdicts == {0: "PASSED", 1: "FAILED", 2: "PASSED", 3: "FAILED"}, out.stdout[-3000:]
    assert "0.161" in out.stdout and "real.png" in out.stdout and "beyond tolerance" in out.stdout

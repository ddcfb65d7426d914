"""Where figures are written, and regenerated figures against the committed ones.

Figures go to ``figures/`` in the checkout, or to ``$PAPER_LIB_FIGURES_DIR``. When
``$PAPER_LIB_FIGURES_REFERENCE`` names a directory (the test suite points it at the
committed ``figures/``), every figure file written there by
:func:`~paper_lib.present.figures.publish` or
:func:`~paper_lib.present.render.render_animation` must match its namesake: the same
pixels for PNG and GIF (decoded, so that an image library's compression settings do not
matter), the same bytes for SVG. A mismatch raises :class:`FigureMismatchError`, which fails the
notebook cell that made the figure. ``make figures`` leaves the variable unset and overwrites.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from ..errors import PaperLibError

ROOT = Path(__file__).resolve().parents[2]
FIGURES_ENV = "PAPER_LIB_FIGURES_DIR"
REFERENCE_ENV = "PAPER_LIB_FIGURES_REFERENCE"


def figures_dir() -> Path:
    return Path(os.environ.get(FIGURES_ENV) or ROOT / "figures")


class FigureMismatchError(PaperLibError):
    """A regenerated figure differs from the committed one."""


def _pixels(path: Path) -> np.ndarray:
    import imageio.v3 as iio

    return np.asarray(iio.imread(path, index=None))


def difference(new, reference) -> str | None:
    """Why ``new`` differs from ``reference`` (None when it does not)."""
    new, reference = Path(new), Path(reference)
    if not reference.exists():
        return f"{reference.name} is not committed"
    if new.suffix == ".svg":
        return None if new.read_bytes() == reference.read_bytes() else f"{new.name}: the SVG text differs"
    a, b = _pixels(new), _pixels(reference)
    if a.shape != b.shape:
        return f"{new.name}: size {a.shape} against the committed {b.shape}"
    diff = np.any(a != b, axis=-1) if a.ndim >= 3 else a != b
    if not diff.any():
        return None
    where = np.argwhere(diff)
    return (f"{new.name}: {int(diff.sum())} pixels differ from the committed figure, in rows "
            f"{where[:, -2].min()}-{where[:, -2].max()}, columns {where[:, -1].min()}-{where[:, -1].max()}")


def check(path) -> None:
    """Raise FigureMismatchError when a reference directory is set and ``path``, a file in the
    figures directory, differs from its namesake there (files written elsewhere, such as the
    command line's animations, are not figures)."""
    folder = os.environ.get(REFERENCE_ENV)
    if folder and Path(path).resolve().parent == figures_dir().resolve():
        problem = difference(path, Path(folder) / Path(path).name)
        if problem:
            raise FigureMismatchError(problem)

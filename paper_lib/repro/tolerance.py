"""Regenerated outputs against the committed ones: figures and printed results, with stated
tolerances.

Why tolerances: the committed outputs were made on one CPU. Another CPU's BLAS kernels
(OpenBLAS picks AVX-512, AVX2 or older code at run time) and numpy's own SIMD loops round
differently in the last bits, so a PCA, and everything computed from it, differs there by
about 1e-15 relative, and a fixed-point iteration that stops at a tolerance may amplify that
to about its tolerance. What a reader sees must not change; the last bits may.

**Figures** (PNG, and the frames of a GIF), decoded to pixels. A regenerated image is *within
tolerance* of the committed one when every pixel of each lies inside the range of the
other's pixels in its 3 x 3 neighbourhood, widened by :data:`INTENSITY_SLACK` levels (of
255) per channel, and the images have one size. A line, an edge or a glyph that moves by up
to one pixel (anti-aliasing turns a sub-pixel shift into intermediate shades) stays inside
that range; a patch that moves by more than a pixel, a different curve or cycle, a missing
or extra element, or a changed colour does not. An SVG is the same drawing as the PNG that
:func:`~paper_lib.present.figures.publish` writes beside it: it is judged through that twin
(its text spells coordinates to many digits, which the last bits do change).

**Printed results** (notebook outputs), see :func:`text_difference`: the text with numbers
set aside must be the same; a number printed without a decimal point (a count, a k, a frame
number, a whole percentage) must be the same; a number printed with decimals may differ by
one unit in its last printed digit, which is exactly when the two values it was rounded
from can be arbitrarily close (0.158 and 0.159 can come from 0.15849999 and 0.15850001;
0.158 and 0.160 cannot be closer than 0.001). Images in notebook outputs follow the figure
rule.

Two uses, one rule:

* the test suite sets ``$PAPER_LIB_FIGURES_REFERENCE`` to the committed ``figures/`` and
  writes regenerated figures elsewhere (``$PAPER_LIB_FIGURES_DIR``): a figure beyond
  tolerance raises :class:`FigureMismatchError`, which fails the notebook cell that drew it;
* ``make figures`` writes into ``figures/`` itself: a figure within tolerance of the file
  already there leaves that file untouched, one beyond is replaced and reported (to the
  file named by ``$PAPER_LIB_CHANGES_LOG``, which the ``figures`` command prints).
"""

from __future__ import annotations

import contextlib
import json
import os
import re
from dataclasses import dataclass
from decimal import Decimal
from pathlib import Path

import numpy as np

from .._atomic import atomic_path
from ..errors import PaperLibError

ROOT = Path(__file__).resolve().parents[2]
FIGURES_ENV = "PAPER_LIB_FIGURES_DIR"
REFERENCE_ENV = "PAPER_LIB_FIGURES_REFERENCE"
CHANGES_ENV = "PAPER_LIB_CHANGES_LOG"
#: Pixel values may lie this many levels (of 255) outside their neighbourhood's range: the
#: rounding of an 8-bit anti-aliased edge. Measured (README, "Same results on every
#: machine"): under three other BLAS kernel sets only Figure 7 changed, in 12 pixels, all
#: inside the range with no slack at all.
INTENSITY_SLACK = 2
#: ... and this fraction of the range beyond it: a line thinner than two pixels whose centre
#: moves from between two pixels onto one gains up to about 0.4 of its contrast there (its
#: anti-aliased coverage peaks), which no neighbour showed before. A flat region has no range,
#: so a change of colour or grey level there gets only the slack.
EDGE_FRACTION = 0.5
#: Formats compared as pixels; an SVG follows its raster twin.
RASTER = (".png", ".gif")


def figures_dir() -> Path:
    return Path(os.environ.get(FIGURES_ENV) or ROOT / "figures")


class FigureMismatchError(PaperLibError):
    """A regenerated figure is beyond tolerance of the committed one."""


# --- images ---------------------------------------------------------------------------------

@dataclass(frozen=True)
class ImageComparison:
    """How a regenerated image differs from the committed one."""

    same_size: bool
    changed: int  # pixels that differ at all
    beyond: int  # pixels outside the other image's neighbourhood range (+ slack)
    rows: tuple = ()  # (first, last) row of the pixels beyond, when any
    columns: tuple = ()

    @property
    def identical(self) -> bool:
        return self.same_size and self.changed == 0

    @property
    def within(self) -> bool:
        return self.same_size and self.beyond == 0

    def describe(self, name: str) -> str:
        if not self.same_size:
            return f"{name}: a different size from the committed figure"
        if self.identical:
            return f"{name}: identical"
        where = (f", in rows {self.rows[0]}-{self.rows[1]}, columns {self.columns[0]}-{self.columns[1]}"
                 if self.beyond else "")
        return (f"{name}: {self.changed} pixels differ, {self.beyond} beyond tolerance (more than one pixel of "
                f"displacement or {INTENSITY_SLACK} levels){where}")


def _outside(a: np.ndarray, b: np.ndarray, slack: int) -> np.ndarray:
    """Pixels of ``a`` outside the range of ``b`` over each 3 x 3 neighbourhood, widened by
    ``slack`` plus :data:`EDGE_FRACTION` of that range: (frames, rows, columns) booleans, any
    channel counting."""
    from scipy.ndimage import maximum_filter, minimum_filter

    size = (1, 3, 3, 1)
    low, high = minimum_filter(b, size=size, mode="nearest"), maximum_filter(b, size=size, mode="nearest")
    widen = slack + EDGE_FRACTION * (high - low)
    return ((a < low - widen) | (a > high + widen)).any(axis=-1)


def _as_frames(pixels) -> np.ndarray:
    """Any decoded image as int16 (frames, rows, columns, channels)."""
    p = np.asarray(pixels).astype(np.int16)
    if p.ndim == 2:
        p = p[None, :, :, None]
    elif p.ndim == 3:
        p = p[None] if p.shape[-1] in (1, 3, 4) else p[..., None]
    return p


def compare_pixels(new, reference, slack: int = INTENSITY_SLACK) -> ImageComparison:
    """Compare two decoded images (or GIF frame stacks) by the figure rule (module docstring)."""
    a, b = _as_frames(new), _as_frames(reference)
    if a.shape != b.shape:
        return ImageComparison(False, -1, -1)
    changed = int((a != b).any(axis=-1).sum())
    if not changed:
        return ImageComparison(True, 0, 0)
    beyond = _outside(a, b, slack) | _outside(b, a, slack)
    if not beyond.any():
        return ImageComparison(True, changed, 0)
    where = np.argwhere(beyond)
    return ImageComparison(True, changed, int(beyond.sum()), (int(where[:, 1].min()), int(where[:, 1].max())),
                           (int(where[:, 2].min()), int(where[:, 2].max())))


def read_pixels(path) -> np.ndarray:
    import imageio.v3 as iio

    return np.asarray(iio.imread(path, index=None))


def decode_png(data: bytes) -> np.ndarray:
    import imageio.v3 as iio

    return np.asarray(iio.imread(data, extension=".png"))


def compare_files(new, reference) -> ImageComparison:
    """Two image files (PNG or GIF) by the figure rule."""
    return compare_pixels(read_pixels(new), read_pixels(reference))


# --- figure files -----------------------------------------------------------------------------

def _log_change(target: Path, detail: str):
    log = os.environ.get(CHANGES_ENV)
    if log:
        with open(log, "a", encoding="utf-8") as f:
            f.write(json.dumps({"file": str(target), "detail": detail}) + "\n")


@contextlib.contextmanager
def figure_files(*targets):
    """Write one figure's files (say ``name.png`` and ``name.svg``; at least one PNG or GIF):
    yields a temporary path per target, then keeps or replaces them together by the figure rule
    (module docstring). Files outside the figures directory (the command line's own outputs)
    are simply written, each to a temporary file renamed into place."""
    targets = [Path(t) for t in targets]
    with contextlib.ExitStack() as stack:
        tmps = [stack.enter_context(atomic_path(t)) for t in targets]
        yield tmps
        if targets[0].resolve().parent != figures_dir().resolve():
            return
        raster = [(t, tmp) for t, tmp in zip(targets, tmps) if t.suffix.lower() in RASTER]
        if not raster:
            raise PaperLibError(f"{targets[0].name}: a figure needs a PNG or GIF to be compared by")
        folder = os.environ.get(REFERENCE_ENV)
        committed = {t: Path(folder) / t.name if folder else t for t, _ in raster}
        problems = []
        for t, tmp in raster:
            result = compare_files(tmp, committed[t]) if committed[t].exists() else None
            if result is None or not result.within:
                problems.append(f"{t.name} is not committed" if result is None else result.describe(t.name))
        if folder:  # under the test suite: fail the cell that drew it
            if problems:
                raise FigureMismatchError("; ".join(problems))
        elif problems:  # make figures: replace the files, and say so
            _log_change(targets[0], "; ".join(problems))
        else:  # within tolerance: the committed files stay as they are
            for tmp in tmps:
                tmp.unlink()


# --- printed results --------------------------------------------------------------------------

#: A number in printed text: not part of a word or an identifier (16_32, fig07, 0x7f), with
#: an optional sign, decimals and exponent.
NUMBER = re.compile(r"(?<![\w.])[-+−]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")


def _decimals(token: str) -> int | None:
    """Digits after the decimal point, shifted by the exponent (None: an integer)."""
    mantissa, _, exponent = token.lower().partition("e")
    if "." not in mantissa:
        return None if not exponent else -int(exponent)
    return len(mantissa.split(".")[1]) - (int(exponent) if exponent else 0)


def _decimal(token: str) -> Decimal:
    """The printed number exactly (no binary rounding): 8192.5799 - 8192.5798 is one unit."""
    return Decimal(token.replace("−", "-"))


def text_difference(new: str, reference: str) -> str | None:
    """Why printed text ``new`` differs from ``reference`` beyond the tolerance of the module
    docstring, or None when it does not."""
    if new == reference:
        return None
    a, b = NUMBER.split(new), NUMBER.split(reference)
    if a != b:
        return "the text differs (not only in numbers)"
    for x, y in zip(NUMBER.findall(new), NUMBER.findall(reference)):
        if x == y:
            continue
        dx, dy = _decimals(x), _decimals(y)
        if dx is None or dy is None:
            if not (dx is None and dy is None and _decimal(x) == _decimal(y)):
                return f"{y} became {x} (a whole number, compared exactly)"
            continue
        if abs(_decimal(x) - _decimal(y)) > Decimal(10) ** -min(dx, dy):
            return f"{y} became {x} (more than one unit in the last printed digit)"
    return None


#: MIME types of notebook outputs compared as printed text, and as pixels.
TEXT_MIME = ("text/plain", "text/markdown", "text/html", "text/latex")
IMAGE_MIME = ("image/png",)


def _item_difference(kind: str, new, reference) -> str | None:
    """How one output value (a stream's text, or one MIME type's data) differs beyond tolerance."""
    join = "".join if isinstance(new, list) else str
    if kind in IMAGE_MIME:
        import base64

        result = compare_pixels(decode_png(base64.b64decode(join(new))), decode_png(base64.b64decode(join(reference))))
        return None if result.within else result.describe(kind)
    if kind in TEXT_MIME or kind == "stream":
        return text_difference(join(new), join(reference))
    return None if new == reference else f"{kind} differs"


def settle(new: list, reference: list) -> tuple[list, list[str]]:
    """A cell's regenerated outputs against its committed ones: (the new outputs with every
    value within tolerance replaced by its committed counterpart, how the others differ).
    Both lists hold nbformat outputs, streams merged; execution counts and metadata are not
    compared. Outputs that differ in number or kind are returned as they are."""
    kinds = [(o.get("output_type"), o.get("name"), sorted(o.get("data", {}))) for o in new]
    if kinds != [(o.get("output_type"), o.get("name"), sorted(o.get("data", {}))) for o in reference]:
        return list(new), ["the outputs differ in number or kind"]
    settled, problems = [], []
    for out, ref in zip(new, reference):
        out = _copy(out)
        if out.get("output_type") == "stream":
            problem = _item_difference("stream", out["text"], ref["text"])
            out["text"] = ref["text"] if problem is None else out["text"]
            problems += [problem] if problem else []
        for kind in out.get("data", {}):
            problem = _item_difference(kind, out["data"][kind], ref["data"][kind])
            out["data"][kind] = ref["data"][kind] if problem is None else out["data"][kind]
            problems += [problem] if problem else []
        if out.get("output_type") == "error" and (out.get("ename"), out.get("evalue")) != (ref.get("ename"),
                                                                                           ref.get("evalue")):
            problems.append(f"error {out.get('ename')} against {ref.get('ename')}")
        settled.append(out)
    return settled, problems


def _copy(output):
    import copy

    return copy.deepcopy(output)

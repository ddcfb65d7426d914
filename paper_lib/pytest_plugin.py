"""The test suite's setup, as a pytest plugin: ``-p paper_lib.pytest_plugin`` in
``pyproject.toml``'s ``addopts``, so that it holds however the tests are invoked (``make test``,
``pytest``, or ``pytest notebooks/03_cost_curves.ipynb`` to re-check one notebook).

* Real data come from the mirror beside the checkout (``../shared/mocap/cmu``) when the
  caller set no ``PAPER_LIB_DATA_MIRROR``.
* Notebooks run under nbval write their figures to a temporary folder and check each one
  against the committed ``figures/`` as they write it: a figure beyond the tolerance of
  :mod:`paper_lib.repro.tolerance` fails the cell that drew it.
* nbval compares each cell's printed results with the committed ones by that module's
  tolerance for numbers (one unit in the last printed digit; whole numbers exactly), and
  character for character otherwise.
* The test processes, the notebooks' kernels and the command lines the tests start run
  under OpenBLAS's Sandybridge kernels (AVX without FMA) unless ``OPENBLAS_CORETYPE`` is set:
  the committed outputs were made with its AVX-512 kernels, so every run of the suite checks
  that they hold on a CPU that rounds differently (on x86-64 Linux, where OpenBLAS reads it).
"""

from __future__ import annotations

import functools
import os
import platform
import shutil
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SHARED_MIRROR = ROOT.parent / "shared" / "mocap" / "cmu"
#: The BLAS kernels of the suite's processes (see the module docstring).
TEST_CORETYPE = "Sandybridge"


def _tolerant(compare_outputs):
    """nbval's comparison, given regenerated outputs whose values within tolerance of the
    committed ones have been replaced by them: nbval then reports only real differences."""
    from .repro.tolerance import settle

    @functools.wraps(compare_outputs)
    def compare(self, test, ref, skip_compare=None):
        return compare_outputs(self, settle(test, ref)[0], ref, skip_compare)

    compare.tolerant = True
    return compare


def pytest_configure(config):
    config.addinivalue_line("markers", "long: a test module much longer than the others (run first)")
    worker = hasattr(config, "workerinput")  # an xdist worker: the controller set the environment
    if not worker and platform.system() == "Linux" and platform.machine() == "x86_64":
        os.environ.setdefault("OPENBLAS_CORETYPE", TEST_CORETYPE)  # before anything loads numpy
    try:
        from nbval.plugin import IPyNbCell
    except ImportError:  # no nbval: no notebooks to compare
        IPyNbCell = None
    if IPyNbCell is not None and not getattr(IPyNbCell.compare_outputs, "tolerant", False):
        IPyNbCell.compare_outputs = _tolerant(IPyNbCell.compare_outputs)
    if worker:
        return
    if "PAPER_LIB_DATA_MIRROR" not in os.environ and SHARED_MIRROR.is_dir():
        os.environ["PAPER_LIB_DATA_MIRROR"] = str(SHARED_MIRROR)
    # The notebooks' kernels inherit the environment.
    if "PAPER_LIB_FIGURES_DIR" not in os.environ:
        config._paper_lib_figures = tempfile.mkdtemp(prefix="paper_lib_figures_")
        os.environ["PAPER_LIB_FIGURES_DIR"] = config._paper_lib_figures
    os.environ.setdefault("PAPER_LIB_FIGURES_REFERENCE", str(ROOT / "figures"))


@functools.lru_cache(maxsize=None)
def _long_notebook(path: str) -> bool:
    from .repro.notebooks import settings

    return bool(settings(path).get("long"))


def pytest_collection_modifyitems(session, config, items):
    """The long test files first (a notebook whose metadata says ``long``, a module marked
    ``long``), each kept whole, so that ``make test``'s workers do not end with one of them
    running alone."""
    def long(item) -> bool:
        path = str(item.fspath)
        return _long_notebook(path) if path.endswith(".ipynb") else item.get_closest_marker("long") is not None

    items.sort(key=lambda item: not long(item))


def pytest_report_header(config):
    coretype = os.environ.get("OPENBLAS_CORETYPE")
    return [f"paper_lib: OpenBLAS kernels {coretype or 'of this CPU'}"
            + (" (the committed outputs were made with SkylakeX's)" if coretype else "")]


def pytest_ignore_collect(collection_path: Path, config):
    """A notebook that needs an optional extra that is not installed is not collected."""
    from .repro.notebooks import missing_requirements

    if collection_path.suffix == ".ipynb" and missing_requirements(collection_path):
        return True
    return None


def pytest_unconfigure(config):
    if hasattr(config, "_paper_lib_figures"):
        shutil.rmtree(config._paper_lib_figures, ignore_errors=True)

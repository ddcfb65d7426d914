"""The notebook runner behind ``python -m paper_lib figures`` (``make figures``).

Every notebook is executed in place, several side by side; its figures are written to
``figures/``. What did not really change is left as it was: a cell whose regenerated
outputs are within the tolerance of :mod:`paper_lib.repro.tolerance` keeps its committed
outputs, a notebook none of whose cells changed is not rewritten at all, and a figure within
tolerance of the committed file leaves that file untouched. So on a machine whose CPU rounds
differently in the last bits, ``git status`` stays clean; what did change is listed, with how.
"""

from __future__ import annotations

import copy
import json
import logging
import os
import shutil
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from queue import Empty

from .._atomic import atomic_path
from ..errors import PaperLibError

NOTEBOOK_DIR = Path(__file__).resolve().parents[2] / "notebooks"
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
#: The longest single wait for a kernel's reply on the shell channel (see :func:`_client_class`).
REPLY_SLICE = 1.0


def settings(path) -> dict:
    """A notebook's ``paper_lib`` metadata: ``requires`` (modules of optional extras) and
    ``long`` (true for a notebook that takes much longer than the others: started first)."""
    return json.loads(Path(path).read_text()).get("metadata", {}).get("paper_lib", {})


def missing_requirements(path) -> list[str]:
    """Modules a notebook declares in its metadata ``paper_lib.requires`` (optional extras)
    that are not installed (such as hmmlearn): such a notebook is skipped, not failed."""
    import importlib.util

    return [m for m in settings(path).get("requires", []) if importlib.util.find_spec(m) is None]


def _client_class(reply_slice: float | None = REPLY_SLICE):
    """nbclient's NotebookClient, waiting for each reply on the shell channel in slices of
    ``reply_slice`` seconds up to the same deadline (None: nbclient's own wait). nbclient
    awaits the execute reply on the shell socket while its stand-in for a front end's Output
    widget sends on that socket (clearing a widget's output); the send can swallow the
    socket's wake-up, and the wait then lasts the whole cell timeout (jupyter/nbclient#312).
    A fresh poll each second sees the reply that is already there."""
    from nbclient import NotebookClient

    if reply_slice is None:
        return NotebookClient

    class Client(NotebookClient):
        async def async_start_new_kernel_client(self):
            kc = await super().async_start_new_kernel_client()
            channel = kc.shell_channel
            get_msg = channel.get_msg

            async def sliced_get_msg(timeout=None):
                deadline = None if timeout is None else time.monotonic() + timeout
                while True:
                    left = reply_slice if deadline is None else max(0.0, deadline - time.monotonic())
                    try:
                        return await get_msg(timeout=min(reply_slice, left))
                    except Empty:
                        if deadline is not None and time.monotonic() >= deadline:
                            raise

            channel.get_msg = sliced_get_msg
            return kc

    return Client


def _drop_widget_state(nb):
    """Widgets get new random ids on every run: keep their text form only, so that the
    committed notebook is the same file each time (a live kernel draws them again)."""
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:
        for output in cell.get("outputs", []):
            output.get("data", {}).pop(WIDGET_VIEW, None)


def keep_unchanged(new, old) -> list[str]:
    """Give every code cell of the executed notebook ``new`` whose outputs are within
    tolerance of those of the same cell (same source) in the committed ``old`` the committed
    outputs and execution count; return how the other cells changed, one line each."""
    old_cells = list(old.cells)
    changes = []
    for i, cell in enumerate(new.cells):
        if cell.cell_type != "code":
            continue
        before = old_cells[i] if i < len(old_cells) else None
        if before is None or before.cell_type != "code" or before.source != cell.source:
            changes.append(f"cell {i}: new or edited")
            continue
        _, problems = _settle(cell.outputs, before.outputs)
        if problems:
            changes.append(f"cell {i}: {problems[0]}")
        else:
            cell.outputs, cell.execution_count = before.outputs, before.execution_count
    return changes


def _settle(new, old):
    from nbval.plugin import coalesce_streams

    from .tolerance import settle

    return settle(coalesce_streams(copy.deepcopy(new)), coalesce_streams(copy.deepcopy(old)))


class _ShutdownRace(logging.Filter):
    """Drops the one log record a kernel shut down after a failed cell can leave behind: a ZMQ
    stream's callback that finds its socket closed while a reply was due (pyzmq logs it through
    tornado as an uncaught exception, with a traceback from deep inside). The failed cell itself
    is reported, in one line, by :func:`execute_notebook`."""

    def filter(self, record) -> bool:
        return "ZMQStream callback" not in record.getMessage()


def execute_notebook(path: Path, timeout: int, kernel_dir: str,
                     reply_slice: float | None = REPLY_SLICE) -> tuple[float, list[str]]:
    """Execute one notebook and keep what did not change (module docstring): (seconds, how
    its cells changed). A failing cell raises PaperLibError and leaves the file as it was.
    ``reply_slice``: see :func:`_client_class` (None only to show the stall it prevents)."""
    import nbformat
    from nbclient.exceptions import CellExecutionError, CellTimeoutError, DeadKernelError
    from traitlets.config import Config

    start = time.perf_counter()
    text = Path(path).read_text()
    old = nbformat.reads(text, as_version=4)
    nb = copy.deepcopy(old)
    for cell in nb.cells:
        cell.metadata.pop("execution", None)
    race = _ShutdownRace()
    logging.getLogger("tornado.general").addFilter(race)
    try:
        # IPC transport: a local kernel needs no TCP port. No timing metadata, and streams merged
        # (a busy machine splits one print into several outputs): stable files.
        config = Config({"KernelManager": {"transport": "ipc", "ip": str(Path(kernel_dir) / path.stem)}})
        _client_class(reply_slice)(nb, config=config, kernel_name="python3", timeout=timeout, record_timing=False,
                        coalesce_streams=True, resources={"metadata": {"path": str(path.parent)}}).execute()
    except CellExecutionError as exc:
        raise PaperLibError(f"{path}: a cell failed ({exc.ename}: {exc.evalue}); the notebook was not rewritten") from None
    except (CellTimeoutError, DeadKernelError) as exc:
        raise PaperLibError(f"{path}: {str(exc).splitlines()[0]}; the notebook was not rewritten") from None
    finally:
        logging.getLogger("tornado.general").removeFilter(race)
    _drop_widget_state(nb)
    changes = keep_unchanged(nb, old)
    if changes:
        with atomic_path(path) as tmp:
            nbformat.write(nb, tmp)
    return time.perf_counter() - start, changes


@dataclass(frozen=True)
class Report:
    """What a run of the notebooks rewrote: one line per changed cell or figure."""

    seconds: dict  # notebook name -> seconds
    notebooks: dict  # notebook name -> lines, for the notebooks that changed
    figures: tuple  # lines, one per figure replaced

    @property
    def clean(self) -> bool:
        return not self.notebooks and not self.figures


def run_notebooks(paths, jobs: int, timeout: int, progress=print) -> Report:
    """Execute ``paths``, ``jobs`` at a time (the long ones first, optional ones last), each
    in place (see :func:`execute_notebook`); raise PaperLibError naming every failed one."""
    from concurrent.futures import ProcessPoolExecutor, as_completed

    from .tolerance import CHANGES_ENV

    paths = [Path(p) for p in paths]
    kernel_dir = tempfile.mkdtemp(prefix="paper_lib_kernels_")
    fd, log = tempfile.mkstemp(prefix="paper_lib_changes_", suffix=".jsonl")
    os.close(fd)
    os.environ[CHANGES_ENV] = log
    meta = {p: settings(p) for p in paths}
    order = sorted(paths, key=lambda p: (bool(meta[p].get("requires")), not meta[p].get("long"), paths.index(p)))
    seconds, notebooks, failed = {}, {}, []
    try:
        with ProcessPoolExecutor(max_workers=jobs) as pool:
            futures = {pool.submit(execute_notebook, p, timeout, kernel_dir): p for p in order}
            for i, future in enumerate(as_completed(futures), 1):
                name = futures[future].name
                try:
                    seconds[name], changes = future.result()
                except PaperLibError as exc:
                    failed.append(str(exc))
                    progress(f"[{i}/{len(paths)}] {name}: failed")
                    continue
                if changes:
                    notebooks[name] = changes
                progress(f"[{i}/{len(paths)}] {name}: {seconds[name]:.1f} s"
                         + (f", {len(changes)} cell(s) changed" if changes else ""))
        figures = tuple(json.loads(line)["detail"] for line in Path(log).read_text().splitlines())
    finally:
        os.environ.pop(CHANGES_ENV, None)
        os.unlink(log)
        shutil.rmtree(kernel_dir, ignore_errors=True)
    if failed:
        raise PaperLibError("; ".join(failed))
    return Report(seconds, notebooks, figures)

"""Command line: ``python -m paper_lib {fetch,fit,figures} ...``.

Errors the user can cause print one line (``paper_lib: error: ...``) and exit with status 2;
no traceback.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from .errors import PaperLibError

NOTEBOOK_DIR = Path(__file__).resolve().parent.parent / "notebooks"


def _fetch(args):
    from .data import fetch_trial, registry

    for trial in args.trials or sorted(registry()):
        print(f"{trial}: {fetch_trial(trial, progressbar=True)}")


def resolve_motions(items, fps=None):
    """Trial ids (from data/trials.tsv) or BVH paths to motions."""
    from .bvh import read_bvh
    from .data import load_trial, registry

    trials = registry()
    motions = [load_trial(x) if x in trials else read_bvh(x) for x in items]
    return [m.resample(fps) for m in motions] if fps else motions


def _fit(args):
    from .model import MotionModel

    model = MotionModel(alignment=args.alignment, variance_kept=args.variance_kept, n_clusters=args.k,
                        k_max=args.k_max, random_state=args.seed, fps=args.fps,
                        progress=not args.json).fit(resolve_motions(args.motions))
    summary = model.summary()
    if args.json:
        print(json.dumps(summary))
        return
    for key, value in summary.items():
        print(f"{key:>20}: {value}")


def _figures(args):
    """Execute every notebook in place (outputs are committed), each writing its figures."""
    import os
    import tempfile

    import nbformat
    from nbclient import NotebookClient
    from traitlets.config import Config
    from nbclient.exceptions import CellExecutionError

    paths = sorted(NOTEBOOK_DIR.glob("*.ipynb")) if not args.notebooks else [Path(p) for p in args.notebooks]
    if not paths:
        print(f"no notebooks in {NOTEBOOK_DIR}")
    tmpdir = tempfile.mkdtemp(prefix="paper_lib_kernels_")
    for i, path in enumerate(paths, 1):
        start = time.perf_counter()
        print(f"[{i}/{len(paths)}] {path.name} ...", end="", flush=True)
        nb = nbformat.read(path, as_version=4)
        for cell in nb.cells:
            cell.metadata.pop("execution", None)
        try:
            # IPC transport: a local kernel needs no TCP port; no timing metadata: stable files.
            config = Config({"KernelManager": {"transport": "ipc", "ip": str(Path(tmpdir) / "kernel")}})
            NotebookClient(nb, config=config, kernel_name="python3", timeout=args.timeout, record_timing=False,
                           resources={"metadata": {"path": str(path.parent)}}).execute()
        except CellExecutionError as exc:
            print()
            raise PaperLibError(f"{path}: a cell failed ({exc.ename}: {exc.evalue}); the notebook was not rewritten") from None
        with tempfile.NamedTemporaryFile("w", dir=path.parent, suffix=".ipynb", delete=False) as tmp:
            nbformat.write(nb, tmp)
        os.replace(tmp.name, path)
        print(f" {time.perf_counter() - start:.1f} s")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m paper_lib", description=(
        "Bowden (2000), Learning Statistical Models of Human Motion: fetch the CMU data, fit the "
        "model, regenerate the figures."))
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("fetch", help="fetch and verify registered trials (all by default)")
    p.add_argument("trials", nargs="*", metavar="TRIAL", help="trial ids from data/trials.tsv, e.g. 16_32")
    p.set_defaults(run=_fetch)

    p = sub.add_parser("fit", help="fit the model to one or more trials/BVH files and print its key numbers")
    p.add_argument("motions", nargs="+", metavar="TRIAL_OR_BVH_PATH",
                   help="trial ids from data/trials.tsv or BVH paths; several make one model of several sequences")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--alignment", default="root-horizontal", choices=["none", "root-horizontal", "procrustes"])
    p.add_argument("--variance-kept", type=float, default=0.95, help="variance kept by the linear PDM (default 0.95)")
    p.add_argument("--k", type=int, default=None, help="number of clusters (default: the natural k)")
    p.add_argument("--k-max", type=int, default=40, help="largest k of the cost curve (default 40)")
    p.add_argument("--fps", type=float, default=None, help="resample to this frame rate first")
    p.add_argument("--seed", type=int, default=0, help="random seed (default 0)")
    p.set_defaults(run=_fit)

    p = sub.add_parser("figures", help="execute every notebook in place, writing figures/")
    p.add_argument("notebooks", nargs="*", metavar="NOTEBOOK", help="only these notebooks")
    p.add_argument("--timeout", type=int, default=600, help="seconds allowed per cell (default 600)")
    p.set_defaults(run=_figures)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        args.run(args)
    except PaperLibError as exc:
        print(f"paper_lib: error: {exc}", file=sys.stderr)
        return 2
    return 0

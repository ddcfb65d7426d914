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


def _figures(args):
    """Execute every notebook in place (outputs are committed), each writing its figures."""
    import os
    import tempfile

    import nbformat
    from nbclient import NotebookClient

    paths = sorted(NOTEBOOK_DIR.glob("*.ipynb")) if not args.notebooks else [Path(p) for p in args.notebooks]
    if not paths:
        print(f"no notebooks in {NOTEBOOK_DIR}")
    for i, path in enumerate(paths, 1):
        start = time.perf_counter()
        print(f"[{i}/{len(paths)}] {path.name} ...", end="", flush=True)
        nb = nbformat.read(path, as_version=4)
        NotebookClient(nb, timeout=args.timeout, kernel_name="python3",
                       resources={"metadata": {"path": str(path.parent)}}).execute()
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

"""Command line: ``python -m paper_lib {fetch,fit,claims,synthesize,figures,site} ...``.

Errors the user can cause print one line (``paper_lib: error: ...``) and exit with status 2;
no traceback.
"""

from __future__ import annotations

import argparse
import json
import sys
from contextlib import contextmanager
from pathlib import Path

from .errors import PaperLibError


def _fetch(args):
    from .data import fetch_trial, registry

    for trial in args.trials or sorted(registry()):
        print(f"{trial}: {fetch_trial(trial, progressbar=True)}")


def _params(args) -> dict:
    """The MotionModel parameters the model options set (all but --k and --seed; --k-max only
    when given, so that each command's own default holds)."""
    params = dict(alignment=args.alignment, variance_kept=args.variance_kept, fps=args.fps, order=args.order)
    return params | ({} if args.k_max is None else {"k_max": args.k_max})


def _model(args, progress):
    from .method import MotionModel

    from .data import motions_of

    return MotionModel(**_params(args), n_clusters=args.k, random_state=args.seed,
                       progress=progress).fit(motions_of(args.motions))


def _claims(args):
    from .analysis import claims
    from .data import kind_of, motions_of

    kind = args.kind or kind_of(args.motions)
    if args.seeds < 1:
        raise PaperLibError(f"--seeds must be at least 1, got {args.seeds}")
    motions = motions_of(args.motions)
    seeds = range(args.seed, args.seed + args.seeds)
    if not args.json:
        print(f"judging claims 1-7 by protocol {args.protocol} on {len(seeds)} k-means seed(s)...", flush=True)
    with _progress_bar("judging", "fit") as progress:
        result = claims.report(args.motions, motions, kind, seeds, args.protocol, args.robustness, progress,
                               **_params(args))
    if args.json:
        print(strict_json(result))
        return
    print(f"{', '.join(args.motions)} as a {kind or 'motion of unknown kind'}: natural k {result['natural_k']}, the "
          f"paper's k {result['paper_k']}")
    for c in result["claims"]:
        v = c["verdicts"]
        robust = c.get("robust", {}).get(c["headline"])
        mark = "" if robust is None else " (robust)" if robust else " (fragile)"
        print(f"claim {c['id']:<3} paper's k: {v.get('paper_k', '-'):<14} natural k: {v['natural_k']:<14} "
              f"{c['statement']}{mark}")
    for warning in result["warnings"]:
        print(f"warning: {warning}")


@contextmanager
def _progress_bar(what: str, unit: str):
    """A progress bar of ``what`` on stderr (where stderr is a terminal: tqdm's own rule), as a
    callable taking (done, total); stdout stays the command's output."""
    from tqdm import tqdm

    with tqdm(total=None, unit=unit, desc=what, file=sys.stderr, disable=None, leave=False) as bar:
        def update(done, total):
            bar.total = total
            bar.n = done
            bar.refresh()

        yield update


def strict_json(obj) -> str:
    """JSON that every parser accepts: NaN or infinity raise instead of being written."""
    return json.dumps(obj, allow_nan=False)


def _fit(args):
    summary = _model(args, progress=not args.json).summary()
    if args.json:
        print(strict_json(summary))
        return
    for key, value in summary.items():
        if key not in ("warnings", "dropped_reference_pose"):
            print(f"{key:>20}: {value}")
    for item, dropped in zip(args.motions, summary["dropped_reference_pose"]):
        if dropped:
            print(f"{item}: the first motion line is a reference pose and was left out")
    for warning in summary["warnings"]:
        print(f"warning: {warning}")


def _synthesize(args):
    from .present.export import check_output, export

    out = Path(args.out)
    check_output(out, args.video_fps)
    if not args.seconds > 0:
        raise PaperLibError(f"--seconds must be positive, got {args.seconds}")
    model = _model(args, progress=True)
    n = max(1, int(round(args.seconds / model.frame_time_)))
    print(export(model, out, n, mode=args.mode, random_state=args.seed, curve=args.curve, variation=args.variation,
                 on_the_spot=args.on_the_spot, video_fps=args.video_fps, say=lambda line: print(line, file=sys.stderr)))


def _notebook(name: str, folder: Path) -> Path:
    """A notebook given by path or by name in ``folder`` ("08_claims", "08_claims.ipynb")."""
    for path in (Path(name), folder / name, folder / f"{name}.ipynb"):
        if path.is_file() and path.suffix == ".ipynb":
            return path
    known = ", ".join(p.stem for p in sorted(folder.glob("*.ipynb")))
    raise PaperLibError(f"{name}: no such notebook (a path, or one of {known})")


def _figures(args):
    """Execute every notebook in place, each writing its figures; ``--jobs`` at a time."""
    from ._parallel import available_cores
    from .repro.notebooks import NOTEBOOK_DIR, missing_requirements, run_notebooks

    paths = sorted(NOTEBOOK_DIR.glob("*.ipynb")) if not args.notebooks else [_notebook(p, NOTEBOOK_DIR) for p in args.notebooks]
    if not paths:
        print(f"no notebooks in {NOTEBOOK_DIR}")
    missing = {p: missing_requirements(p) for p in paths}
    for path in [p for p in paths if missing[p]]:
        print(f"skipping {path.name}: needs {', '.join(missing[path])} (pip install -c constraints.txt -e '.[dev]')")
    paths = [p for p in paths if not missing[p]]
    if args.jobs is not None and args.jobs < 1:
        raise PaperLibError(f"--jobs must be at least 1, got {args.jobs}")
    jobs = min(args.jobs or available_cores(), max(len(paths), 1))
    print(f"executing {len(paths)} notebooks, {jobs} at a time")
    report = run_notebooks(paths, jobs, args.timeout, progress=lambda line: print(line, flush=True))
    if report.clean:
        print("every output and figure is within tolerance of the committed one: nothing rewritten")
    for name, changes in report.notebooks.items():
        print(f"rewritten: notebooks/{name}: " + "; ".join(changes))
    for line in report.figures:
        print(f"rewritten: figures/{line}")
    if not args.notebooks:  # every notebook ran: the README's and docs' copies of their outputs follow them
        from .repro.blocks import sync

        for block in sync():
            print(f"rewritten: block {block} (a notebook output)")


def _site(args):
    from . import site

    print("building the site from the committed notebooks (not executed)"
          + (" and the walk's 3D viewers" if args.viewers else ""), flush=True)
    index = site.build(Path(args.out), viewers=args.viewers, quiet=not args.verbose)
    print(f"site: {index}")
    print(f"serve it with: python -m http.server --directory {index.parent} (or open {index.as_uri()})")


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (no usage block), exit status 2, and no abbreviated options
    (claims has no --k: an abbreviation would read it as --k-max or --kind)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **{"allow_abbrev": False, **kwargs})

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see --help)\n")


def _model_options(p, k: bool = True):
    from .method.model import PARAMETERS as D  # the defaults, as the model's signature writes them
    from .method.shapes import ALIGNMENTS

    p.add_argument("motions", nargs="+", metavar="TRIAL_OR_BVH_PATH",
                   help="trial ids from data/trials.tsv or BVH paths; several make one model of several sequences")
    p.add_argument("--alignment", default=D["alignment"], choices=ALIGNMENTS)
    p.add_argument("--variance-kept", type=float, default=D["variance_kept"],
                   help=f"variance kept by the linear PDM (default {D['variance_kept']:g})")
    if k:  # claims chooses its own k: the paper's and the natural
        p.add_argument("--k", type=int, default=D["n_clusters"], help="number of clusters (default: the natural k)")
    p.add_argument("--k-max", type=int, default=None,
                   help=f"largest k of the cost curve (default {D['k_max']}; claims: the protocol's)")
    p.add_argument("--fps", type=float, default=D["fps"], help="resample to this frame rate first")
    p.add_argument("--seed", type=int, default=D["random_state"], help=f"random seed (default {D['random_state']})")
    p.add_argument("--order", type=int, choices=[1, 2], default=D["order"],
                   help="order of the chain whose cycle is the model's: 1, the paper's (default), or 2")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="python -m paper_lib", description=(
        "Bowden (2000), Learning Statistical Models of Human Motion: fetch the CMU data, fit the "
        "model, regenerate the figures."))
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=_Parser)

    p = sub.add_parser("fetch", help="fetch and verify registered trials (all by default)")
    p.add_argument("trials", nargs="*", metavar="TRIAL", help="trial ids from data/trials.tsv, e.g. 16_32")
    p.set_defaults(run=_fetch)

    p = sub.add_parser("fit", help="fit the model to one or more trials/BVH files and print its key numbers")
    _model_options(p)
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_fit)

    p = sub.add_parser("claims", help="judge the paper's claims 1-7 on one model of the motions, at the "
                                      "paper's k and at the natural k")
    _model_options(p, k=False)
    p.add_argument("--kind", choices=["run", "walk"], default=None,
                   help="whose paper k applies (default: from the trials' descriptions; a BVH path's kind is unknown, "
                        "and it is judged at the natural k only)")
    from .analysis.claims.protocol import CURRENT, VERSIONS

    p.add_argument("--protocol", choices=list(VERSIONS), default=CURRENT,
                   help=f"the version of the claims protocol to judge by (default {CURRENT}, the current one)")
    p.add_argument("--seeds", type=int, default=5, help="k-means seeds from --seed on; a verdict that differs "
                                                        "between them is 'unstable' (default 5)")
    p.add_argument("--no-robustness", dest="robustness", action="store_false",
                   help="skip the robustness check (each verdict judged again with every threshold x0.8 and x1.2, the "
                        "sweep's end shortened, at 60 fps and with seeds 5-9): about half the time on the walk")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=_claims)

    p = sub.add_parser("synthesize", help="generate new motion from a fitted model (.bvh, .mp4, .gif, .npz or .csv)")
    _model_options(p)
    p.add_argument("--seconds", type=float, default=10.0, help="length of the motion (default 10)")
    p.add_argument("--out", required=True, help="output file: .bvh on the training skeleton, .mp4 or .gif "
                                                "animation, or .npz/.csv joint positions")
    p.add_argument("--mode", choices=["cycle", "sample"], default="cycle",
                   help="cycle: the highest-probability cycle; sample: a random walk of the chain (default cycle)")
    p.add_argument("--variation", action="store_true",
                   help="with --mode sample: draw each visited patch's shape from its own modes of variation")
    p.add_argument("--curve", choices=["linear", "cubic"], default="linear",
                   help="curve through the key frames: straight lines (the paper) or a cubic spline (default linear)")
    p.add_argument("--on-the-spot", action="store_true",
                   help=".bvh/.npz/.csv: keep the root where it is instead of moving at the training speed")
    p.add_argument("--video-fps", "--gif-fps", dest="video_fps", type=float, default=None,
                   help="frame rate of a .mp4 (default 30) or .gif (default 20)")
    p.set_defaults(run=_synthesize)

    p = sub.add_parser("figures", help="execute every notebook in place, writing figures/")
    p.add_argument("notebooks", nargs="*", metavar="NOTEBOOK", help="only these notebooks")
    p.add_argument("--timeout", type=int, default=600, help="seconds allowed per cell (default 600)")
    p.add_argument("--jobs", type=int, default=None,
                   help="notebooks executed at a time (default: one per available core)")
    p.set_defaults(run=_figures)

    p = sub.add_parser("site", help="build the static website from the committed notebooks (not executed), "
                                    "the README, the docstrings and this parser")
    p.add_argument("--out", default=str(Path("build") / "site"), help="folder of the site (default build/site)")
    p.add_argument("--no-viewers", dest="viewers", action="store_false",
                   help="leave out the 3D viewers (no model is fitted; a build in seconds)")
    p.add_argument("--verbose", action="store_true", help="show Sphinx's progress")
    p.set_defaults(run=_site)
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

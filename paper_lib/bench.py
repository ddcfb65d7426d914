"""Benchmark (``make bench``): the targets of the speed work, old against new in one run.

``python -m paper_lib.bench model`` (in one process): the k-means cost curve (k = 1..40, 10
restarts, the walk's reduced data) by scikit-learn's ``KMeans`` in a loop with its default
threads against :func:`paper_lib.method.clustering.cost_curve`, alternated, idle and beside one
busy process that the benchmark starts itself; the whole fit of the walk against that plain
scikit-learn loop; the fuzzy k-means sweep of the claims (k = 2..40); starting a worker process
against fitting the walk; and the fit's time against its number of frames, to 100k.

``python -m paper_lib.bench commands``: whole processes, the code of :data:`BASELINE` (main
before the converged fuzzy k-means) against this checkout, each run of one beside one of the
other: ``--help``, ``fit 16_32 --json``, ``claims 16_32 --json`` with and without the
robustness check, idle and beside one busy process; and one judgement of the walk (one seed,
the sweep to k = 90) in each code's own process, with where its time goes (k-means, fuzzy
k-means, patches, chains, the rest) beside the fuzzy k-means' floor.

``python -m paper_lib.bench explorer``: the widget notebook's stress run (the runner's reply wait).

The machine this runs on is shared and its speed drifts from minute to minute, so every
comparison alternates the two ways and reports medians and the median of the pairwise ratios;
seconds from different runs are not comparable.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import statistics
import subprocess
import sys
import time
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path

import numpy as np

from .errors import PaperLibError

K_MAX, N_INIT, REPEAT = 40, 10, 5
#: main before the converged fuzzy k-means and the compiled kernels: the "old" of the command bench.
BASELINE = "fc9bb85"
#: The targets, in seconds or as ratios.
TARGETS = {"help": 0.5, "fit": 1.5, "claims": 12.0, "claims_quick": 6.0, "judgement": 2.0, "busy": 1.3,
           "against_sklearn": 1.5}


def _time(fn, repeat=1, stat=min):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return stat(times)


def _alternate(a, b, repeat=REPEAT):
    """Median seconds of ``a`` and ``b`` run in turn, and the median of the pairwise ratios a/b."""
    ta, tb = [], []
    for _ in range(repeat):
        ta.append(_time(a))
        tb.append(_time(b))
    return statistics.median(ta), statistics.median(tb), statistics.median(x / y for x, y in zip(ta, tb))


@contextmanager
def _busy():
    """One competing busy process (a Python loop) for the duration."""
    proc = subprocess.Popen([sys.executable, "-c", "while True: pass"])
    try:
        time.sleep(0.5)
        yield
    finally:
        proc.kill()
        proc.wait()


def _met(ok: bool) -> str:
    return "met" if ok else "NOT met"


def _sklearn_sweep(B):
    from sklearn.cluster import KMeans

    return np.array([KMeans(n_clusters=k, n_init=N_INIT, random_state=0).fit(B).inertia_ for k in range(1, K_MAX + 1)])


def _import_claims():
    """What a worker of the claims imports before its first task."""
    import paper_lib.analysis.claims.run  # noqa: F401


def _worker_start() -> float:
    """Seconds to start one worker process and import the claims in it, in a fresh interpreter."""
    code = ("import time; t = time.perf_counter()\n"
            "from joblib.externals.loky import get_reusable_executor\n"
            "import paper_lib.bench as b\n"
            "get_reusable_executor(max_workers=1).submit(b._import_claims).result()\n"
            "print(time.perf_counter() - t)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    return float(out.stdout.split()[-1])


def model_comparison():
    from .data import load_trial
    from .method import MotionModel
    from .method.clustering import cost_curve
    from .method.fuzzy_kmeans import fuzzy_kmeans

    walk = load_trial("16_32")
    B = MotionModel(n_clusters=2, k_max=3).fit(walk).reduced_
    ours, sklearn = cost_curve(B, K_MAX, N_INIT, 0).costs, _sklearn_sweep(B)
    print(f"cost curve: walk 16_32, {len(B)} frames x {B.shape[1]} modes, k = 1..{K_MAX}, {N_INIT} restarts; "
          f"medians of {REPEAT}, alternated")
    print(f"  paper_lib's costs equal scikit-learn's to a relative 1e-9: "
          f"{bool(np.allclose(ours, sklearn, rtol=1e-9, atol=0))}")
    rows = []
    for label, context in (("idle", None), ("1 busy", _busy)):
        if context is None:
            rows.append((label, *_alternate(lambda: _sklearn_sweep(B), lambda: cost_curve(B, K_MAX, N_INIT, 0))))
        else:
            with context():
                rows.append((label, *_alternate(lambda: _sklearn_sweep(B), lambda: cost_curve(B, K_MAX, N_INIT, 0))))
    print(f"  {'':>8} {'scikit-learn loop (s)':>22} {'paper_lib (s)':>14} {'speed-up':>9}")
    for label, old, new, ratio in rows:
        print(f"  {label:>8} {old:22.3f} {new:14.3f} {ratio:9.2f}")
    print(f"  paper_lib beside a busy process / idle: {rows[1][2] / rows[0][2]:.2f}")

    old, fit, ratio = _alternate(lambda: _sklearn_sweep(B), lambda: MotionModel().fit(walk))
    print(f"\nthe whole fit of the walk (PDM, cost curve, natural k, CSSPDM, chain) in one process: {fit:.3f} s; "
          f"the plain scikit-learn sweep on its reduced data: {old:.3f} s; {ratio:.2f}x faster "
          f"(target >= {TARGETS['against_sklearn']}: {_met(ratio >= TARGETS['against_sklearn'])})")

    centres = cost_curve(B, K_MAX, N_INIT, 0).centres
    sweep = _time(lambda: [fuzzy_kmeans(B, centres[k - 1]) for k in range(2, K_MAX + 1)], 3)
    fits = [fuzzy_kmeans(B, centres[k - 1]) for k in range(2, K_MAX + 1)]
    print(f"fuzzy k-means at k = 2..{K_MAX} from the cost curve's centres (the claims' sweep): {sweep:.3f} s, "
          f"{sum(f.evaluations for f in fits)} plain-step evaluations; {sum(not f.converged for f in fits)} of "
          f"{len(fits)} fits stop at the cap before converging")
    start = statistics.median(_worker_start() for _ in range(3))
    print(f"starting one worker process and importing the claims in it: {start:.2f} s (median of 3), against "
          f"{fit:.2f} s for the whole fit of the walk: a single fit runs in its own process")

    print("\nfit against frames (copies of the walk time-stretched 0.75-2x, each its own sequence; cost curve "
          "k = 1..40 with 3 restarts, then k = 10), best of 3 below 100k frames")
    print(f"{'frames':>8} {'seconds':>8} {'us/frame':>9}")
    for target in (1_000, 10_000, 100_000):
        motions, total, fps = [], 0, 120.0
        while total < target:
            motions.append(replace(walk.resample(fps), frame_time=walk.frame_time))
            total += motions[-1].n_frames
            fps = 90.0 + (fps * 7.31) % 150.0  # a spread of rates, 90..240 fps
        seconds = _time(lambda: MotionModel(n_clusters=10, n_init=3).fit(motions), 1 if target >= 100_000 else 3)
        print(f"{total:>8} {seconds:8.2f} {1e6 * seconds / total:9.1f}")

    print("\nread_bvh of the walk (581 lines, forward kinematics), best of 5")
    from .data import fetch_trial, read_bvh

    path = fetch_trial("16_32")
    print(f"{_time(lambda: read_bvh(path), 5):8.3f} s")


def explorer_stress(reply_slice, runs: int = 30, limit: float = 60.0, other="06_transition_matrices"):
    """The explorer notebook (the one with widgets) executed ``runs`` times in a row by the
    ``figures`` command's runner, while another notebook is executed over and over beside it:
    the seconds of each run. Without the runner's sliced wait (``reply_slice=None``), a run
    now and then sits idle for the whole cell timeout (jupyter/nbclient#312); ``limit`` is the
    cell timeout here (instead of 600 s), so such a run shows as one that reached it."""
    import tempfile

    from .repro.notebooks import NOTEBOOK_DIR, execute_notebook

    work = Path(tempfile.mkdtemp(prefix="paper_lib_stress_"))
    os.environ["PAPER_LIB_FIGURES_DIR"] = str(work / "figures")  # the figures folder stays as it is
    for name in ("13_explorer", other):
        shutil.copy(NOTEBOOK_DIR / f"{name}.ipynb", work)
    env = {**os.environ, "LOKY_MAX_CPU_COUNT": "1"}
    beside = subprocess.Popen([sys.executable, "-c", "import subprocess, sys\nwhile True: subprocess.run("
                               f"[sys.executable, '-m', 'paper_lib', 'figures', {str(work / (other + '.ipynb'))!r}],"
                               " stdout=subprocess.DEVNULL)"], env=env, start_new_session=True)
    seconds = []
    print(f"explorer notebook, {runs} runs in a row beside {other} (reply slice {reply_slice} s, "
          f"cell timeout {limit:g} s)")
    try:
        for i in range(runs):
            start = time.perf_counter()
            try:
                execute_notebook(work / "13_explorer.ipynb", int(limit), str(work), reply_slice=reply_slice)
            except PaperLibError as exc:
                print(f"  run {i + 1}: {exc}")
            seconds.append(time.perf_counter() - start)
            print(f"  run {i + 1}: {seconds[-1]:.1f} s", flush=True)
    finally:
        os.killpg(beside.pid, signal.SIGKILL)  # the loop, its notebook runner and that one's kernel
        beside.wait()
        shutil.rmtree(work, ignore_errors=True)
    over = sum(s >= limit for s in seconds)
    print(f"  median {statistics.median(seconds):.1f} s, longest {max(seconds):.1f} s; {over} of {runs} "
          f"reached the {limit:g} s timeout")
    return seconds


#: The commands timed: (arguments, repeats, target key).
COMMANDS = ((("--help",), 5, "help"), (("fit", "16_32", "--json"), 5, "fit"), (("claims", "16_32", "--json"), 3, "claims"),
            (("claims", "16_32", "--json", "--no-robustness"), 3, "claims_quick"))

#: One judgement of the walk, profiled in the process of the code it times: the seconds of its
#: second run (the first warms the caches) by step, the functions of each step named by module.
JUDGEMENT = """
import cProfile, json, pstats, time
from paper_lib.analysis.claims.run import _fit_and_judge
from paper_lib.data import load_trial
walk = load_trial("16_32")
_fit_and_judge([walk], "walk", {}, 0)
start = time.perf_counter()
_fit_and_judge([walk], "walk", {}, 1)
seconds = time.perf_counter() - start
profile = cProfile.Profile()
profile.enable()
_fit_and_judge([walk], "walk", {}, 1)
profile.disable()
steps = {"k-means": ("kmeans.py", "_kmeans"), "fuzzy k-means": ("fuzzy_kmeans.py", "_fuzzy", "fuzzy_c_means", "_power"),
         "patches": ("fit_patch", "_linalg.py"), "chains": ("markov.py",)}
own = {step: 0.0 for step in steps}
total = 0.0
for (file, _, name), (_, _, tottime, _, _) in pstats.Stats(profile).stats.items():
    total += tottime
    for step, marks in steps.items():
        if any(mark in file or mark in name for mark in marks):
            own[step] += tottime
            break
print(json.dumps({"seconds": seconds, "profiled": total, "steps": own}))
"""


def _source_at(commit: str) -> Path:
    """The package and its trial registry as they were at ``commit`` (``git archive``), in a
    temporary folder, reading this checkout's cache of captures (so that both sides time the same
    files, and the old side needs no network)."""
    import tempfile

    root = Path(__file__).resolve().parents[1]
    folder = Path(tempfile.mkdtemp(prefix=f"paper_lib_{commit}_"))
    archive = subprocess.run(["git", "-C", str(root), "archive", commit, "paper_lib", "data"], capture_output=True,
                             check=True)
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive.stdout, check=True)
    cache = root / "data" / "cache"
    if cache.is_dir():
        (folder / "data" / "cache").symlink_to(cache, target_is_directory=True)
    _kernels_for(folder / "paper_lib" / "method", root / "paper_lib" / "method", commit)
    return folder


def _kernels_for(old: Path, here: Path, commit: str):
    """The compiled kernels of an old tree (git archive holds their C sources only): this
    checkout's builds, when the old sources are the same bytes; a commit whose kernels differ
    cannot be timed from here."""
    sources = sorted(p.name for p in old.glob("*.[ch]"))
    if not sources:
        return  # before the kernels (fc9bb85 and earlier)
    changed = [n for n in sources if not (here / n).is_file() or (here / n).read_bytes() != (old / n).read_bytes()]
    if changed:
        raise PaperLibError(f"bench: the kernels of {commit} ({', '.join(changed)}) differ from this checkout's; "
                            "build that commit (pip install -e) and time it there")
    for built in here.glob("_*.so"):
        shutil.copy2(built, old / built.name)


def _process(source: Path, args):
    """A function that runs ``python -m paper_lib ARGS`` importing the package from ``source``."""
    env = {**os.environ, "PYTHONPATH": str(source)}
    env.pop("LOKY_MAX_CPU_COUNT", None)

    def once():
        done = subprocess.run([sys.executable, "-m", "paper_lib", *args], cwd=source, env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode:
            # the timed command's own one-line error, not a traceback of the benchmark
            why = (done.stderr.strip().splitlines() or ["no message"])[-1]
            raise SystemExit(f"bench: python -m paper_lib {' '.join(args)} failed with the code of {source} "
                             f"(exit {done.returncode}): {why}")

    return once


def _judgement(source: Path) -> dict:
    """:data:`JUDGEMENT` run with the code of ``source``."""
    env = {**os.environ, "PYTHONPATH": str(source)}
    done = subprocess.run([sys.executable, "-c", JUDGEMENT], cwd=source, env=env, capture_output=True, text=True)
    if done.returncode:
        why = (done.stderr.strip().splitlines() or ["no message"])[-1]
        raise SystemExit(f"bench: the judgement failed with the code of {source}: {why}")
    return json.loads(done.stdout.splitlines()[-1])


def _fuzzy_floor() -> str:
    """The converged sweep's arithmetic: frame x cluster pairs of every plain step of the walk's
    sweep (k = 2..90), at the step's cost per pair in a loop of plain steps."""
    from .data import load_trial
    from .method.fuzzy_kmeans import fuzzy_kmeans
    from .method.space import ShapeSpace

    space = ShapeSpace().fit(load_trial("16_32"))
    B = space.reduced_
    starts = [space.start(k) for k in range(2, 91)]
    fits = [fuzzy_kmeans(B, c) for c in starts]
    pairs = sum(f.evaluations * len(B) * len(c) for f, c in zip(fits, starts))
    sweep = _time(lambda: [fuzzy_kmeans(B, c) for c in starts], 3)
    plain = fuzzy_kmeans(B, starts[28], accelerate=False, tol=0.0, max_evaluations=2000)
    per_pair = _time(lambda: fuzzy_kmeans(B, starts[28], accelerate=False, tol=0.0, max_evaluations=2000), 3) / (
        plain.evaluations * len(B) * 30)
    return (f"the fuzzy k-means sweep of one judgement (k = 2..90 from the k-means centres): "
            f"{sum(f.evaluations for f in fits)} plain-step evaluations, {pairs / 1e9:.2f} G frame x cluster pairs "
            f"(about 25 flops each: {25 * pairs / 1e9:.0f} GFlop), {sweep:.2f} s; a plain step costs "
            f"{1e9 * per_pair:.2f} ns per pair, so its floor is {pairs * per_pair:.2f} s")


def command_comparison():
    """Whole-process commands, the code of :data:`BASELINE` against this checkout, alternated,
    idle and then beside one busy process; each line says whether its target is met. Then one
    judgement of the walk by each, by step."""
    from ._parallel import available_cores

    old, new = _source_at(BASELINE), Path(__file__).resolve().parents[1]
    print(f"whole-process command line, {BASELINE} (old) against this checkout (new), {available_cores()} cores, "
          f"alternated; medians")
    print(f"  {'command':>38} {'old idle':>9} {'new idle':>9} {'speed-up':>8} {'new busy':>9} {'busy/idle':>10}  target")
    try:
        for args, repeat, key in COMMANDS:
            old_idle, new_idle, ratio = _alternate(_process(old, args), _process(new, args), repeat)
            with _busy():
                new_busy = _time(_process(new, args), repeat, statistics.median)
            target = f"< {TARGETS[key]:g} s: {_met(new_idle < TARGETS[key])}"
            if key == "fit":
                target += f"; busy/idle <= {TARGETS['busy']}: {_met(new_busy / new_idle <= TARGETS['busy'])}"
            print(f"  {' '.join(args):>38} {old_idle:9.2f} {new_idle:9.2f} {ratio:8.2f} {new_busy:9.2f} "
                  f"{new_busy / new_idle:10.2f}  {target}")
        runs = [(_judgement(old), _judgement(new)) for _ in range(3)]
        before = min((r[0] for r in runs), key=lambda j: j["seconds"])
        after = min((r[1] for r in runs), key=lambda j: j["seconds"])
        print(f"\none judgement of the walk (seed 1, sweep to k = 90; best of 3, each in its own code's process): "
              f"old {before['seconds']:.2f} s, new {after['seconds']:.2f} s (target <= {TARGETS['judgement']:g} s: "
              f"{_met(after['seconds'] <= TARGETS['judgement'])})")
        print(f"  {'where it goes (profiled s)':>28} {'old':>7} {'new':>7}")
        for step in before["steps"]:
            print(f"  {step:>28} {before['steps'][step]:7.2f} {after['steps'][step]:7.2f}")
        rest = [j["profiled"] - sum(j["steps"].values()) for j in (before, after)]
        print(f"  {'the rest (measures, PDM, ...)':>28} {rest[0]:7.2f} {rest[1]:7.2f}")
        print(f"  {'all (under the profiler)':>28} {before['profiled']:7.2f} {after['profiled']:7.2f}")
        print("  " + _fuzzy_floor())
    finally:
        shutil.rmtree(old, ignore_errors=True)


def main(argv=None):
    import argparse

    parser = argparse.ArgumentParser(prog="python -m paper_lib.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("part", nargs="?", choices=["model", "commands", "explorer"], default="model",
                        help="model: in-process timings (default); commands: whole-process --help, fit and claims, "
                             "old against new; explorer: the widget notebook's stress run")
    parser.add_argument("--runs", type=int, default=30, help="explorer runs (default 30)")
    parser.add_argument("--nbclient-wait", action="store_true",
                        help="explorer: use nbclient's own wait for replies, to show the stall")
    args = parser.parse_args(argv)
    if args.part == "explorer":
        from .repro.notebooks import REPLY_SLICE

        explorer_stress(None if args.nbclient_wait else REPLY_SLICE, args.runs)
    elif args.part == "commands":
        command_comparison()
    else:
        model_comparison()


if __name__ == "__main__":
    main()

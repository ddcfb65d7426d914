"""Benchmark (``make bench``): the cost-curve sweep old way against new, idle and under load;
fit times on the real trials; fit time against the number of frames.

The sweep (k = 1..40, 10 restarts each, on the walk's reduced data) is timed side by side in
one run: scikit-learn's k-means in a loop with its default OpenMP threads (the way before),
and :func:`paper_lib.method.clustering.cost_curve` (k split across worker processes, each fit
single-threaded); first on an otherwise idle machine, then beside one competing busy process
that this benchmark starts and stops itself.

The frames sweep builds 1k, 10k and 100k frames from copies of the walk resampled to a
spread of frame rates and played back at the capture rate, i.e. the walk time-stretched by
0.75-2x (each copy its own sequence); it fits with the defaults but a fixed k, so only the
size changes.
"""

from __future__ import annotations

import os
import signal
import statistics
import subprocess
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
from sklearn.cluster import KMeans

from .data import load_trial
from .method import MotionModel
from .errors import PaperLibError
from .method.clustering import available_cores, cost_curve
from .runner import REPLY_SLICE

K_MAX, N_INIT, REPEAT = 40, 10, 5


def _time(fn, repeat=1, stat=min):
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return stat(times)


def _old_sweep(B):
    return np.array([KMeans(n_clusters=k, n_init=N_INIT, random_state=0).fit(B).inertia_
                     for k in range(1, K_MAX + 1)])


def _new_sweep(B):
    return cost_curve(B, K_MAX, N_INIT, 0).costs


def _pair(B, results):
    """Median seconds of the old and the new sweep, alternated so both see the same load;
    every run's costs are added to ``results`` (old, new) for the determinism check."""
    old, new = [], []
    for _ in range(REPEAT):
        old.append(_time(lambda: results[0].append(_old_sweep(B))))
        new.append(_time(lambda: results[1].append(_new_sweep(B))))
    return statistics.median(old), statistics.median(new)


def _distinct(runs) -> int:
    """How many different cost curves (bit for bit) the runs gave."""
    return len({r.tobytes() for r in runs})


def sweep_comparison():
    walk = load_trial("16_32")
    B = MotionModel(n_clusters=2, k_max=3).fit(walk).reduced_
    start = time.perf_counter()
    new_costs = _new_sweep(B)
    startup = time.perf_counter() - start
    same = np.array_equal(new_costs, cost_curve(B, K_MAX, N_INIT, 0, n_jobs=1).costs)
    close = np.allclose(new_costs, _old_sweep(B), rtol=1e-12, atol=0)
    print(f"cost-curve sweep: walk 16_32, {len(B)} frames x {B.shape[1]} modes, k = 1..{K_MAX}, "
          f"{N_INIT} restarts, {available_cores()} cores; median of {REPEAT}")
    print(f"  first call, starting the worker processes: {startup:.2f} s (once per Python process)")
    print(f"  new costs bit-identical to one process: {same}; equal to the old way's within 1e-12: {close}")
    results = ([], [])
    old_idle, new_idle = _pair(B, results)
    busy = subprocess.Popen([sys.executable, "-c", "while True: pass"])
    try:
        time.sleep(0.5)
        old_busy, new_busy = _pair(B, results)
    finally:
        busy.kill()
        busy.wait()
    print(f"  {'':>28} {'idle':>8} {'1 busy':>8} {'busy/idle':>10}")
    print(f"  {'old: sklearn loop, threads':>28} {old_idle:8.2f} {old_busy:8.2f} {old_busy / old_idle:10.2f}")
    print(f"  {'new: across k, 1 thread':>28} {new_idle:8.2f} {new_busy:8.2f} {new_busy / new_idle:10.2f}")
    print(f"  speed-up idle (old/new): {old_idle / new_idle:.2f} (target >= 1.6); "
          f"new slowed by a busy process: {new_busy / new_idle:.2f} (target <= 1.3); "
          f"new busy against old idle: {new_busy / old_idle:.2f}")
    print(f"  determinism over the {2 * REPEAT} runs of each (idle and busy): old way gave "
          f"{_distinct(results[0])} different cost curves, new way {_distinct(results[1])}")


def explorer_stress(runs: int = 30, limit: float = 60.0, reply_slice=REPLY_SLICE, other="06_transition_matrices"):
    """The explorer notebook (the one with widgets) executed ``runs`` times in a row by the
    ``figures`` command's runner, while another notebook is executed over and over beside it:
    the seconds of each run. Without the runner's sliced wait (``reply_slice=None``), a run
    now and then sits idle for the whole cell timeout (jupyter/nbclient#312); ``limit`` is the
    cell timeout here (instead of 600 s), so such a run shows as one that reached it."""
    import shutil
    import tempfile

    from .runner import NOTEBOOK_DIR, execute_notebook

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


#: main before the shape space and the lazy imports (issue 17): the "old" of the command bench.
BASELINE = "d915a2f"
#: The commands timed, each with its repeats (the median is reported).
COMMANDS = ((("fit", "16_32", "--json"), 3), (("claims", "16_32", "--json"), 1))


def _source_at(commit: str) -> Path:
    """The package and its trial registry as they were at ``commit`` (``git archive``), in a
    temporary folder."""
    import tempfile

    root = Path(__file__).resolve().parents[1]
    folder = Path(tempfile.mkdtemp(prefix=f"paper_lib_{commit}_"))
    archive = subprocess.run(["git", "-C", str(root), "archive", commit, "paper_lib", "data"], capture_output=True,
                             check=True)
    subprocess.run(["tar", "-x", "-C", str(folder)], input=archive.stdout, check=True)
    return folder


def _whole_process(source: Path, args, repeat: int) -> float:
    """Median seconds of ``python -m paper_lib ARGS`` importing the package from ``source``."""
    env = {**os.environ, "PYTHONPATH": str(source)}
    env.pop("LOKY_MAX_CPU_COUNT", None)

    def once():
        subprocess.run([sys.executable, "-m", "paper_lib", *args], cwd=source, env=env, check=True,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    return _time(once, repeat, statistics.median)


def command_comparison():
    """Whole-process ``fit`` and ``claims`` of the walk, the code of :data:`BASELINE` against
    this one, side by side in one run: idle, then beside one busy process. (The new ``claims``
    judges protocol v1 and v2 on the same fits, v2 on a cost curve to k = 48 and on shape
    spaces of its own for claim 7 and the 30 fps diagnostic: more work than the old one.)"""
    import shutil

    old, new = _source_at(BASELINE), Path(__file__).resolve().parents[1]
    print(f"whole-process command line, {BASELINE} (old) against this checkout (new), {available_cores()} cores")
    print(f"  {'command':>22} {'':>4} {'idle':>7} {'1 busy':>7} {'busy/idle':>10}")
    try:
        for args, repeat in COMMANDS:
            times = {}
            for label, source in (("old", old), ("new", new)):
                times[label] = [_whole_process(source, args, repeat)]
            busy = subprocess.Popen([sys.executable, "-c", "while True: pass"])
            try:
                time.sleep(0.5)
                for label, source in (("old", old), ("new", new)):
                    times[label].append(_whole_process(source, args, repeat))
            finally:
                busy.kill()
                busy.wait()
            for label, (idle, loaded) in times.items():
                print(f"  {' '.join(args):>22} {label:>4} {idle:7.2f} {loaded:7.2f} {loaded / idle:10.2f}"
                      f"  (median of {repeat})")
            print(f"  {'':>22} new/old idle: {times['new'][0] / times['old'][0]:.2f}")
    finally:
        shutil.rmtree(old, ignore_errors=True)


def main(argv=None):
    import argparse

    parser = argparse.ArgumentParser(prog="python -m paper_lib.bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("part", nargs="?", choices=["model", "commands", "explorer"], default="model",
                        help="model: the sweep and fit times (default); commands: whole-process fit and claims, "
                             "old against new; explorer: the widget notebook's stress run")
    parser.add_argument("--runs", type=int, default=30, help="explorer runs (default 30)")
    parser.add_argument("--nbclient-wait", action="store_true",
                        help="explorer: use nbclient's own wait for replies, to show the stall")
    args = parser.parse_args(argv)
    if args.part == "explorer":
        explorer_stress(args.runs, reply_slice=None if args.nbclient_wait else REPLY_SLICE)
        return
    if args.part == "commands":
        command_comparison()
        return
    sweep_comparison()

    print("\nfull fit with defaults (k = 1..40 sweep, natural k), best of 3")
    print(f"{'trial':>8} {'frames':>7} {'seconds':>8}")
    for trial in ("16_32", "16_35"):
        m = load_trial(trial)
        print(f"{trial:>8} {m.n_frames:>7} {_time(lambda: MotionModel().fit(m), 3):8.2f}")

    walk = load_trial("16_32")
    print("\nfit against frames (sweep k = 1..40, then k = 10)")
    print(f"{'frames':>8} {'seconds':>8} {'us/frame':>9}")
    for target in (1_000, 10_000, 100_000):
        motions, total, fps = [], 0, 120.0
        while total < target:
            motions.append(replace(walk.resample(fps), frame_time=walk.frame_time))
            total += motions[-1].n_frames
            fps = 90.0 + (fps * 7.31) % 150.0  # a spread of rates, 90..240 fps
        seconds = _time(lambda: MotionModel(n_clusters=10, n_init=3).fit(motions))
        print(f"{total:>8} {seconds:8.2f} {1e6 * seconds / total:9.1f}")

    print("\nread_bvh of the walk (581 lines, forward kinematics), best of 5")
    from .data import fetch_trial, read_bvh

    path = fetch_trial("16_32")
    print(f"{_time(lambda: read_bvh(path), 5):8.3f} s")


if __name__ == "__main__":
    main()

"""Benchmark (``make bench``): fit times on the real trials and against the number of frames.

The sweep builds 1k, 10k and 100k frames from copies of the walk resampled to a spread of
frame rates and played back at the capture rate, i.e. the walk time-stretched by 0.75-2x
(each copy its own sequence); it fits with the defaults but a fixed k, so only the size
changes.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from .data import load_trial
from .model import MotionModel


def _time(fn, repeat=1):
    best = np.inf
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def main():
    print("full fit with defaults (k = 1..40 sweep, natural k), best of 3")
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


if __name__ == "__main__":
    main()

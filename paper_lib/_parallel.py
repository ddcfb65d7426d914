"""Independent tasks side by side, one per core, where it pays.

What runs in parallel is whole fits that share nothing: the claims' k-means seeds and the
verdict matrix's models x seeds (:func:`paper_lib.analysis.claims.judge_seeds`), and the
notebooks of ``make figures``. A single fit never does: a fit of a walk takes about as long as
starting one of joblib's worker processes (loky) and importing the package in it (``make
bench`` measures both), so a fit runs in the process that asks for it, single-threaded
(:mod:`paper_lib.method._threads`).

:func:`run_tasks` computes in the calling process too, beside ``n_jobs - 1`` workers, each
taking the next task as it finishes one: on two cores one worker is started instead of two,
the caller starts at once, and uneven tasks (a long run model beside a short walk) even out.
"""

from __future__ import annotations

import threading


def available_cores() -> int:
    """CPUs this process may use: joblib's count, which honours the affinity mask, cgroup
    quotas and ``LOKY_MAX_CPU_COUNT`` (set it to 1 to keep everything in one process)."""
    from joblib import cpu_count

    return cpu_count()


def run_tasks(function, tasks, n_jobs: int | None = None, progress=None) -> list:
    """``[function(*task) for task in tasks]`` on ``n_jobs`` cores (None: every available one;
    never more than there are tasks; 1: in this process only), this process one of them; the
    results in task order. ``function`` must be importable (a module's top-level function); an
    exception in any task is raised here. ``progress``, when given, is called with (tasks
    finished, tasks) as each one finishes."""
    tasks = list(tasks)
    jobs = min(n_jobs or available_cores(), len(tasks))
    lock, finished = threading.Lock(), 0

    def tick(_=None):
        nonlocal finished
        if progress is not None:
            with lock:
                finished += 1
                progress(finished, len(tasks))

    if jobs <= 1:
        results = []
        for task in tasks:
            results.append(function(*task))
            tick()
        return results
    from joblib.externals.loky import get_reusable_executor

    executor = get_reusable_executor(max_workers=jobs - 1)
    todo, futures = iter(range(len(tasks))), {}

    def take():
        with lock:
            return next(todo, None)

    def feed(_=None):
        """Give a worker the next task when it is free (called again as each one finishes)."""
        with lock:
            i = next(todo, None)
            if i is None:
                return
            futures[i] = executor.submit(function, *tasks[i])
        futures[i].add_done_callback(tick)
        futures[i].add_done_callback(feed)

    for _ in range(jobs - 1):
        feed()
    results = [None] * len(tasks)
    while (i := take()) is not None:
        results[i] = function(*tasks[i])
        tick()
    with lock:  # every task is taken: the workers' futures are all there
        mine = dict(futures)
    for i, future in mine.items():
        results[i] = future.result()
    return results


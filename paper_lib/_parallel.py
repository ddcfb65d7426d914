"""Independent tasks side by side, one worker process per core, where it pays.

What runs in parallel is whole fits that share nothing: the claims' k-means seeds and the
verdict matrix's models x seeds (:func:`paper_lib.analysis.claims.judge_seeds`), and the
notebooks of ``make figures``. A single fit never does: starting joblib's worker processes
(loky) and importing the package in them takes longer than a fit of a walk (``make bench``
measures both), so a fit runs in the process that asks for it, single-threaded
(:mod:`paper_lib.method._threads`).
"""

from __future__ import annotations


def available_cores() -> int:
    """CPUs this process may use: joblib's count, which honours the affinity mask, cgroup
    quotas and ``LOKY_MAX_CPU_COUNT`` (set it to 1 to keep everything in one process)."""
    from joblib import cpu_count

    return cpu_count()


def run_tasks(function, tasks, n_jobs: int | None = None) -> list:
    """``[function(*task) for task in tasks]``, in ``n_jobs`` worker processes (None: one per
    available core; never more than there are tasks; 1: in this process), in task order."""
    tasks = list(tasks)
    jobs = min(n_jobs or available_cores(), len(tasks))
    if jobs <= 1:
        return [function(*task) for task in tasks]
    from joblib import Parallel, delayed

    return Parallel(n_jobs=jobs)(delayed(function)(*task) for task in tasks)

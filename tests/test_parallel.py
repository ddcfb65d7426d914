"""Independent tasks side by side (paper_lib._parallel.run_tasks): results in task order, and a
progress callback told of each task as it finishes, in this process and with a worker."""
import operator

import pytest

from paper_lib._parallel import run_tasks


@pytest.mark.parametrize("n_jobs", [1, 2])
def test_results_come_in_task_order_and_progress_counts_every_task(n_jobs):
    seen = []
    tasks = [(i, 10) for i in range(7)]
    assert run_tasks(operator.mul, tasks, n_jobs, progress=lambda done, total: seen.append((done, total))) == \
        [i * 10 for i in range(7)]
    assert seen == [(i, 7) for i in range(1, 8)]

"""One BLAS thread for every fit, at the cost of a function call.

The fits are small matrix products, which OpenBLAS would share between threads: on two cores
beside a busy process, a thread then waits for its starved partner at every product. So every
fit runs single-threaded and parallelism goes across independent fits instead (the claims'
seeds, the verdict matrix). ``threadpoolctl.threadpool_limits`` finds the loaded BLAS libraries
anew on each call (about 3 ms); the controller here finds them once per process, when first
asked, and each limit after that costs microseconds.
"""

from __future__ import annotations

import functools


@functools.lru_cache(maxsize=None)
def _controller():
    from threadpoolctl import ThreadpoolController

    return ThreadpoolController()


def one_thread():
    """A context in which the BLAS libraries loaded at the first call use one thread."""
    return _controller().limit(limits=1, user_api="blas")

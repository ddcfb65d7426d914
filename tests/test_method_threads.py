"""Every fit on one BLAS thread (paper_lib.method._threads), and back afterwards."""
from threadpoolctl import threadpool_info

from paper_lib.method._threads import one_thread


def _blas_threads():
    return {i["filepath"]: i["num_threads"] for i in threadpool_info() if i["user_api"] == "blas"}


def test_one_thread_inside_and_as_before_after():
    before = _blas_threads()
    with one_thread():
        assert set(_blas_threads().values()) == {1}
    assert _blas_threads() == before

"""make bench's old side: the compiled kernels an old tree gets (paper_lib.bench._kernels_for)."""
import pytest

from paper_lib import bench
from paper_lib.errors import PaperLibError


def test_an_old_tree_with_the_same_kernel_sources_gets_this_checkouts_builds(tmp_path):
    here, old = tmp_path / "here", tmp_path / "old"
    here.mkdir(), old.mkdir()
    for folder in (here, old):
        (folder / "_k.c").write_text("int k;")
    (here / "_k.cpython-311-x86_64-linux-gnu.so").write_bytes(b"built")
    bench._kernels_for(old, here, "abc1234")
    assert (old / "_k.cpython-311-x86_64-linux-gnu.so").read_bytes() == b"built"


def test_an_old_tree_whose_kernels_differ_is_named_and_one_without_kernels_is_left(tmp_path):
    here, old, older = tmp_path / "here", tmp_path / "old", tmp_path / "older"
    for folder in (here, old, older):
        folder.mkdir()
    (here / "_k.c").write_text("int k;")
    (old / "_k.c").write_text("int k = 1;")
    with pytest.raises(PaperLibError, match=r"kernels of abc1234 \(_k.c\) differ"):
        bench._kernels_for(old, here, "abc1234")
    bench._kernels_for(older, here, "fc9bb85")
    assert list(older.iterdir()) == []

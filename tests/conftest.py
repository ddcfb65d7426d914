import os
from pathlib import Path

import pytest

SHARED_MIRROR = Path(__file__).resolve().parents[2] / "shared" / "mocap" / "cmu"


def pytest_configure(config):
    # Tests read real data from the mirror beside the checkout when the caller set none.
    if "PAPER_LIB_DATA_MIRROR" not in os.environ and SHARED_MIRROR.is_dir():
        os.environ["PAPER_LIB_DATA_MIRROR"] = str(SHARED_MIRROR)


@pytest.fixture
def write(tmp_path):
    """Write text to a file in tmp_path and return its path."""
    def _write(text, name="t.bvh"):
        p = tmp_path / name
        p.write_text(text)
        return p
    return _write

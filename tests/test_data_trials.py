"""Step 1: the checksummed registry of CMU trials (cache, mirror, upstream)."""
import shutil

import pytest

import paper_lib as pl
from paper_lib.data import trials as data
from paper_lib import errors as E


@pytest.fixture
def mirror_copy(tmp_path, monkeypatch):
    """An empty cache and a writable copy of the real mirror."""
    real = pl.fetch_trial("16_35")
    mirror = tmp_path / "mirror"
    (mirror / "16").mkdir(parents=True)
    shutil.copy(real, mirror / "16" / "16_35.bvh")
    monkeypatch.setenv("PAPER_LIB_DATA_CACHE", str(tmp_path / "cache"))
    monkeypatch.setenv("PAPER_LIB_DATA_MIRROR", str(mirror))
    return mirror


def test_mirror_copy_is_verified_and_cached(mirror_copy, tmp_path):
    path = pl.fetch_trial("16_35")
    assert path == tmp_path / "cache" / "16_35.bvh"
    assert data.sha256(path) == pl.registry()["16_35"].sha256
    assert [p.name for p in (tmp_path / "cache").iterdir()] == ["16_35.bvh"]  # no temp files left


def test_corrupted_mirror_file_is_rejected_and_not_cached(mirror_copy, tmp_path):
    bad = mirror_copy / "16" / "16_35.bvh"
    raw = bytearray(bad.read_bytes())
    raw[5000] ^= 1
    bad.write_bytes(bytes(raw))
    with pytest.raises(E.ChecksumError) as info:
        pl.fetch_trial("16_35")
    message = str(info.value)
    assert str(bad) in message and pl.registry()["16_35"].sha256 in message and data.sha256(bad) in message
    assert not (tmp_path / "cache" / "16_35.bvh").exists()


def test_corrupted_cache_is_replaced(mirror_copy, tmp_path):
    cached = pl.fetch_trial("16_35")
    cached.write_text("garbage")
    with pytest.warns(UserWarning, match="checksum mismatch"):
        again = pl.fetch_trial("16_35")
    assert data.sha256(again) == pl.registry()["16_35"].sha256


def test_offline_without_mirror_says_what_to_do(tmp_path, monkeypatch):
    monkeypatch.setenv("PAPER_LIB_DATA_CACHE", str(tmp_path / "cache"))
    monkeypatch.delenv("PAPER_LIB_DATA_MIRROR", raising=False)
    trial = pl.registry()["16_35"]
    # Port 9 on loopback refuses the connection at once, as an offline machine would.
    unreachable = data.Trial(**{**trial.__dict__, "url": "http://127.0.0.1:9/16_35.bvh"})
    monkeypatch.setattr(data, "get_trial", lambda _id: unreachable)
    with pytest.raises(E.DataUnavailableError, match="PAPER_LIB_DATA_MIRROR is not set") as info:
        pl.fetch_trial("16_35")
    assert "download" in str(info.value) and trial.sha256 in str(info.value)
    assert not any((tmp_path / "cache").glob("*16_35*"))


def test_unknown_trial():
    with pytest.raises(E.UnknownTrialError, match="unknown trial '99_99'.*16_32"):
        pl.fetch_trial("99_99")

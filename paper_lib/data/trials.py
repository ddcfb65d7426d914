"""The trial registry and checksummed access to the CMU motion-capture files.

The registry ``data/trials.tsv`` lists every trial the project uses with its upstream URL
(pinned to a commit), sha256, size, frame count and frame time. The files are never
committed; :func:`fetch_trial` finds a verified copy in this order:

1. the local cache (``data/cache/`` in the checkout, or ``$PAPER_LIB_DATA_CACHE``);
2. the mirror directory ``$PAPER_LIB_DATA_MIRROR`` (CI points it at ``../shared/mocap/cmu``),
   copied into the cache;
3. the upstream URL, downloaded with pooch into the cache.

The sha256 is checked every time. A corrupted cached copy is deleted and fetched again; a
corrupted mirror file or download raises :class:`ChecksumError` and leaves nothing behind.
"""

from __future__ import annotations

import csv
import hashlib
import os
import shutil
import warnings
from dataclasses import dataclass
from pathlib import Path

from .._atomic import atomic_path
from .bvh import Motion, read_bvh
from ..errors import ChecksumError, DataUnavailableError, UnknownTrialError

ROOT = Path(__file__).resolve().parents[2]
REGISTRY = ROOT / "data" / "trials.tsv"
CACHE_ENV = "PAPER_LIB_DATA_CACHE"
MIRROR_ENV = "PAPER_LIB_DATA_MIRROR"


@dataclass(frozen=True)
class Trial:
    """One row of data/trials.tsv. ``frames`` counts every motion line, T-pose included."""

    trial: str
    description: str
    url: str
    sha256: str
    bytes: int
    frames: int
    frame_time: float
    capture_fps: float
    mirror_path: str

    @property
    def filename(self) -> str:
        return f"{self.trial}.bvh"

    @property
    def kind(self) -> str:
        """"run" for a trial described as a run or jog, else "walk" (whose paper k applies)."""
        return "run" if "run" in self.description else "walk"


def registry() -> dict[str, Trial]:
    """All trials of data/trials.tsv, by trial id."""
    with open(REGISTRY, newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    return {
        r["trial"]: Trial(
            trial=r["trial"], description=r["description"], url=r["url"], sha256=r["sha256"].lower(),
            bytes=int(r["bytes"]), frames=int(r["frames"]), frame_time=float(r["frame_time"]),
            capture_fps=float(r["capture_fps"]), mirror_path=r["mirror_path"],
        )
        for r in rows
    }


def get_trial(trial_id: str) -> Trial:
    trials = registry()
    if trial_id not in trials:
        raise UnknownTrialError(
            f"unknown trial '{trial_id}'; data/trials.tsv lists {', '.join(sorted(trials))}"
            " (add a row there to use another CMU trial)"
        )
    return trials[trial_id]


def cache_dir() -> Path:
    return Path(os.environ.get(CACHE_ENV) or ROOT / "data" / "cache")


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _checksum_error(path: Path, trial: Trial, actual: str) -> ChecksumError:
    return ChecksumError(
        f"checksum mismatch for {path}: expected sha256 {trial.sha256} (data/trials.tsv, trial "
        f"{trial.trial}), got {actual}"
    )


def fetch_trial(trial_id: str, *, progressbar: bool = False) -> Path:
    """Path of a verified local copy of a registered trial's BVH file (see module docstring)."""
    trial = get_trial(trial_id)
    cache = cache_dir()
    target = cache / trial.filename
    if target.exists():
        actual = sha256(target)
        if actual == trial.sha256:
            return target
        target.unlink()
        warnings.warn(f"{_checksum_error(target, trial, actual)}; deleted it and fetching again", stacklevel=2)

    mirror = os.environ.get(MIRROR_ENV)
    if mirror:
        source = Path(mirror) / trial.mirror_path
        if source.exists():
            actual = sha256(source)
            if actual != trial.sha256:
                raise _checksum_error(source, trial, actual)
            cache.mkdir(parents=True, exist_ok=True)
            with atomic_path(target) as tmp:
                shutil.copyfile(source, tmp)
            return target

    import pooch  # only to download

    cache.mkdir(parents=True, exist_ok=True)
    try:
        # pooch downloads to a temporary file and only moves it into place once the hash matches.
        return Path(pooch.retrieve(trial.url, known_hash=f"sha256:{trial.sha256}", fname=trial.filename,
                                   path=cache, progressbar=progressbar))
    except ValueError as exc:
        if "hash" in str(exc).lower():
            raise ChecksumError(f"checksum mismatch for the download of {trial.url}: {exc}") from None
        raise
    except Exception as exc:  # requests' connection/HTTP errors: no network, moved file, ...
        where = f"{MIRROR_ENV}={mirror} has no {trial.mirror_path}" if mirror else f"{MIRROR_ENV} is not set"
        raise DataUnavailableError(
            f"cannot get trial {trial.trial}: it is not in the cache ({cache}), {where}, and downloading "
            f"{trial.url} failed ({type(exc).__name__}). Either set {MIRROR_ENV} to a directory holding "
            f"{trial.mirror_path}, or download that URL to {target} (sha256 {trial.sha256})."
        ) from None


def load_trial(trial_id: str, **read_options) -> Motion:
    """Read a registered trial (verified by :func:`fetch_trial`) with :func:`read_bvh`."""
    return read_bvh(fetch_trial(trial_id), **read_options)


def motions_of(items) -> list[Motion]:
    """Trial ids (of the registry) or BVH paths to motions. An item that is neither a registered
    trial nor an existing file is an error naming the registered trials."""
    trials = registry()
    for x in items:
        if x not in trials and not Path(x).is_file():
            raise UnknownTrialError(f"{x} is not a registered trial (data/trials.tsv lists "
                                    f"{', '.join(sorted(trials))}) nor a BVH file")
    return [load_trial(x) if x in trials else read_bvh(x) for x in items]


def kind_of(items) -> str | None:
    """"run" or "walk" when every item is a registered trial of that kind; None (unknown)
    otherwise: a BVH path carries no description, and a mix has no one kind."""
    trials = registry()
    kinds = {trials[x].kind if x in trials else None for x in items}
    return kinds.pop() if len(kinds) == 1 else None

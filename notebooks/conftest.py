"""Notebooks that need an optional extra that is not installed are not collected by nbval."""
from pathlib import Path

from paper_lib.cli import missing_requirements


def pytest_ignore_collect(collection_path: Path, config):
    if collection_path.suffix == ".ipynb" and missing_requirements(collection_path):
        return True
    return None

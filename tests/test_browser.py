"""The explorer notebook in JupyterLab in headless Chromium, as a student opens it (tests/browser.py).
Skipped, with the reason, where there is no Chromium or no Playwright; .ci/run installs Chromium."""
import pytest

import browser

pytestmark = pytest.mark.long  # JupyterLab started, the notebook run in Chromium


def test_explorer_runs_in_jupyterlab_and_follows_the_k_slider(tmp_path):
    why = browser.missing()
    if why:
        pytest.skip(why)
    seen = browser.explore_in_jupyterlab(tmp_path / "explorer.png")
    assert "k = 9:" in seen["before"] and "k = 30:" in seen["after"], seen
    assert seen["before"] != seen["after"] and "cycle of 20 clusters" in seen["after"]
    assert seen["errors"] == 0
    assert seen["panel_std"] > 5.0  # the 3D panel's canvas is drawn, not blank
    assert seen["screenshot"].stat().st_size > 10_000

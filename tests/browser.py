"""The explorer notebook as people use it: JupyterLab in a real (headless) Chromium.

``explore_in_jupyterlab(screenshot)`` starts JupyterLab on 127.0.0.1 (a free port, a token, its
own configuration, runtime and settings folders, no browser of its own), opens a copy of
``notebooks/13_explorer.ipynb`` in Debian's Chromium driven by Playwright, runs all cells,
moves the k slider, and returns what it saw; every wait is bounded, and the server is stopped
whatever happens. ``python tests/browser.py figures/screenshot_explorer.png`` makes the README's
screenshot the same way.
"""
from __future__ import annotations

import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "notebooks" / "13_explorer.ipynb"
SUMMARY = ".paper-lib-explorer-summary"  # paper_lib.present.explorer.SUMMARY_CLASS
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def chromium() -> str | None:
    return shutil.which("chromium") or shutil.which("chromium-browser")


def missing() -> str | None:
    """Why the browser test cannot run here (None when it can)."""
    if chromium() is None:
        return "no Chromium (Debian: apt-get install chromium chromium-driver)"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "playwright is not installed (pip install -c constraints.txt -e '.[dev]')"
    return None


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _wait_until_up(url: str, server: subprocess.Popen, timeout: float):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if server.poll() is not None:
            raise RuntimeError(f"JupyterLab exited with status {server.returncode}")
        try:
            with urllib.request.urlopen(url, timeout=2) as reply:
                if reply.status == 200:
                    return
        except OSError:
            time.sleep(0.3)
    raise TimeoutError(f"JupyterLab did not answer {url} within {timeout:.0f} s")


def explore_in_jupyterlab(screenshot: Path, timeout: float = 120.0) -> dict:
    """Run the explorer in JupyterLab and Chromium; returns the summary text before and after
    moving k, the number of error outputs, and the screenshot's path."""
    from playwright.sync_api import sync_playwright

    work = Path(tempfile.mkdtemp(prefix="paper_lib_lab_"))
    root = work / "notebooks"
    root.mkdir()
    shutil.copy(NOTEBOOK, root / NOTEBOOK.name)  # JupyterLab saves what it runs: not the committed file
    env = {**os.environ, "JUPYTER_CONFIG_DIR": str(work / "config"), "JUPYTER_RUNTIME_DIR": str(work / "runtime"),
           "JUPYTERLAB_SETTINGS_DIR": str(work / "settings"), "JUPYTERLAB_WORKSPACES_DIR": str(work / "workspaces"),
           "JUPYTER_PLATFORM_DIRS": "1"}
    # No "Would you like to get notified about official Jupyter news?" toast over the page.
    news = work / "settings" / "@jupyterlab" / "apputils-extension"
    news.mkdir(parents=True)
    (news / "notification.jupyterlab-settings").write_text('{"fetchNews": "false", "checkForUpdates": false}')
    port, token = _free_port(), os.urandom(16).hex()
    command = [sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ip=127.0.0.1", f"--port={port}",
               f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}", "--ServerApp.port_retries=0"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        command.append("--allow-root")  # CI runs as root, where JupyterLab refuses to start without it
    log = open(work / "jupyterlab.log", "w")
    server = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    base = f"http://127.0.0.1:{port}"
    try:
        _wait_until_up(f"{base}/api/status?token={token}", server, 60)
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=chromium(), args=CHROMIUM_ARGS, timeout=60_000)
            try:
                page = browser.new_page(viewport={"width": 1400, "height": 1150})
                page.set_default_timeout(timeout * 1000)
                page.goto(f"{base}/lab/tree/{NOTEBOOK.name}?token={token}")
                page.locator(".jp-NotebookPanel .jp-Cell").first.wait_for()
                # the kernel is up and idle (status bar), so the menu's command has a kernel to run on
                page.get_by_text(re.compile(r"Python 3 \(ipykernel\) \| Idle")).first.wait_for()
                page.get_by_role("menuitem", name="Run", exact=True).click()
                page.get_by_role("menuitem", name=re.compile(r"^Run All Cells")).click()
                summary = page.locator(SUMMARY).first
                summary.wait_for()
                page.locator(".jp-Notebook-ExecutionIndicator[data-status='idle']").first.wait_for()
                before = summary.inner_text()
                k = page.locator(".widget-hslider").filter(has=page.locator("label", has_text=re.compile(r"^k$")))
                readout = k.locator(".widget-readout")
                readout.click()
                page.keyboard.press("Control+A")
                page.keyboard.type("30")
                page.keyboard.press("Enter")
                page.wait_for_function(
                    "([sel, old]) => { const e = document.querySelector(sel); return e && e.innerText !== old; }",
                    arg=[SUMMARY, before])
                page.locator(".jp-Notebook-ExecutionIndicator[data-status='idle']").first.wait_for()
                after = summary.inner_text()
                errors = page.locator(".jp-OutputArea-output[data-mime-type='application/vnd.jupyter.stderr']").count()
                page.locator(SUMMARY).first.scroll_into_view_if_needed()
                screenshot.parent.mkdir(parents=True, exist_ok=True)
                page.screenshot(path=str(screenshot))
            finally:
                browser.close()
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(server.pid, signal.SIGKILL)
            server.wait()
        log.close()
        shutil.rmtree(work, ignore_errors=True)
    return {"before": before, "after": after, "errors": errors, "screenshot": screenshot}


if __name__ == "__main__":
    why = missing()
    if why:
        sys.exit(f"cannot run the browser: {why}")
    seen = explore_in_jupyterlab(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "figures" / "screenshot_explorer.png")
    print(seen)

"""The explorer notebook and the website as people use them, in a real (headless) Chromium.

``explore_in_jupyterlab(screenshot)`` starts JupyterLab on 127.0.0.1 (a free port, a token, its
own configuration, runtime and settings folders, no browser of its own), opens a copy of
``notebooks/13_explorer.ipynb`` in Debian's Chromium driven by Playwright, runs all cells,
moves the k slider, and returns what it saw; every wait is bounded, and the server is stopped
whatever happens. ``python tests/browser.py figures/screenshot_explorer.png`` makes the README's
screenshot the same way.

``visit_site(folder, screenshots)`` serves a built site (``make site``) on 127.0.0.1 and opens
every page: what the console said, which requests failed or left the machine, which images did
not load, and how much each 3D viewer's canvas varies (0 for a blank one).
``python tests/browser.py --site build/site`` makes the README's two screenshots of it.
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
import threading
import urllib.request
from functools import partial
from html.parser import HTMLParser
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from urllib.parse import unquote, urlsplit

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOK = ROOT / "notebooks" / "13_explorer.ipynb"
SUMMARY = ".paper-lib-explorer-summary"  # paper_lib.present.explorer.SUMMARY_CLASS
CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync"]
# WebGL in headless Chromium without a GPU: SwiftShader through ANGLE (no --disable-gpu).
WEBGL_ARGS = [a for a in CHROMIUM_ARGS if a != "--disable-gpu"] + ["--enable-unsafe-swiftshader", "--use-angle=swiftshader"]
PANEL = ".paper-lib-explorer-3d"  # paper_lib.present.explorer.PANEL_CLASS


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
            browser = pw.chromium.launch(executable_path=chromium(), args=WEBGL_ARGS, timeout=60_000)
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
                page.get_by_role("button", name="3D panel").click()
                canvas = page.frame_locator(f"{PANEL} iframe").locator("canvas").first
                canvas.wait_for()
                page.wait_for_timeout(1500)  # vtk.js draws after its first frame
                panel_std = float(_pixels(canvas.screenshot()).std())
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
    return {"before": before, "after": after, "errors": errors, "screenshot": screenshot, "panel_std": panel_std}


SCREENSHOTS = {"landing": "screenshot_site.png", "viewer": "screenshot_viewer.png"}


class _Quiet(SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def _serve(folder: Path):
    server = ThreadingHTTPServer(("127.0.0.1", 0), partial(_Quiet, directory=str(folder)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    return server


def visit_site(folder: Path, screenshots: Path, timeout: float = 60.0) -> dict:
    """Every page of a built site in Chromium. Returns per page its console errors, failed
    requests, requests to any other host, unloaded images, the lines of its text that are a
    Markdown table left unrendered (:func:`raw_table_lines`), its output boxes wider than their
    box (:data:`WIDE_OUTPUTS`) and any widget shown as its text (:data:`WIDGET_REPR`); on the
    landing page, where its first figure is and its tables wider than their column at a
    desktop's width and at a phone's (:data:`WIDE_TABLES`); per 3D
    viewer the standard deviation of its canvas's pixels; and where the two screenshots went."""
    from playwright.sync_api import sync_playwright

    pages = sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*.html") if not p.match("viewers/*"))
    viewers = sorted(p.relative_to(folder).as_posix() for p in folder.glob("viewers/*.html"))
    server = _serve(folder)
    base = f"http://127.0.0.1:{server.server_address[1]}/"
    seen = {"pages": {}, "viewers": {}}
    screenshots.mkdir(parents=True, exist_ok=True)
    got = {}  # what the page being visited did; the handlers write into it
    try:
        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=chromium(), args=WEBGL_ARGS, timeout=60_000)
            try:
                # One tab for every page, as a reader clicks through: a new tab per page costs
                # more than loading the page.
                page = browser.new_page(viewport=DESKTOP)
                page.set_default_timeout(timeout * 1000)
                page.on("console", lambda m: got["console"].append(m.text) if m.type == "error" else None)
                page.on("pageerror", lambda e: got["console"].append(str(e)))
                # A request the next page's navigation cancels (net::ERR_ABORTED) is not a failure
                # of either page; a missing file shows as a 404 response.
                page.on("requestfailed", lambda r: None if "ERR_ABORTED" in (r.failure or "") else got["failed"].append(r.url))
                page.on("response", lambda r: got["failed"].append(f"{r.status} {r.url}") if r.status >= 400 else None)
                page.on("request", lambda r: None if r.url.startswith((base, "data:", "blob:", "about:"))
                        else got["outside"].append(r.url))
                for name in pages + viewers:
                    got = seen["pages"].setdefault(name, {"console": [], "failed": [], "outside": [], "images": [],
                                                          "raw tables": [], "wide outputs": [], "widget text": []})
                    page.goto(base + name, wait_until="load")
                    if name in viewers:
                        canvas = page.locator("canvas").first
                        canvas.wait_for()
                        page.wait_for_timeout(1500)  # vtk.js draws after its first frame
                        shot = canvas.screenshot()
                        seen["viewers"][name] = float(_pixels(shot).std())
                        if name.endswith("patches_walk.html"):
                            page.screenshot(path=str(screenshots / SCREENSHOTS["viewer"]))
                    else:
                        text = page.inner_text("body")
                        got["raw tables"] = raw_table_lines(text)
                        got["widget text"] = WIDGET_REPR.findall(text)
                        got["wide outputs"] = page.eval_on_selector_all("div.cell_output", WIDE_OUTPUTS)
                        if not name.startswith(LONG_PAGES):
                            height = page.evaluate("document.documentElement.scrollHeight")
                            got["tall"] = [height] if height > TALLEST else []
                        got["images"] = page.eval_on_selector_all(
                            "img", "imgs => imgs.filter(i => !(i.complete && i.naturalWidth > 0)).map(i => i.src)")
                        if name == "index.html":
                            got["late figure"] = late_figure(page)
                            got["wide tables"] = page.eval_on_selector_all("table", WIDE_TABLES)
                            page.screenshot(path=str(screenshots / SCREENSHOTS["landing"]))
                            page.set_viewport_size(PHONE)
                            got["wide tables on a phone"] = page.eval_on_selector_all("table", WIDE_TABLES)
                            page.set_viewport_size(DESKTOP)
            finally:
                browser.close()
    finally:
        server.shutdown()
        server.server_close()
    seen["screenshots"] = {k: screenshots / v for k, v in SCREENSHOTS.items()}
    return seen


def _pixels(png: bytes):
    import imageio.v3 as iio

    return iio.imread(png)[..., :3].astype(float)


class _Links(HTMLParser):
    def __init__(self):
        super().__init__()
        self.links, self.ids = [], set()

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if attrs.get("id"):
            self.ids.add(attrs["id"])
        for key in ("href", "src"):
            if tag in ("a", "img", "link", "script", "iframe") and attrs.get(key):
                self.links.append(attrs[key])


#: A widget's text repr, which a page shows when the widget itself cannot be drawn.
WIDGET_REPR = re.compile(r"\b(?:VBox|HBox|Box|Dropdown|IntSlider|FloatSlider|Output|Button)\((?:children|description|value)=")
#: The output boxes of a notebook page whose content is wider than the box (a printed line or a
#: table running past its edge): their width, and the content's, in CSS pixels.
WIDE_OUTPUTS = "boxes => boxes.filter(b => b.scrollWidth > b.clientWidth + 1).map(b => [b.clientWidth, b.scrollWidth])"

#: No page is taller than this (CSS pixels at the desktop's width) but the reference pages that
#: list everything (the API, the index): a notebook or a docs page that long is split.
TALLEST, LONG_PAGES = 30_000, ("_api/", "genindex", "py-modindex")

#: The widths a reader sees the site at: a desktop window, and a phone.
DESKTOP, PHONE = {"width": 1300, "height": 900}, {"width": 390, "height": 844}
#: The tables wider than the column they stand in (their page's article): [(table, column)].
WIDE_TABLES = ("tables => tables.map(t => [Math.round(t.getBoundingClientRect().width), "
               "(t.closest('article') || document.body).clientWidth]).filter(([t, c]) => t > c + 1)")

#: The landing page's first figure: within this many CSS pixels of the top at the test's width,
#: with fewer than this many words before it.
FIGURE_TOP, WORDS_BEFORE_FIGURE = 1500, 300
_FIRST_FIGURE = """() => {
  const main = document.querySelector("article") || document.body;
  const img = main.querySelector("img");
  if (!img) return null;
  const before = document.createRange();
  before.setStart(main, 0);
  before.setEndBefore(img);
  const words = before.toString().split(/\\s+/).filter(w => w).length;
  return [Math.round(img.getBoundingClientRect().top + window.scrollY), words];
}"""


def late_figure(page) -> list:
    """[(top, words before it)] when a page's first figure is lower than :data:`FIGURE_TOP` or
    has :data:`WORDS_BEFORE_FIGURE` words or more before it (or [("no figure", 0)]); else []."""
    found = page.evaluate(_FIRST_FIGURE)
    if found is None:
        return [("no figure", 0)]
    top, words = found
    return [] if top <= FIGURE_TOP and words < WORDS_BEFORE_FIGURE else [(top, words)]


#: A line a reader sees as Markdown table source: "| a | b |" or its rule "|---|---|".
RAW_TABLE = re.compile(r"^\s*\|.*\|\s*$")


def raw_table_lines(text: str) -> list[str]:
    """The lines of a page's visible text that are a Markdown table's source: a table the site
    failed to render (a code block that shows one on purpose would be caught too: there is none)."""
    return [line.strip() for line in text.splitlines() if RAW_TABLE.match(line)]


def raw_tables(folder: Path) -> list[str]:
    """'page: line' for every raw Markdown table line in the text of a built site's pages (the
    HTML without its tags, outside ``<pre>``), without a browser."""
    import html as _html

    found = []
    for page in sorted(folder.rglob("*.html")):
        if page.match("viewers/*") or page.match("_static/*"):
            continue
        body = re.sub(r"<pre\b.*?</pre>", "", page.read_text(errors="replace"), flags=re.S)
        body = re.sub(r"<(script|style)\b.*?</\1>", "", body, flags=re.S)
        text = _html.unescape(re.sub(r"<[^>]+>", "", body))
        found += [f"{page.relative_to(folder)}: {line}" for line in raw_table_lines(text)]
    return found


def broken_links(folder: Path) -> list[str]:
    """Every link of the site's pages to a file of the site that does not exist, or to an
    anchor its page does not have: 'page: link'."""
    parsed = {}

    def parse(path):
        if path not in parsed:
            p = _Links()
            p.feed(path.read_text(errors="replace"))
            parsed[path] = p
        return parsed[path]

    broken = []
    for page in sorted(folder.rglob("*.html")):
        if page.match("viewers/*"):
            continue
        for link in parse(page).links:
            target = urlsplit(link)
            if target.scheme or target.netloc or link.startswith(("mailto:", "data:", "javascript:")):
                continue
            path = (page.parent / unquote(target.path)).resolve() if target.path else page
            if path.is_dir():
                path = path / "index.html"
            if not path.exists() or (target.fragment and path.suffix == ".html"
                                     and target.fragment not in parse(path).ids):
                broken.append(f"{page.relative_to(folder)}: {link}")
    return broken


if __name__ == "__main__":
    why = missing()
    if why:
        sys.exit(f"cannot run the browser: {why}")
    if sys.argv[1:2] == ["--site"]:
        site = visit_site(Path(sys.argv[2]) if len(sys.argv) > 2 else ROOT / "build" / "site", ROOT / "figures")
        print(site["screenshots"], site["viewers"])
    else:
        seen = explore_in_jupyterlab(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "figures" / "screenshot_explorer.png")
        print(seen)

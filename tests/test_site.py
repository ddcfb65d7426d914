"""``make site``: the website built from the committed notebooks, the README, the docstrings and
the parser, opened page by page in headless Chromium (tests/browser.py). The browser part is
skipped, with the reason, where there is no Chromium or no Playwright; .ci/run installs Chromium."""
import html
import json
import re
import tomllib
from pathlib import Path

import pytest

import browser
from paper_lib import site
from paper_lib.errors import PaperLibError

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.long  # the site is built, then every page opened in Chromium


def text(page: Path) -> str:
    """A page's text, tags and syntax highlighting removed."""
    return html.unescape(re.sub(r"<[^>]+>", "", page.read_text()))


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    out = tmp_path_factory.mktemp("site") / "site"
    index = site.build(out)
    return out, index


def test_the_site_builds_from_the_committed_files_without_executing_them(built):
    out, index = built
    assert index == out / "index.html"
    pages = sorted(name.removesuffix(".ipynb") for path in (ROOT / "notebooks").glob("*.ipynb")
                   for name, _ in site.site_pages(json.loads(path.read_text()), path.name))
    assert sorted(p.stem for p in (out / "notebooks").glob("*.html")) == pages  # every notebook, 08 in parts
    assert len(pages) > len(list((ROOT / "notebooks").glob("*.ipynb")))
    # the committed outputs, as they are: a printed line of notebook 05
    printed = [o["text"] for c in json.loads((ROOT / "notebooks" / "05_trajectory_3d.ipynb").read_text())["cells"]
               if c["cell_type"] == "code" for o in c["outputs"] if o.get("name") == "stdout"]
    line = "".join(printed[0]).splitlines()[0]
    assert line and line in text(out / "notebooks" / "05_trajectory_3d.html")
    assert "What the replication found" in text(index) and "reproduces" in text(index)  # the README's conclusion block
    for page in ("results", "protocol", "gallery", "using", "performance", "same-results"):
        assert (out / "docs" / f"{page}.html").exists(), page  # the docs pages, in the site
    api = text(out / "_api" / "paper_lib.method.model.html")
    assert "MotionModel" in api and "variance_kept" in api          # from the docstrings
    cli = text(out / "cli.html")
    assert "--no-viewers" in cli and "synthesize" in cli             # from the parser
    cite = text(out / "cite.html")
    assert "@software{paper_lib" in cite and "Bowden, Richard" in cite  # from CITATION.cff
    assert sorted(p.name for p in (out / "viewers").glob("*.html")) == sorted(site.VIEWERS)


def test_no_page_links_to_a_missing_file_or_anchor(built):
    out, _ = built
    assert browser.broken_links(out) == []


def test_every_table_is_rendered(built):
    out, _ = built
    assert browser.raw_tables(out) == []
    conclusion = (out / "index.html").read_text()
    assert conclusion.count("<table") >= 1 and "<th" in conclusion  # the conclusion's table, as HTML


def test_a_raw_table_is_found_and_a_rendered_one_is_not(tmp_path):
    (tmp_path / "raw.html").write_text("<p>| claim | verdict |\n|---|---|\n| 1a | holds |</p>")
    (tmp_path / "ok.html").write_text("<table><tr><th>claim</th><th>verdict</th></tr><tr><td>1a</td></tr></table>"
                                      "<pre>| shown | on purpose |</pre><p>a | b, no table</p>")
    assert browser.raw_tables(tmp_path) == ["raw.html: | claim | verdict |", "raw.html: |---|---|",
                                            "raw.html: | 1a | holds |"]
    assert browser.raw_table_lines("| a | b |\nplain | text\n  |---|  ") == ["| a | b |", "|---|"]


def test_broken_links_are_found(tmp_path):
    (tmp_path / "a.html").write_text('<p id="here"></p><a href="b.html">b</a><a href="a.html#here">ok</a>'
                                     '<a href="#nowhere">x</a><img src="missing.png">')
    assert browser.broken_links(tmp_path) == ["a.html: b.html", "a.html: #nowhere", "a.html: missing.png"]


def test_every_page_loads_in_chromium_with_nothing_broken_and_the_3d_drawn(built, tmp_path):
    why = browser.missing()
    if why:
        pytest.skip(why)
    out, _ = built
    seen = browser.visit_site(out, tmp_path)
    assert len(seen["pages"]) > 20
    trouble = {name: got for name, got in seen["pages"].items() if any(got.values())}
    assert trouble == {}
    # a blank canvas has no variance; the exported scenes have tens of levels of it
    assert set(seen["viewers"]) == {f"viewers/{v}" for v in site.VIEWERS}
    assert min(seen["viewers"].values()) > 5.0, seen["viewers"]
    assert all(p.stat().st_size > 20_000 for p in seen["screenshots"].values())


def test_a_blank_canvas_has_no_variance():
    import numpy as np
    import imageio.v3 as iio

    assert browser._pixels(iio.imwrite("<bytes>", np.full((8, 8, 3), 255, np.uint8), extension=".png")).std() == 0


def test_a_missing_source_file_is_named(tmp_path, monkeypatch):
    monkeypatch.setattr(site, "COPIED", site.COPIED + ("no_such_file.md",))
    with pytest.raises(PaperLibError, match="no_such_file.md: the site reads this file"):
        site.build(tmp_path / "site", viewers=False)
    assert not (tmp_path / "site").exists()


def test_binder_files_agree_with_the_environment_and_ci():
    apt = (ROOT / "apt.txt").read_text().split()
    ci = (ROOT / ".ci" / "run").read_text()
    assert apt and all(pkg in ci for pkg in apt)            # the EGL libraries CI installs
    post = (ROOT / "postBuild").read_text()
    assert re.search(r"pip install .*--no-deps -e \.", post)  # the editable install, packages from environment.yml
    env_pins = set(re.findall(r"^\s+- ([A-Za-z0-9_.-]+==[^\s#]+)", (ROOT / "environment.yml").read_text(), re.M))
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert env_pins == set(project["dependencies"] + project["optional-dependencies"]["dev"])


def test_a_notebook_page_offers_its_file_keeps_collapsed_cells_collapsed_and_pictures_its_widget():
    nb = {"cells": [
        {"cell_type": "markdown", "metadata": {}, "source": "# Title"},
        {"cell_type": "code", "metadata": {"jupyter": {"source_hidden": True, "outputs_hidden": True}}, "outputs": [],
         "source": "answer = 42"},
        {"cell_type": "code", "metadata": {"jupyter": {"outputs_hidden": True}}, "outputs": [], "source": "x"},
        {"cell_type": "code", "metadata": {"paper_lib": {"site_picture": "figures/shot.png"}}, "source": "w",
         "outputs": [{"output_type": "execute_result", "data": {"text/plain": "VBox(children=(...))"}}]},
    ]}
    page = site.for_the_site(nb, "00_x.ipynb")
    assert nb["cells"][1]["metadata"].get("tags") is None  # the committed notebook is left as it is
    assert "00_x.ipynb" in page["cells"][1]["source"] and "{download}" in page["cells"][1]["source"]
    assert page["cells"][2]["metadata"]["tags"] == ["hide-cell"]
    assert page["cells"][3]["metadata"]["tags"] == ["hide-output"]
    (out,) = page["cells"][4]["outputs"]
    assert "../figures/shot.png" in out["data"]["text/markdown"] and "VBox" not in str(out)


def test_a_wide_output_and_a_widget_shown_as_text_are_found(tmp_path):
    why = browser.missing()
    if why:
        pytest.skip(why)
    line = "x" * 400
    (tmp_path / "wide.html").write_text(
        f'<html><body style="width: 600px"><div class="cell_output" style="overflow: auto"><pre>{line}</pre></div>'
        '<p>VBox(children=(Dropdown(description="trial"),))</p></body></html>')
    (tmp_path / "fine.html").write_text(
        f'<html><body style="width: 600px"><div class="cell_output"><pre style="white-space: pre-wrap; '
        f'overflow-wrap: anywhere">{line}</pre></div></body></html>')
    seen = browser.visit_site(tmp_path, tmp_path / "shots")["pages"]
    assert seen["wide.html"]["wide outputs"] and seen["wide.html"]["widget text"]
    assert seen["fine.html"]["wide outputs"] == [] and seen["fine.html"]["widget text"] == []


def test_a_landing_page_whose_figure_comes_late_is_found(tmp_path):
    why = browser.missing()
    if why:
        pytest.skip(why)
    words = " ".join(["word"] * 400)
    late, early = tmp_path / "late", tmp_path / "early"
    for folder, text in ((late, words), (early, "a short line")):
        folder.mkdir()
        (folder / "index.html").write_text(f'<html><body><article><p>{text}</p><img src="data:image/gif;base64,'
                                           'R0lGODlhAQABAAAAACw=" width="10" height="10"></article></body></html>')
    assert browser.visit_site(late, tmp_path / "s1")["pages"]["index.html"]["late figure"] == [(pytest.approx(0, abs=2000), 400)]
    assert browser.visit_site(early, tmp_path / "s2")["pages"]["index.html"]["late figure"] == []


def test_a_landing_table_wider_than_its_column_is_found_at_each_width(tmp_path):
    why = browser.missing()
    if why:
        pytest.skip(why)
    cells = "".join(f"<td>{'x' * 20}</td>" for _ in range(12))  # a word that cannot wrap
    table = f"<table><thead><tr>{'<th>column</th>' * 12}</tr></thead><tbody><tr>{cells}</tr></tbody></table>"
    wide, fine = tmp_path / "wide", tmp_path / "fine"
    for folder, body in ((wide, table), (fine, "<table><tr><td>a</td><td>b</td></tr></table>")):
        folder.mkdir()
        (folder / "index.html").write_text(f'<html><body><article style="max-width: 740px"><img src="data:image/gif;'
                                           f'base64,R0lGODlhAQABAAAAACw=" width="10" height="10">{body}</article>'
                                           '</body></html>')
    got = browser.visit_site(wide, tmp_path / "s1")["pages"]["index.html"]
    assert got["wide tables"] and got["wide tables on a phone"]  # twelve columns fit neither
    got = browser.visit_site(fine, tmp_path / "s2")["pages"]["index.html"]
    assert got["wide tables"] == [] and got["wide tables on a phone"] == []


def test_a_page_taller_than_a_reader_scrolls_is_found(tmp_path):
    why = browser.missing()
    if why:
        pytest.skip(why)
    (tmp_path / "tall.html").write_text(f'<html><body><div style="height: {browser.TALLEST + 5000}px">x</div></body></html>')
    (tmp_path / "short.html").write_text('<html><body><p>a short page</p></body></html>')
    seen = browser.visit_site(tmp_path, tmp_path / "shots")["pages"]
    assert seen["tall.html"]["tall"] and seen["short.html"]["tall"] == []


def test_a_notebook_that_names_its_sections_shows_as_one_page_per_section():
    nb = {"metadata": {"paper_lib": {site.SPLIT: ["## "]}}, "cells": [
        {"cell_type": "markdown", "metadata": {}, "source": "# 99 — A title"},
        {"cell_type": "markdown", "metadata": {}, "source": "## First\nintro"},
        {"cell_type": "code", "metadata": {}, "outputs": [], "source": "x = 1"},
        {"cell_type": "markdown", "metadata": {}, "source": "## Second\ntext"},
        {"cell_type": "code", "metadata": {}, "outputs": [], "source": "y = 2"}]}
    pages = site.site_pages(nb, "99_x.ipynb")
    assert [name for name, _ in pages] == ["99_x.ipynb", "99_x_part02.ipynb"]
    first, second = (p["cells"] for _, p in pages)
    assert "".join(first[0]["source"]) == "# 99 — A title" and "x = 1" in str(first)  # title, set-up, first section
    assert "".join(second[0]["source"]).startswith("# 99 — A title, part 2: Second") and "y = 2" in str(second)
    assert "Part 2 of 2" in second[1]["source"] and "{download}" in second[1]["source"]
    assert [name for name, _ in site.site_pages({**nb, "metadata": {}}, "99_x.ipynb")] == ["99_x.ipynb"]

"""The replication as a static website (``make site``, ``python -m paper_lib site``).

Sphinx with MyST-NB reads the committed notebooks **without executing them** (their outputs
are the results), the README as the landing page (its result tables are notebook 08's
outputs, copied by ``make figures``), the data registry's README, CITATION.cff, the API from
the docstrings (autodoc, numpydoc) and the command line from its parser (sphinx-argparse).
The only thing computed at build time is the 3D: the walk's model (CMU 16_32, the defaults)
is fitted once and its trajectory, patches and a played cycle are exported as standalone
vtk.js pages (:func:`paper_lib.present.render.export_scene`) that need no network and no
kernel.

The pages' sources are in ``paper_lib/site/source/``; the build stages them with copies of
the repository's files in a temporary folder (each notebook as its page shows it:
:func:`for_the_site`) and writes the site to a temporary folder
beside the target, which replaces the old site only when the build has succeeded.
"""

from __future__ import annotations

import json
import shutil
import tempfile
from pathlib import Path

from .. import paper
from ..errors import PaperLibError
from ..present import render

ROOT = Path(__file__).resolve().parents[2]
SOURCE = Path(__file__).resolve().parent / "source"
DEFAULT_OUT = ROOT / "build" / "site"
#: What the site reads from the repository, as it is committed.
COPIED = ("README.md", "CONTRIBUTING.md", "CITATION.cff", "data/README.md", "docs", "figures", "notebooks")
VIEWER_POSE_SECONDS = 0.1


#: The reduced space's axes as the viewers label them.
MODES = ("mode 1", "mode 2", "mode 3")


def _trajectory(model):
    return render.trajectory_scene(model.reduced_[:, :3], model.key_frames()[:, :3], axis_names=MODES)


def _patches(model):
    return render.patches_scene(model, axis_names=MODES)


def _cycle(model):
    every = max(1, int(round(VIEWER_POSE_SECONDS / model.frame_time_)))
    return render.strip_scene(model.poses(model.synthesize())[::every], model.body_)


PAPER_K = paper.CLUSTERS["walk"]
#: What each kind of viewer shows, for its legend.
LEGENDS = {
    "trajectory": "the training frames as a tube from dark (first frame) to light (last), the cycle's key frames as "
                  "red spheres, in the box of the data's range",
    "patches": "each cluster's patch as an ellipsoid of +-3 standard deviations of its own covariance (one colour "
               "per cluster), over the training frames as a thin line",
    "cycle": "the synthesised poses side by side, left limbs blue, right limbs orange",
}
#: The 3D viewers: file name -> (what it shows, the kind of legend, the k (None: the natural
#: k), its scene from the walk's model); ``viewers.md`` embeds them.
VIEWERS = {
    "trajectory_walk.html": ("the walk's trajectory through modes 1-3 with the cycle's key frames at the natural k "
                             "(Figure 8)", "trajectory", None, _trajectory),
    f"trajectory_walk_k{PAPER_K}.html": (f"the same at the paper's k = {PAPER_K}", "trajectory", PAPER_K, _trajectory),
    "patches_walk.html": ("the walk's patches in modes 1-3 at the natural k (Figure 7)", "patches", None, _patches),
    f"patches_walk_k{PAPER_K}.html": (f"the walk's patches at the paper's k = {PAPER_K}", "patches", PAPER_K, _patches),
    "cycle_walk.html": ("one pass of the walk's cycle at the natural k played back, a pose every 0.1 s", "cycle", None,
                        _cycle),
}


def write_viewers(folder: Path) -> list[Path]:
    """Fit the walk (:func:`paper_lib.analysis.study.model`, the defaults) and export
    :data:`VIEWERS` into ``folder``."""
    from ..analysis import study

    folder.mkdir(parents=True, exist_ok=True)
    return [render.export_scene(scene(study.model("walk", n_clusters=k)), folder / name)
            for name, (_, _, k, scene) in VIEWERS.items()]


def bibtex(cff: dict) -> str:
    """BibTeX entries for this replication and the paper it replicates, from CITATION.cff."""
    authors = " and ".join(a.get("name") or f"{a['family-names']}, {a['given-names']}" for a in cff["authors"])
    entries = [f"@software{{paper_lib,\n  title = {{{cff['title']}}},\n  author = {{{authors}}},\n"
               f"  version = {{{cff['version']}}},\n  year = {{{str(cff['date-released'])[:4]}}},\n"
               f"  license = {{{cff['license']}}}\n}}"]
    for ref in cff.get("references", []):
        names = " and ".join(f"{a['family-names']}, {a['given-names']}" for a in ref["authors"])
        entries.append(f"@inproceedings{{bowden2000,\n  title = {{{ref['title']}}},\n  author = {{{names}}},\n"
                       f"  booktitle = {{{ref['collection-title']}}},\n  year = {{{ref['year']}}}\n}}")
    return "\n\n".join(entries)


#: Where the staged site keeps the committed notebooks that each page offers for download.
DOWNLOADS = "_download"
#: MyST-NB's tag for each of JupyterLab's collapsed states (source, outputs).
COLLAPSED = {(True, True): "hide-cell", (True, False): "hide-input", (False, True): "hide-output"}


def for_the_site(notebook: dict, filename: str) -> dict:
    """A notebook as its page shows it: a link to download its .ipynb after its first cell (the
    title); each cell that
    JupyterLab shows collapsed collapsed behind a toggle (:data:`COLLAPSED`); and the outputs of
    a cell whose metadata names a ``paper_lib.site_picture`` (a widget, which needs a kernel)
    replaced by that picture with a note, rather than the widget's text."""
    nb = json.loads(json.dumps(notebook))
    for cell in nb["cells"]:
        meta = cell.setdefault("metadata", {})
        hidden = meta.get("jupyter", {})
        tag = COLLAPSED.get((bool(hidden.get("source_hidden")), bool(hidden.get("outputs_hidden"))))
        if tag and tag not in meta.setdefault("tags", []):
            meta["tags"].append(tag)
        picture = meta.get("paper_lib", {}).get("site_picture")
        if picture:
            cell["outputs"] = [{"output_type": "display_data", "metadata": {}, "data": {"text/markdown": (
                f"*These controls need a running kernel: open the notebook in JupyterLab "
                f"(`.venv/bin/jupyter lab notebooks/`). As they look there:*\n\n![the widget in JupyterLab](../{picture})")}}]
    nb["cells"].insert(1, {"cell_type": "markdown", "id": "paper-lib-download", "metadata": {}, "source": (
        f"{{download}}`Download this notebook ({filename}) <{DOWNLOADS}/{filename}>`, as committed; "
        f"`make figures` re-runs it.")})
    return nb


#: A notebook whose metadata says ``"paper_lib": {"site_split": [heading, ...]}`` shows on the
#: site as several pages, a new one at each Markdown cell that starts with one of the headings
#: ("## ", "### Version "): one long page per notebook is more than a reader scrolls.
SPLIT = "site_split"


def site_pages(notebook: dict, filename: str) -> list[tuple[str, dict]]:
    """The pages a notebook shows as on the site: [(file name, notebook)], itself alone unless
    its metadata names headings to split at (:data:`SPLIT`); then its first page up to the
    second cell that starts with one (its title, set-up and first section), and one page per
    such cell after it, each titled "<the notebook's title>, part i: <its heading>" and saying
    which notebook it is part of."""
    page = for_the_site(notebook, filename)
    heads = tuple(notebook.get("metadata", {}).get("paper_lib", {}).get(SPLIT, ()))
    if not heads:
        return [(filename, page)]
    cells = page["cells"]
    starts = [i for i, c in enumerate(cells) if c["cell_type"] == "markdown" and "".join(c["source"]).startswith(heads)]
    cuts = [0] + starts[1:] + [len(cells)]
    title = "".join(cells[0]["source"]).splitlines()[0].lstrip("# ").strip()
    stem = filename.removesuffix(".ipynb")
    out = []
    for n, (a, b) in enumerate(zip(cuts, cuts[1:])):
        part = json.loads(json.dumps({**page, "cells": cells[a:b]}))
        if n:
            first = "".join(part["cells"][0]["source"]).split("\n", 1)
            heading = first[0].lstrip("# ").strip()
            part["cells"][0]["source"] = f"# {title}, part {n + 1}: {heading}\n" + (first[1] if len(first) > 1 else "")
            part["cells"].insert(1, {"cell_type": "markdown", "id": f"paper-lib-part-{n}", "metadata": {}, "source": (
                f"Part {n + 1} of {len(cuts) - 1} of [{title}]({filename.replace('.ipynb', '')}.ipynb) as the site shows "
                f"it; {{download}}`the notebook whole ({filename}) <{DOWNLOADS}/{filename}>`.")})
        out.append((filename if not n else f"{stem}_part{n + 1:02d}.ipynb", part))
    return out


def _stage(stage: Path, viewers: bool):
    import yaml

    shutil.copytree(SOURCE, stage, dirs_exist_ok=True)
    for name in COPIED:
        src = ROOT / name
        if not src.exists():
            raise PaperLibError(f"{src}: the site reads this file, and it is missing")
        (stage / name).parent.mkdir(parents=True, exist_ok=True)
        if src.is_dir():
            shutil.copytree(src, stage / name, ignore=shutil.ignore_patterns(".*", "*.cfg"))
        else:
            shutil.copy2(src, stage / name)
    (stage / "notebooks" / DOWNLOADS).mkdir()
    for path in sorted((stage / "notebooks").glob("*.ipynb")):
        shutil.copy2(path, stage / "notebooks" / DOWNLOADS / path.name)  # the download is the committed file
        for name, page in site_pages(json.loads(path.read_text()), path.name):
            (path.parent / name).write_text(json.dumps(page, indent=1))
    try:
        cff = yaml.safe_load((ROOT / "CITATION.cff").read_text())
    except yaml.YAMLError as exc:
        raise PaperLibError(f"CITATION.cff: not valid YAML: {exc}") from None
    (stage / "_generated").mkdir()
    (stage / "_generated" / "citation.bib").write_text(bibtex(cff) + "\n")
    (stage / "_extra").mkdir()
    if not viewers:
        (stage / "_generated" / "viewers.html").write_text(
            "<p>This build left the 3D viewers out (<code>python -m paper_lib site --no-viewers</code>).</p>")
    else:
        write_viewers(stage / "_extra" / "viewers")
        (stage / "_generated" / "viewers.html").write_text("\n".join(
            f'<figure class="paper-lib-viewer"><iframe src="viewers/{name}" title="{what}" width="100%" height="520" '
            f'style="border: 1px solid #ccc"></iframe><figcaption>{what[0].upper() + what[1:]}: {LEGENDS[kind]} '
            f'(<a href="viewers/{name}">open on its own</a>)</figcaption></figure>'
            for name, (what, kind, _, _) in VIEWERS.items()))


def build(out: Path = DEFAULT_OUT, *, viewers: bool = True, quiet: bool = True) -> Path:
    """Build the site into ``out`` (replaced only on success); return its ``index.html``.

    ``viewers=False`` leaves the 3D out (the pages that embed them say so): a build in seconds
    for checking the text. Sphinx's warnings are errors: a broken cross-reference, a missing
    image or a docstring Sphinx cannot read fails the build and names the file.
    """
    from sphinx.cmd.build import build_main

    out = Path(out).resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix=".site-src-", dir=out.parent) as src, \
            tempfile.TemporaryDirectory(prefix=f".{out.name}-", dir=out.parent) as tmp:
        stage, html = Path(src) / "source", Path(tmp) / "html"
        _stage(stage, viewers)
        args = ["-b", "html", "-W", "--keep-going", "-j", "auto", "-d", str(Path(src) / "doctrees"),
                str(stage), str(html)]
        if build_main(args + (["-q"] if quiet else [])) != 0:
            raise PaperLibError("the site did not build: Sphinx's messages above name each file and line")
        if out.exists():
            shutil.rmtree(out)
        html.rename(out)
    return out / "index.html"

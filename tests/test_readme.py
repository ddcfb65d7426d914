"""The README's results can never go stale: they are the notebooks' own outputs."""
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_the_readmes_and_the_docs_results_are_the_notebooks_outputs():
    from paper_lib.repro import blocks

    outputs = blocks.cell_outputs()
    found = 0
    for path in blocks.files():
        for name, body in blocks.blocks(path.read_text()).items():
            assert body == blocks.rebased(outputs[name], path), f"{path.name}: {name}"
            found += 1
    assert found >= len(outputs) > 0


def test_a_stale_or_unnamed_block_is_found(tmp_path, monkeypatch):
    from paper_lib.errors import PaperLibError
    from paper_lib.repro import blocks

    page = tmp_path / "page.md"
    page.write_text("<!-- begin: tally -->\nold\n<!-- end: tally -->\n")
    monkeypatch.setattr(blocks, "files", lambda: [page])
    assert blocks.sync() == ["page.md: tally"] and blocks.blocks(page.read_text())["tally"] == blocks.cell_outputs()["tally"]
    page.write_text("<!-- begin: nowhere -->\n<!-- end: nowhere -->\n")
    with pytest.raises(PaperLibError, match="no notebook cell names the block"):
        blocks.sync()


def test_a_blocks_links_are_rebased_from_the_notebooks_onto_the_file():
    from paper_lib.repro import blocks

    text = "[O1](../docs/protocol.md#the-objections-to-v7), [a](https://x.org/a.md), [b](#here), ![f](../figures/f.png)"
    assert blocks.rebased(text, ROOT / "README.md") == ("[O1](docs/protocol.md#the-objections-to-v7), "
                                                        "[a](https://x.org/a.md), [b](#here), ![f](figures/f.png)")
    assert blocks.rebased(text, ROOT / "docs" / "results.md").startswith("[O1](protocol.md#the-objections-to-v7), ")
    assert blocks.rebased(text, ROOT / "notebooks" / "x.md") == text


def test_the_readme_is_a_landing_page_that_leads_with_the_conclusion():
    lines = README.splitlines()
    assert len(lines) <= 200
    assert README.index("<!-- begin: conclusion -->") < README.index("## The two commands")
    for page in ("results", "protocol", "gallery", "using", "performance", "same-results"):
        assert f"(docs/{page}.md)" in README and (ROOT / "docs" / f"{page}.md").exists(), page


def test_gallery_shows_every_figure():
    shown = README + "".join(p.read_text() for p in sorted((ROOT / "docs").glob("*.md")))
    for figure in sorted((ROOT / "figures").glob("*.png")) + sorted((ROOT / "figures").glob("*.gif")):
        assert f"figures/{figure.name})" in shown, figure.name
    gallery = (ROOT / "docs" / "gallery.md").read_text()
    for n in range(1, 13):
        assert f"figures/fig{n:02d}_" in gallery


def test_readme_python_example_runs():
    import re

    block = re.search(r"```python\n(.*?)```", README, re.S).group(1)
    namespace = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["walk"].positions.shape == (580, 31, 3)
    assert len(namespace["model"].cycle_) >= 2

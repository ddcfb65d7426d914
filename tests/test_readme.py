"""The README's results can never go stale: they are the notebooks' own outputs."""
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def _markdown_output(nb, call):
    """The Markdown output of the one code cell of ``nb`` that calls ``call``."""
    (cell,) = [c for c in nb["cells"] if c["cell_type"] == "code" and call in "".join(c["source"])]
    (out,) = [o for o in cell["outputs"] if "text/markdown" in o.get("data", {})]
    return "".join(out["data"]["text/markdown"]).strip()


def test_readme_claims_tables_are_the_claims_notebook_output():
    nb = json.loads((ROOT / "notebooks" / "08_claims.ipynb").read_text())
    for call in ("tables.protocol_table(", "tables.tally_table(", "tables.verdict_table("):
        assert _markdown_output(nb, call) in README, call


def test_gallery_shows_every_figure():
    for figure in sorted((ROOT / "figures").glob("*.png")) + sorted((ROOT / "figures").glob("*.gif")):
        assert f"(figures/{figure.name})" in README, figure.name
    for n in range(1, 13):
        assert f"figures/fig{n:02d}_" in README


def test_readme_python_example_runs():
    import re

    block = re.search(r"```python\n(.*?)```", README, re.S).group(1)
    namespace = {}
    exec(compile(block, "README.md", "exec"), namespace)
    assert namespace["walk"].positions.shape == (580, 31, 3)
    assert len(namespace["model"].cycle_) >= 2

"""The README's results can never go stale: they are the notebooks' own outputs."""
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = (ROOT / "README.md").read_text()


def test_readme_results_are_the_notebooks_outputs():
    from paper_lib.runner import README_BLOCKS, markdown_output, readme_blocks

    blocks = readme_blocks(README)
    for marker, (name, call) in README_BLOCKS.items():
        nb = json.loads((ROOT / "notebooks" / f"{name}.ipynb").read_text())
        assert blocks.get(marker) == markdown_output(nb, call), marker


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

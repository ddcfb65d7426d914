"""No notebook code cell types a number that is a result or a design choice: the k, the frames,
the parameter values and the seconds a notebook studies are named in ``paper_lib.analysis`` (or
are the paper's, ``paper_lib.paper``), and a cell calls them. What a cell may type: 0, 1 and 2 (a
first element, a pair, twice), an index or slice, rounding digits, and the size of a drawing."""
import ast
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
#: Keyword arguments that size or style a drawing.
DRAWING = {"figsize", "fontsize", "ms", "lw", "vmin", "vmax", "alpha", "width_per_slot"}


def typed_numbers(source: str) -> list[tuple[int, object]]:
    """(line, value) of every number in ``source`` a cell may not type (see the module docstring)."""
    tree = ast.parse(source)
    allowed = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Subscript):
            allowed |= {id(n) for n in ast.walk(node.slice)}
        elif isinstance(node, ast.Call):
            name = node.func.attr if isinstance(node.func, ast.Attribute) else getattr(node.func, "id", "")
            if name == "round":
                allowed |= {id(n) for arg in node.args[1 if isinstance(node.func, ast.Name) else 0:] for n in ast.walk(arg)}
            for kw in node.keywords:
                if kw.arg in DRAWING:
                    allowed |= {id(n) for n in ast.walk(kw.value)}
    return [(node.lineno, node.value) for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool)
            and node.value not in (0, 1, 2) and id(node) not in allowed]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_code_cell_types_a_study_number(path):
    found = []
    for i, cell in enumerate(json.loads(path.read_text())["cells"]):
        if cell["cell_type"] == "code":
            source = "".join(cell["source"])
            found += [f"cell {i}, line {line}: {value!r} in {source.splitlines()[line - 1].strip()[:80]!r}"
                      for line, value in typed_numbers(source)]
    assert found == []


def test_the_check_finds_a_typed_number_and_lets_an_index_pass():
    assert typed_numbers("m = study.model('walk', n_clusters=30)\nx = B[:, 3]\ny = round(p, 4)\n") == [(1, 30)]
    assert typed_numbers("fig, ax = plt.subplots(figsize=(7, 2.2))\nstep = 12\n") == [(2, 12)]

"""The notebook runner of `make figures` keeps what did not really change: a cell whose
regenerated outputs are within tolerance keeps its committed outputs, a notebook with no
changed cell is not rewritten, and what changed is reported."""
import copy

import nbformat
from nbformat.v4 import new_code_cell, new_markdown_cell, new_notebook, new_output

from command import run_process
from paper_lib.repro.notebooks import keep_unchanged


def _notebook(*printed):
    return new_notebook(cells=[new_markdown_cell("# a title")] + [
        new_code_cell(f"print({i})", execution_count=i + 1, outputs=[new_output("stream", name="stdout", text=t)])
        for i, t in enumerate(printed)])


def test_outputs_within_tolerance_keep_the_committed_ones():
    old = _notebook("mean p_ii 0.912\n", "k = 30\n")
    new = copy.deepcopy(old)
    new.cells[1].outputs[0].text, new.cells[1].execution_count = "mean p_ii 0.913\n", 7
    assert keep_unchanged(new, old) == []
    assert nbformat.writes(new) == nbformat.writes(old)


def test_a_real_change_is_taken_and_reported():
    old = _notebook("mean p_ii 0.912\n", "k = 30\n")
    new = _notebook("mean p_ii 0.915\n", "k = 29\n")
    changes = keep_unchanged(new, old)
    assert changes == ["cell 1: 0.912 became 0.915 (more than one unit in the last printed digit)",
                       "cell 2: 30 became 29 (a whole number, compared exactly)"]
    assert new.cells[2].outputs[0].text == "k = 29\n"


def test_an_edited_or_added_cell_takes_its_new_outputs():
    old = _notebook("1\n")
    new = copy.deepcopy(old)
    new.cells[1].source = "print(1)  # edited"
    new.cells.append(new_code_cell("print(2)", execution_count=3))
    assert keep_unchanged(new, old) == ["cell 1: new or edited", "cell 2: new or edited"]


def test_figures_leaves_an_unchanged_notebook_untouched(tmp_path):
    nb = new_notebook(cells=[new_code_cell('print(f"{2 / 3:.3f}")')],
                      metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}})
    path = tmp_path / "small.ipynb"
    nbformat.write(nb, path)
    first = run_process("figures", str(path))
    assert first.returncode == 0, first.stderr
    assert "rewritten: notebooks/small.ipynb: cell 0: the outputs differ in number or kind" in first.stdout
    executed = nbformat.read(path, as_version=4)
    executed.cells[0].outputs[0].text = "0.666\n"  # one unit in the last digit off what it prints
    nbformat.write(executed, path)
    before = path.read_bytes()
    again = run_process("figures", str(path))
    assert again.returncode == 0, again.stderr
    assert "nothing rewritten" in again.stdout and path.read_bytes() == before

import json
import subprocess
import sys

from paper_lib.cli import missing_requirements


def run(*args):
    return subprocess.run([sys.executable, "-m", "paper_lib", *args], capture_output=True, text=True, timeout=120)


def test_fit_json():
    out = run("fit", "16_35", "--json")
    assert out.returncode == 0, out.stderr
    result = json.loads(out.stdout)
    assert set(result) >= {"natural_k", "n_frames", "cycle", "cycle_period_frames", "data_period_frames", "frame_time"}
    assert result["n_frames"] == 162 and result["frame_time"] == 0.0083333
    assert len(result["cycle"]) >= 2


def test_fit_several_sequences_plain_text():
    out = run("fit", "16_35", "16_46")
    assert out.returncode == 0, out.stderr
    assert "n_frames: 298" in out.stdout


def test_bad_input_is_one_line_without_traceback(tmp_path):
    bad = tmp_path / "bad.bvh"
    bad.write_text("HIERARCHY\nROOT Hips\n{\n")
    for args in (("fit", str(bad)), ("fit", "16_35", "--variance-kept", "0"), ("fit", "16_35", "--k", "999")):
        out = run(*args)
        assert out.returncode == 2
        lines = out.stderr.strip().splitlines()
        assert lines[-1].startswith("paper_lib: error: ") and "Traceback" not in out.stderr
    assert "bad.bvh:3: file ends inside joint 'Hips'" in run("fit", str(bad)).stderr


def test_help_lists_every_command():
    out = run("--help")
    assert out.returncode == 0
    for command in ("fetch", "fit", "figures", "synthesize"):
        assert command in out.stdout
        assert run(command, "--help").returncode == 0


def test_bad_arguments_are_one_line():
    for args in (("fitt",), ("fit",), ("synthesize", "16_35"), ("fit", "16_35", "--k", "many")):
        out = run(*args)
        assert out.returncode == 2
        assert len(out.stderr.strip().splitlines()) == 1 and "error:" in out.stderr


def test_synthesize_positions_and_gif(tmp_path):
    import imageio.v3 as iio
    import numpy as np

    npz = tmp_path / "run.npz"
    out = run("synthesize", "16_35", "--seconds", "2", "--out", str(npz))
    assert out.returncode == 0, out.stderr
    data = np.load(npz)
    assert data["positions"].shape == (240, 31, 3) and len(data["names"]) == 31
    gif = tmp_path / "run.gif"
    out = run("synthesize", "16_35", "--seconds", "1", "--gif-fps", "10", "--out", str(gif))
    assert out.returncode == 0, out.stderr
    frames = iio.imread(gif, index=None)
    assert frames.shape[0] == 10 and not np.array_equal(frames[0], frames[5])
    assert [p.name for p in tmp_path.iterdir()] and not list(tmp_path.glob(".*"))  # no temp files left
    bad = run("synthesize", "16_35", "--out", str(tmp_path / "run.txt"))
    assert bad.returncode == 2 and "expected a .gif, .npz or .csv" in bad.stderr


def test_fetch_verifies_registered_trials():
    out = run("fetch", "16_35")
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("16_35: ") and out.stdout.strip().endswith("16_35.bvh")
    bad = run("fetch", "99_99")
    assert bad.returncode == 2 and "unknown trial '99_99'" in bad.stderr


def test_figures_reports_a_failing_cell_and_leaves_the_notebook(tmp_path):
    import nbformat

    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell("1 / 0")]
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    path = tmp_path / "broken.ipynb"
    nbformat.write(nb, path)
    before = path.read_bytes()
    out = run("figures", str(path))
    assert out.returncode == 2
    assert "broken.ipynb: a cell failed (ZeroDivisionError" in out.stderr and "Traceback" not in out.stderr
    assert path.read_bytes() == before and list(tmp_path.iterdir()) == [path]


def test_fit_accepts_a_bvh_path():
    import paper_lib as pl

    out = run("fit", str(pl.fetch_trial("16_46")), "--json", "--k", "8")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["n_frames"] == 136


def test_notebook_with_a_missing_extra_is_skipped(tmp_path):
    nb = tmp_path / "x.ipynb"
    nb.write_text(json.dumps({"metadata": {"paper_lib": {"requires": ["numpy", "no_such_module_here"]}}}))
    assert missing_requirements(nb) == ["no_such_module_here"]
    nb.write_text(json.dumps({"metadata": {}}))
    assert missing_requirements(nb) == []


def _strict(text):
    def reject(constant):
        raise ValueError(f"non-standard JSON constant {constant}")
    return json.loads(text, parse_constant=reject)


def test_json_is_strict_and_a_motion_without_a_cycle_says_so(tmp_path):
    import bvh_fixtures as fx

    gesture = tmp_path / "raise.bvh"
    fx.write(gesture, fx.Layout(fps=30), 60, gesture=True)
    out = run("fit", str(gesture), "--json")
    assert out.returncode == 0, out.stderr
    result = _strict(out.stdout)
    assert result["data_period_frames"] is None and result["cycle_period_frames"] is None
    assert any("not periodic" in w for w in result["warnings"])
    assert result["dropped_reference_pose"] == [False]
    plain = run("fit", str(gesture))
    assert "warning: the motion is not periodic" in plain.stdout
    cycle = run("synthesize", str(gesture), "--seconds", "1", "--out", str(tmp_path / "c.npz"))
    assert cycle.returncode == 2 and "the cycle mode needs" in cycle.stderr and "sample" in cycle.stderr
    sample = run("synthesize", str(gesture), "--seconds", "1", "--mode", "sample", "--out", str(tmp_path / "s.npz"))
    assert sample.returncode == 0, sample.stderr


def test_plain_fit_says_when_a_reference_pose_was_left_out():
    out = run("fit", "16_35")
    assert "16_35: the first motion line is a reference pose and was left out" in out.stdout
    assert _strict(run("fit", "16_35", "--json").stdout)["dropped_reference_pose"] == [True]

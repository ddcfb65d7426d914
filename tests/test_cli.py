import json
import subprocess
import sys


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

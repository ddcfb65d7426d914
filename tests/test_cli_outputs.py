"""The command line's outputs: synthesized motion, fetched trials, executed notebooks."""
from command import run, run_process, strict_json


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
    assert bad.returncode == 2 and "expected a .bvh, .gif, .mp4, .npz or .csv file name" in bad.stderr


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
    out = run_process("figures", str(path))
    assert out.returncode == 2
    assert "broken.ipynb: a cell failed (ZeroDivisionError" in out.stderr and "Traceback" not in out.stderr
    assert path.read_bytes() == before and list(tmp_path.iterdir()) == [path]


def test_json_is_strict_and_a_motion_without_a_cycle_says_so(tmp_path, gesture_bvh):
    gesture = gesture_bvh
    out = run("fit", str(gesture), "--json")
    assert out.returncode == 0, out.stderr
    result = strict_json(out.stdout)
    assert result["data_period_frames"] is None and result["cycle_period_frames"] is None
    assert any("not periodic" in w for w in result["warnings"])
    assert result["dropped_reference_pose"] == [False]
    plain = run("fit", str(gesture))
    assert "warning: the motion is not periodic" in plain.stdout
    cycle = run("synthesize", str(gesture), "--seconds", "1", "--out", str(tmp_path / "c.npz"))
    assert cycle.returncode == 2 and "the cycle mode needs" in cycle.stderr and "sample" in cycle.stderr
    sample = run("synthesize", str(gesture), "--seconds", "1", "--mode", "sample", "--out", str(tmp_path / "s.npz"))
    assert sample.returncode == 0, sample.stderr


def test_synthesize_bvh_travels_and_reads_back(tmp_path):
    import numpy as np

    import paper_lib as pl

    out = tmp_path / "walk.bvh"
    result = run("synthesize", "16_35", "--seconds", "2", "--out", str(out))
    assert result.returncode == 0, result.stderr
    assert "travelling at" in result.stderr
    back = pl.read_bvh(out)
    assert back.n_frames == 240 and back.names == pl.load_trial("16_35").names
    assert np.ptp(back.positions[:, 0, 2]) > 50  # about 2 s at 49 units/s
    spot = tmp_path / "spot.bvh"
    assert run("synthesize", "16_35", "--seconds", "1", "--on-the-spot", "--out", str(spot)).returncode == 0
    assert np.ptp(pl.read_bvh(spot).positions[:, 0, 2]) < 1e-6


def test_synthesize_mp4_is_a_deterministic_h264_video(tmp_path):
    import imageio.v3 as iio

    paths = [tmp_path / "a.mp4", tmp_path / "b.mp4"]
    for path in paths:
        result = run("synthesize", "16_35", "--seconds", "0.5", "--video-fps", "20", "--out", str(path))
        assert result.returncode == 0, result.stderr
    assert paths[0].read_bytes() == paths[1].read_bytes()
    frames = iio.imread(paths[0], plugin="FFMPEG", index=None)
    assert frames.shape == (10, 360, 300, 3)
    assert b"avc1" in paths[0].read_bytes()[:4096]


def test_claims_on_a_motion_without_a_cycle_are_not_testable_not_a_crash(gesture_bvh):
    out = run("claims", str(gesture_bvh), "--json", "--seeds", "1")
    assert out.returncode == 0, out.stderr
    result = strict_json(out.stdout)
    assert result["kind"] is None  # a path has no description
    by_id = {c["id"]: c for c in result["claims"]}
    for n in ("3a", "4", "5a", "5b", "7a", "7b"):
        assert set(by_id[n]["verdicts"].values()) == {"not testable"}


def test_the_kernels_shutdown_race_is_not_logged_and_other_records_are():
    import logging

    from paper_lib.repro.notebooks import _ShutdownRace

    race = _ShutdownRace()
    record = logging.LogRecord("tornado.general", logging.ERROR, "", 0, "Uncaught exception in ZMQStream callback",
                               None, None)
    other = logging.LogRecord("tornado.general", logging.ERROR, "", 0, "something else went wrong", None, None)
    assert not race.filter(record) and race.filter(other)

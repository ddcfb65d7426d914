import json

import pytest

from paper_lib.analysis import claims
from paper_lib.repro.notebooks import missing_requirements

from command import run, run_process, strict_json


def test_fit_json():
    out = run_process("fit", "16_35", "--json")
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
    process = run_process("fit", str(bad))  # a real process: exit status 2, one line, no traceback
    assert process.returncode == 2 and len(process.stderr.splitlines()) == 1
    assert process.stderr.startswith(f"paper_lib: error: {bad}:3: file ends inside joint 'Hips'")


def test_help_lists_every_command(capsys):
    from paper_lib.cli import main

    out = run("--help")
    assert out.returncode == 0
    for command in ("fetch", "fit", "claims", "figures", "synthesize"):
        assert command in out.stdout
        with pytest.raises(SystemExit) as exit_:  # each command's own help, in this process
            main([command, "--help"])
        assert exit_.value.code == 0 and "usage:" in capsys.readouterr().out


def test_bad_arguments_are_one_line():
    for args in (("fitt",), ("fit",), ("synthesize", "16_35"), ("fit", "16_35", "--k", "many"),
                 ("claims", "16_35", "--k", "9")):
        out = run(*args)
        assert out.returncode == 2
        assert len(out.stderr.strip().splitlines()) == 1 and "error:" in out.stderr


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


def test_plain_fit_says_when_a_reference_pose_was_left_out():
    out = run("fit", "16_35")
    assert "16_35: the first motion line is a reference pose and was left out" in out.stdout
    assert strict_json(run("fit", "16_35", "--json").stdout)["dropped_reference_pose"] == [True]


ALLOWED = {"holds", "partly", "does not hold", "unstable", "not testable"}


V3_IDS = ["1a", "2a", "3a", "3b", "4", "5a", "5b", "6a", "6b", "7a", "7b"]


def test_claims_json_at_both_k_over_seeds():
    out = run("claims", "16_35", "--json", "--seeds", "2")
    assert out.returncode == 0, out.stderr
    result = strict_json(out.stdout)
    assert result["kind"] == "run" and result["paper_k"] == 25 and result["natural_k"] == 9
    assert result["protocol"] == claims.CURRENT and result["seeds"] == [0, 1] and len(result["natural_k_per_seed"]) == 2
    assert len(result["perturbations"]) == 6  # thresholds, the sweep's end, 60 fps, seeds 5-9, RUN_STRIDES, measure
    assert result["judged_at"] == {"paper_k": 25, "natural_k": 9, "figure_10_k": 15}
    assert [c["id"] for c in result["claims"]] == V3_IDS
    assert sorted({c["number"] for c in result["claims"]}) == list(range(1, 8))
    for claim in result["claims"]:
        assert {"paper_k", "natural_k"} <= set(claim["verdicts"]) == set(claim["figures"]) == set(claim["per_seed"])
        assert set(claim["verdicts"].values()) <= ALLOWED and claim["headline"] in claim["verdicts"]
        for key, each in claim["per_seed"].items():  # one verdict per seed, "unstable" when they differ
            assert len(each) == 2 and claim["verdicts"][key] == (each[0] if each[0] == each[1] else "unstable")
        assert set(claim["margin"]) == set(claim["robust"]) == set(claim["verdicts"])  # keyed like the verdicts
        for key, margin in claim["margin"].items():
            if margin is not None:  # the deciding test: on the passing side when it passes
                assert {"measure", "value", "threshold", "margin", "seed"} <= set(margin) and margin["seed"] in (0, 1)
    by_id = {c["id"]: c for c in result["claims"]}
    assert by_id["6a"]["verdicts"]["natural_k"] == "not testable"  # claim 6 is the walk's
    assert "holds 1.71 of its periods" in by_id["5b"]["figures"]["natural_k"]  # too short for a multiple
    assert "no start-up" in by_id["3b"]["figures"]["paper_k"]
    for claim in ("1a", "7a", "7b"):  # more than one measure: each one's verdict, keyed like the verdicts
        assert "paper_k" in by_id[claim]["by_measure"] and set(by_id[claim]["by_measure"]) <= set(by_id[claim]["verdicts"])
    v1 = strict_json(run("claims", "16_35", "--json", "--seeds", "1", "--protocol", "v1").stdout)
    assert [c["id"] for c in v1["claims"]] == ["1a", "2a", "3", "4", "5a", "5b", "6", "7"]
    assert "margin" not in v1["claims"][0] and "perturbations" not in v1  # v1 states no margins


def test_claims_on_a_bvh_path_say_its_kind_is_unknown_and_several_takes_make_one_model():
    import paper_lib as pl

    out = strict_json(run("claims", str(pl.fetch_trial("16_46")), "--json", "--seeds", "1", "--no-robustness").stdout)
    assert out["kind"] is None and out["paper_k"] is None and out["judged_at"] == {"natural_k": out["natural_k"]}
    assert "kind of motion is not known" in out["warnings"][0]
    assert all(set(c["verdicts"]) == {"natural_k"} for c in out["claims"])
    walk = strict_json(run("claims", str(pl.fetch_trial("16_46")), "--kind", "run", "--json", "--seeds", "1",
                                  "--no-robustness").stdout)
    assert walk["kind"] == "run" and walk["paper_k"] == 25
    takes = strict_json(run("claims", "09_01", "09_03", "09_07", "--json", "--seeds", "1", "--no-robustness").stdout)
    assert takes["kind"] == "run" and takes["motions"] == ["09_01", "09_03", "09_07"]
    assert {c["id"]: c for c in takes["claims"]}["5b"]["verdicts"]["natural_k"] != "not testable"  # 4.6 strides


def test_claims_of_order_2_are_judged_on_the_order_2_cycle():
    order2 = strict_json(run("claims", "16_32", "--json", "--seeds", "1", "--order", "2", "--no-robustness").stdout)
    order1 = strict_json(run("claims", "16_32", "--json", "--seeds", "1", "--no-robustness").stdout)
    assert "robust" not in order1["claims"][0]
    assert order2["order"] == 2
    by = {c["id"]: c for c in order2["claims"]}
    # at the natural k the order-2 cycle passes a cluster twice: claim 6a counts it once
    share = by["6a"]["figures"]["natural_k"]
    distinct = int(share.split(" of ")[0])
    assert distinct < len(strict_json(run("fit", "16_32", "--json", "--order", "2").stdout)["cycle"])
    assert by["4"]["verdicts"]["natural_k"] == "holds" != {c["id"]: c for c in order1["claims"]}["4"]["verdicts"][
        "natural_k"]  # the order-2 cycle's period is right where order 1 takes a short cut


def test_order_2_follows_the_walk_round_its_figure_eight():
    first, second = (strict_json(run("fit", "16_32", "--json", "--order", o).stdout) for o in ("1", "2"))
    assert first["order"] == 1 and abs(first["period_error"]) > 0.2
    assert any("try order 2" in w for w in first["warnings"])
    assert second["order"] == 2 and abs(second["period_error"]) < 0.05 and second["warnings"] == []
    assert len(second["cycle"]) > len(set(second["cycle"]))  # the crossing cluster is passed twice


def test_fit_warns_when_the_periods_differ_by_more_than_the_protocols_ten_percent():
    # 02_03 at its natural k: +14.8%, within v1's old 20% warning but beyond the protocol's 10%
    result = strict_json(run("fit", "02_03", "--json").stdout)
    assert 0.1 < result["period_error"] < 0.2
    assert any("differs from the data's" in w and "+15%" in w for w in result["warnings"])
    calm = strict_json(run("fit", "16_35", "--json").stdout)
    assert abs(calm["period_error"]) <= 0.1 and not any("differs from the data's" in w for w in calm["warnings"])


@pytest.mark.parametrize("args, allowed", [
    (["--help"], ()),
    (["fit", "16_35", "--json"], ()),
    # claim 5a's rank correlation (scipy.stats); kneed, claim 1a's knee (v4), imports matplotlib and scipy.signal
    (["claims", "16_35", "--json", "--seeds", "1", "--no-robustness"], ("scipy", "matplotlib")),
])
def test_a_command_imports_only_what_it_uses(args, allowed):
    import subprocess
    import sys

    heavy = ("scipy.stats", "sklearn", "matplotlib", "pyvista", "vtk", "sphinx", "scipy.spatial", "scipy.interpolate")
    code = (f"import sys\nimport paper_lib.cli\ntry:\n    paper_lib.cli.main({args!r})\nexcept SystemExit:\n    pass\n"
            f"print(sorted(m for m in sys.modules if m.split('.')[0] in ('scipy', 'sklearn', 'matplotlib', 'pyvista', "
            f"'vtk', 'sphinx')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    loaded = set(eval(out.stdout.strip().splitlines()[-1]))
    assert not {m for m in loaded if m.startswith(heavy) and not m.startswith(allowed)}, sorted(loaded)


def test_an_unknown_trial_is_named_with_the_registered_ones():
    out = run("claims", "99_99")
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert "99_99 is not a registered trial" in out.stderr and "16_32" in out.stderr


def test_figures_names_a_missing_notebook_with_the_known_ones():
    out = run("figures", "99_nothing")
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert "99_nothing: no such notebook" in out.stderr and "08_claims" in out.stderr


def test_claims_offers_no_k_since_it_chooses_its_own():
    from paper_lib.cli import build_parser

    claims = build_parser()._subparsers._group_actions[0].choices["claims"]
    options = {o for action in claims._actions for o in action.option_strings}
    assert "--k" not in options and "--k-max" in options
    assert "--k" in {o for a in build_parser()._subparsers._group_actions[0].choices["fit"]._actions
                     for o in a.option_strings}

"""Step 1: BVH files to joint positions by forward kinematics."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import paper_lib as pl
from paper_lib import errors as E

from synthetic import TOY_BVH as TOY



def test_toy_forward_kinematics_by_hand(toy_bvh):
    m = pl.read_bvh(toy_bvh, drop_reference_pose=False, include_end_sites=True)
    assert m.names == ("Root", "A", "A_end")
    assert list(m.parents) == [-1, 0, 1]
    assert m.frame_time == 0.5
    # Frame 0: rest pose.
    np.testing.assert_allclose(m.positions[0], [[0, 0, 0], [1, 0, 0], [1, 0, 1]], atol=1e-12)
    # Frame 1: A turns Rz(90) @ Rx(90); Rx(90) (0,0,1) = (0,-1,0), then Rz(90) gives (1,0,0).
    # (The other order, Rx(90) @ Rz(90), would give (0,-1,0): the order matters.)
    np.testing.assert_allclose(m.positions[1], [[10, 0, 0], [11, 0, 0], [12, 0, 0]], atol=1e-12)
    # Frame 2: the root's Rz(90) also turns A's offset (1,0,0) to (0,1,0) and the tip to (0,1,0).
    np.testing.assert_allclose(m.positions[2], [[10, 0, 0], [10, 1, 0], [10, 2, 0]], atol=1e-12)


def test_reference_pose_dropped_only_when_it_is_one(write):
    # The toy's first two lines both have whole, mostly zero angles: no reference pose to drop.
    toy = write(TOY)
    m = pl.read_bvh(toy)
    assert m.n_frames == 3 and not m.dropped_reference_pose
    forced = pl.read_bvh(toy, drop_reference_pose=True)
    assert forced.n_frames == 2 and forced.dropped_reference_pose and forced.positions.shape == (2, 2, 3)
    np.testing.assert_allclose(forced.positions[0, 1], [11, 0, 0], atol=1e-12)
    # A rest pose followed by captured (fractional) angles, as in CMU files: dropped.
    captured = write(TOY.replace("10 0 0 0 0 0 90 90 0", "10 0 0 0.5 0 0 89.25 90.1 0")
                        .replace("10 0 0 90 0 0 90 90 0", "10 0 0 88.8 0.3 0 90 90.7 0"), "cmu_like.bvh")
    auto = pl.read_bvh(captured)
    assert auto.n_frames == 2 and auto.dropped_reference_pose
    assert pl.read_bvh(captured, drop_reference_pose=False).n_frames == 3
    with pytest.raises(E.ParameterError, match="drop_reference_pose must be"):
        pl.read_bvh(captured, drop_reference_pose="yes")


def test_first_line_of_every_cmu_file_is_a_reference_pose():
    from paper_lib.data.bvh import is_reference_pose

    for trial in pl.registry():
        m = pl.load_trial(trial, drop_reference_pose=False)
        assert is_reference_pose(m.skeleton, m.values[0]), trial
        assert not any(is_reference_pose(m.skeleton, row) for row in m.values[1:]), trial
        auto = pl.load_trial(trial)
        assert auto.dropped_reference_pose
        np.testing.assert_array_equal(auto.positions, m.positions[1:])


def test_resample_to_half_rate_keeps_every_other_frame(write):
    lines = TOY.replace("Frames: 3", "Frames: 5").replace("0.5", "0.25").rstrip("\n").split("\n")
    lines[-3:] = ["0 0 0 0 0 0 0 0 0", "1 0 0 10 0 0 20 0 0", "2 0 0 20 0 0 40 0 0",
                  "3 0 0 30 0 0 60 0 0", "4 0 0 40 0 0 80 0 0"]
    m = pl.read_bvh(write("\n".join(lines) + "\n"), drop_reference_pose=False)
    half = m.resample(2.0)
    assert half.n_frames == 3 and half.frame_time == 0.5
    np.testing.assert_allclose(half.positions, m.positions[::2], atol=1e-9)
    quarter_step = m.resample(8.0)  # slerp midway: 5 deg root turn, root x 0.5
    np.testing.assert_allclose(quarter_step.positions[1, 0], [0.5, 0, 0], atol=1e-9)
    with pytest.raises(E.ParameterError, match="fps"):
        m.resample(0)


@pytest.mark.parametrize("trial", sorted(pl.registry()))
def test_real_trials_parse_with_manifest_frame_counts(trial):
    info = pl.registry()[trial]
    m = pl.load_trial(trial)
    assert m.n_frames == info.frames - 1  # the T-pose line is dropped
    assert pl.load_trial(trial, drop_reference_pose=False).n_frames == info.frames
    assert m.positions.shape == (info.frames - 1, 31, 3)
    assert abs(m.frame_time - info.frame_time) < 1e-12


@pytest.mark.parametrize("trial", sorted(pl.registry()))
def test_bone_lengths_constant_on_real_data(trial):
    m = pl.load_trial(trial, include_end_sites=True)
    child = np.arange(1, len(m.names))
    lengths = np.linalg.norm(m.positions[:, child] - m.positions[:, m.parents[child]], axis=2)
    expected = m.bone_lengths()[child]
    nonzero = expected > 0
    rel = np.abs(lengths[:, nonzero] - expected[nonzero]) / expected[nonzero]
    assert rel.max() < 1e-9
    assert np.abs(lengths[:, ~nonzero]).max() < 1e-9


# --- bad input: one case each, with the file and line named --------------------------------

def _cut(text, marker):
    return text[: text.index(marker)]


BAD = {
    "empty": ("   \n", E.EmptyFileError, r":1: file is empty"),
    "cut_in_hierarchy": (_cut(TOY, "    End Site"), E.TruncatedHierarchyError, r":9: file ends inside joint 'A'"),
    "unknown_channel": (TOY.replace("Zrotation Xrotation Yrotation", "Zrotation Wrotation Yrotation"),
                        E.UnknownChannelError, r":9: unknown channel 'Wrotation' for joint 'A'"),
    "value_count": (TOY.replace("10 0 0 0 0 0 90 90 0", "10 0 0 0 0 0 90 90"), E.ValueCountError,
                    r":20: expected 9 values \(one per channel\), found 8"),
    "non_numeric": (TOY.replace("10 0 0 0 0 0 90 90 0", "10 0 0 0 zero 0 90 90 0"), E.NonNumericValueError,
                    r":20: expected a number, found 'zero'"),
    "nan": (TOY.replace("10 0 0 90 0 0 90 90 0", "10 0 0 90 nan 0 90 90 0"), E.NonFiniteValueError,
            r":21: expected a finite number, found 'nan'"),
    "inf": (TOY.replace("10 0 0 90 0 0 90 90 0", "10 0 0 90 0 -inf 90 90 0"), E.NonFiniteValueError,
            r":21: expected a finite number, found '-inf'"),
    "frame_count": (TOY.replace("Frames: 3", "Frames: 4"), E.FrameCountError,
                    r":17: 'Frames: 4' but the file holds 3 motion lines"),
    "missing_motion": (_cut(TOY, "MOTION"), E.MissingMotionError, r"no 'MOTION' section"),
    "bad_frame_time": (TOY.replace("Frame Time: 0.5", "Frame Time: fast"), E.MotionHeaderError,
                       r":18: expected a positive frame time"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_input_names_file_and_line(write, case):
    text, exc, message = BAD[case]
    path = write(text, f"{case}.bvh")
    with pytest.raises(exc, match=message) as info:
        pl.read_bvh(path)
    assert str(path) in str(info.value)
    assert isinstance(info.value, pl.PaperLibError)


def test_missing_file_is_a_paper_lib_error(tmp_path):
    with pytest.raises(pl.PaperLibError, match="cannot read"):
        pl.read_bvh(tmp_path / "nope.bvh")


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(-180, 180), min_size=6, max_size=6))
def test_bone_lengths_are_kept_for_any_rotation(tmp_path_factory, angles):
    values = [1.0, 2.0, 3.0, *angles]
    path = tmp_path_factory.mktemp("fk") / "toy.bvh"
    head = TOY[: TOY.index("Frames:")]
    path.write_text(head + "Frames: 1\nFrame Time: 0.1\n" + " ".join(f"{v:.6f}" for v in values) + "\n")
    m = pl.read_bvh(path, drop_reference_pose=False, include_end_sites=True)
    child = np.arange(1, 3)
    got = np.linalg.norm(m.positions[0, child] - m.positions[0, m.parents[child]], axis=1)
    np.testing.assert_allclose(got, m.bone_lengths()[child], rtol=1e-9)
    np.testing.assert_allclose(m.positions[0, 0], [1, 2, 3])
    assert m.body.names == m.names and np.array_equal(m.body.parents, m.parents)

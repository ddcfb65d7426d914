"""BVH writing, the inverse of reading: rotations solved from joint positions."""
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import paper_lib as pl
from paper_lib.data.bvh_writer import bvh_text, solve_rotations, write_bvh
from paper_lib.errors import ParameterError


@pytest.fixture(scope="module")
def walk():
    return pl.load_trial("16_32")


@pytest.fixture(scope="module")
def synthesised(walk, tmp_path_factory):
    model = pl.ShapeSpace().fit(walk).at(30)
    poses = model.travel(model.poses(model.synthesize(600)))
    path = write_bvh(tmp_path_factory.mktemp("bvh") / "walk.bvh", model.template_, poses, model.frame_time_)
    return model, poses, path


def test_captured_positions_round_trip_exactly(walk, tmp_path):
    path = write_bvh(tmp_path / "copy.bvh", walk, walk.positions, walk.frame_time)
    back = pl.read_bvh(path)
    assert back.n_frames == walk.n_frames and not back.dropped_reference_pose
    assert back.names == walk.names and back.skeleton.channels == walk.skeleton.channels
    np.testing.assert_allclose(back.skeleton.offsets, walk.skeleton.offsets, atol=1e-9)
    np.testing.assert_allclose(back.positions, walk.positions, atol=1e-5)
    assert back.frame_time == walk.frame_time


def test_synthesised_walk_round_trips_within_2_percent_of_height(synthesised):
    model, poses, path = synthesised
    back = pl.read_bvh(path)
    height = np.ptp(model.template_.positions[..., 1])
    error = np.linalg.norm(back.positions - poses, axis=2)
    assert error.mean() < 0.02 * height
    assert back.frame_time == pytest.approx(model.frame_time_)


def test_an_independent_parser_reads_the_same_skeleton_and_frames(synthesised):
    from bvh import Bvh

    model, poses, path = synthesised
    parsed = Bvh(path.read_text())
    names = [n for n, end in zip(model.template_.skeleton.names, model.template_.skeleton.is_end_site) if not end]
    assert parsed.get_joints_names() == names
    for name, chans in zip(model.template_.skeleton.names, model.template_.skeleton.channels):
        if chans:
            assert parsed.joint_channels(name) == list(chans)
    assert parsed.nframes == len(poses)
    assert parsed.frame_time == pytest.approx(model.frame_time_)


def test_the_root_travels_at_the_training_speed(synthesised, walk):
    _, poses, path = synthesised
    back = pl.read_bvh(path)
    seconds = (back.n_frames - 1) * back.frame_time
    speed = np.linalg.norm((back.positions[-1, 0] - back.positions[0, 0])[[0, 2]]) / seconds
    onset = pl.MotionModel(n_clusters=2, k_max=3).fit(walk).gait_onset()
    steady = np.linalg.norm((walk.positions[-1, 0] - walk.positions[onset, 0])[[0, 2]]) / (
        (walk.n_frames - 1 - onset) * walk.frame_time)
    assert abs(speed - steady) < 0.1 * steady


def test_no_joint_turns_by_a_jump_between_frames(synthesised):
    _, _, path = synthesised
    back = pl.read_bvh(path)
    col = 0
    for chans in back.skeleton.channels:
        rot = [i for i, c in enumerate(chans) if c.endswith("rotation")]
        if rot:
            seq = "".join(chans[i][0] for i in rot)
            r = Rotation.from_euler(seq, back.values[:, [col + i for i in rot]], degrees=True)
            step = np.degrees((r[1:] * r[:-1].inv()).magnitude())
            assert step.max() < 20, chans  # a 120 fps walk turns no joint by 20 degrees in a frame
            assert np.abs(np.diff(back.values[:, [col + i for i in rot]], axis=0)).max() < 180  # unwrapped
        col += len(chans)


def test_bad_input_writes_nothing(walk, tmp_path):
    with pytest.raises(ParameterError, match=r"positions must be \(frames, 31, 3\)"):
        write_bvh(tmp_path / "a.bvh", walk, walk.positions[:, :5], walk.frame_time)
    bad = walk.positions.copy()
    bad[3, 4, 1] = np.nan
    with pytest.raises(ParameterError, match="NaN"):
        write_bvh(tmp_path / "b.bvh", walk, bad, walk.frame_time)
    with pytest.raises(ParameterError, match=r"\.bvh"):
        write_bvh(tmp_path / "c.txt", walk, walk.positions, walk.frame_time)
    with pytest.raises(ParameterError, match="frame_time"):
        bvh_text(walk.skeleton, solve_rotations(walk, walk.positions[:2]), 0)
    assert list(tmp_path.iterdir()) == []

"""BVH files from the wild: other skeletons, channel orders, separators, line ends, a byte-order
mark, frame rates and units (fixtures written by tests/bvh_fixtures.py), and motions without a
cycle. Positions are checked against an independent forward kinematics and every file is fitted."""
import json

import numpy as np
import pytest

import paper_lib as pl
from paper_lib.errors import ParameterError

import bvh_fixtures as fx

LAYOUTS = {
    "21 joints, ZXY, tabs, CRLF, BOM, 30 fps": fx.Layout(order="ZXY", sep="\t", newline="\r\n", bom=True, fps=30),
    "51 joints, XYZ, spaces, LF, 60 fps, cm": fx.Layout(fingers=True, order="XYZ", sep="   ", fps=60, scale=2.54),
    "21 joints, XYZ, root rotations first, CRLF, 60 fps": fx.Layout(order="XYZ", root_rotation_first=True,
                                                                     newline="\r\n", fps=60),
    "51 joints, ZXY, tabs, LF, BOM, 30 fps, cm": fx.Layout(fingers=True, order="ZXY", sep="\t", bom=True, fps=30,
                                                            scale=2.54),
}


@pytest.fixture(params=sorted(LAYOUTS), scope="module")
def written(request, tmp_path_factory):
    layout = LAYOUTS[request.param]
    path = tmp_path_factory.mktemp("wild") / "motion.bvh"
    n = int(3 * layout.fps)  # three periods of 1 s
    joints, values = fx.write(path, layout, n)
    return layout, path, joints, values


def test_every_frame_is_kept_and_positions_match_independent_kinematics(written):
    layout, path, joints, values = written
    m = pl.read_bvh(path)
    assert m.n_frames == len(values) and not m.dropped_reference_pose  # the first line is a real pose
    assert m.names == tuple(j.name for j in joints)
    assert m.frame_time == pytest.approx(1 / layout.fps, rel=1e-5)  # written with 7 decimals
    np.testing.assert_allclose(m.positions, fx.forward_kinematics(layout, joints, values), atol=1e-5 * layout.scale)


def test_every_layout_fits_and_finds_the_period(written):
    layout, path, _, _ = written
    model = pl.MotionModel().fit(pl.read_bvh(path))
    assert abs(model.data_period_.frames - layout.fps) <= 1  # 1 s, at the file's rate
    assert model.cycle_ and model.warnings() == []
    json.loads(json.dumps(model.summary(), allow_nan=False))


def test_skeleton_sizes():
    assert len(fx.skeleton()) == 21 and len(fx.skeleton(fingers=True)) == 51


def test_a_motion_without_a_cycle_is_said_to_be_one(gesture_bvh):
    model = pl.MotionModel().fit(pl.read_bvh(gesture_bvh))
    assert model.data_period_ is None
    summary = model.summary()
    assert summary["data_period_frames"] is None
    assert any("not periodic" in w for w in summary["warnings"])
    json.loads(json.dumps(summary, allow_nan=False))
    sampled = model.synthesize(50, mode="sample")
    assert sampled.shape == (50, model.pdm_.n_modes_)
    with pytest.raises(ParameterError, match="the cycle mode needs a cycl.*use mode=.sample."):
        model.synthesize(50)

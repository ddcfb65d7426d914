import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import paper_lib as pl
from paper_lib.cli import missing_requirements
from paper_lib.errors import ParameterError
from paper_lib.shapes import shape_matrix


@pytest.fixture(scope="module")
def walk():
    return pl.load_trial("16_32")


@pytest.mark.parametrize("alignment", ["none", "root-horizontal", "procrustes"])
def test_alignment_round_trips_to_world_positions(walk, alignment):
    ts = shape_matrix(walk, alignment)
    assert ts.X.shape == (walk.n_frames, 3 * 31)
    back = ts.to_poses(ts.X, frames=np.arange(walk.n_frames))
    np.testing.assert_allclose(back, walk.positions, atol=1e-9)


def test_root_horizontal_removes_travel_but_keeps_height(walk):
    P = shape_matrix(walk, "root-horizontal").to_poses(shape_matrix(walk, "root-horizontal").X)
    np.testing.assert_allclose(P[:, 0, [0, 2]], 0, atol=1e-12)
    np.testing.assert_allclose(P[:, 0, 1], walk.positions[:, 0, 1])


def test_procrustes_frames_are_rigidly_aligned(walk):
    ts = shape_matrix(walk, "procrustes")
    P = ts.to_poses(ts.X)
    np.testing.assert_allclose(P.mean(axis=1), 0, atol=1e-9)
    sizes = np.linalg.norm(P, axis=(1, 2))
    np.testing.assert_allclose(sizes, sizes[0], rtol=1e-9)  # same scale for every frame
    np.testing.assert_allclose(np.linalg.det(ts.rotation), 1, atol=1e-9)  # rotations, not reflections


def test_sequences_are_kept_apart():
    run = pl.load_trial("16_35")
    fast = pl.load_trial("16_46")
    ts = shape_matrix([run, fast])
    assert ts.lengths == (162, 136)
    parts = ts.split(np.arange(ts.n_frames))
    assert [len(p) for p in parts] == [162, 136]


def test_bad_alignment():
    with pytest.raises(ParameterError, match="alignment must be one of"):
        shape_matrix(pl.load_trial("16_35"), "sideways")


TOY = """HIERARCHY
ROOT R
{
 OFFSET 0 0 0
 CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
 JOINT A
 {
  OFFSET 0 2 0
  CHANNELS 3 Yrotation Xrotation Zrotation
  JOINT B
  {
   OFFSET 1.5 0 0.5
   CHANNELS 3 Xrotation Zrotation Yrotation
   End Site
   {
    OFFSET 0 0 1
   }
  }
 }
}
MOTION
Frames: 1
Frame Time: 0.1
"""


@settings(max_examples=40, deadline=None)
@given(st.lists(st.floats(-180, 180), min_size=12, max_size=12))
def test_bone_lengths_are_kept_for_any_rotation(tmp_path_factory, angles):
    values = [1.0, 2.0, 3.0, *angles[:3], *angles[3:6], *angles[6:9]]
    path = tmp_path_factory.mktemp("fk") / "toy.bvh"
    path.write_text(TOY + " ".join(f"{v:.6f}" for v in values) + "\n")
    m = pl.read_bvh(path, drop_reference_frame=False, include_end_sites=True)
    child = np.arange(1, 4)
    got = np.linalg.norm(m.positions[0, child] - m.positions[0, m.parents[child]], axis=1)
    np.testing.assert_allclose(got, m.bone_lengths()[child], rtol=1e-9)
    np.testing.assert_allclose(m.positions[0, 0], [1, 2, 3])


def test_notebook_with_a_missing_extra_is_skipped(tmp_path):
    nb = tmp_path / "x.ipynb"
    nb.write_text(json.dumps({"metadata": {"paper_lib": {"requires": ["numpy", "no_such_module_here"]}}}))
    assert missing_requirements(nb) == ["no_such_module_here"]
    nb.write_text(json.dumps({"metadata": {}}))
    assert missing_requirements(nb) == []

"""Steps 1-2: shape vectors and alignment."""
import numpy as np
import pytest

import paper_lib as pl
from paper_lib.errors import ParameterError
from paper_lib.method.shapes import shape_matrix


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


def test_several_subjects_are_scaled_to_the_first_ones_height():
    from paper_lib.method.shapes import size_scales, standing_height

    a, b = pl.load_trial("07_01"), pl.load_trial("35_01")
    scales = size_scales([a, b])
    assert scales[0] == 1 and scales[1] == pytest.approx(standing_height(a) / standing_height(b))
    ts = shape_matrix([a, b], "root-horizontal")
    assert ts.size_scale == tuple(scales)
    second = ts.to_poses(ts.X[a.n_frames:])
    np.testing.assert_allclose(np.ptp(second[..., 1], axis=1), scales[1] * np.ptp(b.positions[..., 1], axis=1))
    assert size_scales([a, b], "none").tolist() == [1, 1]
    same = [pl.load_trial("16_35"), pl.load_trial("16_46")]  # one subject, one skeleton: left alone
    assert size_scales(same).tolist() == [1, 1] and size_scales(same, "height").tolist() == [1, 1]
    with pytest.raises(ParameterError, match="size must be one of"):
        size_scales([a], "tall")

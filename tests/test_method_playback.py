"""Step 8: curves through the key frames, roughness, bone-length error."""
import numpy as np
import pytest

from paper_lib.errors import ParameterError
from paper_lib.method.playback import bone_length_error, roughness, through_keys


def test_linear_curve_hits_the_key_frames_at_their_times():
    keys = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])
    out = through_keys(keys, np.full(4, 2.0), np.arange(8))
    np.testing.assert_allclose(out[::2], keys)
    np.testing.assert_allclose(out[1], [0.5, 0])
    timed = through_keys(keys, [2, 1, 1, 1], np.arange(6))
    np.testing.assert_allclose(timed[1], [0.5, 0])
    np.testing.assert_allclose(timed[4], keys[3])
    np.testing.assert_allclose(timed[5], keys[0])  # closed: time wraps round to the first key
    held = through_keys(keys, [1, 1, 1, 1], [10], closed=False)
    np.testing.assert_allclose(held[0], keys[-1])
    with pytest.raises(ParameterError, match="one positive finite number per key frame"):
        through_keys(keys, [1, 0, 1, 1], [0])


def test_cubic_curve_passes_through_the_keys_and_is_smoother():
    angles = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    keys = np.c_[np.cos(angles), np.sin(angles)]
    durations = np.full(8, 10.0)
    t = np.arange(200)
    linear = through_keys(keys, durations, t)
    cubic = through_keys(keys, durations, t, curve="cubic")
    np.testing.assert_allclose(cubic[::10][:8], keys, atol=1e-12)
    np.testing.assert_allclose(cubic[:80], cubic[80:160], atol=1e-12)  # periodic
    assert roughness(cubic, 1.0) < 0.2 * roughness(linear, 1.0)
    radius = np.linalg.norm(cubic, axis=1)
    assert np.abs(radius - 1).max() < np.abs(np.linalg.norm(linear, axis=1) - 1).max()
    with pytest.raises(ParameterError, match="curve must be one of"):
        through_keys(keys, durations, t, curve="quintic")


def test_bone_length_error_of_a_stretched_bone():
    parents = np.array([-1, 0, 1])
    lengths = np.array([0.0, 1.0, 2.0])
    pose = np.array([[[0, 0, 0], [1, 0, 0], [1, 2, 0]], [[0, 0, 0], [1.1, 0, 0], [1.1, 2.2, 0]]], dtype=float)
    np.testing.assert_allclose(bone_length_error(pose, parents, lengths), [0.0, 0.1])

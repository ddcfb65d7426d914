"""The tolerances regenerated outputs are compared by (paper_lib.repro.tolerance): they pass
rounding noise, a sub-pixel shift and a last printed digit, and fail every real change."""
import base64
import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from paper_lib.repro.tolerance import compare_pixels, decode_png, settle, text_difference  # noqa: E402


def _drawing(line_shift=0.0, box_shift=0.0, box=True, colour="C1", bend=0.0):
    """A small figure as pixels: a curve, a rectangle and a label; shifts in pixels."""
    fig, ax = plt.subplots(figsize=(3, 2), dpi=100)
    ax.set(xlim=(0, 300), ylim=(0, 200))
    ax.set_position([0, 0, 1, 1])
    ax.set_axis_off()
    x = np.linspace(10, 290, 50)
    ax.plot(x + line_shift, 100 + 40 * np.sin(x / 40) + bend * (x > 150), lw=1.0, color="C0")
    if box:
        ax.add_patch(Rectangle((60 + box_shift, 30), 50, 40, fill=False, lw=0.9, color=colour))
    ax.text(200, 170, "k = 30", fontsize=9)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    plt.close(fig)
    return decode_png(buffer.getvalue())[..., :3]


def test_identical_images_are_identical():
    a = _drawing()
    result = compare_pixels(a, a.copy())
    assert result.identical and result.within


@pytest.mark.parametrize("shift", [0.3, 0.5, 1.0])
def test_a_line_moved_by_up_to_a_pixel_is_within_tolerance(shift):
    result = compare_pixels(_drawing(line_shift=shift, box_shift=shift), _drawing())
    assert result.changed > 0 and result.within, result.describe("drawing")


@pytest.mark.parametrize("change", [dict(box_shift=3.0), dict(box=False), dict(colour="C2"), dict(bend=3.0),
                                    dict(line_shift=2.5)])
def test_a_moved_missing_recoloured_or_changed_element_is_beyond(change):
    result = compare_pixels(_drawing(**change), _drawing())
    assert not result.within, change
    assert result.beyond > 0 and "beyond tolerance" in result.describe("drawing")


def test_a_different_size_is_beyond():
    a = _drawing()
    assert not compare_pixels(a[:-1], a).within


def test_gif_frames_are_compared_one_by_one():
    a = np.stack([_drawing(), _drawing(line_shift=5)])
    b = a.copy()
    b[1] = _drawing(line_shift=0.4)
    assert not compare_pixels(a, b).within  # the second frame moved by 4.6 pixels
    assert compare_pixels(a, a).identical


@pytest.mark.parametrize("new, old", [
    ("0.159", "0.158"), ("0.64% of height", "0.63% of height"), ("-0.000", "0.000"), ("+0.0%", "-0.0%"),
    ("period 86.072 frames", "period 86.071 frames"), ("1.2e-05", "1.1e-05"), ("0.1", "0.10"),
    ("16_32 at k = 30: 0.5", "16_32 at k = 30: 0.4"),
])
def test_a_change_in_the_last_printed_digit_passes(new, old):
    assert text_difference(new, old) is None


@pytest.mark.parametrize("new, old, why", [
    ("0.160", "0.158", "more than one unit"), ("k = 29", "k = 30", "whole number"), ("63%", "64%", "whole number"),
    ("30.0", "30", "whole number"), ("holds", "partly", "text differs"), ("16_31", "16_32", "text differs"),
    ("[0, 2, 5]", "[0, 2, 5, 4]", "text differs"), ("+0.1%", "-0.1%", "more than one unit"),
])
def test_a_real_change_fails(new, old, why):
    assert why in text_difference(new, old)


@settings(max_examples=200, deadline=None)
@given(st.floats(-1e4, 1e4, allow_nan=False), st.integers(1, 6), st.floats(0, 0.999))
def test_any_value_within_one_unit_of_the_last_digit_passes(x, decimals, fraction):
    unit = 10.0 ** -decimals
    assert text_difference(f"{x + fraction * unit:.{decimals}f}", f"{x:.{decimals}f}") is None


@settings(max_examples=200, deadline=None)
@given(st.floats(-1e4, 1e4, allow_nan=False), st.integers(1, 6), st.floats(2.001, 100))
def test_any_value_two_units_away_fails(x, decimals, units):
    unit = 10.0 ** -decimals
    assert text_difference(f"{x + units * unit:.{decimals}f}", f"{x:.{decimals}f}") is not None


def _png(pixels) -> str:
    import imageio.v3 as iio

    return base64.b64encode(iio.imwrite("<bytes>", pixels, extension=".png")).decode()


def test_settle_keeps_what_is_within_tolerance_and_reports_the_rest():
    ref = [{"output_type": "stream", "name": "stdout", "text": "mean p_ii 0.912\n"},
           {"output_type": "execute_result", "execution_count": 3, "metadata": {},
            "data": {"text/plain": "<Figure>", "image/png": _png(_drawing())}}]
    near = [{"output_type": "stream", "name": "stdout", "text": "mean p_ii 0.913\n"},
            {"output_type": "execute_result", "execution_count": 9, "metadata": {},
             "data": {"text/plain": "<Figure>", "image/png": _png(_drawing(line_shift=0.4))}}]
    settled, problems = settle(near, ref)
    assert problems == []
    assert settled[0]["text"] == ref[0]["text"] and settled[1]["data"] == ref[1]["data"]
    far = [dict(near[0], text="mean p_ii 0.920\n"),
           dict(near[1], data={"text/plain": "<Figure>", "image/png": _png(_drawing(box=False))})]
    settled, problems = settle(far, ref)
    assert len(problems) == 2 and settled[0]["text"] == "mean p_ii 0.920\n"
    assert settle(near[:1], ref)[1] == ["the outputs differ in number or kind"]

"""Periods: the training motion's own period and the model's cycle period (claim 4).

The paper claims that at the natural number of clusters the model's cyclic period equals
that of the training motion. The model's period is the sum of expected dwell times along
the cycle (:meth:`MarkovChain.cycle_period`). The data's period is measured here from the
reduced trajectory b(t) itself by autocorrelation:

    r(L) = sum_t <b_t - mean, b_{t+L} - mean> / (n - L),   normalised by r(0),

pooled over sequences (each lag uses only pairs inside one sequence). The period is the
earliest local maximum of r in [min_period, max_fraction x longest sequence] that reaches
``peak_ratio`` (0.9) of the highest one there: the earliest, because multiples of the period
peak as high. For gait it is one full stride (left and right step), since a half stride
mirrors the limbs and correlates poorly.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from .._validation import as_data_matrix, check_range


#: Two periods within this fraction of each other count as equal (the claims protocol's
#: tolerance for claim 4, and the model's period warning).
EQUAL_PERIOD = 0.1


@dataclass(frozen=True)
class PeriodEstimate:
    frames: int
    lags: np.ndarray
    autocorrelation: np.ndarray

    def seconds(self, frame_time: float) -> float:
        return self.frames * frame_time


def data_period(sequences, min_period: int = 36, max_fraction: float = 0.75,
                peak_ratio: float = 0.9, max_period: int | None = None) -> PeriodEstimate:
    """Period in frames of one or more reduced trajectories (see module docstring).

    ``min_period`` defaults to 36 frames (0.3 s at 120 fps), shorter than any human stride.
    ``max_period``, when given, caps the lags searched below ``max_fraction`` of the longest
    sequence (for long synthetic sequences whose phase drifts, e.g. sampled dwell times).
    """
    if isinstance(sequences, np.ndarray):
        sequences = [sequences]
    sequences = [as_data_matrix(s, name="trajectory", min_rows=2) for s in sequences]
    check_range("min_period", min_period, 1, integer=True)
    check_range("max_fraction", max_fraction, 0, 1, low_open=True, high_open=True)
    check_range("peak_ratio", peak_ratio, 0, 1, low_open=True)
    longest = max(len(s) for s in sequences)
    max_lag = int(max_fraction * longest)
    if max_period is not None:
        max_lag = min(max_lag, check_range("max_period", max_period, 1, integer=True) + 1)
    if max_lag <= min_period + 1:
        raise ParameterError(
            f"the longest sequence ({longest} frames) is too short to measure a period of at least "
            f"{min_period} frames")
    mean = np.concatenate(sequences).mean(axis=0)
    lags = np.arange(max_lag + 1)
    num = np.zeros(len(lags))
    pairs = np.zeros(len(lags))
    for s in sequences:
        n = len(s)
        f = np.fft.rfft(s - mean, n=2 * n, axis=0)  # zero-padded: linear, not circular, correlation
        ac = np.fft.irfft(f * f.conj(), n=2 * n, axis=0)[:n].sum(axis=1)
        m = min(n, len(lags))
        num[:m] += ac[:m]
        pairs[:m] += n - np.arange(m)
    r = np.divide(num, pairs, out=np.zeros_like(num), where=pairs > 0)
    r = r / r[0]
    inner = np.arange(max(min_period, 1), max_lag)
    peaks = inner[(r[inner] >= r[inner - 1]) & (r[inner] >= r[inner + 1])]
    if len(peaks) == 0:
        raise ParameterError("no periodicity found: the autocorrelation has no peak in the allowed lags")
    best = r[peaks].max()
    return PeriodEstimate(frames=int(peaks[r[peaks] >= peak_ratio * best][0]), lags=lags, autocorrelation=r)


def min_period_frames(frame_time: float, seconds: float = 0.3) -> int:
    """The shortest period searched for, in frames: 0.3 s is shorter than any human stride,
    at whatever frame rate."""
    return max(2, int(round(seconds / frame_time)))


def mean_return_time(labels, state: int) -> float:
    """Mean frames between successive entries into ``state``: the period of a label sequence
    whose timing is random (sampled dwell times), where autocorrelation smears."""
    labels = np.asarray(labels)
    entries = np.flatnonzero((labels[1:] == state) & (labels[:-1] != state)) + 1
    if len(entries) < 2:
        raise ParameterError(f"state {state} is entered fewer than twice: no return time")
    return float(np.diff(entries).mean())


def gait_onset(motion, fraction: float = 0.8, window: float = 0.25) -> int:
    """First frame from which the root's horizontal speed stays above ``fraction`` of the
    steady speed (the median over the second half of the trial), smoothed over ``window``
    seconds. Frames before it are the start-up (standing, first steps)."""
    check_range("fraction", fraction, 0, 1, low_open=True, high_open=True)
    xz = motion.positions[:, 0, [0, 2]]
    step = np.linalg.norm(np.diff(xz, axis=0), axis=1) / motion.frame_time
    speed = np.r_[step[0], step]
    w = max(1, int(round(window / motion.frame_time)))
    box = np.ones(w)
    speed = np.convolve(speed, box, mode="same") / np.convolve(np.ones_like(speed), box, mode="same")
    steady = np.median(speed[len(speed) // 2:])
    slow = np.flatnonzero(speed[: len(speed) - w] < fraction * steady)
    return int(slow[-1] + 1) if len(slow) else 0

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from paper_lib.clustering import cost_curve, natural_k
from paper_lib.csspdm import CSSPDM
from paper_lib.errors import PaperLibError, ParameterError
from paper_lib.markov import MarkovChain
from paper_lib.pdm import LinearPDM
from paper_lib.periods import data_period
from paper_lib.playback import interpolate

from synthetic import figure_eight, loop


def fit_chain(X, k, seed=0):
    pdm = LinearPDM(0.9).fit(X)
    B = pdm.project(X)
    cs = CSSPDM(k, random_state=seed).fit(B)
    return pdm, B, cs, MarkovChain(k).fit(cs.labels_)


def test_loop_cycle_visits_clusters_in_loop_order_with_the_loop_period():
    X = loop(period=100)
    pdm, B, cs, chain = fit_chain(X, 12)
    assert pdm.n_modes_ == 2
    cycle = chain.dominant_cycle()
    assert sorted(cycle) == list(range(12))  # every cluster lies on the loop
    angles = np.unwrap([np.arctan2(*cs.patches_[s].mean[::-1]) for s in cycle + cycle[:1]])
    steps = np.diff(angles)
    assert np.all(steps > 0) or np.all(steps < 0)  # one direction round the loop
    assert abs(abs(angles[-1] - angles[0]) - 2 * np.pi) < 1e-6  # exactly once round
    assert abs(chain.cycle_period(cycle) - 100) < 10
    assert abs(data_period(B).frames - 100) <= 1
    for p in chain.paths():  # from any start the argmax path settles on that cycle
        r = int(np.argmin(p.cycle))
        assert p.cycle[r:] + p.cycle[:r] == cycle


def test_figure_eight_first_order_chain_keeps_one_lobe():
    # Known limitation of a first-order chain: the crossing cluster has two successors and
    # argmax always takes the same one, so the cycle is one lobe, half the true period.
    X = figure_eight(period=100)
    _, B, _, chain = fit_chain(X, 12)
    cycle = chain.dominant_cycle()
    assert 4 <= len(cycle) < 12
    assert abs(chain.cycle_period(cycle) - 50) < 5
    assert abs(data_period(B).frames - 100) <= 1
    assert all(chain.counts_[a, b] > 0 for a, b in zip(cycle, cycle[1:] + cycle[:1]))


def test_state_never_left_is_an_explicit_dead_end():
    chain = MarkovChain(4).fit([np.array([0, 0, 1, 1, 2, 0, 1, 2, 3])])
    assert chain.dead_ends_ == (3,)
    assert chain.transitions_[3, 3] == 1.0 and chain.dwell_times()[3] == np.inf
    path = chain.highest_probability_path(3)
    assert path.cycle == () and path.dead_end == 3
    assert chain.highest_probability_path(0).cycle == (0, 1, 2)


def test_join_of_two_sequences_is_not_a_transition():
    chain = MarkovChain(4).fit([np.array([0, 0, 1, 1]), np.array([2, 2, 3, 3])])
    assert chain.counts_[1, 2] == 0
    assert chain.counts_.sum() == 6
    assert set(chain.dead_ends_) == {1, 3}


def test_dwell_times_and_cycle_period():
    chain = MarkovChain(2).fit([np.array([0, 0, 0, 1, 0, 0, 0, 1, 0])])
    np.testing.assert_allclose(chain.transitions_, [[4 / 6, 2 / 6], [1, 0]])
    np.testing.assert_allclose(chain.dwell_times(), [3, 1])
    assert chain.cycle_period(chain.dominant_cycle()) == pytest.approx(4)
    np.testing.assert_array_equal(chain.cycle_order((1, 0)), [1, 0])


def test_sampled_dwell_times_match_the_chain():
    chain = MarkovChain(2).fit([np.array([0] * 9 + [1] * 9 + [0] * 9 + [1] * 9)])
    s = chain.sample(20000, start=0, random_state=1)
    edges = np.flatnonzero(np.diff(np.r_[-1, s, -1]) != 0)
    starts, runs = edges[:-1], np.diff(edges)
    for state in (0, 1):
        mean_run = runs[s[starts] == state].mean()
        assert abs(mean_run - chain.dwell_times()[state]) < 0.1 * chain.dwell_times()[state]


@settings(max_examples=50, deadline=None)
@given(st.lists(st.lists(st.integers(0, 5), min_size=1, max_size=40), min_size=1, max_size=4))
def test_transition_rows_sum_to_one(seqs):
    chain = MarkovChain(6).fit([np.array(s) for s in seqs])
    np.testing.assert_allclose(chain.transitions_.sum(axis=1), 1.0)
    assert np.all(chain.transitions_ >= 0)


def test_projection_is_idempotent_and_respects_bounds():
    X = loop()
    pdm, B, cs, _ = fit_chain(X, 8)
    far = 3 * X[:50] + 1.0
    once = pdm.closest_allowable(far)
    np.testing.assert_allclose(pdm.closest_allowable(once), once, atol=1e-9)
    assert np.all(np.abs(pdm.project(once)) <= pdm.limits_ + 1e-9)
    Bfar = 2.5 * B[:50]
    c1, which = cs.closest_allowable(Bfar)
    c2, _ = cs.closest_allowable(c1)
    np.testing.assert_allclose(c2, c1, atol=1e-9)
    assert cs.is_allowable(c1).all()
    for i, w in enumerate(which):
        assert np.all(np.abs(cs.patches_[w].coefficients(c1[i])) <= cs.patches_[w].bounds + 1e-9)


def test_same_seed_same_results():
    X = loop(seed=3)
    a = cost_curve(LinearPDM(0.9).fit(X).project(X), k_max=10, random_state=5)
    b = cost_curve(LinearPDM(0.9).fit(X).project(X), k_max=10, random_state=5)
    np.testing.assert_array_equal(a.costs, b.costs)
    _, _, cs1, _ = fit_chain(X, 8, seed=2)
    _, _, cs2, _ = fit_chain(X, 8, seed=2)
    np.testing.assert_array_equal(cs1.labels_, cs2.labels_)


def test_natural_k_gain_rule_on_a_known_curve():
    costs = np.array([100.0, 40, 20, 10, 5, 4.5, 4.2, 4.0, 3.9])
    # gains: 60, 20, 10, 5, .5, .3, .2, .1; tol 2% of 100 = 2 -> the last big gain is k=4 -> 5
    assert natural_k(np.arange(1, 10), costs, tol=0.02) == 5
    assert natural_k(np.arange(1, 10), costs, rule="kneedle") in (3, 4)


def test_pdm_keeps_modes_by_variance():
    rng = np.random.default_rng(0)
    X = rng.normal(size=(500, 3)) * [10.0, 3.0, 1.0]
    assert LinearPDM(0.5).fit(X).n_modes_ == 1
    assert LinearPDM(0.95).fit(X).n_modes_ == 2
    assert LinearPDM(1.0).fit(X).n_modes_ == 3


def test_interpolation_hits_the_key_frames():
    keys = np.array([[0.0, 0], [1, 0], [1, 1], [0, 1]])
    out = interpolate(keys, 8)
    np.testing.assert_allclose(out[::2], keys)
    np.testing.assert_allclose(out[1], [0.5, 0])
    timed = interpolate(keys, 5, durations=[2, 1, 1, 1])
    np.testing.assert_allclose(timed[1], [0.5, 0])


@pytest.mark.parametrize("call, message", [
    (lambda X: CSSPDM(1000).fit(X[:, :2]), "n_clusters=1000 is larger than the number of frames"),
    (lambda X: cost_curve(X[:20, :2], k_max=40), "k_max=40 is larger than the number of frames"),
    (lambda X: MarkovChain(3).fit([np.array([], dtype=int)]), "at least one frame"),
    (lambda X: LinearPDM().fit(np.where(np.arange(X.size).reshape(X.shape) == 77, np.nan, X)), "NaN"),
    (lambda X: LinearPDM(variance_kept=0).fit(X), r"variance_kept must be in \(0, 1\]"),
    (lambda X: LinearPDM(variance_kept=1.5).fit(X), r"variance_kept must be in \(0, 1\]"),
    (lambda X: CSSPDM(3, fuzziness=1.0).fit(X), r"fuzziness must be in \(1"),
    (lambda X: MarkovChain(2).fit([np.array([0, 2])]), r"labels must be integers in \[0, 1\]"),
])
def test_bad_parameters_raise_clear_errors(call, message):
    with pytest.raises(ParameterError, match=message) as info:
        call(loop())
    assert isinstance(info.value, PaperLibError)


def test_max_period_caps_the_search():
    B = loop(period=100, cycles=6)
    assert data_period(B).frames == 100
    with pytest.raises(ParameterError, match="no periodicity"):
        data_period(B, max_period=80)


def test_mean_return_time():
    from paper_lib.periods import mean_return_time

    assert mean_return_time([0, 0, 1, 2, 0, 1, 1, 2, 2, 0, 1, 0], 0) == 3.5  # entries at 4, 9, 11
    with pytest.raises(ParameterError, match="fewer than twice"):
        mean_return_time([0, 1, 1], 0)


def test_cubic_curve_passes_through_the_keys_and_is_smoother():
    from paper_lib.playback import roughness, through_keys

    angles = np.linspace(0, 2 * np.pi, 8, endpoint=False)
    keys = np.c_[np.cos(angles), np.sin(angles)]
    durations = np.full(8, 10.0)
    t = np.arange(200)
    linear = through_keys(keys, durations, t)
    cubic = through_keys(keys, durations, t, kind="cubic")
    np.testing.assert_allclose(cubic[::10][:8], keys, atol=1e-12)
    np.testing.assert_allclose(cubic[:80], cubic[80:160], atol=1e-12)  # periodic
    assert roughness(cubic, 1.0) < 0.2 * roughness(linear, 1.0)
    radius = np.linalg.norm(cubic, axis=1)
    assert np.abs(radius - 1).max() < np.abs(np.linalg.norm(linear, axis=1) - 1).max()
    with pytest.raises(ParameterError, match="kind must be one of"):
        through_keys(keys, durations, t, kind="quintic")


def test_second_order_chain_keeps_both_lobes_of_a_figure_eight():
    from paper_lib.markov import SecondOrderChain

    X = figure_eight(period=100)
    _, B, cs, chain = fit_chain(X, 12)
    second = SecondOrderChain(12).fit([cs.labels_])
    cycle = second.dominant_cycle()
    assert len(cycle) > len(set(cycle))  # the crossing cluster is passed twice per period
    assert set(chain.dominant_cycle()) < set(cycle)  # the first-order lobe is part of it
    assert abs(chain.cycle_period(cycle) - 100) < 10  # first-order dwell times along the order-2 cycle
    assert abs(second.cycle_period(cycle) - 100) < 10  # its own per-context dwell times


def test_second_order_chain_counts_within_sequences():
    from paper_lib.markov import SecondOrderChain

    chain = SecondOrderChain(4).fit([np.array([0, 0, 1, 1, 2]), np.array([3, 3, 0, 0, 0, 1])])
    assert chain.counts_ == {(0, 1): {2: 1}, (3, 0): {1: 1}}
    assert chain.dwell_ == {(0, 1): 2.0, (3, 0): 3.0}  # first runs (no context) and last runs (cut) left out
    assert chain.next_state(1, 2) is None
    np.testing.assert_array_equal(SecondOrderChain.jumps([5, 5, 2, 2, 2, 5]), [5, 2, 5])

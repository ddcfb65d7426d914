"""Steps 6-7: the Markov chain over clusters and its highest-probability path."""
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from paper_lib.errors import ParameterError
from paper_lib.method.markov import MarkovChain, SecondOrderChain, canonical_cycle, runs
from paper_lib.method.periods import data_period

from synthetic import figure_eight, fit_chain, loop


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

def test_second_order_chain_keeps_both_lobes_of_a_figure_eight():
    X = figure_eight(period=100)
    _, B, cs, chain = fit_chain(X, 12)
    second = SecondOrderChain(12).fit([cs.labels_])
    cycle = second.dominant_cycle()
    assert len(cycle) > len(set(cycle))  # the crossing cluster is passed twice per period
    assert set(chain.dominant_cycle()) < set(cycle)  # the first-order lobe is part of it
    assert abs(chain.cycle_period(cycle) - 100) < 10  # first-order dwell times along the order-2 cycle
    assert abs(second.cycle_period(cycle) - 100) < 10  # its own per-context dwell times

def test_second_order_chain_counts_within_sequences():
    chain = SecondOrderChain(4).fit([np.array([0, 0, 1, 1, 2]), np.array([3, 3, 0, 0, 0, 1])])
    assert chain.triples_ == {(0, 1): {2: 1}, (3, 0): {1: 1}}
    assert chain.dwell_ == {(0, 1): 2.0, (3, 0): 3.0}  # first runs (no context) and last runs (cut) left out
    assert chain.next_state(1, 2) is None
    assert chain.entries_ == {(0, 1): 2, (1, 2): 1, (3, 0): 1} and chain.dead_ends_ == (2,)


@pytest.mark.parametrize("n_states, sequences, message", [
    (3, [np.array([], dtype=int)], "at least one frame"),
    (2, [np.array([0, 2])], r"labels must be integers in \[0, 1\]"),
])
def test_bad_label_sequences(n_states, sequences, message):
    with pytest.raises(ParameterError, match=message):
        MarkovChain(n_states).fit(sequences)


def test_cycles_lists_every_cycle_with_the_starts_that_end_on_it():
    # a 3-cycle 0-1-2, a 2-cycle 3-4 that 5 runs into
    labels = [np.array([0, 1, 2] * 4), np.array([5, 3, 4, 3, 4, 3, 4])]
    chain = MarkovChain(6).fit(labels)
    assert chain.cycles() == {(0, 1, 2): (0, 1, 2), (3, 4): (3, 4, 5)}
    assert chain.dominant_cycle() == (0, 1, 2)  # as many starts: the longer


def test_both_chains_answer_the_same_questions():
    from paper_lib.method.markov import chain_of_order

    X = figure_eight(period=100)
    _, _, cs, first = fit_chain(X, 12)
    second = chain_of_order(2, 12).fit([cs.labels_])
    for chain in (first, chain_of_order(1, 12).fit([cs.labels_]), second):
        cycle = chain.dominant_cycle()
        cycles = chain.cycles()
        assert cycle in cycles and all(set(starts) <= set(range(12)) for starts in cycles.values())
        assert chain.cycle_period(cycle) == pytest.approx(chain.dwell_along(cycle).sum())
        assert all(p.cycle for p in chain.paths()) and chain.dead_ends_ == ()
        for state in range(12):  # the walk from any cluster ends on one of the cycles
            assert canonical_cycle(chain.highest_probability_path(state).cycle) in cycles
        np.testing.assert_allclose(chain.transitions_.sum(axis=1), 1.0)  # Figure 9's matrix, either order
        np.testing.assert_array_equal(chain.transitions_, first.transitions_)
        assert len(chain.sample(50, start=int(cycle[0]), random_state=3)) == 50
    with pytest.raises(ParameterError, match="order must be one of 1, 2"):
        chain_of_order(3, 12)


def test_the_second_order_walk_from_a_cluster_enters_it_the_most_common_way():
    labels = np.array([0, 1, 2, 0, 1, 2, 3, 1, 2, 0, 1, 2])  # 1 is entered from 0 three times, from 3 once
    chain = SecondOrderChain(4).fit([labels])
    assert chain.highest_probability_path(1).cycle == (1, 2, 0)
    assert chain.highest_probability_path(3).transient[:1] == (3,)


def test_a_sequence_sampled_from_the_second_order_chain_follows_it():
    # the figure-eight: the crossing cluster goes on to either lobe depending on where it came from
    X = figure_eight(period=100)
    _, _, cs, _ = fit_chain(X, 12)
    chain = SecondOrderChain(12).fit([cs.labels_])
    visited, _ = runs(chain.sample(5000, start=int(chain.dominant_cycle()[0]), random_state=2))
    triples = list(zip(visited[:-2], visited[1:-1], visited[2:]))
    assert len(triples) > 100
    assert all(chain.triples_.get((int(a), int(b)), {}).get(int(c), 0) > 0 for a, b, c in triples)
    # the first-order chain's samples break that: it forgets which lobe the crossing was entered from
    visited, _ = runs(MarkovChain(12).fit([cs.labels_]).sample(5000, start=int(chain.dominant_cycle()[0]), random_state=2))
    assert not all(chain.triples_.get((int(a), int(b)), {}).get(int(c), 0) > 0
                   for a, b, c in zip(visited[:-2], visited[1:-1], visited[2:]))

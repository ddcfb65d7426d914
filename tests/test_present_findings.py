"""The landing table's "what we found" sentences: each reads the numbers off the first seed's
findings of the models that test the claim, and its counts follow them (checked both ways)."""
from types import SimpleNamespace

import pytest

from paper_lib.analysis import claims
from paper_lib.analysis.claims.protocol import DOMINANT
from paper_lib.analysis.claims.v4 import ELBOW, KNEE
from paper_lib.present import findings


def stub(per_set=None, across=None):
    """A verdict matrix with the face the sentences read: {set: {claim: (verdict, figures[,
    by_measure])}} on the first seed, and the first seed's finding of each claim judged across
    models, {claim: (figures, by_measure)}."""
    per_set = per_set or {}

    def judgement(s):
        def claim(number, k_name, version):
            verdict, figures, *by = per_set[s][number]
            return SimpleNamespace(verdict=verdict, figures=figures, by_measure=tuple(*by))
        return SimpleNamespace(claim=claim)

    def across_seeds(number, version, k_name):
        figures, by = (across or {})[number]
        return [SimpleNamespace(figures=figures, by_measure=by)]

    return SimpleNamespace(headline_sets=lambda version: tuple(per_set), judged={s: [judgement(s)] for s in per_set},
                           across_seeds=across_seeds, seeds=(0, 1))


def concluded(number, reported=None):
    return SimpleNamespace(claim=number, k_name="paper_k", reported=reported or {})


def test_every_claim_of_the_current_version_has_a_sentence():
    assert claims.CURRENT in findings.WRITTEN_FOR
    assert set(findings.SENTENCES) == {r.claim for r in claims.WRITTEN[claims.CURRENT]}


def test_spans_read_as_a_range_or_one_value():
    assert findings._span([0.65, 0.79, 0.7]) == "0.65-0.79"
    assert findings._span([0.7, 0.7]) == "0.70"
    assert findings._span([0.2, 0.93], "{:.0%}") == "20-93%"
    assert findings._span([-0.032, 0.077], "{:+.1%}") == "-3.2% to +7.7%"
    assert findings._of(0, 6) == "none of the 6" and findings._of(6, 6) == "all 6" and findings._of(2, 6) == "2 of 6"
    assert findings._of(1, 1) == "1 of 1"


def test_dominance_counts_the_models_whose_every_cluster_stays_and_leaves_out_the_untestable():
    low = DOMINANT - 0.1
    m = stub({"a": {"2a": (claims.HOLDS, {"min p_ii": 0.7, "mean p_ii": 0.8})},
              "b": {"2a": (claims.FAILS, {"min p_ii": low, "mean p_ii": 0.6})},
              "c": {"2a": (claims.NOT_TESTABLE, {"why not testable": "x"})}})
    text = findings.what_we_found(m, concluded("2a"))
    assert text.startswith("On 1 of 2 models each cluster is more likely to stay than to leave")
    assert f"{low:.2f}-0.70" in text and "0.60-0.80" in text
    m = stub({"a": {"2a": (claims.HOLDS, {"min p_ii": 0.7, "mean p_ii": 0.8})}})
    assert findings.what_we_found(m, concluded("2a")).startswith("On 1 of 1 models")


def test_the_elbow_sentence_says_whether_any_curve_has_one():
    def curve(elbows, largest, knee=5):
        return {"elbows at k": elbows, "largest elbow strength": largest, "kneedle knee": knee, "power law's knee": 5}

    near = ((ELBOW, claims.FAILS), (KNEE, claims.FAILS))
    none = stub({"a": {"1a": (claims.FAILS, curve([], 1.2), near)}, "b": {"1a": (claims.FAILS, curve([], 1.5), near)}})
    text = findings.what_we_found(none, concluded("1a"))
    assert text.startswith("No cost curve has an elbow (largest elbow strength 1.20-1.50")
    assert "on all 2" in text and "stands apart" not in text
    apart = ((ELBOW, claims.FAILS), (KNEE, claims.PARTLY))
    one = stub({"a": {"1a": (claims.HOLDS, curve([28], 2.5), near)}, "b": {"1a": (claims.FAILS, curve([], 1.5, 9), apart)}})
    text = findings.what_we_found(one, concluded("1a"))
    assert text.startswith("1 of 2 cost curves have an elbow") and "on 1 of 2" in text
    assert text.endswith("; on b (k = 9 against 5) it stands apart, which counts as partly")


def test_the_period_sentence_names_the_models_off_and_where_the_match_starts_below_the_papers_k():
    m = stub({"a": {"4": (claims.HOLDS, {"period error": 0.03})}, "b": {"4": (claims.FAILS, {"period error": -0.46})}})
    text = findings.what_we_found(m, concluded("4", {"a": (40, claims.HOLDS, 30), "b": (None, claims.FAILS, 30)}))
    assert "on 1 of 2 models (errors +3.0%); b -46.0%" in text and "below the paper's k" not in text
    text = findings.what_we_found(m, concluded("4", {"a": (12, claims.HOLDS, 30), "b": (None, claims.FAILS, 30)}))
    assert text.endswith("1 of them match from k = 12 on, below the paper's k")


def test_the_walk_and_run_sentences_count_pairs_and_gaps():
    gains = {"gain rule at 1%": {"walks": {"w1": 10, "w2": 12}, "runs": {"r1": 8}},
             "gain rule at 2%": {"walks": {"w1": 4, "w2": 4}, "runs": {"r1": 6}}}
    m = stub(across={"2b": ({"mean p_ii, walks": {"w1": 0.9, "w2": 0.7}, "mean p_ii, runs": {"r1": 0.8}}, ()),
                     "1b": (gains, (("gain rule at 1%", claims.PARTLY), ("gain rule at 2%", claims.FAILS)))})
    assert "higher than a run's in 1 of 2 pairs (walks 0.70-0.90, runs 0.80)" in findings.what_we_found(
        m, concluded("2b"))
    text = findings.what_we_found(m, concluded("1b"))
    assert text.startswith("At 2 common tolerances") and "is -2.0 to +3.0 clusters (the paper: +5)" in text
    assert text.endswith("; the walks' mean is above the runs' at 1% (+3.0), which counts as partly")


@pytest.mark.parametrize("wider, closer, words", [(True, True, "grows on 1 of 1 models, and its deviation from the "
                                                                  "captured frames' blend falls on 1 of 1"),
                                                  (False, False, "grows on none of the 1 models, and its deviation "
                                                                 "from the captured frames' blend falls on none of "
                                                                 "the 1")])
def test_the_projection_sentence_counts_where_the_scatter_grows(wider, closer, words):
    f = {"shortening against the key frames, projected": 0.0001,
         "scatter against the key frames": 0.001, "scatter against the key frames, projected": 0.002 if wider else 0.0005,
         "scatter against the captured frames": 0.002,
         "scatter against the captured frames, projected": 0.001 if closer else 0.003}
    assert words in findings.what_we_found(stub({"a": {"7b": (claims.FAILS, f)}}), concluded("7b"))


def test_measures_named_together_say_their_common_words_once():
    from paper_lib.present.conclusion import _named

    assert _named(["gain rule at 0.5%", "gain rule at 0.2%"]) == "gain rule at 0.5% and 0.2%"
    assert _named(["mean", "largest", "95th percentile"]) == "mean, largest and 95th percentile"
    assert _named(["gain rule at 1%"]) == "gain rule at 1%"
    assert _named(["a b", "a c d", "a b e"]) == "a b, c d and b e"

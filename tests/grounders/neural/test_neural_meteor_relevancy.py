"""METEOR with and without WordNet, and the relevancy clustering's edge cases."""

from pathlib import Path

import numpy as np
import pytest

from grounders.neural.meteor import NO_WORDNET, dataset_synonyms, lexnames_text, load_wordnet, meteor
from grounders.neural.relevancy import CAP, relevant

HAS_DEBIAN_WORDNET = Path("/usr/share/wordnet/data.noun").is_file()


def test_meteor_without_wordnet_matches_exact_words_and_stems():
    assert meteor("the red can".split(), "the red can".split(), wordnet=NO_WORDNET) > 0.9
    assert meteor("the red cans".split(), "the red can".split(), wordnet=NO_WORDNET) > 0.9  # stems
    assert meteor("the red can".split(), "the red tin".split(), wordnet=NO_WORDNET) < 0.7
    assert meteor([], "the red can".split(), wordnet=NO_WORDNET) == 0.0


def test_the_fallback_knows_the_datasets_synonyms():
    table = dataset_synonyms()
    assert meteor("the mug".split(), "the medium cup".split(), wordnet=table) == pytest.approx(
        meteor("the mug".split(), "the medium mug".split(), wordnet=NO_WORDNET), abs=0.05)
    assert meteor("the big can".split(), "the large tin".split(), wordnet=table) > 0.9
    assert meteor("the red can".split(), "the red bowl".split(), wordnet=table) < 0.7


@pytest.mark.skipif(not HAS_DEBIAN_WORDNET, reason="Debian's wordnet-base is not installed")
def test_meteor_with_debian_wordnet_matches_synonyms():
    wordnet = load_wordnet("/usr/share/wordnet")
    assert wordnet is not None
    assert meteor("the red can".split(), "the red tin".split(), wordnet=wordnet) > 0.9
    assert meteor("the red can".split(), "the blue bowl".split(), wordnet=wordnet) < 0.4


def test_lexnames_is_what_nltk_reads():
    lines = lexnames_text().splitlines()
    assert len(lines) == 45 and lines[0] == "00\tadj.all\t3" and lines[44] == "44\tadj.ppl\t3"


def test_missing_wordnet_folder_gives_none(tmp_path):
    assert load_wordnet(str(tmp_path)) is None


def test_one_region_is_relevant_by_itself():
    assert relevant(np.array([2.0]), np.array([0.1])) == [0]


def test_no_regions_gives_nothing():
    assert relevant(np.array([]), np.array([])) == []


def test_all_equal_scores_keep_everyone_up_to_the_cap():
    assert relevant(np.ones(3), np.full(3, 0.5)) == [0, 1, 2]
    assert len(relevant(np.ones(9), np.full(9, 0.5))) == CAP


def test_clear_split_keeps_the_good_cluster_best_first():
    ce = np.array([3.0, 0.5, 3.1, 0.7, 2.9, 3.3])
    met = np.array([0.1, 0.9, 0.2, 0.8, 0.1, 0.0])
    assert relevant(ce, met) == [1, 3]
    assert relevant(ce, met) == relevant(ce, met)  # seeded: the same scores give the same clusters


def test_never_empty_and_capped():
    rng = np.random.default_rng(0)
    for _ in range(20):
        n = int(rng.integers(1, 15))
        out = relevant(rng.random(n) * 3, rng.random(n))
        assert 1 <= len(out) <= CAP and len(set(out)) == len(out)

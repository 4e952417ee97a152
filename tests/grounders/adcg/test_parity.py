"""ADCG against the exhaustive DCG on small worlds: same answers, far fewer symbols."""

from grounders.adcg.corpus import build_corpus
from grounders.adcg.model import Model
from grounders.adcg.scoring import answer_of
from grounders.adcg.search import SearchConfig


def test_adcg_matches_dcg_on_small_worlds():
    model = Model.load()
    clusters = ("container", "container_index", "counting", "members")
    examples = [e for e in build_corpus(400, 7) if e.scene_spec[2] <= 6 and e.cluster in clusters]
    assert len(examples) >= 8
    agree, fewer = 0, 0
    for ex in examples[:12]:
        root = model.analyze(ex.text).root
        a = model.search(root, ex.scene(), SearchConfig(mode="adcg"))
        d = model.search(root, ex.scene(), SearchConfig(mode="dcg"))
        assert d.finished
        agree += answer_of(a.best) == answer_of(d.best)
        fewer += a.n_symbols < d.n_symbols
    n = len(examples[:12])
    assert agree >= n - 1 and fewer == n

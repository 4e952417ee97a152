"""placeholder"""
from __future__ import annotations

from grounders.adcg.scoring import complete_correct, root_correct
from grounders.adcg.search import SearchConfig


def score(model, ex, cfg):
    an = model.analyze(ex.text)
    if an.root is None:
        return False, False, True
    res = model.search(an.root, ex.scene(), cfg)
    r = root_correct(res.best, ex.action, ex.referents, ex.destination)
    return r, r and complete_correct(res.best, ex.gold), res.finished


def accuracy(model, examples, mode="adcg", cfg=None):
    cfg = cfg or SearchConfig(mode=mode)
    n = len(examples)
    r = c = 0
    for ex in examples:
        a, b, _ = score(model, ex, cfg)
        r += a
        c += b
    return {"root": round(r / n, 4), "complete": round(c / n, 4), "n": n}

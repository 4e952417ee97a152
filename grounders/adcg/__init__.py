"""ADCG grounder (Paul et al. 2017): parse with a corpus-trained tagger and PCFG (CKY), ground
concrete symbols first, then only the abstract containers (rows, columns, groups, towers)
built from them; the DCG baseline searches every subset.

Modules: tokens, tagger, grammar (language in; the words are grounders/lexicon.py's); phrases,
groundings (what a phrase means; the geometry is world/space.py's);
symbols, features, factors, search (the factor graph); corpus, realize, families (data);
train, evaluate, bench (commands); model, grounder, describe (the public face).
"""

from grounders.adcg.grounder import AdcgGrounder
from grounders.adcg.search import SearchConfig

__all__ = ["AdcgGrounder", "SearchConfig"]

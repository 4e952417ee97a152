"""Tokenizer, tagger and CKY parser on fixed sentences, unknown words included."""

from grounders.adcg.model import Model
from grounders.adcg.tokens import MAX_TOKENS, tokenize


def test_tokenizer_drops_politeness_and_joins_multiword_prepositions():
    toks = tokenize("Could you please put the red block next to the cup, pls?")
    assert toks.words == ("put", "the", "red", "block", "next_to", "the", "cup")


def test_tokenizer_keeps_meaningful_robot_and_you():
    assert tokenize("the block in front of the robot").words == ("the", "block", "in_front_of", "the", "robot")
    assert tokenize("the block closest to you").words[-1] == "you"


def test_tokenizer_survives_control_characters_and_huge_text():
    toks = tokenize("pick\x00 up\x07 the block")
    assert toks.words == ("pick", "up", "the", "block") and "control characters removed" in toks.notes
    huge = tokenize("block " * 2000)
    assert len(huge.words) <= MAX_TOKENS and any("cut" in n for n in huge.notes)


def test_tagger_tags_known_and_unknown_words():
    tagger = Model.load().tagger
    assert tagger.tag(["pick", "up", "the", "second", "block", "from", "the", "left"]) == \
        ["VB", "RP", "DT", "JJ", "NN", "IN", "DT", "NN"]
    tags = tagger.tag(["grab", "the", "gorgeous", "zibbles"])
    assert tags[0] == "VB" and tags[1] == "DT" and tags[2] == "JJ" and tags[3] == "NNS"
    assert tagger.tag(["the", "left", "tower"]) == ["DT", "JJ", "NN"]
    assert tagger.tag([]) == []


def test_parser_builds_the_nested_tree():
    model = Model.load()
    an = model.analyze("pick up the middle block in the row of five blocks on the right")
    assert not an.parse.fallback
    root = an.root
    assert root.label == "VP"
    np_ = root.children[0]
    assert np_.words == ("the", "middle", "block")
    row = np_.children[0].children[0]
    assert row.words == ("the", "row") and [c.words for c in row.children] == [("of",), ("on",)]


def test_parser_reports_its_fallback():
    model = Model.load()
    an = model.analyze("block the the red of of")
    assert an.root is not None
    assert an.parse.fallback and any("fell back" in n for n in an.notes)


def test_place_verb_takes_the_destination():
    root = Model.load().analyze("put the red block next to the cup").root
    assert [c.label for c in root.children] == ["NP", "PP"]
    root = Model.load().analyze("grab the red block next to the cup").root
    assert [c.label for c in root.children] == ["NP"] and root.children[0].children[0].label == "PP"


def test_span_filter_keeps_nltk_viterbi_results():
    from nltk import ViterbiParser

    from grounders.adcg.grammar import refine

    model = Model.load()
    plain = ViterbiParser(model.parser.grammar)
    for text in ("pick up the second block from the left in the row of five blocks on the right",
                 "put it on the green block", "the blocks in the tower closest to me"):
        words = text.split()
        terms = [refine(w, t) for w, t in zip(words, model.tagger.tag(words))]
        ours = next(iter(model.parser._viterbi.parse(terms)))
        theirs = next(iter(plain.parse(terms)))
        assert str(ours) == str(theirs) and abs(ours.logprob() - theirs.logprob()) < 1e-9


def test_phrase_text_splits_multi_word_tokens_again(grounder, row_of_five):
    """Trees and messages quote the words as said: 'next to', not the tokenizer's 'next_to'."""
    g = grounder.ground("put the red block next to the green block", row_of_five)
    texts = []
    stack = [g.phrases]
    while stack:
        node = stack.pop()
        texts.append(node.text)
        stack.extend(node.children)
    assert "put the red block next to the green block" in texts and not any("_" in t for t in texts)

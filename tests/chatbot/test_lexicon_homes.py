"""Each word table the dialog reads has one home, grounders/lexicon.py."""

from grounders import lexicon


def test_word_tables_have_one_home():
    from chatbot.clarify import answers, claims, facts
    from chatbot.dialog import intent, placement
    from grounders.neural import language

    assert intent.RELATIONS is lexicon.RELATION_PATTERNS and intent.REGION_WORDS is lexicon.REGION_WORDS
    assert claims.SIZE_SYNONYMS is lexicon.SIZE_SYNONYMS and claims.RELATION_PHRASES is lexicon.RELATION_PHRASES
    assert claims.KIND_SYNONYMS is lexicon.KIND_SYNONYMS is answers.KIND_SYNONYMS
    assert facts.POSITION_SYNONYMS is lexicon.POSITION_SYNONYMS and facts.RELATION_WORDS is lexicon.DESCRIBED_RELATIONS
    assert language.DIRECTION_WORDS is lexicon.NEURAL_DIRECTION_WORDS
    assert set(placement.REGION_OF) == set(lexicon.PLACE_REGIONS) and set(placement.DIRECTION_OF) == set(
        lexicon.SIDE_RELATIONS)
    for word in lexicon.DESTINATION_PHRASES + lexicon.RELATION_MARKS:
        assert word in language.DESTINATION.pattern or word in language.RELATION_MARK.pattern

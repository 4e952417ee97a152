"""Shorthand, endearments, asides and similes (grounders/abbreviations.py, grounders/asides.py,
the filler table): each shorthand reads as its word, the words that never pick an object out are
noted and dropped, and a word that could change the referent is still read or still asks.
No model: normalize only."""

import pytest

from grounders import lexicon as lx
from grounders.abbreviations import expand, expand_text
from grounders.lexicon import symbol_vocabulary
from grounders.normalize import normalize

VOCAB = symbol_vocabulary()


def read(text: str, labels=()) -> str:
    return normalize(text, VOCAB, labels).text


@pytest.mark.parametrize("short, word", sorted(lx.ABBREVIATIONS.items()))
def test_every_abbreviation_reads_as_a_known_word(short, word):
    assert short not in VOCAB, f"{short!r} is a word the grounders know: no shorthand"
    assert all(w in VOCAB or w in lx.FUNCTION_WORDS or w in lx.NEGATION_WORDS for w in word.split()), word
    n = normalize(f"the {short} thing", VOCAB)
    assert n.text.split()[1:1 + len(word.split())] == word.split() or word in ("very", "not")
    assert any(f"read '{short}'" in note for note in n.notes)


@pytest.mark.parametrize("typed, expected", [
    ("grab the blk on the far left", "grab the block on the far left"),
    ("yellow blk next to the mug", "yellow block next to the mug"),
    ("the blk cube by the bowl", "the black cube by the bowl"),
    ("pick up that blk one", "pick up that black one"),
    ("the purple blk one space further on", "the purple block one space far on"),
    ("the row of blks nearest me", "the row of blocks nearest me"),
    ("top blk of the stk", "top block of the stack"),
    ("lift the btm blk in the col", "lift the bottom block in the column"),
    ("the grn blk mid row", "the green block middle row"),
    ("the only non-green blk", "the only non green block"),  # "non" is a negation word itself (lexicon.NEGATION_WORDS)
])
def test_block_and_black_read_by_context(typed, expected):
    assert read(typed) == expected


@pytest.mark.parametrize("typed, side", [
    ("2nd from the L", "left"), ("third one from the R in the near row", "right"),
    ("the block to the L of the mug", "left"), ("the L end of the row", "left"),
    ("take the R side one", "right"), ("shift it one space further R", "right"),
    ("the cube on the L of the front row", "left"), ("the R hand corner block", "right"),
])
def test_side_letters_read_as_sides(typed, side):
    assert side in read(typed).split()


@pytest.mark.parametrize("typed", [
    "the corner of the L", "the L's short arm", "the middle block of the L", "take the L",
    "the block behind the R", "the top of the R",
])
def test_a_letter_that_names_a_shape_or_a_block_is_not_a_side(typed):
    words = read(typed).split()
    assert "left" not in words and "right" not in words


@pytest.mark.parametrize("typed", ["the block left of the L", "pick the R", "2nd from the L"])
def test_a_letter_a_scene_object_carries_stays_a_label(typed):
    words = read(typed, labels=("L", "R")).split()
    assert ("l" in words or "r" in words) and words.count("left") == typed.split().count("left")


@pytest.mark.parametrize("typed, expected", [
    ("the cube w/o a sticker", "the cube without a sticker"),
    ("the mug that doesn't have a handle", "the mug that does not have a handle"),
    ("the block that won't fit", "the block that will not fit"),
    ("the can that didn't move", "the can that did not move"),
    ("the cup that doesn't say mum", "the cup that is not labelled mum"),
    ("the block that hasn't got a logo", "the block that has not got a logo"),
    ("the block that can't be reached", "the block that can not be reached"),
    ("the tin that wasn't there", "the tin that was not there"),
])
def test_contractions_and_slashes(typed, expected):
    assert expand_text(typed)[0] == expected


@pytest.mark.parametrize("typed, expected", [
    ("grab the red block, dear", "grab the red block"),
    ("hon, the blue mug please", "the blue mug"),
    ("the little yellow ball for me sweetheart", "the little yellow ball"),
    ("be a dear and fetch the green cup", "fetch the green cup"),
    ("take the top one, bless it", "take the top one"),
    ("the red one ha", "the red one"),
    ("darling could you get the pink tin", "get the pink tin"),
    ("my dear, the orange block at the back", "the orange block at the back"),
    ("sweetie take the purple cube heh", "take the purple cube"),
])
def test_endearments_are_noted_and_dropped(typed, expected):
    n = normalize(typed, VOCAB)
    assert n.text == expected and any("left out" in note for note in n.notes)


@pytest.mark.parametrize("typed, expected", [
    ("lift the top block off, gently now", "lift the top block off"),
    ("careful, grab the blue cube", "grab the blue cube"),
    ("take hold of the green mug", "take the green mug"),
    ("pick up the red block, steady now", "pick up the red block"),
    ("the tower that is a tiny bit wobbly", "the tower that is wobbly"),
    ("grab hold of the yellow one, be careful", "grab the yellow one"),
    ("take care, the white ball", "the white ball"),
    ("the leaning stack a wee bit crooked, its tippy top block", "the leaning stack crooked its very top block"),
])
def test_manner_asides_are_noted_and_dropped(typed, expected):
    assert read(typed) == expected


@pytest.mark.parametrize("typed, expected", [
    ("the K, K for kitten", "the k"),
    ("the block marked D - D for dog", "the block marked d"),
    ("take the B, B as in bravo", "take the b"),
    ("the M, M for mother, on the left", "the m on the left"),
    ("the P, p for papa", "the p"),
    ("grab the T - t as in tango", "grab the t"),
    ("the S, S for sugar", "the s"),
    ("the block with the A on it, A for apple", "the block with the a on it"),
])
def test_a_spelled_letter_keeps_the_letter(typed, expected):
    assert read(typed, labels=tuple("KDBMPTSA")) == expected


@pytest.mark.parametrize("typed, expected", [
    ("the crooked row, bent like an old rope, its left end", "the crooked row its left end"),  # "bent": how it runs
    ("the column as wobbly as my grandad, the top one", "the column as wobbly the top one"),
    ("the slanted line like a little staircase, the middle one", "the slanted line the middle one"),
    ("the row of four, all touching like a wall, the right one", "the row of four all touching the right one"),
    ("the stack, tall as a lighthouse - the bottom block", "the stack tall the bottom block"),
    ("the blocks in a line like soldiers, the first one", "the blocks in a line like soldiers the first one"),
    ("the group like a little flower, the middle block", "the group the middle block"),
    ("the wonky tower, like some old chimney, the top one", "the wonky tower the top one"),
])
def test_a_simile_names_no_object(typed, expected):
    # "like soldiers" has no determiner: it stays, and the grounding asks about it
    assert read(typed) == expected


def test_a_comparison_with_something_known_stays():
    assert read("the cube the same colour as the mug") == "the cube the same colour as the mug"
    assert "little" not in read("the row like a little staircase").split()


@pytest.mark.parametrize("typed", [
    "the two blocks pressed together", "the pair pushed up against each other", "the cubes squeezed together",
    "the two that are jammed together", "the blocks packed together", "the ones butted up against one another",
    "the two red ones squashed together", "the pair pushed together on the left",
])
def test_pressed_together_reads_as_touching(typed):
    assert "touching" in read(typed).split()


@pytest.mark.parametrize("word", ["stubby", "stumpy", "squat"])
def test_stubby_is_a_structure_size(word):
    assert lx.EXTENT_WORDS[word] == "short" and word in VOCAB


def test_expand_leaves_known_words_and_labels():
    words, notes = expand(["the", "mid", "blk"], {"mid"}, VOCAB)
    assert words == ["the", "mid", "block"] and notes == ["read 'blk' as 'block'"]


@pytest.mark.parametrize("typed, expected", [
    ("point it out to me", "point at it"), ("point out the red block", "point at the red block"),
    ("point that out", "point at that"), ("point them out to me please", "point at them"),
    ("let's count together from the left end", "let's count from the left end"),
    ("counting together from my end, the second", "counting from my end the second"),
    ("count with me from the far end", "count from the far end"),
    ("then look straight back from it", "then look back from it"),
])
def test_particles_and_company_that_change_nothing(typed, expected):
    assert read(typed) == expected


@pytest.mark.parametrize("typed, expected", [
    ("oh, and next I'd like the red tower", "the red tower"), ("next, grab the blue one", "grab the blue one"),
    ("next to the mug, the red block", "next to the mug the red block"), ("the next one along", "the next one along"),
])
def test_next_opens_a_command_but_next_to_stays(typed, expected):
    assert read(typed) == expected


@pytest.mark.parametrize("typed, expected", [
    ("the top one, if you can get it out without knocking the rest", "the top one get it without knocking the rest"),
    ("take it out of the row", "take it in the row"),  # "out of" a row is in it (phrasing.py)
    ("from my side, the nearest block", "the nearest block"),
    ("from my side of the table the red one", "from my side the red one"),
])
def test_get_it_out_and_from_my_side(typed, expected):
    assert read(typed) == expected


@pytest.mark.parametrize("typed, expected", [
    ("the green cup, my hands are full", "the green cup"),
    ("grab the yellow duck - she'd love that", "grab the yellow duck"),
    ("the top block; it's a long way up", "the top block"),
    ("pick the blue tin. otherwise tell me", "pick the blue tin"),
    ("the brown bear, he's my favourite", "the brown bear"),
    ("fetch the pink ball - we'd better hurry", "fetch the pink ball"),
    ("the white mug, that's the one", "the white mug that is the one"),
    ("the orange can, i'm sure it's that", "the orange can"),
])
def test_a_remark_with_its_own_subject_names_nothing(typed, expected):
    # a piece that holds "one" or "it" may point back at the object: it stays
    assert read(typed) == expected


@pytest.mark.parametrize("typed", [
    "the red block, it's on the left", "the cube - it's the big one", "the mug, my left one",
    "take the tin, it is next to the bowl",
])
def test_a_piece_that_names_a_place_or_size_stays(typed):
    assert len(read(typed).split()) > 4

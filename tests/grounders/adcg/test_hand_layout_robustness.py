"""How often the structure a person sees on a hand-laid table is the one the grounder finds (issue 13),
measured on the test-side generator `hand_layouts` (spacing varied up to 2x, one wide gap, skew and bend
up to 25 degrees, blocks a quarter spacing off the line, touching lines, towers a third of a block off,
two or three structures about 6 cm apart, every user position, coloured and blank blocks), and the
words people use around them (`hand_phrases`: the structure named by colour, type, count or place,
the member by its place in it, "the middle two", a clause on how it runs).

The rates were, before this work and after it (seeds 0-299, 775 structures; seeds 0-39, 474 phrases):
structures 0.908 -> 0.988, phrases 0.576 -> 0.992 (most of the rise: "the middle two", a structure
named by its place after its member, a clause on how it runs). The thresholds leave room for seeds.
"""

import random

import pytest

from grounders import GROUNDERS
from grounders.adcg.symbols import Geometry, adcg_containers
from world.scene import scene_from_dict

from .hand_layouts import USERS, hand_table
from .hand_phrases import phrases


def _seen(scene, laid) -> list[bool]:
    """Per structure: found whole among the well-formed ones of its type, and no other of that type
    takes part of it (a row of four plus strays, a row that swallows a column's end)."""
    geo = Geometry(scene)
    out = []
    for s in laid:
        sets = [frozenset(c.members) for c in geo.well_formed(s.type)]
        me = frozenset(s.members)
        out.append(me in sets and not any(x != me and x & me for x in sets))
    return out


def test_hand_laid_structures_are_the_ones_a_person_sees():
    seen = [ok for seed in range(120) for ok in _seen(*hand_table(seed, USERS[seed % 4], colours=seed % 8 < 4))]
    assert sum(seen) / len(seen) >= 0.97, sum(seen) / len(seen)


@pytest.mark.parametrize("user", USERS)
def test_every_user_position_is_measured(user):
    seen = [ok for seed in range(24) for ok in _seen(*hand_table(seed, user))]
    assert sum(seen) / len(seen) >= 0.9, (user, sum(seen) / len(seen))


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


def test_words_for_members_of_hand_laid_structures(adcg):
    good = total = 0
    misses = []
    for seed in range(100, 112):
        scene, laid = hand_table(seed, USERS[seed % 4], colours=seed % 8 < 4)
        for _, text, gold in phrases(scene, laid, random.Random(seed)):
            g = adcg.ground(text, scene)
            ok = tuple(sorted(g.referents)) == tuple(sorted(gold)) and not g.ambiguous
            good, total = good + ok, total + 1
            if not ok:
                misses.append((seed, text, gold, g.referents))
    assert total >= 100 and good / total >= 0.95, (good / total, misses[:5])


def _block(i, x, y, z=0.025, color="red"):
    return {"id": i, "kind": "block", "color": color, "size": "medium", "position": [x, y, z]}


def _two_rows_and_two_stacks():
    """A person at the front (their left is -y, near is +x): a far row (1-4) and a near row (5-8) of red
    blocks, a short stack on their left (9, 10) and a taller one on their right (11-13)."""
    objs = [_block(k + 1, 0.42, -0.1 + 0.065 * k) for k in range(4)]
    objs += [_block(5 + k, 0.62, -0.1 + 0.065 * k) for k in range(4)]
    objs += [_block(9, 0.5, -0.28), _block(10, 0.5, -0.28, 0.075), _block(11, 0.52, 0.27), _block(12, 0.52, 0.27, 0.075),
             _block(13, 0.52, 0.27, 0.125)]
    return scene_from_dict({"version": 1, "user": "front", "objects": objs})


@pytest.mark.parametrize("text, gold", [
    # the middle n of a structure, said in several ways
    ("the middle two blocks of the row nearest me", (6, 7)),
    ("grab the middle 2 in the back row", (2, 3)),
    ("middle two of the front row please", (6, 7)),
    ("take the two middle cubes of the far row", (2, 3)),
    ("the 2 blocks in the middle of the near row", (6, 7)),
    ("pick up the centre two of the row farthest from me", (2, 3)),
    ("could you lift the central two blocks in the row closest to me", (6, 7)),
    ("the very middle two ones of the back row", (2, 3)),
])
def test_the_middle_n_of_a_structure(adcg, text, gold):
    g = adcg.ground(text, _two_rows_and_two_stacks())
    assert tuple(sorted(g.referents)) == gold and not g.ambiguous, (text, g.referents, g.notes)


@pytest.mark.parametrize("text, gold", [
    # a structure named by where it stands, after the member it holds
    ("the second block from the left in the row nearest me", 6),
    ("pick up the second block from the left in the row closest to me", 6),
    ("grab 2nd block from the left in the row farthest from me", 2),
    ("the third cube from the left of the row furthest away from me", 3),
    ("take the top block of the stack on the right", 13),
    ("the bottom one of the pile on my left", 9),
    ("could you get the second block from the bottom of the tower on my right", 12),
    ("the block at the right end of the row closest to me", 8),
    ("the leftmost block in the line at the back", 1),
])
def test_a_structure_named_by_its_place(adcg, text, gold):
    g = adcg.ground(text, _two_rows_and_two_stacks())
    assert g.referents == (gold,) and not g.ambiguous, (text, g.referents, g.notes)


@pytest.mark.parametrize("text, gold", [
    # how the structure runs, said as a clause: it picks nothing out
    ("the leftmost block of the row nearest me that bends a bit", 5),
    ("in the far row, which sort of slants, take the rightmost block", 4),
    ("the tall stack - it leans a little - its top block", 13),
    ("the near row - kind of curving away at the right end - the block on its left end", 5),
    ("grab the top block of the tower which is leaning", 13),
    ("the back row that starts to wander off at one end: the third block from the left", 3),
    ("from the row at the back that zigzags a bit take the block at the left end", 1),
    ("the short stack that tilts slightly, bottom block", 9),
])
def test_how_a_structure_runs_changes_nothing(adcg, text, gold):
    g = adcg.ground(text, _two_rows_and_two_stacks())
    assert g.referents == (gold,) and not g.ambiguous, (text, g.referents, g.notes)


def test_a_lone_block_past_a_wide_gap_stays_the_rows_but_a_column_end_does_not():
    """A row of four with a 5 cm gap before its last block (nothing else claims it) is one row of
    four; a row whose end lies 6 cm from the middle of a column of three parts from it."""
    objs = [_block(k + 1, 0.45, -0.2 + 0.06 * k) for k in range(3)] + [_block(4, 0.45, -0.2 + 0.12 + 0.1)]
    geo = Geometry(scene_from_dict({"version": 1, "user": "front", "objects": objs}))
    assert geo.links["row"][3] & geo.bit[4]  # the gap leaves the lone block linked: "the one alone after the gap"
    assert "row(1,2,3,4)" in {str(c) for c in adcg_containers(geo.ids, geo)}
    objs = [_block(k + 1, 0.45, -0.25 + 0.065 * k) for k in range(3)]  # a row 1-3, its right end 3 at y -0.12
    objs += [_block(4 + k, 0.40 + 0.062 * k, -0.0095) for k in range(3)]  # a column 4-6, 6 cm past the row's end
    geo = Geometry(scene_from_dict({"version": 1, "user": "front", "objects": objs}))
    assert {str(c) for c in geo.well_formed("row")} == {"row(1,2,3)"}
    assert {str(c) for c in geo.well_formed("column")} == {"column(6,5,4)"}

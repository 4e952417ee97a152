"""Every destination meaning a person uses on a table, each said eight or more ways
(tests/grounders/adcg/destination_meanings.py), grounded through the router as the people evaluation
grounds them. Each phrasing is grounded for one of the four places the user can stand, in turn, so all
four are covered across the set (the module's `measure` grounds every phrasing for all four).

The phrasings the grounders do not read yet are listed in `NOT_YET` with why: they are expected to
fail (strict), so one that starts passing says so and moves out of the list."""

import pytest

from grounders.batch import Batch
from tests.grounders.adcg.destination_meanings import TABLES, USERS, cases, check

NOT_YET = {
    "yellow block next to the mug, on its right": "a verbless 'next to X, on its side' is read as a place in front",
    "move the yellow block to the end of the column closest to me": "a bowl, a ball and a block link into a rival column",
    "add the yellow block to the column of green blocks, at my end": "'at my end' after the line is not read",
    "yellow block at the near end of the column": "a bowl, a ball and a block link into a rival column",
    "put the yellow block on the end of the column, the end nearest to me": "a bowl, a ball and a block link into a rival column",
    "put the yellow block at the bottom of the green column": "'the bottom of' a column is read as its near member",
    "move the yellow block to the back end of the column": "a bowl, a ball and a block link into a rival column",
    "yellow block on the far end of the column": "a bowl, a ball and a block link into a rival column",
    "put the yellow block at the end of the column furthest from me": "a bowl, a ball and a block link into a rival column",
    "put the orange block to the left of the red block, two spaces over": "a distance said after the side is not read",
    "set the orange block on top of the block by itself on the left side": "'by itself on the left side' is read as a side remark",
    "the block in front that isn't green or yellow put it left of the red one": "'not' after 'in front' is taken for the place's",
}

_CASES = cases()
_BATCH = None


def _batch() -> Batch:
    global _BATCH
    if _BATCH is None:
        _BATCH = Batch()
    return _BATCH


@pytest.mark.parametrize("k", range(len(_CASES)), ids=[f"{c[0]}-{k}" for k, c in enumerate(_CASES)])
def test_destination_meaning(k):
    meaning, table, text, moved, gold = _CASES[k]
    user = USERS[k % len(USERS)]
    scene = TABLES[table](user)
    why = check(_batch().ground(text, scene, "auto"), scene, moved, gold)
    if text in NOT_YET:
        assert why is not None, f"now read ({user}): take it out of NOT_YET: {text!r}"
        return
    assert why is None, (meaning, user, text, why)


def test_every_meaning_has_eight_phrasings():
    counts = {}
    for meaning, *_ in _CASES:
        counts[meaning] = counts.get(meaning, 0) + 1
    assert min(counts.values()) >= 8, counts

"""A technician's shorthand for structures and their members (issue 13): "blk", "col", "2-stack", on
the pairs table of test_pair_units (a yellow row 1..6, a white column 7..10 near to far, a green
tower 13 under 14), seen from every side."""

import pytest

from grounders import GROUNDERS
from tests.grounders.adcg.test_pair_units import USERS, table


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, want", [
    ("top blk of the green stack", 14),
    ("white col, far end", 10),
    ("the nearest blk in the white col", 7),
    ("bottom blk of the 2-stack", 13),
    ("2nd blk from the left in the yellow row", 2),
    ("yellow row, last blk on the right", 6),
    ("the blk at the near end of the col", 7),
    ("green stack, bottom blk pls", 13),
])
def test_shorthand_for_a_member(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,), (text, user, g.referents, g.reason, g.notes)
    assert not g.ambiguous

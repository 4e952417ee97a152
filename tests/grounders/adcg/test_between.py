"""'between A and B': the conjunction as one abstract symbol (a pair), the relation's geometry,
picks and places through the shipped weights, and no other corpus family worse for it."""

from collections import defaultdict
from pathlib import Path

import pytest

from grounders.adcg.corpus import all_families, build_corpus
from grounders.adcg.model import Model
from grounders.adcg.pairs import between_geometry
from grounders.adcg.scoring import root_correct
from grounders.adcg.symbols import Geometry, adcg_containers
from grounders.adcg.tokens import tokenize
from world.scene import load_scene

BLOCKS_SIX = Path(__file__).resolve().parents[3] / "transcripts" / "scenes" / "blocks_six.json"


@pytest.fixture(scope="module")
def blocks_six():
    return load_scene(BLOCKS_SIX)


def test_geometry_two_blocks_lie_between_the_red_and_the_blue(blocks_six):
    """The large red block (1) and the blue block (2) stand 30 cm apart at x = 0.5; the small red
    (3) and the large green (4) are 12 cm either side of the midpoint; 5 and 6 lie past the ends."""
    geo = Geometry(blocks_six)
    got = {i: between_geometry(geo, i, 1, 2) for i in (3, 4, 5, 6)}
    for i in (3, 4):
        assert got[i][0] == pytest.approx(0.5) and got[i][1] == pytest.approx(0.4)
    assert got[5][0] < 0 and got[6][0] > 1


def test_pick_between_is_ambiguous_between_the_two_in_the_middle(grounder, blocks_six):
    g = grounder.ground("pick up the block between the red block and the blue block", blocks_six)
    assert g.action == "pick" and g.ambiguous and set(g.referents) <= {3, 4}
    assert g.probabilities[3] > 0.3 and g.probabilities[4] > 0.3 and g.probabilities.get(6, 0.0) < 0.05
    pair = g.phrases.children[0].children[0].children[0]
    assert pair.text == "the red block and the blue block" and pair.grounding == "group(2,1)"
    assert [c.grounding for c in pair.children] == ["object 1", "object 2"]  # the large red one, by the joint


def test_in_between_and_a_plural_pair(grounder, blocks_six):
    g = grounder.ground("grab the cube in between the big red block and the blue one", blocks_six)
    assert g.ambiguous and set(g.probabilities) >= {3, 4}
    # The two green blocks (4 and 6): only the blue block (2) projects inside their segment.
    assert grounder.ground("the middle block between the two green blocks", blocks_six).referents == (2,)


def test_place_between_puts_it_at_the_midpoint(grounder, blocks_six):
    g = grounder.ground("put the yellow block between the large red block and the blue block", blocks_six)
    assert g.action == "place" and g.referents == (5,) and g.relation == "between" and not g.ambiguous
    assert g.destination == {"position": [0.5, 0.0, 0.0]}
    # Two red blocks: for a place nothing settles which one, so the grounding says so.
    g = grounder.ground("put the yellow block between the red block and the blue block", blocks_six)
    assert g.ambiguous and "'the red block' fits more than one object" in g.reason
    g = grounder.ground("put it in between the small green block and the small red block", blocks_six)
    assert g.relation == "between" and g.destination["position"][:2] == pytest.approx([0.51, -0.13], abs=0.005)


def test_parse_of_the_conjunction():
    an = Model.load().analyze("pick up the block between the red block and the blue block")
    assert not an.parse.fallback
    np_ = an.root.children[0]
    pp = np_.children[0]
    assert np_.words == ("the", "block") and pp.words == ("between",)
    pair = pp.children[0]
    assert pair.words == ("and",) and [c.words for c in pair.children] == [("the", "red", "block"),
                                                                           ("the", "blue", "block")]
    assert tokenize("the cup in between the mugs").words == ("the", "cup", "in_between", "the", "mugs")


def test_adcg_space_holds_the_pair_a_conjunction_names(blocks_six):
    geo = Geometry(blocks_six)
    assert "group:1,2" not in {c.key() for c in adcg_containers([1, 2], geo)}  # 30 cm apart: no linked group
    assert "group:1,2" in {c.key() for c in adcg_containers([1, 2], geo, whole=True)}


def test_every_family_still_grounds_with_the_shipped_weights():
    """Fresh instructions (a seed training never used), by family: 'between' joined the
    corpus without costing any other family its accuracy. About 40 per family: at 20, one miss
    moves a family by 5 points."""
    model = Model.load()
    per: dict[str, list[bool]] = defaultdict(list)
    for ex in build_corpus(1040, seed=4242):
        an = model.analyze(ex.text)
        res = model.search(an.root, ex.scene()) if an.root is not None else None
        per[ex.family].append(res is not None and root_correct(res.best, ex.action, ex.referents, ex.destination))
    assert set(per) == set(all_families())
    worst = {f: sum(v) / len(v) for f, v in per.items() if sum(v) / len(v) < 0.9}
    assert not worst, worst


def test_dcg_agrees_on_the_pick(blocks_six):
    from grounders.adcg import AdcgGrounder, SearchConfig

    dcg = AdcgGrounder.load(config=SearchConfig(mode="dcg"))
    g = dcg.ground("pick up the block between the red block and the blue block", blocks_six)
    assert g.ambiguous and g.probabilities[3] == pytest.approx(g.probabilities[4])


def test_between_one_object_says_it_needs_two(grounder, blocks_six):
    for text in ("pick the block between it and the blue block", "put it between the red block"):
        g = grounder.ground(text, blocks_six)
        assert g.ambiguous and "needs two objects" in g.reason

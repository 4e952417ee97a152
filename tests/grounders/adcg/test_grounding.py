"""Grounding on fixed scenes with known answers (shipped weights)."""

from world.scene import Scene, SceneObject


def test_middle_of_a_row(grounder, row_of_five):
    g = grounder.ground("pick up the middle block in the row", row_of_five)
    assert g.action == "pick" and g.referents == (3,) and not g.ambiguous


def test_second_from_the_left_in_the_row(grounder, row_of_five):
    assert grounder.ground("the second block from the left in the row", row_of_five).referents == (2,)
    assert grounder.ground("the 2nd block from the right in the line", row_of_five).referents == (4,)


def test_top_of_a_tower(grounder, structures):
    g = grounder.ground("grab the top block of the tower", structures)
    assert g.referents == (9,)
    tree = g.phrases.to_dict()
    assert "tower(7,8,9)" in str(tree)


def test_plural_grounds_to_a_set(grounder, row_of_five):
    g = grounder.ground("pick up the two blocks on the left", row_of_five)
    assert sorted(g.referents) == [1, 2]


def test_place_destinations(grounder, row_of_five):
    g = grounder.ground("put it on the green block", row_of_five)
    assert g.action == "place" and g.destination == {"object": 6} and g.relation == "on"
    g = grounder.ground("put the yellow block next to the mug", row_of_five)
    assert g.action == "place" and g.referents == (3,) and "position" in g.destination
    assert g.relation == "next to"
    x, y, _ = g.destination["position"]
    assert abs(x - 0.65) + abs(y + 0.2) < 0.2
    g = grounder.ground("place it left of the mug", row_of_five)
    assert g.relation == "left of" and g.destination["position"][1] < -0.2  # user front: their left is -y


def test_your_left_is_the_robots(grounder, four_front):
    assert grounder.ground("the block on your left", four_front).referents == (1,)
    assert grounder.ground("the block on my left", four_front).referents == (2,)


def test_bare_corrective_noun_phrases(grounder, row_of_five):
    g = grounder.ground("the yellow one", row_of_five)
    assert g.action is None and g.referents == (3,)


def test_ambiguous_when_two_fit(grounder, row_of_five):
    g = grounder.ground("the red block", row_of_five)
    assert g.ambiguous and set(g.referents) <= {1, 4}
    assert g.probabilities[1] > 0.3 and g.probabilities[4] > 0.3


def test_tabletop_words(grounder):
    from world.scene import SceneObject
    objs = (SceneObject(1, "mug", "red", (0.5, 0.1, 0.045)), SceneObject(2, "teddy", "brown", (0.6, -0.2, 0.06)),
            SceneObject(3, "mug", "blue", (0.45, -0.2, 0.045)), SceneObject(4, "bottle", "green", (0.7, 0.2, 0.1)))
    scene = Scene(objects=objs, user="front")
    assert grounder.ground("give me the cup next to the teddy bear", scene).referents == (3,)
    assert grounder.ground("the green bottle", scene).referents == (4,)


def test_describe_names_what_sets_an_object_apart(grounder, row_of_five, structures):
    assert grounder.describe(row_of_five.by_id(3), row_of_five) == "the yellow block"
    assert grounder.describe(row_of_five.by_id(1), row_of_five) == "the red block on the left"
    text = grounder.describe_relation(row_of_five.by_id(6), row_of_five.by_id(7), row_of_five)
    assert text == "the green block to the right of the mug"
    assert "table" in grounder.describe_relation(row_of_five.by_id(6), None, row_of_five)
    assert grounder.describe_relation(structures.by_id(8), structures.by_id(7), structures).startswith("the green block on")


def test_confidence_is_lower_when_two_fit(grounder, row_of_five):
    sure = grounder.ground("the yellow block", row_of_five)
    unsure = grounder.ground("the red block", row_of_five)
    assert 0.0 <= unsure.confidence < 0.75 < sure.confidence <= 1.0


def test_word_orders_of_a_container_phrase(grounder):
    from world.scene import SceneObject
    # The user in front faces the robot: their right is the robot's left (+y).
    right = [SceneObject(i + 1, "block", "red", (0.42, 0.30 - 0.06 * i, 0.025)) for i in range(5)]
    left = [SceneObject(i + 6, "block", "blue", (0.62, -0.06 - 0.06 * i, 0.025)) for i in range(5)]
    scene = Scene(objects=tuple(right + left), user="front")
    want = {1, 2, 3, 4, 5}
    for text in ("the row of five blocks on the right", "the right row of five blocks", "the line of 5 cubes on the right"):
        assert set(grounder.ground(text, scene).referents) == want, text
    assert grounder.ground("the middle block in the row of five blocks on the right", scene).referents == (3,)
    assert grounder.ground("the middle block in the row of five blocks on the right", scene.with_user("behind")).referents == (8,)


def test_middle_of_scattered_objects(grounder):
    """Among four scattered cans, "the can in the middle" is the one nearest the centre of their
    spread (along the user's left-right, where they spread most); two as near are both meant."""
    def can(i, x, y):
        return SceneObject(id=i, kind="can", color="red", position=(x, y, 0.06))

    cans = [can(1, 0.45, -0.30), can(2, 0.60, -0.02), can(3, 0.40, 0.15), can(4, 0.55, 0.30)]
    scene = Scene(objects=tuple(cans), user="front")
    g = grounder.ground("the can in the middle", scene)
    assert g.referents == (2,) and not g.ambiguous
    tied = Scene(objects=(cans[0], can(2, 0.60, -0.05), can(3, 0.40, 0.05), cans[3]), user="front")
    probs = grounder.ground("the middle can", tied).probabilities
    assert abs(probs[2] - probs[3]) < 0.05 and min(probs[2], probs[3]) > 3 * max(probs.get(1, 0), probs.get(4, 0))


def test_a_counted_row_must_have_that_many(grounder, row_of_five):
    """"the row of five" is the row of five; with no row of that many (or no tower), nothing is meant."""
    for text in ("the middle block in the row of five", "the middle block in the row of five blocks"):
        g = grounder.ground(text, row_of_five)
        assert g.referents == (3,), (text, g.to_dict())
    for text, said in [("the middle block in the row of four", "a row of four"),
                       ("the top block of the tower", "a tower")]:
        g = grounder.ground(text, row_of_five)
        assert not g.referents and said in g.reason, (text, g.to_dict())


def test_size_superlatives(grounder):
    """"the biggest X" is the one of the extreme size; two of that size leave it ambiguous."""
    objs = (SceneObject(1, "mug", "red", (0.5, 0.15, 0.045), size="large"),
            SceneObject(2, "mug", "blue", (0.5, -0.15, 0.045), size="small"),
            SceneObject(3, "mug", "green", (0.6, 0.0, 0.045)),
            SceneObject(4, "ball", "red", (0.4, 0.0, 0.03), size="large"))
    scene = Scene(objects=objs, user="front")
    assert grounder.ground("the biggest mug", scene).referents == (1,)
    assert grounder.ground("pick up the smallest mug", scene).referents == (2,)
    g = grounder.ground("the largest thing", scene)
    assert g.ambiguous and set(g.ranked()[i][0] for i in range(2)) == {1, 4}, g.to_dict()


def test_a_direction_does_not_split_a_tie(grounder):
    """Two mugs level along the asked direction (here 0.03 mm apart, as the sim leaves them) are both
    "the mug on my left": the grounder must not pick one by rounding noise."""
    objs = (SceneObject(1, "mug", "red", (0.450014, 0.2, 0.045)), SceneObject(2, "mug", "blue", (0.449983, -0.2, 0.045)),
            SceneObject(3, "duck", "yellow", (0.62, 0.1, 0.035)))
    g = grounder.ground("the mug on my left", Scene(objects=objs, user="right"))
    assert g.ambiguous and abs(g.probabilities[1] - g.probabilities[2]) < 0.05, g.to_dict()
    g = grounder.ground("the mug on my left", Scene(objects=objs, user="front"))  # now they differ by 40 cm
    assert g.referents == (2,) and not g.ambiguous


def test_two_rows_end_to_end_are_two_rows(grounder):
    """Two rows of five on one line, 5 cm apart (faces 1.5 cm apart within a row): the one on the left
    is a complete row of five, not the left half of a row of ten."""
    ys = [-0.33 + 0.065 * k + 0.055 * (k >= 5) for k in range(10)]  # 6.5 cm apart, 12 cm across the break
    objs = tuple(SceneObject(k + 1, "block", "red" if k % 2 else "blue", (0.55, y, 0.025)) for k, y in enumerate(ys))
    scene = Scene(objects=objs, user="front")  # the user's left is -y: blocks 1-5
    assert grounder.ground("the last block in the row on the left", scene).referents == (5,)
    assert grounder.ground("the middle block in the row of five on the right", scene).referents == (8,)

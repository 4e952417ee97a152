"""The router reads words as the grounders do (grounders/normalize.py) and sends a label named as
a name to ADCG, which grounds labels (grounders/labels.py)."""

from grounders.router import rule_for
from world.scene import Scene, SceneObject

TABLE = Scene((SceneObject(1, "mug", "red", (0.5, 0.1, 0.045), label="adidas"),
               SceneObject(2, "teddy", "brown", (0.6, -0.1, 0.06)), SceneObject(3, "mug", "blue", (0.5, -0.2, 0.045))),
              user="front")


def test_a_misspelt_ordinal_is_an_ordinal():
    assert rule_for("the secnd mug from the left", TABLE) == ("adcg", "ordinal word 'second'")


def test_fillers_are_not_open_vocabulary():
    assert rule_for("hey robot pls grab the blue mug thx", TABLE) == (None, "no rule applies")


def test_a_label_goes_to_adcg():
    assert rule_for("the addidas mug", TABLE) == ("adcg", "label of object 1")
    assert rule_for("the one with the adidas logo", TABLE)[0] == "adcg"

"""Questions name the object truly: a wrong caption is read back by ADCG and replaced."""

from chatbot.clarify.checked_describer import CheckedDescriber
from grounders import GROUNDERS
from world.scene import Scene, SceneObject

SCENE = Scene(objects=(
    SceneObject(1, "mug", "red", (0.45, 0.20, 0.045)),
    SceneObject(2, "mug", "blue", (0.45, -0.20, 0.045)),
    SceneObject(3, "block", "red", (0.60, 0.00, 0.025)),
))


class WrongCaptioner:
    """Says 'the red block' of everything, as an undertrained image captioner might."""

    name = "wrong"

    def describe(self, obj, scene):
        return "the red block"

    def describe_relation(self, obj, other, scene):
        return "the red block on the left"


def test_a_wrong_caption_is_replaced_by_the_world_models_words():
    adcg = GROUNDERS["adcg"]()
    checked = CheckedDescriber(WrongCaptioner(), adcg)
    mug = SCENE.by_id(1)
    text = checked.describe(mug, SCENE)
    assert "mug" in text or "cup" in text
    assert checked.replaced == 1
    assert checked.describe(SCENE.by_id(3), SCENE) == "the red block"  # true of the block: kept
    assert checked.replaced == 1


def test_the_world_model_grounder_passes_through_unchecked():
    adcg = GROUNDERS["adcg"]()
    checked = CheckedDescriber(adcg, adcg)
    assert checked.checker is None
    assert checked.describe(SCENE.by_id(2), SCENE) == adcg.describe(SCENE.by_id(2), SCENE)

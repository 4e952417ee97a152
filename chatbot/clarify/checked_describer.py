"""Questions that name the object truly: a describer that checks a pixel grounder's words against the world model.

A clarifying question is only useful if it describes the object it points at ("Do you mean
the blue cup?" about a red mug misleads the user and the belief update both). The neural
grounder captions image regions and can name the wrong kind or colour; the ADCG grounder
reads descriptions against the symbolic world model (true kinds, colours, sizes, poses).
So a description from the answering grounder is read back by the world-model grounder, and
kept only when it points back at the object (or uses words that grounder cannot read);
otherwise the world-model grounder's own description is used. When the answering grounder
is the world-model one, its words pass through unchecked.
"""

from __future__ import annotations

from grounders.base import Grounder
from world.scene import Scene, SceneObject

POINTS_BACK = 0.5  # the object must score at least this share of the best reading's probability


class CheckedDescriber:
    """`describe` / `describe_relation` of `primary`, checked by `checker` (see the module docstring).

    Args:
        primary: the grounder that answered, whose words the question should use.
        checker: the world-model grounder that reads them back, or None to pass `primary` through.
    """

    def __init__(self, primary: Grounder, checker: Grounder | None):
        self.primary = primary
        self.checker = None if checker is primary else checker
        self.replaced = 0  # how many descriptions the check rejected (for tests and the log)
        self._cache: dict[tuple, str] = {}

    def describe(self, obj: SceneObject, scene: Scene) -> str:
        return self._checked("describe", obj, None, scene)

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        return self._checked("describe_relation", obj, other, scene)

    def _checked(self, method: str, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        key = (method, obj.id, other.id if other is not None else None, scene.user, scene.objects)
        if key not in self._cache:
            self._cache[key] = self._choose(method, obj, other, scene)
        return self._cache[key]

    def _choose(self, method: str, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        text = self._call(self.primary, method, obj, other, scene)
        if self.checker is None or self._points_back(text, obj, scene):
            return text
        self.replaced += 1
        return self._call(self.checker, method, obj, other, scene)

    @staticmethod
    def _call(grounder: Grounder, method: str, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        if method == "describe":
            return grounder.describe(obj, scene)
        return grounder.describe_relation(obj, other, scene)

    def _points_back(self, text: str, obj: SceneObject, scene: Scene) -> bool:
        reading = self.checker.ground(text, scene)
        if reading.reason is not None or not reading.probabilities:
            return True  # words the world model cannot read (open vocabulary): nothing to check them against
        best = max(reading.probabilities.values())
        return reading.probabilities.get(obj.id, 0.0) >= POINTS_BACK * best


__all__ = ["CheckedDescriber", "POINTS_BACK"]

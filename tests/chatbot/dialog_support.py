"""Test helpers for the dialog tests: a small hand-made scene and a `ScriptedGrounder` fake.

The fake grounds by the words of the phrase over object attributes and the user's
left/right, so that dialog tests exercise the dialog (not a model) on the real sim;
the transcripts in transcripts/ run on the real grounders.
"""

from __future__ import annotations

from grounders.base import Grounding
from world.frames import user_coords
from world.scene import COLORS, KINDS, SIZES, Scene, SceneObject

OBJECTS = (
    SceneObject(1, "block", "red", (0.5, 0.15, 0.025)),
    SceneObject(2, "block", "blue", (0.5, -0.15, 0.025)),
    SceneObject(3, "block", "red", (0.62, 0.0, 0.025), size="small"),
    SceneObject(4, "mug", "green", (0.38, 0.0, 0.045)),
    SceneObject(5, "duck", "yellow", (0.64, 0.22, 0.035)),
    SceneObject(6, "block", "green", (0.4, -0.26, 0.025)),
)
SCENE = Scene(OBJECTS, user="front", name="dialog-test")


class ScriptedGrounder:
    """Grounds colour / size / kind words and 'left' / 'right' (the user's, or 'your' the robot's)."""

    def __init__(self, name: str = "adcg", confidence: float = 0.9, fail: bool = False):
        self.name = name
        self.confidence = confidence
        self.fail = fail
        self.calls: list[str] = []

    def ground(self, text: str, scene: Scene) -> Grounding:
        self.calls.append(text)
        if self.fail:
            raise RuntimeError("scripted failure")
        words = text.lower().replace(",", " ").split()
        fits = [o for o in scene.objects
                if all(w not in COLORS or o.color == w for w in words)
                and all(w not in SIZES or o.size == w for w in words)
                and all(w.rstrip("s") not in KINDS or o.kind == w.rstrip("s") for w in words)]
        if not any(w in COLORS or w.rstrip("s") in KINDS or w in SIZES for w in words):
            return Grounding(text, self.name, reason="no object words")
        if "left" in words or "right" in words:
            frame_robot = "your" in words
            key = (lambda o: o.position[1]) if frame_robot else (lambda o: user_coords(o.position, scene.user)[0])
            pick = max if "left" in words else min
            fits = [pick(fits, key=key)] if fits else []
        if not fits:
            return Grounding(text, self.name, reason="nothing fits")
        probs = {o.id: 1.0 / len(fits) for o in fits}
        ambiguous = len(fits) > 1
        return Grounding(text, self.name, referents=() if ambiguous else (fits[0].id,), probabilities=probs,
                         ambiguous=ambiguous, confidence=self.confidence if not ambiguous else 0.4)

    def vocabulary(self) -> frozenset[str]:
        return frozenset()  # no words beyond the router's symbolic ones

    def describe(self, obj: SceneObject, scene: Scene) -> str:
        return f"the {obj.size} {obj.color} {obj.kind}"

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        side = "left" if user_coords(obj.position, scene.user)[0] > 0 else "right"
        return f"the {obj.color} {obj.kind} on the {side}"


def reply_changing_nothing(dm, text: str):
    """`dm.handle(text)`, checking that the world did not move and no question was left open."""
    digest = dm._sim.state_digest()
    reply = dm.handle(text)
    assert dm._sim.state_digest() == digest and dm.state["mode"] == "idle", reply.text
    return reply

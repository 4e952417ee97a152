"""Questions about the table that move nothing: "how many ducks are there?", "is there a red
block?", "what are you holding?".

`inventory` and `look` say what is on the table ("what do you see"); `answer(cmd, scene, held)` reads the object words with the clarifier's claim reader (kinds,
colours, sizes; words, never substrings) and counts the objects that have them. Places and
relations are not read here: "how many blocks are on the left?" counts the blocks.
"""

from __future__ import annotations

import re

from chatbot.clarify.claims import read_claims
from chatbot.dialog import actions
from chatbot.dialog.intent import Command
from world.checks import reach_problem
from world.scene import Scene, SceneObject

KINDS = ("count", "exists", "holding")
_GENERIC = frozenset("thing things object objects item items".split())
WHERE_USER = {"front": "in front of me", "behind": "behind me", "left": "at my left", "right": "at my right"}
_NUMBERS = ("no", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve")


_QUESTION = re.compile(r"^(?:what|what's|whats|which|where|how|who|is|are|does|do|can|could\s+you\s+tell)\b", re.I)


def is_question(text: str) -> bool:
    """The words ask something rather than tell the robot to act ("what's on the red block?")."""
    return bool(_QUESTION.match(text.strip())) and not re.match(r"^(?:can|could)\s+you\s+(?!tell)", text.strip(), re.I)


def inventory(scene: Scene, held: int | None) -> str:
    """'I can see ...': the objects on the table, and the ones that fell off it."""
    objs = scene.objects
    if not objs:
        return "The table is empty."
    # A knocked-off object is still in the scene (on the floor): say so rather than list it as on the table.
    fallen = [o for o in objs if o.id != held and reach_problem(o.position, table_only=True) is not None]
    on = [o for o in objs if o not in fallen]
    shown = ", ".join(actions.name(o) for o in on[:12])
    more = f" and {len(on) - 12} more" if len(on) > 12 else ""
    text = f"I can see {shown}{more}." if on else "Nothing is left on the table."
    if fallen:
        names = ", ".join(actions.name(o) for o in fallen)
        text += (f" {names[0].upper()}{names[1:]} {'has' if len(fallen) == 1 else 'have'} fallen off the table, out of my reach; "
                 "'reset' puts everything back.")
    return text


def look(scene: Scene, held: int | None) -> str:
    """The reply to 'what do you see': the inventory, what the arm holds, where the user stands."""
    holding = f" I'm holding {actions.name(scene.by_id(held))}." if held is not None else ""
    return f"{inventory(scene, held)}{holding} You're standing {WHERE_USER[scene.user]}."


def matching(scene: Scene, phrase: str) -> list[SceneObject] | None:
    """The objects with every kind, colour and size `phrase` names (all of them for "things"); None when
    it names none of those."""
    np = read_claims(phrase).head
    if not (np.kinds or np.colors or np.sizes):
        return list(scene.objects) if _GENERIC.intersection(np.words) else None
    return [o for o in scene.objects if (not np.kinds or o.kind in np.kinds) and (not np.colors or o.color in np.colors)
            and (not np.sizes or o.size in np.sizes)]


def answer(cmd: Command, scene: Scene, held: int | None) -> str:
    """The reply to a question about the table (`cmd.kind` in KINDS)."""
    if cmd.kind == "holding":
        return f"I'm holding {actions.name(scene.by_id(held))}." if held is not None else "Nothing: my gripper is empty."
    phrase = cmd.target or ""
    found = matching(scene, phrase)
    if found is None:
        return (f"I can tell you about objects by kind, colour and size, e.g. 'how many red blocks are there?'; "
                f"'{phrase}' names none of those.")
    names = _listed(found)
    if cmd.kind == "count":
        count = _NUMBERS[len(found)] if len(found) < len(_NUMBERS) else str(len(found))
        return f"{count.capitalize()}: {names}." if found else f"None: I don't see any {phrase} on the table."
    return f"Yes: {names}." if found else f"No, I don't see any {phrase} on the table."


def _listed(objects: list[SceneObject]) -> str:
    """'the red block (1), the blue block (2) and the duck (5)'."""
    names = [actions.name(o) for o in objects]
    if len(names) < 2:
        return "".join(names)
    return ", ".join(names[:-1]) + " and " + names[-1]


__all__ = ["KINDS", "WHERE_USER", "answer", "inventory", "look", "matching"]

"""Every destination meaning a person uses on a table, each said at least eight ways in our own words,
on three tables of our own laid in the user's frame (so each line is grounded for all four places the
user can stand, and the gold is the same spot in that frame).

Gold follows the writers' conventions (WRITERS_13): "next to" / a side is touching plus about a
centimetre on the named side; "two spaces right of B" is two block widths to the person's right of B;
the end of a row is the next slot in the row's spacing; on / into an object is that object. A medium
block is 5 cm wide, a mug 9 cm. Lengths below are (leftness, nearness) in metres off the table centre:
leftness grows to the person's left, nearness toward them.

`CASES` holds (meaning, table, text, moved id, gold); gold is ("at", (l, n)) for a point, ("on", id)
for on / into an object, or ("any", ((l, n), ...)) where a careful person may use any of those spots.
tests/grounders/adcg/test_destination_meanings.py grounds them; `python -m
tests.grounders.adcg.destination_meanings` prints the pass rate per meaning (the measurement).
"""

from __future__ import annotations

import math

from tests.grounders.adcg.as_seen import obj
from world import space
from world.frames import user_coords
from world.scene import Scene

USERS = ("front", "behind", "left", "right")
TOL = 0.05  # metres in x-y: the people evaluation's "within one block"


def blocks_table(user: str) -> Scene:
    """Blocks only: a red block in the middle, a blue one 15 cm to its right, a row of four green blocks
    6 cm apart at the back, a yellow tower of two at the front left, a white block on the left and an
    orange block at the front right (the one moved)."""
    objs = (obj(1, "block", "red", 0.0, 0.0, user), obj(2, "block", "blue", -0.15, 0.0, user),
            obj(3, "block", "green", 0.09, -0.15, user), obj(4, "block", "green", 0.03, -0.15, user),
            obj(5, "block", "green", -0.03, -0.15, user), obj(6, "block", "green", -0.09, -0.15, user),
            obj(7, "block", "yellow", 0.16, 0.08, user), obj(8, "block", "yellow", 0.16, 0.08, user, 0.075),
            obj(9, "block", "orange", -0.06, 0.16, user), obj(10, "block", "white", 0.16, -0.06, user))
    return Scene(objects=objs, user=user)


def kitchen_table(user: str) -> Scene:
    """A blue row at the back with one empty slot in it, a green column on the left, a red mug in the
    middle, a white bowl at the front right, a red ball on the right and a yellow block at the front
    (the one moved)."""
    objs = (obj(1, "block", "blue", 0.14, -0.15, user), obj(2, "block", "blue", 0.08, -0.15, user),
            obj(3, "block", "blue", -0.04, -0.15, user), obj(4, "block", "blue", -0.10, -0.15, user),
            obj(5, "block", "green", 0.17, -0.03, user), obj(6, "block", "green", 0.17, 0.03, user),
            obj(7, "block", "green", 0.17, 0.09, user),
            obj(8, "bowl", "white", -0.15, 0.11, user, 0.03), obj(9, "mug", "red", 0.0, 0.02, user, 0.045),
            obj(10, "block", "yellow", 0.05, 0.16, user), obj(11, "ball", "red", -0.16, -0.05, user, 0.03))
    return Scene(objects=objs, user=user)


def open_table(user: str) -> Scene:
    """A sparse table for regions and the middle: a red block front left, a blue block at the back, a green
    mug back left, a purple block at the front right, and a yellow block on the right (the one moved)."""
    objs = (obj(1, "block", "red", 0.12, 0.11, user), obj(2, "block", "blue", 0.0, -0.15, user),
            obj(3, "mug", "green", 0.12, -0.12, user, 0.045), obj(4, "block", "purple", -0.12, 0.12, user),
            obj(5, "block", "yellow", -0.15, 0.0, user))
    return Scene(objects=objs, user=user)


TABLES = {"blocks": blocks_table, "kitchen": kitchen_table, "open": open_table}

B = 0.05  # a medium block's width
NEXT = 0.06  # block beside block: touching plus a centimetre
MUG_NEXT = 0.045 + 0.025 + 0.01

_M = []


def _add(meaning: str, table: str, moved: int, gold, *texts: str) -> None:
    for text in texts:
        _M.append((meaning, table, text, moved, gold))


# --- sides of an object ----------------------------------------------------------------------------
_add("left_of", "blocks", 9, ("at", (NEXT, 0.0)),
     "put the orange block to the left of the red block",
     "move the orange one left of red",
     "orange block -> left side of the red one",
     "place the orange cube just to the left of the red cube",
     "set the orange block down on the left of the red one, touching it",
     "slide orange over so it's on the red block's left",
     "stick the orange block on the left-hand side of the red block",
     "could you park the orange block immediately left of the red block please",
     "put orange blokc to the lft of the red")
_add("right_of", "kitchen", 10, ("at", (-MUG_NEXT, 0.02)),
     "put the yellow block to the right of the mug",
     "move the yellow block on the right side of the red mug",
     "yellow block next to the mug, on its right",
     "set the yellow one down just right of the cup",
     "place the yellow cube beside the mug on the right hand side",
     "shift the yellow block so it sits to the mug's right",
     "drop the yellow block right next to the mug on my right",
     "pls put yellow block rite of the mug",
     "the yellow block, put it to the right of the red mug")
_add("behind", "blocks", 9, ("at", (0.0, -NEXT)),
     "put the orange block behind the red block",
     "move the orange block in back of the red one",
     "place orange behind red",
     "set the orange cube down directly behind the red cube",
     "the orange block goes behind the red block",
     "slide the orange block round to the far side of the red block",
     "stick the orange one just behind the red one, about a centimetre away",
     "move the orange block to the back of the red block",
     "put the oragne block behnd the red block")
_add("in_front_of", "blocks", 10, ("at", (0.0, NEXT)),
     "put the white block in front of the red block",
     "move the white one in front of red",
     "place the white cube right in front of the red cube",
     "set the white block down on the near side of the red block",
     "white block in front of the red block please",
     "move the white block so it sits between the red block and me",
     "shift the white block to just in front of the red one, on my side",
     "put the white block infront of the red one",
     "could you place the white block directly in front of the red block")
_add("next_to", "blocks", 9, ("any", ((NEXT, 0.0), (-NEXT, 0.0), (0.0, NEXT), (0.0, -NEXT))),
     "put the orange block next to the red block",
     "move the orange block beside the red one",
     "place orange by the red block",
     "set the orange cube down alongside the red cube",
     "slide the orange block up against the red block",
     "stick the orange one right beside red",
     "orange block next to red one pls",
     "park the orange block near the red one, touching it",
     "put the orange block nxet to the red block")

# --- between ---------------------------------------------------------------------------------------
_add("between", "blocks", 9, ("at", (-0.075, 0.0)),
     "put the orange block between the red block and the blue block",
     "move the orange one in between red and blue",
     "place the orange cube between the red and the blue cubes",
     "set the orange block down halfway between the blue block and the red one",
     "orange block goes between the red and blue ones",
     "slide the orange block into the space between the red and blue blocks",
     "put orange in the middle between red and blue",
     "drop the orange block in the gap between the blue and the red block",
     "put the orange block betwen the red and blue")
_add("between_objects", "kitchen", 10, ("at", (-0.075, 0.065)),
     "put the yellow block between the mug and the bowl",
     "move the yellow block in between the red mug and the white bowl",
     "place the yellow cube between the bowl and the mug",
     "set the yellow block halfway between the mug and the bowl",
     "yellow block between mug and bowl",
     "slide the yellow one over between the cup and the bowl",
     "the yellow block should go between the bowl and the mug",
     "put the yellow block in the middle of the mug and the bowl",
     "pop the yellow block between the red mug and the bowl")

# --- on / onto / into ------------------------------------------------------------------------------
_add("on_object", "blocks", 9, ("on", 1),
     "put the orange block on the red block",
     "stack the orange block on top of the red one",
     "place orange onto red",
     "set the orange cube on top of the red cube",
     "move the orange block onto the red block",
     "pile the orange one on the red one",
     "put orange on red pls",
     "drop the orange block on the red",
     "put the orange block ontop of the red block")
_add("on_tower", "blocks", 9, ("on", 8),
     "put the orange block on top of the yellow tower",
     "stack the orange block on the yellow stack",
     "place the orange one on the tower",
     "move the orange block onto the top of the tower",
     "set the orange cube on the yellow pile",
     "add the orange block to the top of the yellow tower",
     "put orange on top of the stack",
     "drop the orange block onto the yellow tower",
     "make the yellow tower taller with the orange block")
_add("into_bowl", "kitchen", 10, ("on", 8),
     "put the yellow block in the bowl",
     "drop the yellow block into the white bowl",
     "place the yellow cube inside the bowl",
     "move the yellow block into the bowl",
     "toss the yellow one in the bowl",
     "yellow block in bowl",
     "set the yellow block down in the white bowl",
     "put the yellow block in the bowl please",
     "pop the yellow block into the bowl")

# --- ends of lines ---------------------------------------------------------------------------------
_add("row_end_left", "blocks", 9, ("at", (0.15, -0.15)),
     "put the orange block at the left end of the green row",
     "move the orange block to the left end of the row",
     "place the orange one at the end of the green row on the left",
     "add the orange block to the left end of the row of green blocks",
     "set the orange cube down at the left of the green line, keeping the spacing",
     "extend the green row on the left with the orange block",
     "orange block on the left end of the row",
     "slide the orange block so it continues the green row to the left",
     "put the orange block on the end of the row, the left end")
_add("row_end_right", "blocks", 9, ("at", (-0.15, -0.15)),
     "put the orange block at the right end of the green row",
     "move the orange block to the end of the row on the right",
     "place the orange one at the right-hand end of the line of green blocks",
     "add the orange block to the row on the right end",
     "set the orange cube at the right end of the row, same spacing",
     "extend the row of green blocks to the right with the orange block",
     "orange block at right end of green row",
     "put the orange block at the end of the green row",
     "make the green row one longer on the right with the orange block")
_add("column_end", "kitchen", 10, ("at", (0.17, 0.15)),
     "put the yellow block at the near end of the green column",
     "move the yellow block to the end of the column closest to me",
     "place the yellow one at the front end of the green column",
     "add the yellow block to the column of green blocks, at my end",
     "set the yellow block at the end of the green line nearest me",
     "extend the green column toward me with the yellow block",
     "yellow block at the near end of the column",
     "put the yellow block on the end of the column, the end nearest to me",
     "put the yellow block at the bottom of the green column")
_add("column_far_end", "kitchen", 10, ("at", (0.17, -0.09)),
     "put the yellow block at the far end of the green column",
     "move the yellow block to the back end of the column",
     "place the yellow one at the end of the green column away from me",
     "set the yellow block at the far end of the green line",
     "extend the column of green blocks away from me with the yellow block",
     "yellow block on the far end of the column",
     "put the yellow block at the top end of the green column",
     "put the yellow block at the end of the column furthest from me")
_add("in_gap", "kitchen", 10, ("at", (0.02, -0.15)),
     "put the yellow block in the gap in the blue row",
     "move the yellow block into the empty spot in the row",
     "place the yellow one in the hole in the blue row",
     "fill the gap in the row of blue blocks with the yellow block",
     "set the yellow block down in the empty space in the blue line",
     "slide the yellow block into the gap in the row",
     "yellow block into the gap of the blue row",
     "put the yellow block in the missing spot in the blue row",
     "drop the yellow block where the row has a gap")

# --- distances -------------------------------------------------------------------------------------
_add("spaces_from_object", "blocks", 9, ("at", (0.105, 0.0)),
     "put the orange block two spaces left of the red block",
     "move the orange block two spaces to the left of the red one",
     "place the orange cube 2 spaces left of the red cube",
     "set the orange block two block widths to the left of the red block",
     "slide the orange block so it's two blocks left of the red one",
     "the orange block goes two spaces to the left of red",
     "put the orange block two block lengths left of the red block",
     "move orange 2 spaces left of red",
     "put the orange block to the left of the red block, two spaces over")
_add("cm_from_object", "blocks", 10, ("at", (0.0, 0.1)),
     "put the white block 10 cm in front of the red block",
     "move the white block ten centimetres in front of the red one",
     "place the white cube 10cm in front of the red cube",
     "set the white block about 10 cm in front of the red block",
     "slide the white block to 10 centimeters in front of the red block",
     "put the white block in front of the red block, 10 cm away",
     "white block 10 cm in front of red",
     "move the white block so it's ten cm in front of the red block, toward me",
     "put the white block 4 inches in front of the red block")
_add("shift_from_itself", "blocks", 9, ("at", (0.04, 0.16)),
     "move the orange block 10 cm to the left",
     "slide the orange block ten centimetres left",
     "shift the orange one 10cm to my left",
     "move the orange block two spaces to the left",
     "slide orange left by two blocks",
     "push the orange block about four inches to the left",
     "move the orange block to the left by two block widths",
     "shift the orange block left 10 cm",
     "nudge the orange block two spaces left")
_add("toward_me", "blocks", 1, ("at", (0.0, 0.05)),
     "slide the red block one space toward me",
     "move the red block one block closer to me",
     "pull the red block toward me by one block",
     "bring the red block a block's width towards me",
     "move the red one 5 cm toward me",
     "shift the red block one space closer to me",
     "slide the red block forward one block, toward me",
     "move the red block one space in my direction",
     "red block one space towards me")
_add("away_from_me", "blocks", 9, ("at", (-0.06, 0.11)),
     "slide the orange block one space away from me",
     "move the orange block one block further from me",
     "push the orange block a block's width away from me",
     "shift the orange one 5 cm away from me",
     "move the orange block back by one space",
     "push the orange block back one block",
     "slide the orange block one space farther away from me",
     "move the orange block 5 cm further away",
     "move orange one space back")
_add("spaces_beside_itself", "kitchen", 10, ("at", (-0.05, 0.16)),
     "slide the yellow block two spaces to the right",
     "move the yellow block 10 cm right",
     "shift the yellow one two blocks to my right",
     "move the yellow block to the right by 10 centimetres",
     "slide the yellow cube right two spaces",
     "push the yellow block about 4 inches to the right",
     "move the yellow block two block widths to the right",
     "yellow block two spaces right",
     "nudge the yellow block over to the right by two spaces")

# --- diagonals -------------------------------------------------------------------------------------
_add("diagonal", "blocks", 9, ("at", (-0.05, 0.05)),
     "put the orange block diagonally in front of the red block, to its right, corners touching",
     "place the orange block diagonal to the red one, front right, corners touching",
     "move the orange block to the front right corner of the red block, corner to corner",
     "set the orange cube diagonally in front and to the right of the red cube, corners touching",
     "put orange diagonally front-right of red, corners touching",
     "slide the orange block so it touches the red block's front right corner",
     "put the orange block at the red block's front right corner, corners touching",
     "move the orange block in front of the red block and to the right, diagonally")

# --- regions and the middle ------------------------------------------------------------------------
_add("middle", "open", 5, ("at", (0.0, 0.0)),
     "put the yellow block in the middle of the table",
     "move the yellow block to the centre of the table",
     "place the yellow one in the center",
     "set the yellow cube down in the middle",
     "slide the yellow block to the middle of the table",
     "yellow block to the middle",
     "put the yellow block right in the centre of the table",
     "move the yellow block to the table's center",
     "put the yellow block in the midle of the table")
_add("corner", "open", 5, ("any", ((-0.17, -0.17), (-0.24, -0.17), (-0.30, -0.17))),
     "put the yellow block in the back right corner",
     "move the yellow block to the far right corner of the table",
     "place the yellow one in the back right corner of the table",
     "set the yellow cube down in the right back corner",
     "slide the yellow block into the far right corner",
     "yellow block to the back right corner",
     "put the yellow block in the corner at the back on the right",
     "move the yellow block to the top right corner of the table")
_add("region", "open", 5, ("at", (0.0, 0.17)),
     "put the yellow block at the front of the table",
     "move the yellow block to the front",
     "place the yellow one near me",
     "set the yellow cube down on my side of the table",
     "move the yellow block toward the front edge of the table",
     "put the yellow block at the near edge",
     "bring the yellow block to the front of the table",
     "yellow block to the front of the table")

# --- into / onto a landmark described by where it stands (the place words are the landmark's) ------------
_add("into_described_bowl", "kitchen", 10, ("on", 8),
     "put the yellow block in the bowl on the right",
     "drop the yellow block into the white bowl at the front",
     "put yellow block in the bowl near me",
     "place the yellow one inside the bowl on my right",
     "toss the yellow block in the bowl in the front right corner",
     "the yellow block goes in the bowl on the right side",
     "put the yellow block into the bowl that's near me",
     "set the yellow block in the bowl over on the right")
_add("onto_described_block", "blocks", 9, ("on", 10),
     "put the orange block on the white block on the left",
     "stack the orange block on top of the white block at the back left",
     "move the orange one onto the lone block on the left",
     "place the orange cube on the white one on my left",
     "set the orange block on top of the block by itself on the left side",
     "the orange block goes on the white block on the left",
     "put orange onto the white block over on the left",
     "pile the orange block on the single white block at the left")

# --- the object said first, the command after it with no comma (as dictation writes it) ---------------
_add("said_first", "blocks", 9, ("at", (NEXT, 0.0)),
     "the orange block put it to the left of the red block",
     "the orange one move it left of the red one",
     "orange block that is not green put it on the left of the red block",
     "the block in front that isn't green or yellow put it left of the red one",
     "the orange cube on my right set it down to the left of the red cube",
     "that orange block slide it over to the left of the red block",
     "the one that is orange place it just left of red",
     "the orange block near me shift it so its left of the red block")


def cases():
    """(meaning, table, text, moved, gold) for every written phrasing."""
    return list(_M)


def spot(destination, scene: Scene) -> tuple[float, float] | None:
    """A ground --json destination in the user's frame, off the table centre."""
    if not destination:
        return None
    if destination.get("object") is not None:
        found = [o for o in scene.objects if o.id == destination["object"]]
        if not found:
            return None
        xy = found[0].position[:2]
    else:
        xy = destination["position"][:2]
    (left, near), (cl, cn) = user_coords(xy, scene.user), user_coords(space.TABLE_CENTRE, scene.user)
    return left - cl, near - cn


def check(grounding, scene: Scene, moved: int, gold) -> str | None:
    """None when the grounding moves `moved` to `gold` (within TOL, as the people evaluation scores); else why not."""
    if tuple(grounding.referents) != (moved,) or grounding.ambiguous:
        return f"referents {grounding.referents} ambiguous {grounding.ambiguous} ({grounding.reason})"
    if grounding.action != "place":
        return f"action {grounding.action}"
    kind, where = gold
    got = spot(grounding.destination, scene)
    if got is None:
        return f"no destination {grounding.destination}"
    if kind == "on":
        if grounding.destination.get("object") == where:
            return None
        target = spot({"object": where}, scene)
        return None if math.dist(got, target) <= TOL else f"got {grounding.destination}, gold on {where}"
    points = where if kind == "any" else (where,)
    if any(math.dist(got, p) <= TOL for p in points):
        return None
    return f"got ({got[0]:.3f}, {got[1]:.3f}), gold {where}"


def measure(grounder_mode: str = "auto", verbose: bool = False) -> dict:
    """Ground every case for every user: the pass rate overall and per meaning."""
    from grounders.batch import Batch

    batch = Batch()
    per: dict[str, list[int]] = {}
    fails = []
    for meaning, table, text, moved, gold in cases():
        ok = 0
        whys = []
        for user in USERS:
            scene = TABLES[table](user)
            why = check(batch.ground(text, scene, grounder_mode), scene, moved, gold)
            ok += why is None
            if why:
                whys.append(f"{user}: {why}")
        per.setdefault(meaning, [0, 0])
        per[meaning][0] += ok
        per[meaning][1] += len(USERS)
        if whys:
            fails.append((meaning, text, whys))
    total = sum(p[0] for p in per.values()), sum(p[1] for p in per.values())
    if verbose:
        for meaning, text, whys in fails:
            print(f"[{meaning}] {text}\n    " + "\n    ".join(whys))
    return {"pass_rate": round(total[0] / total[1], 4), "n": total[1],
            "meanings": {m: round(p[0] / p[1], 3) for m, p in per.items()}}


if __name__ == "__main__":
    import json
    import sys

    print(json.dumps(measure(sys.argv[1] if len(sys.argv) > 1 else "auto", verbose=True)))

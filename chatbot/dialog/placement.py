"""Where "next to the cup", "left of the block", "between the two mugs" or "on the left" puts an
object: a free spot.

Directions follow world/frames.py: the user's frame unless the words said "your" (the
robot's). A spot is free when it is inside the arm's reach and clear of every other
object by a margin, and the hand has room there (world/room.py: to let go, to pick it up
again, and not to box in a neighbour); the sim still verifies the place physically.
"""

from __future__ import annotations

import math
import re

from grounders.adcg import moves
from grounders.lexicon import PLACE_REGIONS, SIDE_RELATIONS
from grounders.move_words import tidy
from world import room, space
from world.frames import LEFT, NEAR, ROBOT_LEFT, ROBOT_NEAR
from world.scene import Scene, SceneObject
from world.space import CLEARANCE, FAN_DEGREES, NEAR_MAX_RADIUS

MAX_TRIES = 6  # spots offered to the sim, nearest first; it checks the fingers' room itself
# spots offered beside a landmark: the hand's room to let go depends on the grasp it carries the object by,
# which the spot search does not know, so a bowl held by its rim may find all six nearest a tall bottle
# refused and the seventh fine (each refusal comes before anything moves)
BESIDE_TRIES = 3 * MAX_TRIES
DIRECTION_OF = {rel: space.SIDE_OF[rel] for rel in SIDE_RELATIONS}
REGION_OF = {word: space.REGION_DIRECTIONS[region] for word, region in PLACE_REGIONS.items()}


def frame_axes(user: str, frame: str | None) -> tuple[tuple[float, float], tuple[float, float]]:
    """(left, near) unit vectors in the robot frame for the user's or the robot's frame."""
    if frame == "robot":
        return ROBOT_LEFT, ROBOT_NEAR
    return LEFT[user], NEAR[user]


def is_free(scene: Scene, obj: SceneObject, xy: tuple[float, float]) -> bool:
    """Inside the reach and clear of every other object by space.CLEARANCE."""
    return space.is_free(scene, obj, xy)


def beside(scene: Scene, obj: SceneObject, landmark: SceneObject, relation: str, user: str,
           frame: str | None, tries: int = MAX_TRIES) -> list[tuple[float, float]]:
    """Free spots `relation` ("left of", "next to", ...) `landmark`, nearest first (maybe none)."""
    return space.spots_beside(scene, obj, landmark, relation, user, frame, tries, room.fits_tiers(scene, obj))


def beside_leaving_room(scene: Scene, obj: SceneObject, landmark: SceneObject, relation: str, user: str,
                        frame: str | None, later: list[SceneObject], tries: int = MAX_TRIES) -> list[tuple[float, float]]:
    """`beside`'s spots, those first that still leave each of `later` (the plan's next objects going
    `relation` the same landmark: "put both mugs next to the teddy") a spot of its own there, each
    set on the first spot it would get. The first object taking the one spot the second would need,
    where another spot suited it as well, stopped "every X next to Y" half done."""
    spots = beside(scene, obj, landmark, relation, user, frame, tries)
    if not later or len(spots) < 2:
        return spots
    gone = {o.id for o in later}

    def room_left(xy: tuple[float, float]) -> bool:
        table = tuple(o.moved((xy[0], xy[1], obj.position[2])) if o.id == obj.id else o
                      for o in scene.objects if o.id not in gone)
        for other in later:
            here = scene.with_objects(table)
            got = beside(here, other, landmark, relation, user, frame)
            if not got:
                return False
            table = table + (other.moved((got[0][0], got[0][1], other.position[2])),)
        return True

    good = next((xy for xy in spots if room_left(xy)), None)
    return spots if good is None else [good] + [xy for xy in spots if xy != good]


def near(scene: Scene, obj: SceneObject, xy: tuple[float, float], max_radius: float = NEAR_MAX_RADIUS,
         exact_first: bool = False) -> list[tuple[float, float]]:
    """Free spots nearest `xy` on rings of growing radius (a deterministic order).

    `exact_first` offers `xy` itself even when it looks tight ("put it back" where it stood
    in a row 1 cm from its neighbours: the sim judges the fingers' room).
    """
    return space.spots_near(scene, obj, xy, MAX_TRIES, max_radius=max_radius, exact_first=exact_first,
                            fits=room.fits_tiers(scene, obj), tight=True)


def between(scene: Scene, obj: SceneObject, first: SceneObject, second: SceneObject) -> list[tuple[float, float]]:
    """Free spots between two objects: their midpoint first, then the nearest free spots around it."""
    return space.spots_between(scene, obj, first, second, MAX_TRIES, room.fits_tiers(scene, obj))


def region(scene: Scene, obj: SceneObject, region: str, user: str, frame: str | None) -> list[tuple[float, float]]:
    """Free spots in a table region ("left", "middle", "back", ...) of the arm's reach."""
    return space.spots_in_region(scene, obj, PLACE_REGIONS.get(region, "middle"), user, frame, MAX_TRIES,
                                  room.fits_tiers(scene, obj))


AT_POINT_RADIUS = 0.06  # metres: how far from a grounder's point placement looks when that spot itself is taken


def at_point(scene: Scene, obj: SceneObject, xy: tuple[float, float]) -> list[tuple[float, float]]:
    """A grounder's destination point first when nothing stands on it (the sim judges the fingers' room),
    then free spots close round it (out to NEAR_MAX_RADIUS when none is that close)."""
    cut = any(math.dist(xy, o.position[:2]) < obj.radius + o.radius for o in scene.objects if o.id != obj.id)
    spots = [] if cut else [xy]
    spots += [s for s in space.spots_near(scene, obj, xy, MAX_TRIES, max_radius=AT_POINT_RADIUS) if s != xy]
    if len(spots) < 2:
        spots += [s for s in space.spots_near(scene, obj, xy, MAX_TRIES) if s not in spots]
    return spots[:MAX_TRIES]


def plain_words(text: str) -> str:
    """A place's words as the grounders read them: lower case, no punctuation, "take X and put it ..." as
    "put X ...", and the remarks that name no other place gone (grounders/move_words.py: "next to the
    mug, on its left" is "left of the mug")."""
    return tidy(moves.take_and(" ".join(re.sub(r"[,;.!?]", " ", text.lower()).split())))[0]


def grounded_move(text: str) -> moves.Stepped | moves.Diagonal | moves.Region | str | None:
    """What a place's destination words say when only a grounder reads them (grounders/adcg/moves.py):
    a distance ("two spaces left of the mug", "5 cm toward me"), a diagonal, a table corner ("in the back
    left corner"); the landmark's words for "under" (which the robot cannot do); else None, and the
    dialog's own reading (chatbot/dialog/intent.py, the functions above) places it: the table's sides,
    middle and "near me" are its own."""
    said = plain_words(text)
    region = moves.split_region(said)
    corner = region if region is not None and region.depth and region.side else None  # the rest: intent.py's regions
    return moves.split(said) or moves.split_diagonal(said) or corner or moves.split_under(said)


def spoken_place(found: moves.Stepped | moves.Diagonal | moves.Region) -> str:
    """The destination in the user's words, to complete "I put the red block (3) down ..."."""
    if isinstance(found, moves.Stepped):
        return found.phrase
    if isinstance(found, moves.Diagonal):
        return f"diagonally {'behind' if found.depth == 'back' else 'in front of' if found.depth == 'front' else 'off'} " \
               f"{found.landmark}" + (", corners touching" if found.touching else "")
    return found.phrase


__all__ = ["AT_POINT_RADIUS", "at_point", "plain_words", "grounded_move", "spoken_place", "CLEARANCE", "FAN_DEGREES", "MAX_TRIES", "DIRECTION_OF", "REGION_OF", "frame_axes", "is_free", "beside",
           "near", "between", "region", "beside_leaving_room"]

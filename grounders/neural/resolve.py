"""One referring expression on one encoded view: checks, perspective, both stages, object ids.

The expression is rewritten into the camera frame first (perspective.py), words the
networks never saw are reported (and lower the routing confidence by the share of content
words they are), and the regions' scores are mapped to object ids (a region no object
covers, possible with RGB proposals, is never an answer).
"""

from __future__ import annotations

from grounders.neural.language import FILLERS, is_relational, self_part
from grounders.neural.perspective import to_camera
from grounders.neural.scoring import EncodedView, Scores, TwoStage

IGNORED = FILLERS | {"the", "a", "an", "that", "this", "one", "is", "of", "to", "me", "my", "your", "which"}


def prepare(model: TwoStage, expression: str, user: str) -> tuple[str, list[str]]:
    """(camera-frame text with unknown words kept, unknown content words)."""
    camera = to_camera(expression, user)
    unknown = [w for w in model.vocab.unknown(camera) if w not in IGNORED]
    return camera, unknown


def score_expression(model: TwoStage, encoded: EncodedView, camera_text: str) -> Scores:
    """Both stages for a camera-frame expression on a non-empty view."""
    return model.ground(encoded, camera_text, self_part(camera_text), is_relational(camera_text))


def ground_expression(model: TwoStage, encoded: EncodedView, ids: list[int | None], expression: str,
                      user: str) -> dict:
    """Fields of a Grounding (referents, probabilities, ambiguous, confidence, reason, notes)."""
    empty = {"referents": (), "probabilities": {}, "ambiguous": False, "confidence": 0.0, "notes": ()}
    camera, unknown = prepare(model, expression, user)
    known = [w for w in camera.split() if w in model.vocab and w not in IGNORED]
    if not known:
        what = ", ".join(repr(w) for w in unknown) if unknown else repr(expression)
        return {**empty, "reason": f"unknown words {what}; the neural grounder knows colours, kinds such as "
                "cup, block, teddy, and relations such as 'left of', 'next to', 'on top of'"}
    if not encoded.boxes:
        return {**empty, "reason": "the camera sees no objects (no region proposals in the image)"}
    scores = score_expression(model, encoded, camera)
    probabilities: dict[int, float] = {}
    for region, p in scores.posterior.items():
        if ids[region] is not None:
            probabilities[ids[region]] = probabilities.get(ids[region], 0.0) + p
    candidates = list(dict.fromkeys(ids[c] for c in scores.candidates if ids[c] is not None))
    notes = [f"camera frame: {camera!r}"] + ([f"unknown words ignored: {', '.join(unknown)}"] if unknown else [])
    if not candidates:
        return {**empty, "probabilities": probabilities, "notes": tuple(notes),
                "reason": "the best matching region covers no known object"}
    best = candidates[0]
    # The posterior is over what the networks read; words they skipped may say something else
    # ("the thing on the far right": "thing" and "far" unread), so the routing confidence counts
    # only the share of the content words that were read.
    read = len(known) / (len(known) + len(unknown))
    return {"referents": (best,), "probabilities": probabilities, "ambiguous": len(candidates) > 1,
            "confidence": probabilities.get(best, 0.0) * read, "reason": None, "notes": tuple(notes)}


__all__ = ["prepare", "score_expression", "ground_expression", "IGNORED"]

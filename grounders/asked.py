"""A question that asks which object is meant is answered by pointing at it.

"Which blue block is farthest to your left?", "robot, which pink block is most close to you?",
"in the left col which blk is closest to you", "which of the mugs is nearest to you? point it out":
no verb names the action, and the answer to "which" is to show the object, not to pick it up.
`action(text, said)` is the action a grounding reports: `said` (the verb's) when there is one, else
"point" for a which-question or a request to show ("show me", "point to it"), else None (a bare
description, which the dialog reads as "pick"). A relative "which" ("the block which is red")
asks nothing.
"""

from __future__ import annotations

import re

# "which blue block is", "which of the", "which one's", "which blk on the diagonal is": a noun phrase, then its verb
_WHICH = re.compile(r"\bwhich\s+(?:of\b|one(?:'s|s)?\b|(?!is\b|are\b|'s\b|has\b|have\b|sits\b|stands\b|was\b)"
                    r"(?:[a-z0-9-]+\s+){1,4}?(?:is|are|'s|sits|stands|lies|would|do|does|should)\b)")
_VERB = r"(?:is|are|'s|was|has|have|sits|stands|lies|rests|isn't|aren't)\b"
# "..., which is not in the row": a relative clause after a comma, not a question
_OPENING = re.compile(rf"(?:^|[.;:!?,\u2014-]\s*)(?:(?:so|ok|okay|now|tell\s+me|say)\s*,?\s*)?which\b(?!\s+{_VERB})")
_SHOW = re.compile(r"\b(?:point\s+(?:it\s+out|to\s+it|at\s+it|to\s+that|at\s+that)|show\s+me(?:\s+which)?\b|point\s+(?:to|at)\b)")


def action(text: str, said: str | None) -> str | None:
    """The grounding's action: `said`, else "point" for a which-question or a request to show."""
    if said is not None:
        return said
    low = text.lower()
    return "point" if _SHOW.search(low) or _OPENING.search(low) or _WHICH.search(low) else None


__all__ = ["action"]

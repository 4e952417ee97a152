"""Whether one object fits the words so much better than every other that there is nothing to ask.

ADCG's object factor scores each candidate on its own (eq. 3), so its probabilities are not a
distribution: in "the 2nd red block from the left in the back row" the second block fits every
word (p ~ 1.0) and the other red blocks of that row still fit most of them (p ~ 0.7). Normalised
over the candidates, the runner-up is then over half as probable as the best and the grounding
would ask although no careful reader would. `clear_lead` reads the factor's own probabilities:
the best fits the words (at least FITS) and no other does (each below RUNNER_FITS). Two objects
that both fit ("the red block" with two red blocks, p ~ 1.0 each) still tie, and so do two weak
fits ("the block on the left" where nothing is plainly left).
"""

from __future__ import annotations

from collections.abc import Mapping

FITS = 0.99  # the factor is sure this object matches every stated word
RUNNER_FITS = 0.9  # a runner-up this good also matches the words: the two tie (a dev miss had 0.9996 vs 1.0)


def clear_lead(object_probs: Mapping[int, float] | None, chosen: int) -> bool:
    """Whether `chosen` fits the words (factor probability >= FITS) and every other candidate
    fits them less (each < RUNNER_FITS)."""
    if not object_probs or chosen not in object_probs:
        return False
    others = [p for i, p in object_probs.items() if i != chosen]
    return object_probs[chosen] >= FITS and all(p < RUNNER_FITS for p in others)


__all__ = ["FITS", "RUNNER_FITS", "clear_lead"]

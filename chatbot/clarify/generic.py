"""The generic-question baseline (INGRESS section 7.3, after Hatori et al. 2018).

Point at the candidates in order of belief and ask "Do you mean this one?"; only yes or
no counts. A yes picks the object, a no moves on; when one candidate is left it is
picked without asking. Descriptions in an answer are ignored, with a note saying so.
"""

from __future__ import annotations

import numpy as np

from chatbot.clarify.answers import Answer
from chatbot.clarify.belief import response_likelihood, update
from chatbot.clarify.policies import GENERIC
from chatbot.clarify.session import Ask, Choose, GiveUp, Session, Step

ONLY_YES_NO = "this baseline takes only yes or no"


class GenericSession(Session):
    """Baseline: exhaustive pointing with yes/no answers."""

    policy = GENERIC

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.rejected: set[int] = set()

    def _decide(self) -> Step:
        left = [i for i in sorted(self.ids, key=lambda i: -self.b[self.index(i)]) if i not in self.rejected]
        if not left:
            return GiveUp("you said no to every candidate; please describe the object again")
        if len(left) == 1:
            return Choose(left[0])
        return Ask("Do you mean this one?", left[0], GENERIC, pointing=True)

    def _update(self, answer: Answer, reground) -> Answer:
        asked = self.pending
        if asked is None or answer.kind == "describe":
            return Answer("unknown", answer.description, note=f"{ONLY_YES_NO}: is it this one?")
        onehot = np.array([1.0 if i == asked.object_id else 0.0 for i in self.ids])
        self.b = update(self.b, response_likelihood(onehot, answer.says_yes, self.config.belief.truthful))
        if answer.says_yes:
            self.final = Choose(asked.object_id)
        else:
            self.rejected.add(asked.object_id)
        if answer.description:
            return Answer(answer.kind, answer.description, note=f"{ONLY_YES_NO}; the description was not used")
        return answer


__all__ = ["GenericSession"]

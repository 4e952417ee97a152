"""INGRESS-Heuristic (section 5.1): point at candidates in order of likelihood and ask about each.

    for x in candidates by descending probability:
        E = describe(x)                       # self-referential (S-LSTM)
        if mean METEOR(E, describe(y) for other y) >= 0.5: E = describe_relation(x)  # R-LSTM
        ask "Do you mean E?" while pointing at x
        yes -> pick x;  no -> next x;  "no, <description>" -> re-ground it, x is out
        "<description>" alone -> a yes when it clearly means x, else as "no, <description>"
                                 (x stays in when the description cannot tell it from the rest)

Each question-answer pair is treated on its own: a correction re-grounds from scratch,
keeping only this turn's "no" (so earlier rejections are forgotten, as in the paper,
which "cannot infer the meaning of 'other cup' with respect to earlier interactions").
An unambiguous re-grounding (>= `confident`) is picked without asking again.
"""

from __future__ import annotations

import numpy as np

from chatbot.clarify.answers import Answer
from chatbot.clarify.policies import HEURISTIC
from chatbot.clarify.session import Ask, Choose, GiveUp, Session, Step


class HeuristicSession(Session):
    """Section 5.1's heuristic disambiguation."""

    policy = HEURISTIC

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.asked: set[int] = set()

    def _decide(self) -> Step:
        best = int(np.argmax(self.b))
        if self.b[best] >= self.config.confident:
            return Choose(self.ids[best])
        order = sorted(range(len(self.ids)), key=lambda k: (-self.b[k], k))
        left = [self.ids[k] for k in order if self.ids[k] not in self.asked and self.b[k] > 0]
        if not left:
            return GiveUp("you said no to every candidate; please describe the object again")
        if len(left) == 1 and self.asked:
            return Choose(left[0])
        x = left[0]
        bank = self.bank
        question = bank.self_question(x) if bank.informative(x) else bank.relational_question(x)
        return Ask(question.text, x, question.kind, question.other_id, pointing=True)

    def _reject(self, object_id: int) -> None:
        self.asked.add(object_id)
        self.b[self.index(object_id)] = 0.0
        total = self.b.sum()
        if total > 0:
            self.b = self.b / total

    def _update(self, answer: Answer, reground) -> Answer:
        asked = self.pending
        if answer.says_yes and asked is not None:
            self.final = Choose(asked.object_id)
            return answer
        probs = self.description_probabilities(answer.description, reground)
        verdict = self.verdict(probs, asked) if answer.kind == "describe" else None
        if verdict:  # "the large one" to "the large red block?": a yes in other words
            self.final = Choose(asked.object_id)
            return answer
        if answer.kind in ("correct", "describe") and probs is not None:
            self.b = probs  # a fresh grounding: earlier answers are not remembered
            self.asked = set()
        elif answer.kind == "describe":
            return Answer("unknown", answer.description, note="that description fits none of the candidates")
        if asked is not None and (answer.says_no or verdict is False):
            self._reject(asked.object_id)  # a bare correction that means another object is a no too
        return answer


__all__ = ["HeuristicSession"]

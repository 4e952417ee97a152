"""INGRESS-POMDP (section 5.2): plan questions over a belief, update it with the full answer.

Model: states = candidates; actions AskSelf(x) (the describer's words, or one attribute
that fits a group: "the red mug?"), AskRel(x), Pick(x); p(yes | s, q) =
0.01 + 0.98 * fit[q, s], fit 1 where q's description fits s (questions.py; the paper's
table when it fits only x_q); rewards +10 / -10 / -1. Planning: exact belief-tree search
to depth 4 with the yes/no observations of equation 4 (planner.py); a question already
answered is not planned again. Belief update: the full model of equation 3, the yes/no
part times the re-grounded description, so "no, the red one" both rules out the asked
object and favours the red one (belief.py). A bare description ("the large one") answers a
question about one object with a yes when it clearly means that object, with a no when it
clearly means another (as "no, the large one" would), and with neither when it cannot tell;
after a question that fits several ("the red mug?") the description alone decides.
Questions are verbal: nothing is pointed at.
"""

from __future__ import annotations

import numpy as np

from chatbot.clarify.answers import Answer
from chatbot.clarify.belief import description_likelihood, response_likelihood, update
from chatbot.clarify.planner import Plan, plan
from chatbot.clarify.policies import POMDP
from chatbot.clarify.session import Ask, Choose, Session, Step


class PomdpSession(Session):
    """Section 5.2's POMDP disambiguation."""

    policy = POMDP
    attribute_questions = True

    def p_yes(self) -> np.ndarray:
        """(Q, N) planning observation model: rows are questions, columns states.

        A question already answered gets a flat row, and so does every question that fits the
        same candidates: the same user would answer it the same way again (the model's
        independent answers would make repeating look informative).
        """
        fit = self.bank.fit
        p = np.vstack([response_likelihood(row, True, self.config.belief.truthful) for row in fit])
        for asked, _ in self.history:
            if asked is not None:
                p[(fit == fit[self._question_index(asked)]).all(axis=1)] = 0.5
        return p

    def plan(self) -> Plan:
        return plan(self.b, self.p_yes(), self.config.depth, self.config.rewards, self.config.plan_corrections)

    def _decide(self) -> Step:
        result = self.plan()
        if result.action == "pick":
            return Choose(self.ids[result.index])
        question = self.bank.questions[result.index]
        return Ask(question.text, question.object_id, question.kind, question.other_id)

    def _ask_for_target(self) -> Ask:
        """Below the success target the plan's best question, even where picking paid more."""
        result = self.plan()
        question = self.bank.questions[int(np.argmax(result.ask_values))]
        return Ask(question.text, question.object_id, question.kind, question.other_id)

    def _update(self, answer: Answer, reground) -> Answer:
        factors = []
        asked = self.pending
        probs = self.description_probabilities(answer.description, reground)  # grounded once per answer
        if asked is not None:
            fit = self.bank.fit[self._question_index(asked)]
            said_yes = answer.says_yes
            if answer.kind == "describe":  # a bare description: see the module docstring
                said_yes = self.verdict(probs, asked)
            if said_yes is not None and (answer.kind != "describe" or fit.sum() <= 1):
                factors.append(response_likelihood(fit, said_yes, self.config.belief.truthful))
        if probs is not None:
            factors.append(description_likelihood(probs, self.config.belief.epsilon))
        if probs is None and answer.kind == "describe":
            return Answer("unknown", answer.description, note="that description fits none of the candidates")
        self.b = update(self.b, *factors)
        return answer

    def _question_index(self, asked: Ask) -> int:
        for q, question in enumerate(self.bank.questions):
            if question.object_id == asked.object_id and question.kind == asked.kind and question.text == asked.text:
                return q
        raise KeyError(f"question {asked.text!r} is not in this session's bank")


__all__ = ["PomdpSession"]

"""Questions about candidates: their descriptions, their texts, and what a yes would mean.

For every candidate x the bank holds a self-referential question ("Do you mean the blue
mug?", the grounder's `describe`, reworded by contrast.py to name what tells x from the other
candidates) and a relational one ("Do you mean the blue mug on the
left?", `describe_relation`, or x beside a landmark when that tells more). `fit[q, s]` is
1 when question q's description fits candidate s, else 0: a user whose target is s says
yes to q when it fits (INGRESS section 5.2.2: two identical blue cups make "the blue
cup?" useless, "the left cup?" useful). A description fits every candidate the real
grounder (`reground`) rates at least `FIT_RATIO` of the best, which need not include the
object it was generated for when a describer errs ("the yellow mug" said of a yellow
lego); without `reground`, its own object and any candidate described in identical
words. With fit = identity this is the paper's table p(yes | x, a) = 0.99 if x = x_q. `informativeness` is section 5.1's
average METEOR of a candidate's description to the other candidates' (< 0.5 informative).
With `attributes`, the bank also holds one-attribute questions that fit a group of
candidates ("the red mug?" among two red and two blue), for the POMDP to weigh.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol, runtime_checkable

import numpy as np

from chatbot.clarify.among import ground_among
from chatbot.clarify.contrast import contrast
from chatbot.clarify.similarity import meteor
from world.scene import Scene, SceneObject

log = logging.getLogger(__name__)
INFORMATIVE_METEOR = 0.5  # section 5.1's threshold
# A description fits another candidate too when the grounder rates that one at least this
# close to the best: "the blue cup" with two blue cups (1.0), not "the cup on the right"
# read softly as 0.6 / 0.4 (0.67). Below it the paper's table holds: yes only for x_q.
FIT_RATIO = 0.8
MIN_SHARE = 0.05
# One-attribute questions are added only while the bank stays within this many questions:
# the planner's depth-4 lattice at 16 distinct questions (32 answer pairs) is 52k leaves,
# about 10 ms; at 18 it passes 20 ms (python -m chatbot.evaluate: plan_seconds_6_distinct).
MAX_QUESTIONS = 16
NOUNS = {"teddy": "teddy bear"}  # what people (and the describers) call a kind


@runtime_checkable
class Describer(Protocol):
    """What the grounders offer for questions (grounders/base.py `Grounder` has both)."""

    def describe(self, obj: SceneObject, scene: Scene) -> str: ...

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str: ...


@dataclass(frozen=True)
class Question:
    """One possible question: about `object_id`, of `kind` 'self' or 'relational'."""

    object_id: int
    kind: str
    description: str
    other_id: int | None = None

    @property
    def text(self) -> str:
        return question_text(self.description)


def noun_phrase(description: str) -> str:
    """'blue mug' -> 'the blue mug'; keeps a leading article or demonstrative."""
    d = " ".join(description.strip().rstrip("?.!").split())
    if not d:
        return "this one"
    first = d.split()[0].lower()
    return d if first in ("the", "a", "an", "this", "that") else f"the {d}"


def question_text(description: str) -> str:
    return f"Do you mean {noun_phrase(description)}?"


def _safe(call: Callable[[], str], fallback: str) -> str:
    """A describer that fails or says nothing must not end the dialog: fall back to attributes."""
    try:
        text = call()
    except Exception as exc:  # a grounder's own bug must not lose the dialog
        log.warning("describer failed (%s); using the attribute description", exc)
        return fallback
    return text if isinstance(text, str) and text.strip() else fallback


class QuestionBank:
    """Self and relational questions for each candidate, with the fit matrix (module docstring).

    Args:
        ids: the candidate ids, in state order.
        scene: the scene they are in.
        describer: any object with `describe` and `describe_relation`.
        reground: text -> {id: probability} through the real grounder, or None.
    """

    def __init__(self, ids: list[int], scene: Scene, describer: Describer,
                 reground: Callable[[str], dict[int, float]] | None = None, attributes: bool = False):
        self.ids = list(ids)
        self.scene = scene
        self.reground = reground
        objs = [scene.by_id(i) for i in self.ids]
        rows: list[np.ndarray] = []
        self.questions: list[Question] = []
        for o in objs:
            others = [x for x in objs if x.id != o.id]
            words = contrast(_safe(lambda o=o: describer.describe(o, scene), o.describe()), o, others, scene)
            question = Question(o.id, "self", words)
            self.questions.append(question)
            rows.append(self._fit_row(question))
        for o in objs:
            question, row = self._relational(o, describer)
            self.questions.append(question)
            rows.append(row)
        if attributes and reground is not None:
            rows += self._attribute_questions(objs, rows)
        self.fit = np.vstack(rows) if reground is not None else self._fit_by_words()  # (Q, N), Q >= 2N
        self._meteor: dict[int, float] = {}

    def self_question(self, object_id: int) -> Question:
        return self.questions[self.ids.index(object_id)]

    def relational_question(self, object_id: int) -> Question:
        return self.questions[len(self.ids) + self.ids.index(object_id)]

    def _relational(self, obj: SceneObject, describer: Describer) -> tuple[Question, np.ndarray]:
        """AskRel(x): where x stands, or x beside the nearest object of another kind, whichever
        the grounder reads back as fitting fewer other candidates (the first on a tie)."""
        fallback = obj.describe()
        options = [Question(obj.id, "relational", _safe(lambda: describer.describe_relation(obj, None, self.scene),
                                                        fallback))]
        others = [o for o in self.scene.objects if o.kind != obj.kind]
        if others and self.reground is not None:
            near = min(others, key=lambda o: math.dist(o.position[:2], obj.position[:2]))
            text = _safe(lambda: describer.describe_relation(obj, near, self.scene), fallback)
            options.append(Question(obj.id, "relational", text, near.id))
        scored = []
        for option in options:
            row = self._fit_row(option)
            others_fit = row.sum() - row[self.ids.index(obj.id)]
            scored.append((others_fit, len(scored), option, row))
        _, _, question, row = min(scored, key=lambda t: t[:2])
        return question, row

    def _attribute_questions(self, objs: list[SceneObject], rows: list[np.ndarray]) -> list[np.ndarray]:
        """AskSelf(x) on one attribute ("the red mug", "the small mug"), after the 2N questions:
        kept when the grounder reads it as fitting x and some, not all, other candidates, and
        no earlier question fits the same set. One answer to it tells groups apart rather than
        one object from the rest (two red mugs and two blue: "the red mug?")."""
        seen = {tuple(r) for r in rows}
        added = []
        for o in objs:
            noun = NOUNS.get(o.kind, o.kind)
            for words in (f"{o.color} {noun}", f"{o.size} {noun}"):
                if len(rows) + len(added) >= MAX_QUESTIONS:
                    return added
                question = Question(o.id, "self", f"the {words}")
                row = self._fit_row(question)
                fits = int(row.sum())
                if row[self.ids.index(o.id)] and 2 <= fits < len(self.ids) and tuple(row) not in seen:
                    seen.add(tuple(row))
                    self.questions.append(question)
                    added.append(row)
        return added

    def _fit_row(self, question: Question) -> np.ndarray:
        """fit[q, s] for every candidate s: the description read among the candidates as an answer
        would be (among.py: how a person hearing the question in context reads it), else re-grounded
        by the grounder; scaled so its best is 1."""
        probs = ground_among(question.description, self.ids, self.scene) if self.reground else None
        if probs is not None and np.allclose(probs, probs[0]):
            probs = None  # words it reads but cannot split ("the mug"): the grounder's reading decides
        if probs is None and self.reground:
            probs = restrict_probabilities(self.reground, question.description, self.ids)
        if probs is not None:  # the grounder's reading decides, even against the describer's intent
            return (probs >= FIT_RATIO * probs.max()).astype(float)
        row = np.zeros(len(self.ids))
        row[self.ids.index(question.object_id)] = 1.0
        return row

    def _fit_by_words(self) -> np.ndarray:
        """Without a grounder: a question fits its own object and those described in identical words."""
        n = len(self.ids)
        fit = np.zeros((len(self.questions), n))
        for q, question in enumerate(self.questions):
            mine = noun_phrase(question.description).lower()
            same_kind = self.questions[:n] if question.kind == "self" else self.questions[n:]
            fit[q] = [1.0 if noun_phrase(o.description).lower() == mine else 0.0 for o in same_kind]
            fit[q, self.ids.index(question.object_id)] = 1.0
        return fit

    def informativeness(self, object_id: int) -> float:
        """Average METEOR of the self description to the other candidates' (section 5.1; low = informative)."""
        if object_id not in self._meteor:
            mine = self.self_question(object_id).description
            others = [self.self_question(i).description for i in self.ids if i != object_id]
            self._meteor[object_id] = float(np.mean([meteor(o, mine) for o in others])) if others else 0.0
        return self._meteor[object_id]

    def informative(self, object_id: int) -> bool:
        return self.informativeness(object_id) < INFORMATIVE_METEOR


def restrict_probabilities(reground, text: str, ids: list[int]) -> np.ndarray | None:
    """reground(text) over `ids` as an array summing to 1, or None when it fails or fits none.

    "Fits none": the candidates hold under `MIN_SHARE` of the grounder's mass (the words
    describe some other object).
    """
    try:
        probs = reground(text)
    except Exception as exc:  # the grounder's failure is reported, the dialog goes on without it
        log.warning("re-grounding %r failed: %s", text, exc)
        return None
    if not isinstance(probs, dict):
        return None
    try:
        arr = np.array([max(float(probs.get(i, 0.0)), 0.0) for i in ids])
        everything = sum(max(float(v), 0.0) for v in probs.values())
    except (TypeError, ValueError):
        return None
    total = arr.sum()
    if not np.isfinite(total) or total <= 0 or total < MIN_SHARE * everything:
        return None
    return arr / total


__all__ = ["Describer", "Question", "QuestionBank", "noun_phrase", "question_text", "INFORMATIVE_METEOR", "MAX_QUESTIONS",
           "restrict_probabilities"]

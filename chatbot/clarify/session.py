"""One clarification: the steps it takes (Ask / Choose / GiveUp) and the shared bookkeeping.

    session = Clarifier("pomdp").start(candidates, scene, describer, reground)
    step = session.next()           # Ask | Choose | GiveUp; asking again repeats the pending question
    session.answer("no, the red one", reground)   # parse + belief update, returns the Answer

A policy subclass decides (`_decide`) and updates (`_update`); this class keeps the
belief, the pending question, the counts and the history, and turns every bad input
(unknown answer, failing grounder, empty candidates) into an Answer or a GiveUp.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from chatbot.clarify.among import ground_among
from chatbot.clarify.answers import Answer, parse_answer, tokens
from chatbot.clarify.belief import BeliefConfig, select_candidates, with_kind
from chatbot.clarify.planner import Rewards
from chatbot.clarify.questions import Describer, QuestionBank, restrict_probabilities
from world.scene import Scene, SceneObject

Reground = Callable[[str], dict[int, float]]
CLEAR_MARGIN = 2.0  # a description means one object over another when it is this many times likelier


@dataclass(frozen=True)
class Ask:
    """Ask `text` about `object_id`; `kind` is 'self', 'relational' or 'generic'.

    `pointing`: the robot points at the object while asking (generic and heuristic, as in
    the paper); the POMDP's questions are purely verbal.
    """

    text: str
    object_id: int
    kind: str
    other_id: int | None = None
    pointing: bool = False


@dataclass(frozen=True)
class Choose:
    """The clarification settled on `object_id`."""

    object_id: int


@dataclass(frozen=True)
class ChooseAll:
    """The user meant several ("both", "all of them"): act on each of `object_ids`, in order."""

    object_ids: tuple[int, ...]


@dataclass(frozen=True)
class GiveUp:
    """The clarification ended without an object; `reason` says why, for the user."""

    reason: str


Step = Ask | Choose | ChooseAll | GiveUp


@dataclass(frozen=True)
class ClarifyConfig:
    """Knobs shared by the policies."""

    belief: BeliefConfig = field(default_factory=BeliefConfig)
    rewards: Rewards = field(default_factory=Rewards)
    depth: int = 4  # section 5.2.2: a belief tree of depth at most 4
    max_questions: int = 6  # then pick the most likely rather than annoy the user further
    confident: float = 0.9  # the heuristic picks without asking above this probability
    plan_corrections: float = 0.0  # rho: 0 plans with equation 4's yes/no only (the paper); see planner.py
    # The success target P (`--target-success`, `/target`): act only when the belief gives the likeliest
    # object at least P, ask otherwise; None leaves it to the policy. Asking may go on longer under it.
    target_success: float | None = None
    max_questions_target: int = 10  # the question limit while a target is set (then the likeliest, as usual)


class Session:
    """Bookkeeping common to the three policies; subclasses implement `_decide` and `_update`."""

    policy = "base"
    attribute_questions = False  # the bank's one-attribute group questions (questions.py); the POMDP's

    def __init__(self, candidates: dict[int, float], scene: Scene, describer: Describer,
                 reground: Reground | None = None, config: ClarifyConfig | None = None):
        self.config = config or ClarifyConfig()
        self.scene = scene
        self.describer = describer
        self.reground = reground
        chosen = select_candidates(candidates, set(scene.ids), self.config.belief)
        self.ids = list(chosen)
        self.b = np.array([chosen[i] for i in self.ids], dtype=float)
        self.n_questions = 0
        self.cancelled = False
        self.history: list[tuple[Ask | None, Answer]] = []
        self.pending: Ask | None = None
        self.final: Choose | ChooseAll | GiveUp | None = None
        self.plan_seconds: list[float] = []
        self.it: SceneObject | None = None  # the object being moved, for "the one next to it" (asking.py sets it)
        self.model_seconds = 0.0
        self._bank: QuestionBank | None = None
        self.kind = self._main_kind()
        self.extra_words = frozenset(w for o in scene.objects if o.label for w in tokens(o.label))
        if not self.ids:
            self.final = GiveUp("I have no candidate objects to ask about; please describe the object again")
        elif len(self.ids) == 1:
            self.final = Choose(self.ids[0])

    def _main_kind(self) -> str | None:
        """The kind holding most of the belief: "the red one" is re-grounded as "the red mug"."""
        mass: dict[str, float] = {}
        for i, p in zip(self.ids, self.b):
            kind = self.scene.by_id(i).kind
            mass[kind] = mass.get(kind, 0.0) + float(p)
        return max(mass, key=mass.get) if mass else None

    @property
    def belief(self) -> dict[int, float]:
        return {i: float(p) for i, p in zip(self.ids, self.b)}

    @property
    def done(self) -> bool:
        return self.final is not None

    @property
    def bank(self) -> QuestionBank:
        if self._bank is None:
            start = time.perf_counter()
            self._bank = QuestionBank(self.ids, self.scene, self.describer, self.reground, self.attribute_questions)
            self.model_seconds += time.perf_counter() - start
        return self._bank

    def next(self) -> Step:
        """The next step; repeats the pending question until it is answered."""
        if self.final is not None:
            return self.final
        if self.pending is not None:
            return self.pending
        target = self.config.target_success
        limit = self.config.max_questions if target is None else self.config.max_questions_target
        best = int(np.argmax(self.b))
        if self.n_questions >= limit or (target is not None and self.b[best] >= target):
            self.final = Choose(self.ids[best])
            return self.final
        self.bank  # noqa: B018 -- build the questions outside the timed decision
        start = time.perf_counter()
        step = self._decide()
        if target is not None and not isinstance(step, Ask):  # short of the target: ask rather than act
            step = self._ask_for_target()
        self.plan_seconds.append(time.perf_counter() - start)
        if isinstance(step, Ask):
            self.pending = step
            self.n_questions += 1
        else:
            self.final = step
        return step

    def answer(self, text: str, reground: Reground | None = None) -> Answer:
        """Parse `text` as the answer to the pending question and update the belief.

        Args:
            text: the user's words.
            reground: re-grounds a corrective description with the real grounder; defaults
                to the one given to `start`.

        Returns:
            The `Answer`; kind 'unknown' leaves everything unchanged (ask again).
        """
        if self.final is not None:
            return Answer("unknown", note="this question is already settled")
        answer = parse_answer(text, self.extra_words)
        if answer.kind == "unknown":
            return answer
        if answer.kind == "cancel":
            self.cancelled = True
            self.final = GiveUp("cancelled")
        elif answer.kind == "none":
            self.final = GiveUp("you said it is none of these; please describe the object again")
        elif answer.kind in ("any", "ordinal", "other", "all"):
            answer = self._in_context(answer, reground or self.reground)
            if answer.kind == "unknown":
                return answer
        else:
            if answer.kind == "this":
                answer = Answer("yes", note=answer.note)
            answer = self._update(answer, reground or self.reground)
            if answer.kind == "unknown":
                return answer
        self.history.append((self.pending, answer))
        self.pending = None
        return answer

    def _in_context(self, answer: Answer, reground: Reground | None) -> Answer:
        """Answers that point into the dialog: 'either' (the likeliest), 'the first one you said'
        (the questions asked), 'the other one' (the next by belief, not the one just asked about),
        'both' (every candidate the words fit)."""
        asked = self.pending
        if answer.kind == "any":
            self.final = Choose(asked.object_id if asked is not None else self.ids[int(np.argmax(self.b))])
        elif answer.kind == "ordinal":
            named = [a.object_id for a, _ in self.history if a is not None] + ([asked.object_id] if asked else [])
            if not named or not -len(named) <= answer.index < len(named):
                return Answer("unknown", note=f"I've asked about {len(named)} so far; which one do you mean?")
            self.final = Choose(named[answer.index])
        elif answer.kind == "other":
            live = [self.ids[k] for k in np.argsort(-self.b, kind="stable")
                    if self.b[k] > 0 and (asked is None or self.ids[k] != asked.object_id)]
            if asked is None or len(live) == 1:
                self.final = Choose(live[0] if live else self.ids[int(np.argmax(self.b))])
            else:  # several left: "the other one" is a no to this one, and the policy asks on
                return self._update(answer, reground)
        else:  # all
            probs = self.description_probabilities(answer.description, reground) if answer.description else None
            chosen = list(self.ids) if probs is None else [i for i, p in zip(self.ids, probs) if p >= 0.5 * probs.max()]
            self.final = ChooseAll(tuple(chosen))
        return answer

    def description_probabilities(self, description: str, reground: Reground | None) -> np.ndarray | None:
        """The description read among the candidates (among.py), else re-grounded over them (kind
        filled in); None if unusable."""
        if not description:
            return None
        probs = ground_among(description, self.ids, self.scene, self.it)
        if probs is not None or reground is None:
            return probs
        return restrict_probabilities(reground, with_kind(description, self.kind), self.ids)

    def verdict(self, probs: np.ndarray | None, asked: Ask | None) -> bool | None:
        """What a bare description ("the large one") says of the object just asked about: True when it
        clearly means that object (twice as likely as any other), False when it clearly means
        another, None when it cannot tell them apart or there is nothing to tell."""
        if probs is None or asked is None or len(self.ids) < 2:
            return None
        i = self.index(asked.object_id)
        mine, rest = float(probs[i]), float(np.delete(probs, i).max())
        if mine >= CLEAR_MARGIN * rest:
            return True
        if rest >= CLEAR_MARGIN * mine:
            return False
        return None

    def _ask_for_target(self) -> Ask:
        """A question when the policy would act below the success target: about the likeliest object,
        in the policy's own manner (a policy with a planner overrides this with its best question)."""
        x = self.ids[int(np.argmax(self.b))]
        question = self.bank.self_question(x)
        pointing = self.policy != "pomdp"
        if self.policy == "generic":
            return Ask("Do you mean this one?", x, "generic", pointing=True)
        return Ask(question.text, x, question.kind, question.other_id, pointing=pointing)

    def index(self, object_id: int) -> int:
        return self.ids.index(object_id)

    def _decide(self) -> Step:
        raise NotImplementedError

    def _update(self, answer: Answer, reground: Reground | None) -> Answer:
        raise NotImplementedError


__all__ = ["Ask", "Choose", "ChooseAll", "GiveUp", "Step", "ClarifyConfig", "Session", "Reground", "CLEAR_MARGIN"]

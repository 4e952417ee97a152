"""Clarification: a belief over the referred object and three policies that ask about it.

    clarifier = Clarifier(policy="pomdp")          # or "heuristic", "generic"
    session = clarifier.start(candidates, scene, describer, reground)
    step = session.next()                          # Ask | Choose | GiveUp
    session.answer("no, the red one", reground)    # -> Answer; updates session.belief

Policies (INGRESS, Shridhar et al. 2020, section 5): `generic` points and asks "this one?" (the
baseline), `heuristic` asks self-referential or relational questions by METEOR
informativeness (5.1), `pomdp` plans questions by exact belief-tree search (5.2).
Answers are parsed by words (answers.py). Bad input comes back as an Answer of kind
'unknown' or a GiveUp with a reason; only a misconfigured Clarifier raises:

    ValueError      unknown policy name
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

# Names load on first use (PEP 562): the policy names (policies.py) are needed by the command
# line before anything else, and answers.py pulls in nltk.
_HOMES = {
    "Clarifier": "clarifier", "SESSIONS": "clarifier",
    "Session": "session", "Ask": "session", "Choose": "session", "GiveUp": "session", "Step": "session",
    "ClarifyConfig": "session", "Answer": "answers", "parse_answer": "answers", "Describer": "questions",
    "BeliefConfig": "belief", "Rewards": "planner", "plan": "planner",
    "POLICIES": "policies", "DEFAULT_POLICY": "policies",
}
__all__ = ["Clarifier", "SESSIONS", "Session", "Ask", "Choose", "GiveUp", "Step", "ClarifyConfig", "Answer",
           "parse_answer", "Describer", "BeliefConfig", "Rewards", "plan", "POLICIES", "DEFAULT_POLICY"]

if TYPE_CHECKING:
    from chatbot.clarify.answers import Answer, parse_answer
    from chatbot.clarify.belief import BeliefConfig
    from chatbot.clarify.clarifier import SESSIONS, Clarifier
    from chatbot.clarify.planner import Rewards, plan
    from chatbot.clarify.policies import DEFAULT_POLICY, POLICIES
    from chatbot.clarify.questions import Describer
    from chatbot.clarify.session import Ask, Choose, ClarifyConfig, GiveUp, Session, Step


def __getattr__(name: str) -> Any:
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_HOMES[name]}"), name)

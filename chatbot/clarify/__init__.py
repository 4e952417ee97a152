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

from chatbot.clarify.answers import Answer, parse_answer
from chatbot.clarify.belief import BeliefConfig
from chatbot.clarify.generic import GenericSession
from chatbot.clarify.heuristic import HeuristicSession
from chatbot.clarify.planner import Rewards, plan
from chatbot.clarify.pomdp import PomdpSession
from chatbot.clarify.questions import Describer
from chatbot.clarify.session import Ask, Choose, ClarifyConfig, GiveUp, Reground, Session, Step
from world.scene import Scene

SESSIONS: dict[str, type[Session]] = {"generic": GenericSession, "heuristic": HeuristicSession,
                                      "pomdp": PomdpSession}
POLICIES = tuple(SESSIONS)


class Clarifier:
    """Starts clarification sessions with one policy.

    Args:
        policy: 'pomdp', 'heuristic' or 'generic'.
        config: the shared knobs (ClarifyConfig).

    Raises:
        ValueError: for an unknown policy, naming the choices.
    """

    def __init__(self, policy: str = "pomdp", config: ClarifyConfig | None = None):
        if policy not in SESSIONS:
            raise ValueError(f"unknown clarification policy {policy!r}; choose one of {', '.join(POLICIES)}")
        self.policy = policy
        self.config = config or ClarifyConfig()

    def start(self, candidates: dict[int, float], scene: Scene, describer: Describer,
              reground: Reground | None = None) -> Session:
        """A new session over `candidates` ({id: probability} from the grounder).

        `reground(text) -> {id: probability}` lets the POMDP judge what each question's
        description fits before any answer; without it identical descriptions count as
        fitting each other and nothing else.
        """
        return SESSIONS[self.policy](candidates, scene, describer, reground, self.config)


__all__ = ["Clarifier", "Session", "Ask", "Choose", "GiveUp", "Step", "Answer", "parse_answer", "Describer",
           "ClarifyConfig", "BeliefConfig", "Rewards", "POLICIES", "plan"]

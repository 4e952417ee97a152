"""`Clarifier`: starts a clarification session with one policy (the policy name -> session class table)."""

from __future__ import annotations

from chatbot.clarify.generic import GenericSession
from chatbot.clarify.heuristic import HeuristicSession
from chatbot.clarify.policies import DEFAULT_POLICY, GENERIC, HEURISTIC, POLICIES, POMDP
from chatbot.clarify.pomdp import PomdpSession
from chatbot.clarify.questions import Describer
from chatbot.clarify.session import ClarifyConfig, Reground, Session
from world.scene import Scene

SESSIONS: dict[str, type[Session]] = {GENERIC: GenericSession, HEURISTIC: HeuristicSession, POMDP: PomdpSession}


class Clarifier:
    """Starts clarification sessions with one policy.

    Args:
        policy: 'pomdp', 'heuristic' or 'generic'.
        config: the shared knobs (ClarifyConfig).

    Raises:
        ValueError: for an unknown policy, naming the choices.
    """

    def __init__(self, policy: str = DEFAULT_POLICY, config: ClarifyConfig | None = None):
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


__all__ = ["Clarifier", "SESSIONS"]

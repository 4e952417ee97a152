"""The names of the clarification policies: the one list the CLI, slash commands, transcripts and TUI use.

INGRESS (Shridhar et al. 2020) section 5: `generic` points and asks "this one?" (the
baseline), `heuristic` asks the most informative question by METEOR (5.1), `pomdp` plans
questions by belief-tree search (5.2). chatbot/clarify/__init__.py maps each to its session.
"""

POMDP, HEURISTIC, GENERIC = "pomdp", "heuristic", "generic"
POLICIES = (POMDP, HEURISTIC, GENERIC)  # best first, as menus and error messages list them
DEFAULT_POLICY = POMDP

__all__ = ["POMDP", "HEURISTIC", "GENERIC", "POLICIES", "DEFAULT_POLICY"]

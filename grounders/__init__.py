"""Language -> which object(s): the ADCG factor-graph grounder and the INGRESS neural grounder.

`GROUNDERS` maps a name (`ADCG`, `NEURAL`) to a zero-argument factory; factories import
lazily so that using ADCG never loads torch. `Router` ("auto") picks a grounder per utterance
and says why. Knows nothing of dialog; imports only `world`.
"""

from __future__ import annotations

from collections.abc import Callable

from grounders.base import (
    ADCG,
    ASKS_DESTINATION,
    ASKS_REFERENT,
    NEURAL,
    Grounder,
    GrounderError,
    Grounding,
    GroundingFailed,
    PhraseGrounding,
)
from grounders.router import MODES, Route, Router


def _adcg() -> Grounder:
    from grounders.adcg import AdcgGrounder

    return AdcgGrounder.load()


def _neural() -> Grounder:
    from grounders.neural import NeuralGrounder

    return NeuralGrounder.load()


GROUNDERS: dict[str, Callable[[], Grounder]] = {ADCG: _adcg, NEURAL: _neural}

__all__ = ["GROUNDERS", "ADCG", "ASKS_DESTINATION", "ASKS_REFERENT", "NEURAL", "MODES", "Grounder", "GrounderError", "GroundingFailed", "Grounding",
           "PhraseGrounding", "Route", "Router"]

"""The INGRESS two-stage neural grounder: S-LSTM and R-LSTM, grounding by generation.

Modules: vocab (words), expressions (training language), perspective (whose left),
language (instruction parsing), encoder / slstm / rlstm (the networks), meteor (NLTK
METEOR with Debian WordNet), relevancy (K-means clustering), scoring (both stages),
resolve (one expression to object ids), grounder (the Grounder contract), image (figures),
dataset / train / evaluate (the commands).

Errors: GrounderError (grounders.base) when the weights are missing or damaged; it names
`python -m grounders.neural.train`. Bad input never raises: the Grounding has a reason.
"""

from grounders.neural.grounder import NeuralConfig, NeuralGrounder

__all__ = ["NeuralGrounder", "NeuralConfig"]

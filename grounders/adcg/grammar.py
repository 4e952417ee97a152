"""Probabilistic grammar over Penn tags: NLTK `PCFG` induced from the corpus trees, parsed by
NLTK's `ViterbiParser` (CKY), with a chunking fallback so a parse always comes back.

The grammar's terminals are the tags themselves (the tagger has already chosen each word's
tag), which keeps it compact and makes a parse a function of the tag sequence alone, so
parses are cached by tag sequence. `parse(words, tags)` puts the words back under the tags.
When CKY finds no tree, an `nltk.RegexpParser` chunker builds a flat noun phrase with its
prepositional attachments, and the result says it fell back.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import lru_cache

from nltk import PCFG, Nonterminal, Tree, ViterbiParser, induce_pcfg
from nltk.chunk import RegexpParser

from grounders.lexicon import CONTAINER_WORDS, DIRECTION_WORDS, RELATION_WORDS

START = Nonterminal("S")
# Chunk grammar for the fallback: noun groups, then a preposition with its noun group.
_CHUNKS = RegexpParser(r"""
    NP: {<DT|PRP\$>*<JJ|JJS|CD>*<NN|NNS>+}
        {<DT|PRP\$>+<JJ|JJS|CD>+}
        {<CD>}
        {<PRP>}
    PP: {<IN|TO><NP>}
    ADJP: {<JJS><PP>}
""")


@dataclass(frozen=True)
class Parse:
    """A parse tree over the words (preterminals are Penn tags) and how it was obtained."""

    tree: Tree
    fallback: bool = False
    log_prob: float = 0.0


def refine(word: str, tag: str) -> str:
    """The grammar terminal for a tagged word: the Penn tag, split where attachment depends on it.

    Direction nouns ("the left"), container nouns ("the row") and the prepositions "of",
    "from" and "between" get their own terminals, so the grammar learns that a PP rarely hangs off "the
    left" and that "of five blocks" closes a container phrase (Klein & Manning-style splits).
    """
    if tag in ("NN", "NNS", "JJ") and word in DIRECTION_WORDS and tag != "JJ":
        return tag + "-D"
    if tag in ("NN", "NNS") and word in CONTAINER_WORDS:
        return tag + "-C"
    if tag == "IN" and word in ("of", "from"):
        return f"IN-{word}"
    if tag == "IN" and RELATION_WORDS.get(word) == "between":
        return "IN-between"  # its landmark is a pair: "between [the red block and the blue block]"
    return tag


def _head_class(tree: Tree) -> str:
    leaves = [t for t in tree if isinstance(t, str)]
    if "CC" in leaves:
        return "-J"  # a conjunction of noun phrases: only "between" takes one as its landmark
    if leaves and leaves[0] == "CD":
        return "-N"  # "five blocks": the complement of "row of"; it takes no modifiers
    nouns = [t for t in leaves if t.startswith("NN")]
    if nouns:
        return nouns[-1][len(nouns[-1].split("-")[0]):]
    first = tree[0] if len(tree) and not isinstance(tree[0], str) else None
    return _head_class(first) if first is not None and first.label().startswith("NP") else ""


def tag_tree(tree: Tree) -> Tree:
    """The corpus tree with each (TAG word) preterminal replaced by its refined terminal, and
    NP / PP labels split by head class (NP-D, NP-C, NP-J for a conjunction, PP-of, PP-from,
    PP-between)."""
    if isinstance(tree[0], str):
        return refine(tree[0], tree.label())
    out = Tree(tree.label(), [tag_tree(child) for child in tree])
    if out.label() == "NP":
        out.set_label("NP" + _head_class(out))
    elif out.label() == "PP" and isinstance(out[0], str) and out[0].startswith("IN-"):
        out.set_label("PP-" + out[0][3:])
    return out


def induce(trees: Iterable[Tree]) -> PCFG:
    """Maximum-likelihood rule probabilities from the corpus trees (relative frequencies).

    The grammar stays flat (no binarization or smoothing rules): NLTK's Viterbi parser
    slows down with every rule, and the chunking fallback covers what the grammar lacks.
    """
    productions = []
    for tree in trees:
        productions.extend(tag_tree(tree).productions())
    return induce_pcfg(START, productions)


def grammar_text(grammar: PCFG) -> str:
    """One rule per line, start rules first, readable by `PCFG.fromstring`."""
    rules = sorted(grammar.productions(), key=lambda p: (p.lhs() != START, str(p.lhs()), -p.prob()))
    return "\n".join(f"{p.lhs()} -> {' '.join(_sym(s) for s in p.rhs())} [{p.prob():.10g}]" for p in rules) + "\n"


def _sym(symbol) -> str:
    return str(symbol) if isinstance(symbol, Nonterminal) else f"'{symbol}'"


class _SpanViterbi(ViterbiParser):
    """NLTK's Viterbi parser, trying only the rules that can cover a span at all.

    A rule of k right-hand symbols needs at least k tokens, an all-terminal rule
    (NP -> DT JJ NN) exactly k, and a rule starting with a tag needs the span to start
    with it; skipping the others leaves every parse and probability unchanged and saves
    most of the rule matching on long instructions.
    """

    def __init__(self, grammar: PCFG, max_time: float = 1.0) -> None:
        super().__init__(grammar, max_time=max_time)
        self._lexical: dict[int, list] = {}
        self._phrasal = []
        for prod in grammar.productions():
            if all(isinstance(sym, str) for sym in prod.rhs()):
                self._lexical.setdefault(len(prod.rhs()), []).append(prod)
            else:
                self._phrasal.append(prod)
        self._tokens: list[str] = []
        self._candidates: dict[tuple[int, str], list] = {}

    def parse(self, tokens):
        self._tokens = list(tokens)
        return super().parse(tokens)

    def _rules_for(self, width: int, first: str) -> list:
        key = (width, first)
        if key not in self._candidates:
            rules = self._lexical.get(width, []) + [p for p in self._phrasal if len(p.rhs()) <= width]
            self._candidates[key] = [p for p in rules if not isinstance(p.rhs()[0], str) or p.rhs()[0] == first]
        return self._candidates[key]

    def _find_instantiations(self, span, constituents):
        out = []
        for production in self._rules_for(span[1] - span[0], self._tokens[span[0]]):
            for childlist in self._match_rhs(production.rhs(), span, constituents):
                out.append((production, childlist))
        return out


class Parser:
    """Viterbi (CKY) parsing over tags with an LRU cache and a chunking fallback."""

    def __init__(self, grammar: PCFG, cache_size: int = 4096) -> None:
        self.grammar = grammar
        self._viterbi = _SpanViterbi(grammar)
        self._terminals = {s for p in grammar.productions() for s in p.rhs() if isinstance(s, str)}
        self._cached = lru_cache(maxsize=cache_size)(self._parse_tags)

    @classmethod
    def from_text(cls, text: str) -> Parser:
        return cls(PCFG.fromstring(text))

    def _parse_tags(self, tags: tuple[str, ...]) -> tuple[str, float] | None:
        if not tags or any(t not in self._terminals for t in tags):
            return None
        try:
            best = next(iter(self._viterbi.parse(list(tags))), None)
        except TimeoutError:  # NLTK's own bound on pathological inputs: fall back to chunks
            return None
        if best is None:
            return None
        return Tree.convert(best).pformat(margin=10**6), best.logprob()

    def parse(self, words: Sequence[str], tags: Sequence[str]) -> Parse:
        """The most probable tree for the tagged words, or the fallback chunk tree.

        Never raises; an empty input gives an empty S with `fallback=True`.
        """
        found = self._cached(tuple(refine(w, t) for w, t in zip(words, tags)))
        if found is None:
            return Parse(fallback_tree(words, tags), fallback=True)
        skeleton = Tree.fromstring(found[0])
        return Parse(_fill(skeleton, iter(words)), log_prob=found[1])

    def clear_cache(self) -> None:
        """Forget cached parses (the benchmark times cold parses)."""
        self._cached.cache_clear()


def _fill(skeleton: Tree, words) -> Tree:
    """Put the words back under the tag leaves of a tag-level tree."""
    children = []
    for child in skeleton:
        children.append(Tree(child.split("-")[0], [next(words)]) if isinstance(child, str) else _fill(child, words))
    return Tree(skeleton.label(), children)


def fallback_tree(words: Sequence[str], tags: Sequence[str]) -> Tree:
    """A flat parse: the verb (if any), then noun groups, each PP attached to the NP before it."""
    if not words:
        return Tree("S", [])
    chunks = _CHUNKS.parse(list(zip(words, tags)))
    verb, parts = [], []
    joined: set[int] = set()  # parts said after "and" / "or": a conjunct, never a restatement
    for piece in chunks:
        if isinstance(piece, Tree):
            parts.append(_chunk_tree(piece))
        elif piece[1] in ("VB", "RP") and not parts:
            verb.append(Tree(piece[1], [piece[0]]))
        elif piece[1] == "CC":
            joined.add(len(parts))
    nps: list[Tree] = []
    conjunct: set[int] = set()
    for k, part in enumerate(parts):
        if part.label() in ("PP", "ADJP") and nps:
            nps[-1] = Tree("NP", [nps[-1], part])
        elif part.label() == "NP":
            if k in joined:
                conjunct.add(len(nps))
            nps.append(part)
    if len(nps) > 1 and conjunct:
        body = [Tree("NP", [nps[0], *[Tree("PP", [n]) for n in nps[1:]]])]
        return Tree("S", [Tree("VP", verb + body)]) if verb else Tree("S", body)
    if len(nps) > 1 and _says_nothing(_head_group(nps[0])) and _names_a_thing(nps[1]):
        # "the one on the left, the red mug": a bare noun group after "the one" restates it, it is no landmark
        nps = [_with_head(nps[0], nps[1]), *nps[2:]]
    if len(nps) > 1:
        first, rest = nps[0], []
        for later in nps[1:]:
            merged = _restated(first, later)
            if merged is None:
                rest.append(later)
            else:
                first = merged
        nps = [first, *rest]
    # Later bare noun groups join the first as modifiers, so no word is silently lost.
    body = [Tree("NP", [nps[0], *[Tree("PP", [n]) for n in nps[1:]]])] if len(nps) > 1 else nps
    if verb and body:
        return Tree("S", [Tree("VP", verb + body)])
    return Tree("S", body or [Tree("NP", [Tree(t, [w]) for w, t in zip(words, tags)])])


_CONTENTLESS = frozenset("the a an this that these those one ones thing things".split())


def _says_nothing(np: Tree) -> bool:
    """Whether a noun group names nothing of its own ("the one", "that", "it"): no kind, colour or place."""
    return all(w in _CONTENTLESS for w in np.leaves())


def _names_a_thing(np: Tree) -> bool:
    """Whether a noun group has a noun or adjective of its own ("the red mug"; not "me", "the one")."""
    return any(tag.startswith(("NN", "JJ")) and w not in _CONTENTLESS for w, tag in np.pos())


def _restated(np: Tree, later: Tree) -> Tree | None:
    """`np` with `later` joined to it when `later` is "the <adjectives> one ..." said again of it ("the green
    bottle ..., the small one (near me)"): its adjectives join `np`'s head noun group, its attachments
    `np`'s; None when `later` is no such restatement (it stays a landmark)."""
    group = _head_group(later)
    words = group.leaves()
    adjectives = [t for t in group if isinstance(t, Tree) and t.label() in ("JJ", "JJS")]
    if not words or words[-1] not in ("one", "ones") or not adjectives or len(words) != len(adjectives) + 2:
        return None  # only "the small one", "the red big one": a determiner, adjectives, "one"
    np = np.copy(deep=True)
    head = _head_group(np)
    nouns = [k for k, t in enumerate(head) if isinstance(t, Tree) and t.label().startswith("NN")]
    if not nouns:
        return None
    for offset, adjective in enumerate(adjectives):
        head.insert(nouns[-1] + offset, adjective.copy(deep=True))
    attached = _attachments(later)
    return Tree("NP", [np, *attached]) if attached else np


def _attachments(np: Tree) -> list[Tree]:
    """The PPs (and ADJPs) attached along `np`'s head chain, innermost first."""
    out: list[Tree] = []
    while len(np) and isinstance(np[0], Tree) and np[0].label() == "NP":
        out = [t.copy(deep=True) for t in np[1:]] + out
        np = np[0]
    return out


def _head_group(np: Tree) -> Tree:
    """The noun group at the head of `np` (its PPs stripped)."""
    while len(np) and isinstance(np[0], Tree) and np[0].label() == "NP":
        np = np[0]
    return np


def _with_head(np: Tree, head: Tree) -> Tree:
    """`np` with its head noun group replaced by `head`, its attachments kept."""
    if len(np) and isinstance(np[0], Tree) and np[0].label() == "NP":
        return Tree("NP", [_with_head(np[0], head), *np[1:]])
    return head


def _chunk_tree(chunk: Tree) -> Tree:
    children = [(_chunk_tree(c) if isinstance(c, Tree) else Tree(c[1], [c[0]])) for c in chunk]
    return Tree(chunk.label(), children)


__all__ = ["Parse", "Parser", "induce", "grammar_text", "tag_tree", "fallback_tree", "START"]

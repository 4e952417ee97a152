"""Which grounder takes an utterance, and why.

`Router(mode, grounders)`: mode "adcg" or "neural" forces one grounder for the whole
conversation; "auto" decides per utterance and records the reason:

1. words for structures (row, column, tower, group, ...; and what only a structure has: its levels,
   a gap in it, blocks touching, a loner apart from it), counts ("two", "3") or
   ordinals ("second", "last", "middle ... of") -> ADCG, the grounder with abstract
   symbols for containers, numbers and indices (ADCG paper section 4); a negation
   ("not the red one", "any mug but the blue ones", "neither ... nor") -> ADCG, which
   removes the excluded objects (grounders/adcg/negation.py): a caption scorer reads
   "the mug that is not red" as "the red mug", so where ADCG is unsure the other
   grounder may overrule it only with an object ADCG did not exclude;
2. a chain of relations in ADCG's words ("the cube left of the one behind the mug", said in
   steps too: "there's a block behind the mug; take the one left of it", grounders/antecedents.py)
   -> ADCG, which nests each relation under its landmark; a caption scorer reads one pair. A scene
   of blocks only -> ADCG (blocks differ only in colour, size and place: symbolic features say
   everything); so does a distance from the robot or the person ("the mug closest to you", "near me"),
   measured from the base or the person's edge;
3. open-vocabulary words (ones outside ADCG's lexicon: "rubber", "shiny", "striped",
   a printed label) -> the neural grounder, which scores any caption; a word of the lexicon's
   table of words that change nothing ("think", "sorry", "I'll", "today") is none;
4. otherwise both are asked and the higher calibrated confidence decides (within CONFIDENCE_TIE
   it is a tie, and ties go to ADCG).

A move the neural grounder takes gets ADCG's place where ADCG grounds the same object and is
sure of its reading: ADCG measures sides, distances, line ends and table regions with symbols, the
neural grounder only scores a landmark (where both name a place, only for the same relation, or where
ADCG read what a caption scorer cannot: two landmarks of "between", a side said as a noun, "where X was").

A rule's grounder that finds nothing, or is unsure (confidence below LOW_CONFIDENCE),
is checked against the other, and the higher confidence wins (but an answer that would ask
never overrules one that would ask too: the rule's grounder asks), except that ADCG's reasoned
"nothing" under rule 1 stands ("I don't see a row of five here": the neural grounder has no
rows, counts or ordinals to know better), and under rule 1 the other grounder may overrule an unsure
ADCG only with an object ADCG's reading left possible (never one outside the row the words name); a
grounder that cannot load (missing weights) is
skipped with the reason said.

A grounder that raises `GrounderError` while grounding has failed: the router logs it and
raises `GroundingFailed` (naming the grounder) rather than take the failure for "found
nothing" and ask the other grounder; the dialog says that the grounder failed.

Errors:
    GroundingFailed(GrounderError)   a grounder raised while grounding `text`
"""

from __future__ import annotations

import logging
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace

from grounders import lexicon
from grounders.adcg import checks, negation, relative
from grounders.base import ADCG, NEURAL, Grounder, GrounderError, Grounding, GroundingFailed, failed
from grounders.labels import mark_labels
from grounders.normalize import normalize
from world.scene import COLORS, KINDS, SIZES, Scene

# The grounder modes: every name in grounders.GROUNDERS forces that grounder; AUTO routes per utterance.
AUTO = "auto"
GROUNDER_NAMES = (ADCG, NEURAL)  # the keys of grounders.GROUNDERS
MODES = (AUTO, *GROUNDER_NAMES)
DEFAULT_MODE = AUTO
log = logging.getLogger(__name__)
LOW_CONFIDENCE = 0.5  # below this a rule's choice is checked against the other grounder
CONFIDENCE_TIE = 0.01  # calibrated confidences this close are a tie, which goes to ADCG (0.998 vs 1.0 says nothing)
# Rule 1's reasons: what only ADCG's symbols express. A rule-1 "nothing" from ADCG stands (Router.route).
_STRUCTURE, _COUNT, _ORDINAL, _NEGATION = "structure word", "count word", "ordinal word", "negation"
_ADCG_ONLY_RULES = (_STRUCTURE, _COUNT, _ORDINAL, _NEGATION)

# Besides the structure nouns, the lexicon's words for what only a structure has, which ADCG reads with
# symbols and a caption scorer cannot: its levels ("the second tier"), its gaps, blocks touching in it, a
# loner apart from it (gap_words.py, contact_words.py, structure_words.py): "the block after the gap" on
# a table with mugs is no open vocabulary.
STRUCTURE_WORDS = frozenset(
    "row rows line lines column columns col tower towers stack stacks pile piles group groups cluster clusters "
    "bunch bunches heap heaps set sets pair pairs clump clumps grid gap gaps touch touches stacked".split()
    + list(lexicon.CONTAINER_WORDS) + list(lexicon.LINE_WORDS) + list(lexicon.LEVEL_NOUNS) + list(lexicon.TOUCH_WORDS)
    + list(lexicon.APART_WORDS) + [w for w in lexicon.LONER_WORDS if w not in ("loose", "separate")])
COUNT_WORDS = frozenset("two three four five six seven eight nine ten eleven twelve both couple".split())
ORDINAL_WORDS = frozenset(
    "first second third fourth fifth sixth seventh eighth ninth tenth eleventh twelfth last middle "
    "1st 2nd 3rd 4th 5th 6th 7th 8th 9th 10th 11th 12th".split()) | frozenset(lexicon.ORDINAL_WORDS)
# The words a symbolic world model can ground without a learned caption model: kinds,
# colours, sizes, directions, and the function words of a command.
SYMBOLIC_WORDS = frozenset(
    set(KINDS) | set(COLORS) | set(SIZES) | {k + "s" for k in KINDS}
    | set("cube cubes box boxes object objects thing things one ones item items piece pieces".split())
    | set("small little tiny big large huge medium sized size smaller larger bigger biggest smallest largest".split())
    | set("left right front back behind near far middle centre center top bottom side edge end corner "
          "leftmost rightmost nearest farthest furthest closest close closer next beside between near "
          "above below under over on onto in into of from to at by with the a an this that these those "
          "it its me my you your robot table other another same which who is are and or not any "
          "pick up put place move set get grab take give hand show point lift drop stack".split())
)


# A relation to an object whose landmark has a relation of its own ("the cube left of the one behind the
# mug"): ADCG nests the second under the first (grounders/adcg/phrases.py); a caption scorer reads one pair.
CHAIN = re.compile(r"\b(?:(?:left|right)\s+of|front\s+of|behind|next\s+to|beside|near|close\s+to|on\s+top\s+of|under|below|"
                   r"beneath|beyond|past|into|inside|onto)\b(?!\s+(?:me|you|us|myself|yourself)\b)")

# "the mug closest to you", "near me", "farthest from the robot": nearness to the robot is the distance
# from its base, to the person the distance to their edge (world/frames.py), which ADCG measures; a
# caption scorer reads depth in the camera's view.
ROBOT_DISTANCE = re.compile(r"\b(?:close|closer|closest|near|nearer|nearest|far|farther|farthest|further|furthest)"
                            r"(?:\s+away)?\s+(?:to\s+|from\s+)?(?:you|u|yourself|the\s+robot|robot|me|myself)\b")

_symbolic_cache: frozenset[str] | None = None


def symbolic_words() -> frozenset[str]:
    """The words ADCG's symbols cover: its lexicon (grounders/lexicon.py) and SYMBOLIC_WORDS.

    A word outside this set is one only a learned caption model can score: open vocabulary.
    """
    global _symbolic_cache
    if _symbolic_cache is None:
        words = set(SYMBOLIC_WORDS) | lexicon.symbol_vocabulary()
        _symbolic_cache = frozenset(words)
    return _symbolic_cache


def words_of(text: str) -> list[str]:
    """Lower-case words, matched as whole words (never substrings: 'me' is not in 'metal')."""
    return re.findall(r"[a-z0-9']+", text.lower())


def negation_word(words: list[str]) -> str | None:
    """The first word (or phrase) of `words` that negates part of a description, else None
    ("but one" counts from an end: "the last but one" is no negation)."""
    for k, w in enumerate(words):
        nxt = words[k + 1] if k + 1 < len(words) else ""
        if w in lexicon.NEGATION_WORDS and not (w == "but" and nxt == "one"):
            return w
        if (w, nxt) in lexicon.NEGATION_PHRASES:
            return f"{w} {nxt}"
    return None


def _names_nothing_new(word: str, known: frozenset[str]) -> bool:
    """Whether `word` is one ADCG's symbols cover, or one that changes nothing (lexicon.NO_REFERENT_WORDS:
    "think", "sorry", "today"; a contraction of such words, "it's", "i'll", "let's"): no open vocabulary
    for a caption scorer to read."""
    parts = word.split("'")
    return all(p in known or p in lexicon.NO_REFERENT_WORDS or not p for p in parts)


@dataclass(frozen=True)
class Route:
    """The grounding that answered, which grounder gave it, and why that one.

    `considered` holds the calibrated confidence of every grounder that was asked.
    """

    grounder: str
    reason: str
    grounding: Grounding
    considered: dict[str, float] = field(default_factory=dict)


def open_vocabulary(words: list[str], scene: Scene) -> list[str]:
    """The words outside ADCG's lexicon (a printed label counts as one: the neural grounder reads it)."""
    labels = {o.label.lower() for o in scene.objects if o.label}
    known = symbolic_words() | STRUCTURE_WORDS  # "gap", "stray": a structure's, read by rule 1 (not typo targets)
    return [w for w in words if not _names_nothing_new(w, known) and w not in labels] + [w for w in words if w in labels]


def rule_for(text: str, scene: Scene) -> tuple[str | None, str]:
    """(grounder or None, reason) from the words and the scene alone; None means ask both.

    The words are read as the grounders read them (grounders/normalize.py: typos corrected,
    fillers gone), and a label named as a name ("box 6", "the adidas block") goes to ADCG,
    which grounds labels exactly (grounders/labels.py).
    """
    text = normalize(text, symbolic_words(), [o.label for o in scene.objects if o.label]).text
    named = mark_labels(text, scene).named
    if named:
        return ADCG, f"label of object {named[0]}"
    words = words_of(text)
    hits = [w for w in words if w in STRUCTURE_WORDS]
    if hits:
        return ADCG, f"{_STRUCTURE} '{hits[0]}'"
    counts = [w for w in words if w in COUNT_WORDS or w.isdigit()]
    if counts:
        return ADCG, f"{_COUNT} '{counts[0]}'"
    ordinals = [w for w in words if w in ORDINAL_WORDS]
    if ordinals:
        return ADCG, f"{_ORDINAL} '{ordinals[0]}'"
    said = negation_word(words)
    if said and negation.split(text) is not None:  # only ADCG removes what is excluded: a caption scorer reads "not red" as red
        return ADCG, f"{_NEGATION} '{said}'"
    chain = CHAIN.findall(" ".join(words))
    if len(chain) >= 2 and not open_vocabulary(words, scene):
        return ADCG, f"a chain of relations ('{chain[0]}' ... '{chain[1]}')"
    near_robot = ROBOT_DISTANCE.search(" ".join(words))
    if near_robot and not open_vocabulary(words, scene):
        return ADCG, f"a distance from the robot ('{near_robot[0]}')"
    if scene.objects and all(o.kind == "block" for o in scene.objects):
        return ADCG, "a scene of blocks only"
    open_words = open_vocabulary(words, scene)
    if open_words:
        return NEURAL, "open-vocabulary word" + ("s " if len(open_words) > 1 else " ") + ", ".join(
            f"'{w}'" for w in open_words[:3])
    return None, "no rule applies"


class Router:
    """Send each utterance to a grounder and say why (see the module docstring for the rules).

    Args:
        mode: one of MODES ("auto", or a grounder's name to force it).
        grounders: name -> Grounder, or name -> zero-argument factory that builds one.
    """

    def __init__(self, mode: str, grounders: Mapping[str, Grounder | Callable[[], Grounder]]):
        if mode not in MODES:
            raise ValueError(f"unknown grounder {mode!r}; choose one of {', '.join(MODES)}")
        self.mode = mode
        self._sources = dict(grounders)
        self._built: dict[str, Grounder] = {}
        self.unavailable: dict[str, str] = {}

    def needed(self) -> list[str]:
        """The grounders this mode can use."""
        return [n for n in (ADCG, NEURAL) if n in self._sources and (self.mode == AUTO or self.mode == n)]

    def get(self, name: str) -> Grounder | None:
        """The grounder `name`, built on first use; None (with the reason kept) if it cannot load."""
        if name in self._built:
            return self._built[name]
        if name in self.unavailable or name not in self._sources:
            return None
        source = self._sources[name]
        try:
            grounder = source if hasattr(source, "ground") else source()  # a factory has no ground()
        except (GrounderError, ImportError, OSError, RuntimeError, ValueError) as exc:
            text = " ".join(str(exc).split())
            if len(text) > 240:  # a state-dict mismatch lists every key: keep the head and the fix at the end
                text = f"{text[:160]} ... {text[-70:]}"
            self.unavailable[name] = f"{name} grounder unavailable: {text}"
            return None
        self._built[name] = grounder
        return grounder

    def loaded(self) -> tuple[Grounder, ...]:
        """The grounders built so far (none is built by asking)."""
        return tuple(self._built.values())

    def available(self) -> list[str]:
        return [n for n in self.needed() if self.get(n) is not None]

    def route(self, text: str, scene: Scene) -> Route | None:
        """Ground `text` with the right grounder. None when no grounder can run at all."""
        route = self._route(text, scene)
        return self._adcg_place(route, text, scene) if route is not None else None

    def _adcg_place(self, route: Route, text: str, scene: Scene) -> Route:
        """A move the neural grounder took: where both agree on the object, the place is ADCG's, whose
        spatial symbols measure sides, distances, ends and regions (the neural grounder scores a landmark
        only); ADCG unsure of its place, or reading another relation than the neural place's, leaves it."""
        g = route.grounding
        if self.mode != AUTO or route.grounder != NEURAL or g.action not in ("place", None) or not g.referents \
                or ADCG not in self.available():
            return route
        adcg = self._ground(ADCG, text, scene)
        if adcg.action != "place" or adcg.destination is None or adcg.ambiguous \
                or set(adcg.referents) != set(g.referents) or adcg.destination == g.destination:
            return route
        if g.destination is not None and adcg.relation != g.relation and not (
                adcg.relation == "between" or relative.misread(normalize(text, symbolic_words()).text)):
            return route  # they read different places: leave it, unless ADCG read two landmarks or a side said as a noun
        placed = replace(g, action="place", destination=adcg.destination, relation=adcg.relation,
                         notes=g.notes + ("the place to put it is adcg's reading",))
        return replace(route, grounding=placed)

    def _route(self, text: str, scene: Scene) -> Route | None:
        names = self.available()
        if not names:
            return None
        if self.mode != AUTO:
            if self.mode not in names:
                return None
            return self._ask(self.mode, text, scene, f"{self.mode} chosen for this conversation")
        choice, reason = rule_for(text, scene)
        if len(names) == 1:
            lone = names[0]
            why = reason if choice == lone else self.unavailable.get(NEURAL if lone == ADCG else ADCG, reason)
            return self._ask(lone, text, scene, f"only {lone} is available ({why})" if choice != lone else why)
        if choice is not None:
            first = self._ask(choice, text, scene, reason)
            if first.grounding.referents and first.grounding.confidence >= LOW_CONFIDENCE:
                return first
            if not first.grounding.referents and first.grounding.reason and reason.startswith(_ADCG_ONLY_RULES):
                return first  # "no row of five here" is the answer: the neural grounder has no rows or counts
            other = NEURAL if choice == ADCG else ADCG
            second = self._ask(other, text, scene, "")
            if (choice == ADCG and first.grounding.probabilities and (reason.startswith(_ADCG_ONLY_RULES) or negation_word(
                    words_of(normalize(text, symbolic_words()).text))) and not set(second.grounding.referents) <= set(
                    first.grounding.probabilities)):
                # the other grounder chose an object ADCG's reading left out: one its negation excluded, or one
                # outside the structure, count or place in it the words name (a caption scorer has none of those)
                return first
            if not first.grounding.referents:
                why = f"{choice} found nothing ({reason}), so {other} was asked"
                return replace(second, reason=why) if second.grounding.referents else first
            # The rule's grounder was unsure: the other's calibrated confidence may overrule it.
            conf = {choice: first.grounding.confidence, other: second.grounding.confidence}
            considered = {k: round(float(v), 4) for k, v in conf.items()}
            # Only a sure answer overrules: where both would ask, the rule's grounder, which has the
            # symbols for the words that chose it, asks about its own best object.
            if second.grounding.referents and conf[other] > conf[choice] and not (
                    second.grounding.ambiguous and first.grounding.ambiguous):
                why = f"{reason} chose {choice}, but it was unsure ({conf[choice]:.2f}): {other} {conf[other]:.2f} decided"
                return Route(other, why, second.grounding, considered)
            return Route(choice, f"{reason} ({choice} {conf[choice]:.2f} vs {other} {conf[other]:.2f})",
                         first.grounding, considered)
        return self._both(text, scene)

    def _ask(self, name: str, text: str, scene: Scene, reason: str) -> Route:
        grounding = self._ground(name, text, scene)
        return Route(name, reason, grounding, {name: round(float(grounding.confidence), 4)})

    def _ground(self, name: str, text: str, scene: Scene) -> Grounding:
        grounder = self._build_or_fail(name)
        try:
            return grounder.ground(text, scene)
        except GroundingFailed:
            raise  # the grounder logged it with its traceback
        except GrounderError as exc:
            raise failed(name, text, exc) from exc

    def _build_or_fail(self, name: str) -> Grounder:
        grounder = self.get(name)
        if grounder is None:
            raise GrounderError(self.unavailable.get(name, f"no grounder named {name!r}"))
        return grounder

    def _both(self, text: str, scene: Scene) -> Route:
        got = {name: self._ground(name, text, scene) for name in (ADCG, NEURAL)}
        conf = {name: round(float(g.confidence), 4) for name, g in got.items()}
        found = [n for n, g in got.items() if g.referents]
        # Finding something beats finding nothing; then the calibrated confidence; ties go to ADCG,
        # the cheaper and more literal of the two.
        best = max((ADCG, NEURAL), key=lambda n: (n in found, round(conf[n] / CONFIDENCE_TIE), n == ADCG))
        other = NEURAL if best == ADCG else ADCG
        reason = f"both asked: {best} {conf[best]:.2f} vs {other} {conf[other]:.2f}"
        if (best == NEURAL and got[ADCG].probabilities and negation_word(words_of(normalize(text, symbolic_words()).text))
                and not set(got[NEURAL].referents) <= set(got[ADCG].probabilities)):
            # a caption scorer reads "the mug that is not red" as "the red mug": it chose an object
            # ADCG's negation reading excluded (grounders/adcg/negation.py)
            reason = f"both asked: neural {conf[NEURAL]:.2f} chose what the negation excludes; adcg {conf[ADCG]:.2f}"
            return Route(ADCG, reason, got[ADCG], conf)
        if (best == NEURAL and got[ADCG].ambiguous and checks.contradicts_words(got[ADCG].reason)
                and set(got[NEURAL].referents) <= set(got[ADCG].referents)):
            # ADCG found that this object lacks a colour, kind, size or side the words state (never act
            # on it, DESIGN rule 5); a caption scorer's certainty about the same object does not answer that
            reason = f"both asked: neural {conf[NEURAL]:.2f} chose the object adcg found the words contradict"
            return Route(ADCG, reason, got[ADCG], conf)
        alike = _alike(got[ADCG])
        if best == NEURAL and len(alike) > 1 and set(got[NEURAL].referents) <= alike:
            # The world model knows every object's attributes: when several fit the words equally,
            # a pixel grounder's certainty about one of them is not evidence, so ask instead.
            reason = f"both asked: neural {conf[NEURAL]:.2f}, but adcg sees {len(alike)} objects that fit alike"
            return Route(ADCG, reason, got[ADCG], conf)
        return Route(best, reason, got[best], conf)


def _alike(grounding: Grounding, share: float = 0.9) -> set[int]:
    """Ids an ambiguous grounding rates within `share` of its best (the objects the words fit equally)."""
    if not grounding.ambiguous or not grounding.probabilities:
        return set()
    top = max(grounding.probabilities.values())
    return {i for i, v in grounding.probabilities.items() if v >= share * top}


__all__ = ["ADCG", "NEURAL", "AUTO", "GROUNDER_NAMES", "MODES", "DEFAULT_MODE", "STRUCTURE_WORDS", "COUNT_WORDS",
           "ORDINAL_WORDS", "SYMBOLIC_WORDS", "Route", "Router", "negation_word",
           "rule_for", "symbolic_words", "words_of"]

"""`AdcgGrounder`: the ADCG model behind the project's `Grounder` protocol.

ground(text, scene): tokens -> tags -> CKY parse -> phrases -> ADCG search -> `Grounding`
(referents, action, destination, probabilities, ambiguity, the phrase tree). Bad input
never raises: it comes back with `reason` set; a fault inside the grounder is logged and
raised as GroundingFailed (grounders/base.py), never reported as "nothing found".
"""

from __future__ import annotations

import math
import re
import time
from dataclasses import replace
from pathlib import Path

from grounders import lexicon as lx
from grounders.adcg import board, calibrate, checks, counting, framing, moves, negation
from grounders.adcg.describe import describe, describe_relation
from grounders.adcg.model import Model
from grounders.adcg.scoring import answer_of
from grounders.adcg.search import Hyp, SearchConfig
from grounders.adcg.tagger import lexicon_tags
from grounders.base import ADCG, Grounding, PhraseGrounding, failed
from grounders.labels import TOKEN as LABEL_TOKEN
from grounders.labels import mark_labels, unmark
from grounders.lexicon import (
    ACTION_WORDS,
    COLOR_WORDS,
    CONTAINER_WORDS,
    DIRECTION_WORDS,
    GENERIC_NOUNS,
    KIND_WORDS,
    NUMBER_WORDS,
    ORDINAL_WORDS,
    ORIENTATION_WORDS,
    PLURAL_NOUNS,
    RELATION_WORDS,
    SIDE_SYMBOLS,
    SIZE_SUPERLATIVES,
    SIZE_WORDS,
    SYMBOL_RELATIONS,
    number_of,
    symbol_vocabulary,
)
from grounders.normalize import normalize
from world import space
from world.scene import Scene, SceneObject

AMBIGUITY_RATIO = 0.5  # a runner-up at least half as probable as the best makes the dialog ask
CONTENT = set(KIND_WORDS) | set(COLOR_WORDS) | set(SIZE_WORDS) | set(SIZE_SUPERLATIVES) | set(GENERIC_NOUNS) \
    | set(CONTAINER_WORDS) | set(DIRECTION_WORDS) | set(ACTION_WORDS) | set(NUMBER_WORDS) | set(ORDINAL_WORDS) \
    | set(RELATION_WORDS) | {"me", "you", "it", "robot"}


class AdcgGrounder:
    """Grounds instructions with the trained ADCG factor graph (see grounders/adcg/search.py)."""

    name = ADCG

    def __init__(self, model: Model, config: SearchConfig | None = None, calibrated: bool = True) -> None:
        self.model, self.config = model, config or SearchConfig()
        self._calibration = model.factors.calibration if calibrated else None
        self.last_confidence_inputs: tuple[float, float] = (0.0, 0.0)
        self._known = set(model.tagger.unigram) | set(lexicon_tags())

    @classmethod
    def load(cls, path: str | Path | None = None, config: SearchConfig | None = None) -> AdcgGrounder:
        """The shipped weights (or those in `path`); GrounderError naming the training command."""
        return cls(Model.load(path), config)

    def ground(self, text: str, scene: Scene) -> Grounding:
        """Which object(s) `text` means; bad input comes back with `reason`.

        Raises:
            GroundingFailed: the grounder itself broke (logged with the traceback); never
                reported as "nothing found", so a bug does not become a routing decision.
        """
        start = time.perf_counter()
        try:
            return self._ground(text, scene, start)
        except Exception as exc:
            raise failed(self.name, text, exc) from exc

    def vocabulary(self) -> frozenset[str]:
        """The words ADCG's lexicon names (grounders/lexicon.py)."""
        return symbol_vocabulary()

    def _ground(self, text: str, scene: Scene, start: float) -> Grounding:
        """Normalize (typos, informal words), then read it; a typo whose corrections tie and
        ground differently makes the grounding ask, naming the word and its candidates."""
        text = text if isinstance(text, str) else ("" if text is None else str(text))
        norm = normalize(structure_first(framing.reframe(text.lower())), self._known, [o.label for o in scene.objects if o.label])
        if not norm.unsure:
            g = self._read(norm.text, scene, start, list(norm.notes))
        else:
            word, candidates = norm.unsure[0]
            readings = [self._read(_swap(norm.text, word, c), scene, start, list(norm.notes)) for c in candidates]
            if len({r.referents for r in readings}) == 1 and readings[0].referents and not readings[0].ambiguous:
                g = replace(readings[0], notes=readings[0].notes + (
                    f"'{word}' read as {' or '.join(repr(c) for c in candidates)} means the same object",))
            else:
                g = replace(readings[0], ambiguous=True, reason=norm.reason(), confidence=0.0)
        notes = tuple(unmark(n, scene) for n in g.notes)  # people read labels, not label tokens
        reason = unmark(g.reason, scene) if g.reason else g.reason
        return replace(g, text=text[:400], notes=notes, reason=reason, seconds=time.perf_counter() - start)

    def _read(self, text: str, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """Labels, then negation, then a move by a distance, else one plain parse and search."""
        marked = mark_labels(text, scene)
        text, notes = marked.text, notes + list(marked.notes)
        # people's counting and board words in the grammar's forms, before "but" ("the last but two") reads as an exception
        text, read = counting.rewrite(text)
        text, board_read = board.rewrite(text)
        notes += read + board_read
        if negation.in_destination(text):
            g = self._core(text, scene, start, notes)
            return replace(g, ambiguous=True, confidence=0.0,
                           reason="I can't read 'not' in the place to put it yet; name that place another way")
        neg = negation.split(text)
        if neg is not None:
            return self._negated(neg, scene, start, notes)
        step = moves.split(text)
        if step is not None:
            return self._stepped(step, scene, start, notes)
        end = moves.split_end(text)
        if end is not None:
            return self._at_end(end, scene, start, notes)
        return self._core(text, scene, start, notes)

    def _negated(self, neg: negation.Negated, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """What the positive part means, less what the excluded phrase names."""
        kept = self._core(neg.positive, scene, start, notes + [f"read the negation: not {neg.excluded!r}"])
        gone = self._core(neg.excluded, scene, start, [])
        excluded = set(gone.referents) | _alike(gone.probabilities)
        if not kept.probabilities:  # the positive part found nothing: its reason stands
            return kept
        if not gone.referents:
            return replace(kept, notes=kept.notes + (f"nothing fits {neg.excluded!r}, so nothing was excluded",))
        plural = len(kept.referents) > 1
        probs = {i: p for i, p in kept.probabilities.items() if i not in excluded}
        total = sum(probs.values())
        notes = list(kept.notes) + [f"excluded {', '.join(map(str, sorted(excluded)))} ({neg.excluded})"]
        if not probs or total <= 0:
            return replace(kept, referents=(), probabilities={}, ambiguous=True, confidence=0.0, notes=tuple(notes),
                           reason=f"everything that fits {neg.positive!r} is {neg.excluded!r}")
        probs = {i: p / total for i, p in probs.items()}
        ranked = sorted(probs.items(), key=lambda kv: (-kv[1], kv[0]))
        if plural:
            referents = tuple(i for i in kept.referents if i not in excluded)
            return replace(kept, referents=referents, probabilities=probs, notes=tuple(notes))
        best, share = ranked[0]
        runner = ranked[1][1] if len(ranked) > 1 else 0.0
        ambiguous = runner >= AMBIGUITY_RATIO * share and not neg.any_
        if neg.any_ and runner >= AMBIGUITY_RATIO * share:
            notes.append(f"'any': chose {best} of the {sum(p >= AMBIGUITY_RATIO * share for _, p in ranked)} that fit")
        reason = kept.reason if kept.reason and "know the word" in kept.reason else None
        return replace(kept, referents=(best,), probabilities=probs, ambiguous=ambiguous or bool(reason),
                       reason=reason, confidence=round(share if not ambiguous else share / 2, 4), notes=tuple(notes))

    def _at_end(self, end: moves.AtEnd, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """'put X at the far end of the row': the spot one step past that end of the line."""
        words = end.head.split()
        head = self._core(" ".join(words[1:]) or end.head, scene, start, notes + [f"read the end of {end.line!r}"])
        line = self._core(end.line, scene, start, [])
        members = [scene.by_id(i) for i in line.referents]
        if len(members) < 2:
            return replace(head, action="place", destination=None, ambiguous=True, confidence=0.0,
                           reason=f"I see no line of objects for '{end.line}'")
        a, b = max(((p, q) for k, p in enumerate(members) for q in members[k + 1:]),
                   key=lambda pq: math.dist(pq[0].position[:2], pq[1].position[:2]))
        moved = scene.by_id(head.referents[0]) if len(head.referents) == 1 else None
        if end.which in ("left", "right", "front", "back"):
            lead = space.axis_value(a, end.which, scene.user) - space.axis_value(b, end.which, scene.user)
            if abs(lead) < space.DIR_TIE and end.which in ("front", "back") and moved is not None:
                lead = space.distance(a, moved) - space.distance(b, moved)  # a row's "far end": far from it
            chosen = a if lead > 0 else b
        elif end.which == "other" and moved is not None:
            chosen = a if space.distance(a, moved) > space.distance(b, moved) else b
        else:
            return replace(head, action="place", destination=None, ambiguous=True, confidence=0.0,
                           reason=f"which end of '{end.line}' do you mean?")
        rest = [o for o in members if o.id != chosen.id]
        before = min(rest, key=lambda o: math.dist(o.position[:2], chosen.position[:2]))
        point = space.clamp_to_reach(*space.past_end(chosen.position, before.position))
        return replace(head, action="place", destination={"position": point}, relation="next to",
                       notes=head.notes + (f"the end of {end.line!r} is object {chosen.id}",))

    def _stepped(self, step: moves.Stepped, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """A move by a distance: the object from the instruction, the spot `steps` from the landmark."""
        # The object alone, without its verb: a place verb would take "at the front" as the destination.
        words = step.head.split()
        np_text = " ".join(words[1:]) if len(words) > 1 and ACTION_WORDS.get(words[0]) == "place" else step.head
        head = self._core(np_text, scene, start, notes + [f"read the distance '{step.phrase}'"])
        relation = SYMBOL_RELATIONS[_SIDE_OF_DIRECTION[step.direction]]
        if step.landmark is not None:
            lm = self._core(step.landmark, scene, start, [])
            if len(lm.referents) != 1 or lm.ambiguous:
                return replace(head, action="place", destination=None, relation=relation, ambiguous=True,
                               confidence=0.0, reason=f"'{step.landmark}' fits more than one object; say which one")
            origin = scene.by_id(lm.referents[0]).position
        elif len(head.referents) == 1:
            origin = scene.by_id(head.referents[0]).position
        else:  # "slide it one block toward me": 'it' is the dialog's, so the spot is too
            return replace(head, action="place", destination=None, relation=relation, notes=head.notes + (
                f"the spot is {step.phrase} from the object the dialog resolves 'it' to",))
        point = space.clamp_to_reach(*space.stepped_point(origin, step.direction, step.steps, scene.user))
        return replace(head, action="place", destination={"position": point}, relation=relation)

    def _core(self, text: str, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """Parse and search one normalized instruction, then check what it said against the answer.

        Function words the model never saw ("hmm", "which is", "there") carry no attribute; left in,
        they only break the parse, so they are left out, and a note says so."""
        text = _relative_clause(text)
        words = text.split()
        spare = [w for w in words if w in lx.FUNCTION_WORDS and w not in self._known]
        if spare and len(spare) < len(words):
            text = " ".join(w for w in words if w not in spare)
            notes = list(notes) + ["left out " + ", ".join(repr(w) for w in dict.fromkeys(spare))]
        an = self.model.analyze(text)
        notes = list(notes) + list(an.notes)
        unknown = [w for w in an.words if w not in self._known and not LABEL_TOKEN.match(w)]
        if unknown:
            notes.append("unknown words " + ", ".join(repr(w) for w in unknown[:5]))

        def empty(reason: str, **kw) -> Grounding:
            return Grounding(text=text[:400], grounder=self.name, reason=reason, notes=tuple(notes),
                             seconds=time.perf_counter() - start, **kw)

        if an.root is None:
            return empty("no words I could read; try e.g. 'pick up the red block'")
        if not scene.objects:
            return empty("the table is empty: there is nothing to pick or point at")
        if not any(w in CONTENT or LABEL_TOKEN.match(w) for w in an.words):
            if not unknown:  # only function words ("the", "it on the"): none is unknown, none names a thing
                return empty("there's no word for an object, a colour or a place in it", ambiguous=True)
            return empty(f"I don't know the word{'s' * (len(unknown) > 1)} {', '.join(repr(w) for w in unknown[:5])}; "
                         "name an object, a colour or a place", ambiguous=True)
        result = self.model.search(an.root, scene, self.config)
        if not result.finished:
            notes.append("search did not finish within its time cap")
        notes.append(f"{self.config.mode} searched {result.n_symbols} symbols")
        best = result.best
        answer = answer_of(best)
        patient = _patient(best)
        probs = _probabilities(patient)
        referents = tuple(answer.referents)
        ambiguous, share, fit = _ambiguity(patient, probs, referents)
        self.last_confidence_inputs = (share, fit)  # for calibrate.py
        confidence = round(calibrate.apply((share, fit), self._calibration), 4) if referents else 0.0
        destination, relation = _destination(best, scene)
        reason = None
        weak, unclear, unpaired = _weak_destination(best), _unclear_conjunct(best), _unpaired(best)
        missing = _missing_structure(best)
        if missing:  # "the row of five" where no five blocks stand in a row: no object of it is meant
            return empty(f"nothing on the table forms {_indefinite(missing)}", action=answer.action,
                         phrases=_phrase_tree(best))
        if unpaired:
            reason, ambiguous = f"'{unpaired}' needs two objects to be between; name both, e.g. 'the red block and " \
                                "the blue block'", True
        elif weak:
            reason, ambiguous = f"nothing fits '{weak}' well as the place to put it", True
        elif unclear:
            reason, ambiguous = f"'{unclear}' fits more than one object; say which one to put it beside", True
        if not referents and not (patient is not None and patient.g.kind == "it"):
            reason = "I could not tell which object you mean; name it, e.g. 'the red block'"
            ambiguous = True
        if best is not None:
            said = checks.unread_words(best, unknown, notes) or checks.overridden(best, scene)
            if said and not reason:
                reason, ambiguous, confidence = said, True, min(confidence, checks.UNSURE_CONFIDENCE)
        return Grounding(text=text[:400], grounder=self.name, referents=referents, probabilities=probs,
                         action=answer.action, destination=destination, relation=relation, ambiguous=ambiguous,
                         reason=reason, confidence=confidence, seconds=time.perf_counter() - start,
                         phrases=_phrase_tree(best) if best is not None else None, notes=tuple(notes))

    def describe(self, obj: SceneObject, scene: Scene) -> str:
        return describe(obj, scene)

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        return describe_relation(obj, other, scene)


_SIDE_OF_DIRECTION = {"left": "left_of", "right": "right_of", "front": "front_of", "back": "behind"}


_ATTRIBUTE = "|".join(sorted(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS), key=len, reverse=True))
_KIND = "|".join(sorted(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS), key=len, reverse=True))
# "the block that is red" -> "the red block"; "the mug which is on the left" -> "the mug on the left"
_ATTRIBUTE_CLAUSE = re.compile(rf"\b({_KIND})\s+(?:that|which)\s+(?:is|are|'s)\s+((?:(?:{_ATTRIBUTE})\s*)+)(?=$|\s+(?:and|then|,))")
_CLAUSE = re.compile(r"\b(?:that|which|who)\s+(?:is|are|'s)\s+(?!not\b|n't\b)")
# "on the far right" is the extreme right, not the far-and-right corner ("the far right corner" is)
_FAR_SIDE = re.compile(r"\b(?:far|very|extreme)\s+(left|right)\b(?!\s*(?:-\s*)?(?:hand\s+)?corner)")


_CONTAINER_WORDS = "|".join(sorted(lx.CONTAINER_WORDS, key=len, reverse=True))
_CONTAINER = re.compile(rf"\b(?:{_CONTAINER_WORDS})\b")
_LEADING_PREPOSITION = re.compile(r"^(?:in|from|of|on|along|at|for|within)\s+")
_BACK_REFERENCE = re.compile(r"\s+(?:there|of it|in it|from it|of that|in that|on it|of them)\b")
_NEXT_STEP = re.compile(r"^(?:then|and|after|before|next)\b")


def structure_first(text: str) -> str:
    """'the tall tower, the top block' -> 'the top block in the tall tower': people name the
    structure first and the member after it; the grammar names the member first. Applies to a
    comma-separated part that names a structure and no action, followed by parts that name none."""
    parts = [p.strip() for p in text.split(",")]
    for i, part in enumerate(parts[:-1]):
        rest = ", ".join(parts[i + 1:])
        if (_CONTAINER.search(part) and not _CONTAINER.search(rest) and not _NEXT_STEP.match(rest)
                and not any(w in lx.ACTION_WORDS for w in part.split())):
            member = _BACK_REFERENCE.sub("", f" {rest} ").replace(" its ", " the ").strip()
            return ", ".join(parts[:i] + [f"{member} in {_LEADING_PREPOSITION.sub('', part)}"])
    return text


def _relative_clause(text: str) -> str:
    """Plain forms the grammar reads: a relative clause ("the block that is red" -> "the red block") and an intensified side
    ("the far right" -> "the right")."""
    text = _ATTRIBUTE_CLAUSE.sub(lambda m: f"{m[2].strip()} {m[1]}", text)
    text = _FAR_SIDE.sub(r"\1", text)
    return _CLAUSE.sub("", text)


def _swap(text: str, word: str, replacement: str) -> str:
    return " ".join(replacement if w == word else w for w in text.split())


def _alike(probs: dict[int, float]) -> set[int]:
    """The ids about as probable as the best (the objects an excluded phrase fits alike)."""
    top = max(probs.values(), default=0.0)
    return {i for i, p in probs.items() if p >= AMBIGUITY_RATIO * top} if top > 0 else set()


def _patient(best: Hyp | None) -> Hyp | None:
    if best is None:
        return None
    if best.phrase.label != "VP":
        return best if best.phrase.label == "NP" else None
    return next((h for h in best.children if h.phrase.label == "NP"), None)


def _probabilities(patient: Hyp | None) -> dict[int, float]:
    if patient is None or not patient.object_probs:
        return {}
    total = sum(patient.object_probs.values())
    if total <= 0:
        return {}
    return {i: p / total for i, p in patient.object_probs.items() if p / total >= 0.005}


def _ambiguity(patient: Hyp | None, probs: dict[int, float], referents: tuple[int, ...]) -> tuple[bool, float, float]:
    """(ambiguous, share, fit): close runner-ups make it ambiguous; `share` is the chosen
    object's part of the distribution (1 for a set), `fit` its own factor probability.
    The calibrated confidence is a function of the two (calibrate.py)."""
    if patient is None or not referents:
        return False, 0.0, 0.0
    if patient.g.kind == "obj":
        ranked = sorted(probs.values(), reverse=True)
        share = ranked[0] if ranked else 0.0
        runner = ranked[1] if len(ranked) > 1 else 0.0
        return runner >= AMBIGUITY_RATIO * share or patient.p < 0.5, share, patient.p
    return patient.p < 0.5, 1.0, patient.p


def _weak_destination(best: Hyp | None) -> str | None:
    """The destination phrase's words when its landmark grounding is improbable, else None."""
    if best is None or best.phrase.label != "VP":
        return None
    pp = next((h for h in best.children if h.phrase.label == "PP"), None)
    if pp is None or not pp.children or pp.children[0].p >= 0.3:
        return None
    return pp.children[0].phrase.text()


def _unpaired(best: Hyp | None) -> str | None:
    """The words of a 'between' phrase whose landmark is not two objects ("between it and the
    blue block": 'it' is no object here), else None."""
    for h in best.walk() if best is not None else ():
        said = h.g.value == "between" or any(RELATION_WORDS.get(w) == "between" for w in h.phrase.words)
        if h.phrase.label == "PP" and said and h.children and len(h.children[0].g.objects()) < 2:
            return h.phrase.text()
    return None


def _missing_structure(best: Hyp | None) -> str | None:
    """The words of a phrase naming a row, column, group or tower the scene does not have, else None.

    ADCG's search always returns its best symbol; for "the row of five blocks" among four blocks
    that is no row of five, so the phrase's grounding is checked: a container of the named type
    and, when the phrase states a number ("the row of five", "the tower of three blocks"), of that
    many members.
    """
    for h in best.walk() if best is not None else ():
        named = [CONTAINER_WORDS[w] for w in h.phrase.words if w in CONTAINER_WORDS and w not in PLURAL_NOUNS]
        if h.phrase.label != "NP" or not named:
            continue
        turned = [ORIENTATION_WORDS[w] for w in h.phrase.words if w in ORIENTATION_WORDS]
        if turned and named[-1] in ("row", "column"):
            named[-1] = turned[-1]  # "the vertical line" names a column
        elif named[-1] == "row" and h.g.kind == "container" and h.g.value.type == "column" and any(
                w in lx.EITHER_LINE_WORDS for w in h.phrase.words):
            named[-1] = "column"  # "the blue line" may run toward the person
        if h.g.kind != "container" or h.g.value.type != named[-1]:
            return h.phrase.text()
        stated = [n for c in h.walk() if c.phrase.label == "NP" for n in map(number_of, c.phrase.words) if n]
        if stated and len(h.g.value.members) != stated[-1]:
            return h.phrase.text()
    return None


def _indefinite(phrase: str) -> str:
    """'the row of five blocks' -> 'a row of five blocks'."""
    words = phrase.split()
    if words and words[0] in ("the", "that", "this"):
        words[0] = "an" if len(words) > 1 and words[1][:1] in "aeiou" else "a"
    return " ".join(words)


def _unclear_conjunct(best: Hyp | None) -> str | None:
    """For a place between two objects: the words of a conjunct that fits two objects about
    equally ("the red block" with two red blocks), else None. (For a pick the joint search
    settles it: only one reading may have something between.)"""
    pp = next((h for h in best.children if h.phrase.label == "PP"), None) if best and best.phrase.label == "VP" else None
    if pp is None or pp.g.value != "between" or not pp.children:
        return None
    for conjunct in pp.children[0].children:
        ranked = sorted((conjunct.object_probs or {}).values(), reverse=True)
        if conjunct.g.kind == "obj" and len(ranked) > 1 and ranked[1] >= AMBIGUITY_RATIO * ranked[0]:
            return conjunct.phrase.text()
    return None


def _destination(best: Hyp | None, scene: Scene) -> tuple[dict | None, str | None]:
    if best is None or best.phrase.label != "VP":
        return None, None
    pp = next((h for h in best.children if h.phrase.label == "PP"), None)
    if pp is None or not pp.children:
        return None, None
    rel, lm = pp.g.value, pp.children[0].g
    text = SYMBOL_RELATIONS.get(rel, rel)
    if rel == "between":
        point = _between_point(scene, lm.objects())
        return ({"position": point}, text) if point is not None else (None, None)
    if lm.kind == "obj" and rel == "on":
        return {"object": lm.value}, text
    if lm.kind == "container":
        members = lm.value.members
        top = max(members, key=lambda i: scene.by_id(i).position[2])
        return ({"object": top}, "on") if rel == "on" else ({"position": _beside(scene, top, rel)}, text)
    if lm.kind == "obj":
        return {"position": _beside(scene, lm.value, rel)}, text
    if lm.kind == "dir":
        return {"position": _region_point(scene, lm.value[0], lm.value[1])}, f"{text} the {lm.value[0]}"
    return None, None


def _region_point(scene: Scene, direction: str, frame: str) -> list[float]:
    return space.clamp_to_reach(*space.region_point(direction, scene.user, frame))


def _between_point(scene: Scene, ids: tuple[int, ...]) -> list[float] | None:
    """The midpoint of the pair (a plural's two farthest apart); None for fewer than two objects."""
    mid = space.midpoint([scene.by_id(i).position[:2] for i in ids])
    return space.clamp_to_reach(*mid) if mid is not None else None


def _beside(scene: Scene, landmark: int, relation: str) -> list[float]:
    """A spot space.BESIDE_OFFSET from the landmark: on the named side, or on the freest side for 'next to'."""
    lm = scene.by_id(landmark)
    best, best_clear = None, -1.0
    for x, y in space.beside_points(lm, SIDE_SYMBOLS.get(relation, space.NEXT_TO), scene.user):
        spot = space.clamp_to_reach(x, y)
        clear = min((math.dist(spot[:2], o.position[:2]) for o in scene.objects if o.id != landmark), default=1.0)
        if clear > best_clear:
            best, best_clear = spot, clear
    return best


def _phrase_tree(h: Hyp) -> PhraseGrounding:
    return PhraseGrounding(label=h.phrase.label, text=h.phrase.text(), span=h.phrase.span, grounding=str(h.g),
                           probability=float(h.p), children=tuple(_phrase_tree(c) for c in h.children))


__all__ = ["AdcgGrounder"]

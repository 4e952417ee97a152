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

from grounders import abbreviations, antecedents, asides, asked
from grounders import lexicon as lx
from grounders.adcg import (
    beneath,
    between_described,
    board,
    calibrate,
    checks,
    colour_structures,
    contact_words,
    counting,
    destinations,
    diagonals,
    either_side,
    ell_words,
    exclusions,
    framing,
    gap_words,
    landmark_ends,
    lead,
    line_gaps,
    moves,
    negation,
    pair_units,
    pair_words,
    ranked,
    redundant,
    relative,
    rivals,
    scope,
    shorthand,
    standing_out,
    structure_words,
    ties,
)
from grounders.adcg.describe import describe, describe_relation
from grounders.adcg.model import FLAT_PARSE, Model
from grounders.adcg.scoring import answer_of
from grounders.adcg.search import Hyp, SearchConfig
from grounders.adcg.symbols import Geometry
from grounders.adcg.tagger import lexicon_tags
from grounders.base import ADCG, ASKS_DESTINATION, ASKS_REFERENT, Grounding, PhraseGrounding, failed
from grounders.discourse import restated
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
from grounders.move_words import one_for_kind
from grounders.move_words import tidy as tidy_move
from grounders.normalize import normalize
from grounders.phrasing import line_nouns
from grounders.viewpoint import member_superlative, partitive, stance
from world import landmark_points, space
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
        self._reading_member = False  # inside _member_of's own reading (it never nests)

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
            return rivals.reported(self._ground(text, scene, start))
        except Exception as exc:
            raise failed(self.name, text, exc) from exc

    def vocabulary(self) -> frozenset[str]:
        """The words ADCG's lexicon names (grounders/lexicon.py)."""
        return symbol_vocabulary()

    def _ground(self, text: str, scene: Scene, start: float, exclude: frozenset[int] = frozenset()) -> Grounding:
        """Normalize (typos, informal words), then read it; a typo whose corrections tie and
        ground differently makes the grounding ask, naming the word and its candidates."""
        text = text if isinstance(text, str) else ("" if text is None else str(text))
        plain, shaped = asides.shapes(text)  # "the row that bends at its right end": before the rewriters join pieces
        plain, believed = framing.hedged(plain)  # "- the blue one, if I'm right": checked against the answer below
        label_words = {w for o in scene.objects if o.label for w in o.label.lower().split()}
        said, short = abbreviations.line(shorthand.arrow(plain).lower(), label_words, self._known)  # "middle blk"
        said, lines = line_nouns(said)  # "the six-block run": a line, before the structure readers
        said, ends = counting.next_to_last_from(said)  # "next to last from the right", as said
        short = [*short, *lines, *ends]
        gap = gap_words.read(said, scene, lambda p: self._ground(p, scene, start).referents,
                             lambda t, sub, out: self._ground(t, sub, start, out))  # "the two past the gap"
        if gap is not None:
            return replace(gap, text=text[:400], notes=tuple(shaped + short) + gap.notes, seconds=time.perf_counter() - start)
        if structure_words.standing_out(text.lower()):  # "the one sticking out toward me": read before the
            whole = abbreviations.line(shorthand.arrow(text).lower(), label_words, self._known)[0]  # asides' shapes
            out = standing_out.read(whole, scene, lambda p: self._ground(p, scene, start).referents,
                                    lambda t, sub, ex: self._ground(t, sub, start, ex))
            if out is not None:
                return replace(out, text=text[:400], notes=tuple(short) + out.notes, seconds=time.perf_counter() - start)
        said, formed = tidy_move(said, keep_asides=True)  # a move's wording, before the structure rewrites
        said, chained = antecedents.said_in_steps(stance(pair_words.restate(said))[0])  # "there's a block ...; take the one left of it"
        touched = contact_words.read(said, scene, lambda p: self._candidates(p, scene),
                                     lambda t, out: self._ground(t, scene, start, out | exclude))  # "jammed up against"
        if touched is not None:
            return replace(touched, text=text[:400], notes=tuple(shaped + short) + touched.notes,
                           seconds=time.perf_counter() - start)
        framed = partitive(framing.reframe(partitive(structure_words.said_of(said))))
        within = self._scoped(framed, scene, start)
        if within is not None:
            return replace(within, text=text[:400], seconds=time.perf_counter() - start)
        said = structure_first(structure_words.statement(framed))
        said, ranks = ranked.rewrite(said, scene)  # "the medium-height tower", before normalize splits its words
        said, coloured = colour_structures.rewrite(said, scene)  # "the red-blue tower": by its count
        ranks = list(ranks) + list(coloured)
        said, tidied = tidy_move(said)  # a move's remarks ("by behind I mean ...") before fillers are dropped
        tidied = shaped + short + list(formed) + chained + ranks + list(tidied)
        norm = normalize(said, self._known, [o.label for o in scene.objects if o.label])
        norm = replace(norm, notes=tuple(tidied) + norm.notes)
        if not norm.unsure:
            g = self._read(norm.text, scene, start, list(norm.notes), exclude)
        else:
            word, candidates = norm.unsure[0]
            readings = [self._read(_swap(norm.text, word, c), scene, start, list(norm.notes), exclude) for c in candidates]
            if len({r.referents for r in readings}) == 1 and readings[0].referents and not readings[0].ambiguous:
                g = replace(readings[0], notes=readings[0].notes + (
                    f"'{word}' read as {' or '.join(repr(c) for c in candidates)} means the same object",))
            else:
                g = replace(readings[0], ambiguous=True, reason=norm.reason(), confidence=0.0)
        g = self._member_reading(g, said, scene, start)
        g = self._placed_scope(g, framed, scene, start)
        g = self._before_restatement(g, text, scene, start)
        g = _believed_colour(g, believed, scene)
        notes = tuple(unmark(n, scene) for n in g.notes)  # people read labels, not label tokens
        reason = unmark(g.reason, scene) if g.reason else g.reason
        return replace(g, text=text[:400], notes=notes, reason=reason, action=asked.action(text, g.action),
                       seconds=time.perf_counter() - start)

    def _scoped(self, text: str, scene: Scene, start: float) -> Grounding | None:
        """'in the big clump, the one right of the one closest to me': the rest read among the scope's
        members (grounders/adcg/scope.py); None when the text has no scope or the reading finds no one object."""
        said = scope.split(text)
        if said is not None and scope.counts_along(said.rest):  # "the tall tower, the second block": its own order
            return self._member_of(said, scene, start)
        if said is None:
            return None
        if pair_units.split(text, scene) is not None:  # "white column: the near block of the back pair": the pair's own reading
            return None
        group = self._ground(said.scope, scene, start)
        members = frozenset(group.referents)
        if (group.ambiguous or group.reason or len(members) < 2 or len(members) == len(scene.objects)
                or any(FLAT_PARSE in n for n in group.notes)):  # a scope the grammar could not parse names no set
            return None
        note = f"read {said.rest!r} among {said.scope!r} (objects {', '.join(map(str, sorted(members)))})"
        if not scope.names_structure(said.rest):
            inside = self._ground(said.rest, scope.sub_scene(scene, members), start)
            if inside.referents and not inside.ambiguous and not inside.reason:
                return replace(inside, notes=inside.notes + (note,))
        whole = self._ground(said.rest, scene, start, exclude=frozenset(scene.ids) - members)
        if whole.reason or not whole.referents or whole.ambiguous or not set(whole.referents) <= members:
            return None
        return replace(whole, notes=whole.notes + (note,))

    def _before_restatement(self, g: Grounding, text: str, scene: Scene, start: float) -> Grounding:
        """'the block left of the block left of the yellow one - so two steps left from the yellow': a line
        that asks or names no one object, read again without the restatement after its last dash (discourse.restated), when that
        reading finds one object clearly."""
        split = restated(text) if (g.ambiguous or len(g.referents) != 1) and g.action != "place" else None
        if split is None:
            return g
        alone = self._ground(split[0], scene, start)
        if alone.ambiguous or len(alone.referents) != 1 or alone.reason:
            return g
        return replace(alone, notes=alone.notes + (f"read without the restatement {split[1]!r}",))

    def _member_of(self, said: scope.Scoped, scene: Scene, start: float) -> Grounding | None:
        """'stack on my right, middle one' read as 'the middle one of the stack on my right' (scope.member_of),
        kept when it names one object clearly; else None and the text is read as said."""
        whole = scope.member_of(said)
        if whole is None or self._reading_member:  # read once: the whole phrase is never split again
            return None
        self._reading_member = True
        try:
            g = self._ground(whole, scene, start)
        finally:
            self._reading_member = False
        if g.ambiguous or g.reason or len(g.referents) != 1 or any(FLAT_PARSE in n for n in g.notes):
            return None
        return replace(g, notes=g.notes + (f"read the member after its structure as {whole!r}",))

    def _placed_scope(self, g: Grounding, text: str, scene: Scene, start: float) -> Grounding:
        """'the second block from the left in the row nearest me' left with no single answer, or one only a
        tie-break or a flat parse chose: read with the structure and its place as the scope (scope.placed_first), when the
        place picks one structure out of several (with one row, "the row furthest from me" is no choice, and
        the place is the member's: "the end of the row furthest from me") and the reading finds one object."""
        moving = g.action == "place" or any(lx.ACTION_WORDS.get(w) == "place" for w in text.split())  # a place is the move's
        unsure = not moving and (g.ambiguous or not g.referents or ties.broken(g.notes) or any(FLAT_PARSE in n for n in g.notes))
        placed = scope.placed_first(text) if unsure else None
        if placed is None:
            return g
        if placed.rivals(scene) < 2:
            return g  # the structure needs no place to be told apart
        within = self._ground(placed.text, scene, start)
        if within.ambiguous or not within.referents or within.reason:
            return g
        return replace(within, notes=within.notes + (f"read {text!r} as {placed.text!r}",))

    def _member_reading(self, g: Grounding, said: str, scene: Scene, start: float) -> Grounding:
        """'the block of the row which is closest to you', read as the row's superlative, leaving no
        single answer: the member's reading instead, when it finds one (viewpoint.member_superlative)."""
        alt = member_superlative(said) if g.ambiguous or len(g.referents) != 1 else None
        if alt is None:
            return g
        norm = normalize(alt, self._known, [o.label for o in scene.objects if o.label])
        other = self._read(norm.text, scene, start, list(norm.notes)) if not norm.unsure else None
        if other is None or other.ambiguous or not other.referents:
            return g
        return replace(other, notes=other.notes + (f"read the superlative as the member's: {alt!r}",))

    def _read(self, text: str, scene: Scene, start: float, notes: list[str],
              exclude: frozenset[int] = frozenset()) -> Grounding:
        """Labels, then negation, then a move by a distance, else one plain parse and search."""
        marked = mark_labels(text, scene)
        text, tidied = tidy_move(marked.text)
        text, kinds = one_for_kind(text, _colours_of(scene))  # "the orange duck ... in front of the yellow one"
        tidied = tidied + kinds
        notes = notes + list(marked.notes) + list(tidied)
        # people's counting and board words in the grammar's forms, before "but" ("the last but two") reads as an exception
        plain = text  # a move's destination words are moves.py's ("in the back right corner"), before these rewrites
        sides = either_side.readings(text)  # "across from the 2", "level with the blue one": each side it may be
        if sides is not None:
            said, read = sides
            chosen = either_side.choose(said, [(r, self._read(r.text, scene, start, notes, exclude)) for r in read], scene)
            if chosen is not None:
                return chosen
        ends = landmark_ends.split(text)
        if ends is not None and (g := self._landmark_end(ends, scene, start, notes)) is not None:
            return g
        text, ranks = ranked.rewrite(text, scene)  # "the medium tower", "the second tallest stack": by its count
        text, coloured = colour_structures.rewrite(text, scene)
        plain, _ = colour_structures.rewrite(plain, scene)
        ranks = list(ranks) + list(coloured)
        text, read = counting.rewrite(text)
        text, board_read = board.rewrite(text)
        notes += ranks + read + board_read
        if negation.in_destination(text):
            g = self._core(text, scene, start, notes)
            return replace(g, ambiguous=True, confidence=0.0,
                           reason="I can't read 'not' in the place to put it yet; name that place another way")
        paired = pair_units.split(text, scene)  # "the right block of the left pair"
        if paired is not None:
            outside = frozenset(o.id for o in scene.objects if o.id not in paired.pair)
            g = self._core(paired.member_text(text), scene, start, notes + [paired.note], exclude=outside | exclude)
            return g if paired.rest is not None else pair_units.as_pair(g, paired)
        ell = ell_words.split(text, scene)  # "the corner block of the L", "the L's short arm, the end block"
        if ell is not None:
            outside = frozenset(o.id for o in scene.objects if o.id not in ell.members)
            g = self._core(ell.rest or pair_units.whole_text(text), scene, start, notes + [ell.note], exclude=outside | exclude)
            return g if ell.rest is not None else pair_units.as_members(g, ell.members)
        diagonal = diagonals.split(text, scene)  # "the far end of the diagonal"
        if diagonal is not None:
            outside = frozenset(o.id for o in scene.objects if o.id not in diagonal.members)
            g = self._core(diagonal.rest or pair_units.whole_text(text), scene, start, notes + [diagonal.note],
                           exclude=outside | exclude)
            return g if diagonal.rest is not None else pair_units.as_members(g, diagonal.members)
        neg = negation.split(text)
        if neg is not None:  # a move the destination readers take keeps its place; its object's words are read whole
            return self._moved(plain, scene, start, notes) or self._negated(neg, scene, start, notes)
        under = beneath.split(text)
        if under is not None:
            return self._under(under, scene, start, notes)
        put = relative.as_put(plain)  # "add X to the end of the row", "red block in the top left corner"
        g = self._moved(plain, scene, start, notes) or (put and relative.kept(self._moved(put.text, scene, start, notes), put, scene)) \
            or relative.resolve(plain, self._core(text, scene, start, notes, exclude), scene,
                                lambda w: self._core(w, scene, start, notes))
        g = self._onto_apart(g, plain, scene, start, notes)
        return self._between_described(self._shared_colour(g, text, scene, start, notes), text, scene, start, notes)

    def _between_described(self, g: Grounding, text: str, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """'the block between the red and the yellow' left unpaired or unclear: each landmark grounded alone
        and the candidate between them (grounders/adcg/between_described.py)."""
        unpaired = bool(g.reason and "to be between" in g.reason) or (g.ambiguous and not g.reason)
        said = between_described.split(text) if unpaired and g.action != "place" and " between " in f" {text} " else None
        if said is None:
            return g
        ends = [self._read(w, scene, start, []) for w in (said.first, said.second)]
        if any(e.ambiguous or len(e.referents) != 1 or e.reason for e in ends) or ends[0].referents == ends[1].referents:
            return g
        a, b = ends[0].referents[0], ends[1].referents[0]
        head = self._core(said.head, scene, start, notes)
        top = max(head.probabilities.values(), default=0.0)
        pool = [i for i, p in head.probabilities.items() if top and p >= 0.5 * top]
        chosen, inside = between_described.choose(pool, a, b, scene)
        if chosen is None:
            return g
        note = f"read {said.first!r} as object {a} and {said.second!r} as object {b}; object {chosen} stands between them"
        return replace(head, referents=(chosen,), probabilities={chosen: 1.0}, ambiguous=False, reason=None,
                       confidence=max(head.confidence, 0.8), relation=None, notes=g.notes + (note,))

    def _landmark_end(self, ends: landmark_ends.Split, scene: Scene, start: float, notes: list[str]) -> Grounding | None:
        """Counted from the end a landmark names ("second from the teddy end"); None when the landmark is not one object."""
        lm = self._core(ends.landmark, scene, start, [])
        if len(lm.referents) != 1 or lm.ambiguous:
            return None
        # what stands at the end is where the count starts, never one counted ("the 2nd one from the mug end")
        away = frozenset(lm.referents)
        return landmark_ends.choose(ends, lambda t: self._read(t, scene, start, notes, away), lm.referents[0], scene)

    def _shared_colour(self, g: Grounding, text: str, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """An ambiguous count said with a colour every member shares (grounders/adcg/redundant.py):
        clear when read without the colour, naming the same object, which has that colour."""
        if not g.ambiguous or g.reason or len(g.referents) != 1 or g.action == "place":
            return g
        for word, plain in redundant.variants(text):
            alt = self._core(plain, scene, start, notes)
            if alt.referents == g.referents and not alt.ambiguous and redundant.holds(
                    word, scene.by_id(alt.referents[0]).color):
                said = f"read without {word!r} as well: the same object, clearly, and it is {word}"
                return replace(alt, notes=alt.notes + (said,))
        return g

    def _moved(self, text: str, scene: Scene, start: float, notes: list[str]) -> Grounding | None:
        """A move whose destination the grammar does not read (grounders/adcg/moves.py), else None."""
        said = moves.take_and(text)
        under = moves.split_under(said)
        if under is not None:
            # the head without its 'below ...': read whole, a verbless line ("the block just below the top") comes back here
            head = self._object_of(moves.under_head(said), scene, start, notes)
            return replace(head, action="place", destination=None, relation="under", ambiguous=True, confidence=0.0,
                           reason=f"I can't put things under {under}: I'd have to lift it first. Say another place, "
                                  "e.g. next to it or on it")
        step = moves.split(said)
        if step is not None:
            return self._stepped(step, scene, start, notes)
        diagonal = moves.split_diagonal(said)
        if diagonal is not None:
            return self._diagonal(diagonal, scene, start, notes)
        gap = moves.split_gap(said)
        if gap is not None:
            return self._in_gap(gap, scene, start, notes)
        end = moves.split_end(said)
        if end is not None:
            return self._at_end(end, scene, start, notes)
        region = moves.split_region(said)
        if region is not None:
            head = self._object_of(region.head, scene, start, notes + [f"read the place '{region.phrase}'"])
            point = destinations.region(scene, region, _one(head, scene))
            return replace(head, action="place", destination={"position": point}, relation="in")
        onto = moves.split_onto(said)
        return self._onto(onto, scene, start, notes) if onto is not None else None

    def _onto(self, onto: moves.Onto, scene: Scene, start: float, notes: list[str], whole: bool = False) -> Grounding | None:
        """'put the block at the end of the row on top of the red one': the object and the landmark apart;
        None (the plain parse reads it) unless the object is found; a landmark not found asks where.
        `whole`: the landmark read with the whole reader (a loner word, a count), not one parse."""
        head = self._object_of(onto.head, scene, start, notes + [f"read the place 'on top of {onto.landmark}'"])
        if len(head.referents) != 1 or head.ambiguous:
            return None
        lm = (self._read if whole else self._core)(onto.landmark, scene, start, [])
        if not lm.referents or lm.ambiguous or set(lm.referents) & set(head.referents):
            return _ask_where(head, f"which one is '{onto.landmark}', to put it on?", relation="on")
        top = max((scene.by_id(i) for i in lm.referents), key=lambda o: o.position[2])
        return replace(head, action="place", destination={"object": top.id}, relation="on")

    def _onto_apart(self, g: Grounding, text: str, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """'put X on the lone block on the left' read as one parse that puts X on itself or cannot tell the place
        (words only a reader knows, in the landmark's description): X and the landmark read apart, each whole."""
        on = g.destination.get("object") if g.destination else None
        unclear = g.ambiguous and g.asks != ASKS_REFERENT and len(g.referents) == 1
        if g.action != "place" or not (on is not None and on in g.referents or unclear):
            return g
        onto = moves.split_onto_any(text)
        alt = self._onto(onto, scene, start, notes, whole=True) if onto is not None else None
        return alt if alt is not None and not alt.ambiguous else g

    def _object_of(self, head: str, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """The moved object's grounding from a move's words without the destination; its verb goes, since a
        place verb would take "at the front" as the destination."""
        words = head.split()
        if len(words) > 2 and words[-1] in ("down", "over", "back"):  # "put the red block down"
            words = words[:-1]
        np_text = " ".join(words[1:]) if len(words) > 1 and ACTION_WORDS.get(words[0]) == "place" else " ".join(words)
        # the whole reader a pick's description gets ("second from the left", "the far right end of the row",
        # "the lone green block", "the block that isn't red"): without a place verb no destination reader takes it
        return self._read(np_text, scene, start, notes)

    def _landmark(self, words: str, scene: Scene, start: float, direction: str | None,
                  moved: SceneObject | None) -> SceneObject | str:
        """The object a destination is measured from (a structure's member nearest the named side), or why not."""
        lm = self._core(words, scene, start, [])
        if not lm.referents or lm.ambiguous:
            return f"'{words}' fits more than one object; say which one" if lm.probabilities else \
                f"I can't find '{words}' to measure from"
        return landmark_points.anchor(scene, lm.referents, direction, moved)

    def _diagonal(self, d: moves.Diagonal, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """'place it diagonally behind the tower, corners touching': off one of the landmark's corners."""
        head = self._object_of(d.head, scene, start, notes + [f"read a diagonal from {d.landmark!r}"])
        moved = _one(head, scene)
        lm = self._landmark(d.landmark, scene, start, None, moved)
        if isinstance(lm, str):
            return _ask_where(head, lm)
        relation = "behind" if d.depth == "back" else "in front of" if d.depth == "front" else "next to"
        return replace(head, action="place", destination={"position": destinations.diagonal(scene, d, lm, moved)},
                       relation=relation)

    def _negated(self, neg: negation.Negated, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """What the positive part means among the candidates the excluded parts leave
        (grounders/adcg/negation.py): superlatives and ordinals rank among the rest."""
        notes = notes + [f"read the negation: not {neg.excluded!r}"]
        first = self._core(neg.positive, scene, start, notes)
        best = self._best(neg.positive, scene)
        if best is None or not (first.probabilities or first.referents):
            return first  # the positive part found nothing: its reason stands
        pool = exclusions.candidates(_patient(best), scene)
        outside = frozenset(o.id for o in scene.objects if o.id not in pool)
        excluded: set[int] = set()
        for part in neg.parts:
            if part.kind == "related":  # "not the ones near the mug": the landmark grounded, then each candidate so placed
                mark = self._core(part.phrase, scene, start, [])
                if len(mark.referents) == 1 and not mark.ambiguous:
                    excluded |= exclusions.related(part, pool, scene, mark.referents)
                    continue
                part = replace(part, kind="phrase", phrase=part.words)
            if part.kind != "phrase":
                excluded |= exclusions.removed(part, pool, scene)
                continue
            # grounded among the candidates; a named structure ("in the near row") among all, and all its members go
            gone = self._core(part.phrase, scene, start, [], exclude=frozenset() if part.whole else outside)
            if checks.asks_about_a_word(gone.reason):  # "not the 1 itself, the neighbour": rule 5 holds there too
                return replace(first, ambiguous=True, confidence=min(first.confidence, checks.UNSURE_CONFIDENCE),
                               reason=gone.reason)
            alike = set() if part.whole or len(gone.referents) > 1 else _alike(gone.probabilities)  # a set is itself
            excluded |= (set(gone.referents) | alike) & set(pool)
        if not excluded:
            return replace(first, notes=first.notes + (f"nothing fits {neg.excluded!r}, so nothing was excluded",))
        if not set(pool) - excluded:
            return replace(first, referents=(), probabilities={}, ambiguous=True, confidence=0.0,
                           reason=f"everything that fits {neg.positive!r} is {neg.excluded!r}")
        notes = notes + [f"excluded {', '.join(map(str, sorted(excluded)))} ({neg.excluded})"]
        g = self._core(neg.positive, scene, start, notes, exclude=frozenset(excluded))
        if g.referents and set(g.referents) & excluded:  # the search kept no survivor it could rank
            return replace(g, referents=(), ambiguous=True, confidence=0.0,
                           reason=f"everything that fits {neg.positive!r} is {neg.excluded!r}")
        survivors = [i for i, p in g.probabilities.items() if i not in excluded]
        if g.ambiguous and g.referents and not g.reason and (neg.any_ or len(g.referents) > 1 or len(survivors) == 1):
            # "any block but the green ones" (any will do), "the blocks except the blue one" (a set),
            # or one candidate left: nothing to ask
            why = "'any': chose one of those left" if neg.any_ and len(g.referents) == 1 else "one answer is left"
            g = replace(g, ambiguous=False, confidence=max(g.confidence, 0.5), notes=g.notes + (why,))
        return g

    def _under(self, under: beneath.Under, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """Among what the noun phrase fits, the object the landmark stands on (the highest below it)."""
        head = self._core(under.head, scene, start, notes + [f"read 'under {under.landmark}'"])
        landmark = self._read(under.landmark, scene, start, [])  # itself "under" another, or negated: read whole
        if len(landmark.referents) != 1 or landmark.ambiguous:  # "the white one, the white one on top": the plain parse
            landmark = self._core(under.landmark, scene, start, [])
        if len(landmark.referents) != 1 or landmark.ambiguous:
            return replace(head, referents=(), probabilities={}, ambiguous=True, confidence=0.0,
                           reason=f"which one is '{under.landmark}'?")
        top = scene.by_id(landmark.referents[0])
        pool = exclusions.candidates(_patient(self._best(under.head, scene)), scene)
        below = [scene.by_id(i) for i in pool if space.on_top(top, scene.by_id(i), space.ON_XY_MAX)]
        if not below:
            return replace(head, referents=(), probabilities={}, ambiguous=True, confidence=0.0,
                           reason=f"nothing that fits {under.head!r} is under {under.landmark!r}")
        best = max(below, key=lambda o: o.position[2])
        return replace(head, referents=(best.id,), probabilities={best.id: 1.0}, ambiguous=False, reason=None,
                       confidence=max(head.confidence, 0.9), notes=head.notes + (
                           f"{under.landmark!r} is object {top.id}; directly under it stands object {best.id}",))

    def _at_end(self, end: moves.AtEnd, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """'put X at the far end of the row': the spot one step past that end of the line."""
        head = self._object_of(end.head, scene, start, notes + [f"read the end of {end.line!r}"])
        words = end.line if end.line.split()[0] in ("the", "that", "this", "its") else f"the {end.line}"
        line = self._read(words, scene, start, [])  # the whole reader: "the diagonal", "the L's long arm"
        members = [scene.by_id(i) for i in _line_as_seen(scene, _coloured(scene, words.split(), line.referents))]
        if len(members) < 2:
            return _ask_where(head, f"I see no line of objects for '{end.line}'")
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
        elif moved is not None and abs(space.distance(a, moved) - space.distance(b, moved)) > END_LEAD:
            chosen = a if space.distance(a, moved) < space.distance(b, moved) else b  # the end it is nearer
        else:
            return _ask_where(head, f"which end of '{end.line}' do you mean?")
        rest = [o for o in members if o.id != chosen.id]
        before = min(rest, key=lambda o: math.dist(o.position[:2], chosen.position[:2]))
        point = destinations.line_end(chosen, before, _spacing(members))
        return replace(head, action="place", destination={"position": point}, relation="next to",
                       notes=head.notes + (f"the end of {end.line!r} is object {chosen.id}",))

    def _in_gap(self, gap: moves.InGap, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """'put X in the gap in the row': the middle of that line's one clear gap; with no line named, of
        the one line on the table that has a gap (grounders/adcg/line_gaps.py)."""
        head = self._object_of(gap.head, scene, start, notes + [f"read the gap in {gap.line or 'a line'!r}"])
        moved = {head.referents[0]} if len(head.referents) == 1 else set()
        if gap.line is None:  # a line of like objects over one whose far part is another colour or kind
            lines = [g.members for g in line_gaps.gapped_lines(Geometry(scene))]
            alike = [m for m in lines if len({(scene.by_id(i).kind, scene.by_id(i).color) for i in m}) == 1]
            lines = alike or lines
        else:
            line = self._read(gap.line, scene, start, [])
            lines = [_line_as_seen(scene, _coloured(scene, gap.line.split(), line.referents))] if line.referents else []
        points = [p for p in (destinations.gap_point(scene, [i for i in m if i not in moved]) for m in lines) if p]
        if len(points) != 1:
            return _ask_where(head, f"I see no gap in '{gap.line}'" if gap.line and not points else "which gap do you mean?")
        return replace(head, action="place", destination={"position": points[0]}, relation="in")

    def _stepped(self, step: moves.Stepped, scene: Scene, start: float, notes: list[str]) -> Grounding:
        """A move by a distance: the object from the instruction, the spot that far from the landmark (or itself)."""
        head = self._object_of(step.head, scene, start, notes + [f"read the distance '{step.phrase}'"])
        relation = SYMBOL_RELATIONS[_SIDE_OF_DIRECTION[step.direction]] if step.direction else "next to"
        moved = _one(head, scene)
        if step.landmark is not None:
            lm = self._landmark(step.landmark, scene, start, step.direction, moved)
            if isinstance(lm, str):
                return _ask_where(head, lm, relation=relation)
        elif moved is None:  # "slide it one block toward me": 'it' is the dialog's, so the spot is too
            return replace(head, action="place", destination=None, relation=relation, notes=head.notes + (
                f"the spot is {step.phrase} from the object the dialog resolves 'it' to",))
        else:
            lm = None
        point = destinations.stepped(scene, step, lm, moved)
        return replace(head, action="place", destination={"position": point}, relation=relation)

    def _plain(self, text: str, notes: list[str]) -> tuple[str, list[str]]:
        """The plain form the grammar reads (relative clauses, function words it never saw left out)."""
        said = text
        text = shorthand.plain(_relative_clause(structure_words.plain(text)))
        if structure_words.plain(said) != said:
            notes = list(notes) + [f"read {said!r} as {text!r}"]
        words = text.split()
        spare = [w for w in words if w in lx.FUNCTION_WORDS and w not in self._known]
        if spare and len(spare) < len(words):
            text = " ".join(w for w in words if w not in spare)
            notes = list(notes) + ["left out " + ", ".join(repr(w) for w in dict.fromkeys(spare))]
        return text, notes

    def _candidates(self, text: str, scene: Scene) -> list[int]:
        """The ids the noun phrase of `text`, read as people write it, compares (exclusions.candidates)."""
        norm = normalize(text, self._known, [o.label for o in scene.objects if o.label])
        return exclusions.candidates(_patient(self._best(mark_labels(norm.text, scene).text, scene)), scene)

    def _best(self, text: str, scene: Scene) -> Hyp | None:
        """The search's best hypothesis for `text` (the negation reads its candidates from it)."""
        an = self.model.analyze(self._plain(text, [])[0])
        return self.model.search(an.root, scene, self.config).best if an.root is not None and scene.objects else None

    def _core(self, text: str, scene: Scene, start: float, notes: list[str],
              exclude: frozenset[int] = frozenset()) -> Grounding:
        """Parse and search one normalized instruction, then check what it said against the answer.
        `exclude`: objects the command's noun phrase may not mean (a negation's).

        Function words the model never saw ("hmm", "which is", "there") carry no attribute; left in,
        they only break the parse, so they are left out, and a note says so."""
        text, notes = self._plain(text, notes)
        an = self.model.analyze(text)
        if checks.command_verb(an.words, self._known):  # "use the red block": the verb names no object
            notes = list(notes) + [f"read {an.words[0]!r} as the verb: it names no object"]
            an = self.model.analyze(" ".join(text.split()[1 + (an.words[1] == "me"):]))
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
        result = self.model.search(an.root, scene, replace(self.config, exclude=exclude) if exclude else self.config)
        if not result.finished:
            notes.append("search did not finish within its time cap")
        notes.append(f"{self.config.mode} searched {result.n_symbols} symbols")
        best = result.best
        answer = answer_of(best)
        patient = _patient(best)
        probs = _probabilities(patient)
        referents = tuple(answer.referents)
        ambiguous, share, fit = _ambiguity(patient, probs, referents)
        other = None if ambiguous else rivals.rival(result.hyps, best, patient, _patient, AMBIGUITY_RATIO, scene)
        if other is not None:  # two rows and "the row": noted; only the finished answer asks (rivals.py)
            notes.append(rivals.note(referents, patient.phrase.text(), other, patient))
        if ambiguous and patient is not None and patient.g.kind == "obj" and share > 0:
            tied = sorted(i for i, p in probs.items() if p >= AMBIGUITY_RATIO * share)
            said = [t.word for t in patient.phrase.all_tokens()]
            picked = ties.break_tie(said, tied, scene)
            near = ties.landmark_of(said) if picked is None else None
            if near is not None:
                landmark = self._core(" ".join(near[1]), scene, start, [])
                stated = {COLOR_WORDS[w] for w in near[1] if w in COLOR_WORDS}
                if (landmark.referents and not landmark.ambiguous  # and its stated colour holds (rule 5)
                        and all(not stated or scene.by_id(i).color in stated for i in landmark.referents)):
                    picked = ties.landmark_tie(said, tied, landmark.referents, scene)
            if picked is not None and (patient.p >= 0.5 or len(tied) > 1):
                chosen, why = picked
                mass = sum(probs[i] for i in tied)
                probs = {i: (mass if i == chosen else p) for i, p in probs.items() if i == chosen or i not in tied}
                referents, share, ambiguous = (chosen,), mass, False
                notes.append(why)
        self.last_confidence_inputs = (share, fit)  # for calibrate.py
        confidence = round(calibrate.apply((share, fit), self._calibration), 4) if referents else 0.0
        destination, relation = _destination(best, scene, scene.by_id(referents[0]) if len(referents) == 1 else None)
        reason, object_unclear = None, ambiguous
        weak, unclear, unpaired = _weak_destination(best), _unclear_conjunct(best), _unpaired(best)
        if weak and self._picks_out(weak, best, scene, start):
            notes.append(f"'{weak}' read alone picks out the same object: it is the place")
            weak = None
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
        place_reasons = {reason} if reason else set()
        if not referents and not (patient is not None and patient.g.kind == "it"):
            reason = "I could not tell which object you mean; name it, e.g. 'the red block'"
            ambiguous = True
        if best is not None:
            said = (checks.unread_words(best, unknown, notes, scene) or checks.structure_words_off_structure(best)
                    or checks.overridden(best, scene) or checks.contradicted_side(best, scene))
            if said and not reason:
                reason, ambiguous, confidence = said, True, min(confidence, checks.UNSURE_CONFIDENCE)
        about_place = reason in place_reasons and len(referents) == 1 and not object_unclear
        return Grounding(text=text[:400], grounder=self.name, referents=referents, probabilities=probs,
                         action=answer.action, destination=destination, relation=relation, ambiguous=ambiguous,
                         reason=reason, confidence=confidence, seconds=time.perf_counter() - start,
                         phrases=_phrase_tree(best) if best is not None else None, notes=tuple(notes),
                         asks=None if not ambiguous else ASKS_DESTINATION if about_place else ASKS_REFERENT)

    def _picks_out(self, words: str, best: Hyp, scene: Scene, start: float) -> bool:
        """Whether a destination's landmark words, grounded alone, name just the object the move's
        parse put there ("on the big red one" where no red one is large: the factor fits 'big' weakly,
        the words alone, read with relative sizes and ties, still pick that one out)."""
        pp = next((h for h in best.children if h.phrase.label == "PP"), None)
        lm = pp.children[0].g if pp is not None and pp.children else None
        if lm is not None and lm.kind == "objs" and len(lm.objects()) == 2:  # "between the two bottles"
            return _names_the_pair(self._core(words, scene, start, []), lm.objects())
        if lm is None or lm.kind != "obj":
            return False
        alone = self._core(words, scene, start, [])
        return alone.referents == (lm.value,) and not alone.ambiguous and not alone.reason

    def describe(self, obj: SceneObject, scene: Scene) -> str:
        return describe(obj, scene)

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        return describe_relation(obj, other, scene)


def _ask_where(head: Grounding, reason: str, **kw) -> Grounding:
    """A move whose place is unclear: it asks about the place where the moved object is clear
    (ASKS_DESTINATION), else about the object first."""
    asks = ASKS_DESTINATION if len(head.referents) == 1 and not head.ambiguous else ASKS_REFERENT
    return replace(head, action="place", destination=None, ambiguous=True, confidence=0.0, reason=reason, asks=asks, **kw)


PAIR_LEAD = 3.0  # how many times every other object's share each of a plural's two must hold to be "the two"


def _names_the_pair(alone: Grounding, pair: tuple[int, ...]) -> bool:
    """Whether a plural read alone ("the two bottles", "both mugs", "the red ones") names just these two:
    they are its referents and each holds PAIR_LEAD times the share of any other object (a plural of two
    fits both alike, which the search's set factor scores low, but the words leave no choice)."""
    if set(alone.referents) != set(pair) or alone.reason:  # a reason: a stated colour or kind the answer lacks
        return False
    others = [p for i, p in alone.probabilities.items() if i not in pair]
    return all(alone.probabilities.get(i, 0.0) >= PAIR_LEAD * max(others, default=0.0) for i in pair)


END_LEAD = 0.03  # metres: an end of a line nearer the moved object by this is "the end" when none is named


def _one(g: Grounding, scene: Scene) -> SceneObject | None:
    """The one object a grounding names, or None."""
    return scene.by_id(g.referents[0]) if len(g.referents) == 1 else None


_SIDE_OF_DIRECTION = {"left": "left_of", "right": "right_of", "front": "front_of", "back": "behind"}


_ATTRIBUTE = lx.alternation(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS) | set(lx.SIZE_SUPERLATIVES))  # "the cup that is smaller"
_KIND = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
# "the block that is red" -> "the red block"; "the mug which is on the left" -> "the mug on the left"
_ATTRIBUTE_CLAUSE = re.compile(rf"\b({_KIND})\s+(?:that|which)\s+(?:is|are|'s)\s+((?:(?:{_ATTRIBUTE})\s*)+)(?=$|\s+(?:and|then|,))")
# "the mug that is the closest to you": the superlative's own "the" goes with the clause
_CLAUSE = re.compile(r"\b(?:that|which|who)\s+(?:is|are|'s)\s+(?!not\b|n't\b)(?:the\s+(?=(?:very\s+)?[a-z]+(?:est|most)\b))?")
# "on the far right" is the extreme right, not the far-and-right corner ("the far right corner" is)
_FAR_SIDE = re.compile(r"\b(?:far|very|extreme)\s+(left|right)\b(?!\s*(?:-\s*)?(?:hand\s+)?corner)")


_CONTAINER_WORDS = lx.alternation(lx.CONTAINER_WORDS)
_CONTAINER = re.compile(rf"\b(?:{_CONTAINER_WORDS})\b")
_LEADING_PREPOSITION = re.compile(r"^(?:in|from|of|on|along|at|for|within)\s+")
_BACK_REFERENCE = re.compile(r"\s+(?:there|of it|in it|from it|of that|in that|on it|of them)\b")
_NEGATED = re.compile(r"\b(?:not|except|excluding|but|neither|nor|isnt|arent)\b|n't\b")
_NEXT_STEP = re.compile(r"^(?:then|and|after|before|next)\b|^(?:but|though|although|except|and)?\s*(?:(?:is|are)\s+)?not\b|^except\b"
                        r"|^(?:(?:but|and)\s+)?(?:isn't|isnt|aren't|arent|neither|nor|excluding|besides|apart\s+from|other\s+than)\b")


_VERB_AFTER_STRUCTURE = re.compile(
    rf"^((?:in|from|of|out\s+of|among|along)\s+(?:the|that|this)\s+[^,]*?\b(?:{_CONTAINER_WORDS})\b[^,]*?)\s+"
    rf"(?=(?:(?:please|pls|now|then)\s+)?(?:{lx.verb_alternation(exclude=lx.CONTAINER_WORDS)})\b)")


def structure_first(text: str) -> str:
    """'the tall tower, the top block' -> 'the top block in the tall tower': people name the
    structure first and the member after it; the grammar names the member first. Applies to a
    comma-separated part that names a structure and no action, followed by parts that name none
    (the command said straight after the structure is a part of its own: "from the back row take ...")."""
    parts = [p.strip() for p in _VERB_AFTER_STRUCTURE.sub(r"\1, ", text).split(",")]
    for i, part in enumerate(parts[:-1]):
        rest = ", ".join(parts[i + 1:])
        if (_CONTAINER.search(part) and not _CONTAINER.search(rest) and not _NEXT_STEP.match(rest)
                and not _NEGATED.search(part)
                and not any(w in lx.ACTION_WORDS and w not in lx.CONTAINER_WORDS for w in part.split())):
            where = _LEADING_PREPOSITION.sub('', part)
            if _NEGATED.search(rest) and len(parts) > i + 2:  # "X, pick a green block, though not ...": X is where
                return ", ".join(parts[:i] + [f"{parts[i + 1]} in {where}"] + parts[i + 2:])
            member = _BACK_REFERENCE.sub("", f" {rest} ").replace(" its ", " the ").strip()
            return ", ".join(parts[:i] + [f"{member} in {where}"])
    return text


def _relative_clause(text: str) -> str:
    """Plain forms the grammar reads: a relative clause ("the block that is red" -> "the red block") and an intensified side
    ("the far right" -> "the right")."""
    text = _ATTRIBUTE_CLAUSE.sub(lambda m: f"{m[2].strip()} {m[1]}", text)
    text = _FAR_SIDE.sub(r"\1", text)
    return _CLAUSE.sub("", text)


def _swap(text: str, word: str, replacement: str) -> str:
    return " ".join(replacement if w == word else w for w in text.split())


def _believed_colour(g: Grounding, colour: str | None, scene: Scene) -> Grounding:
    """A colour said with a hedge ("- the blue one, I think") checks the answer: the same colour is
    noted; another makes the grounding ask, since a stated colour is never overridden."""
    if colour is None or len(g.referents) != 1:
        return g
    obj = scene.by_id(g.referents[0])
    if obj.color == colour:
        return replace(g, notes=g.notes + (f"object {obj.id} is {colour}, as you thought",))
    return replace(g, ambiguous=True, confidence=0.0,
                   reason=f"the one I count is the {obj.color} {obj.kind}, not a {colour} one: is that the one you mean?")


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
        close = runner >= AMBIGUITY_RATIO * share or patient.p < 0.5
        return close and not lead.clear_lead(patient.object_probs, referents[0]), share, patient.p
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
        either = not turned and any(w in lx.LINE_WORDS for w in h.phrase.words)  # "the line": a row or a column
        heap = named[-1] == "tower" and any(w in ("pile", "piles") for w in h.phrase.words)  # a heap on the table too
        if h.g.kind != "container" or (h.g.value.type != named[-1] and not (either and h.g.value.type == "column")
                                       and not (heap and h.g.value.type == "group")):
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


def _destination(best: Hyp | None, scene: Scene, moved: SceneObject | None) -> tuple[dict | None, str | None]:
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
    if lm.kind == "obj" and rel in ("on", "in"):  # "in the bowl" is into it, not beside it
        return {"object": lm.value}, text
    if lm.kind == "container":
        members = _coloured(scene, pp.children[0].phrase.words, lm.value.members)
        top = max(members, key=lambda i: scene.by_id(i).position[2])
        if rel == "on" or (rel == "in" and lm.value.type == "tower"):  # "put it on / in the short tower": on its top
            return {"object": top}, "on"
        return {"position": landmark_points.beside_point(scene, members, SIDE_SYMBOLS.get(rel, space.NEXT_TO), moved)}, text
    if lm.kind == "obj":
        return {"position": landmark_points.beside_point(scene, (lm.value,), SIDE_SYMBOLS.get(rel, space.NEXT_TO), moved)}, text
    if lm.kind == "dir":
        return {"position": _region_point(scene, lm.value[0], lm.value[1])}, f"{text} the {lm.value[0]}"
    return None, None


def _colours_of(scene: Scene) -> dict[str, set[str]]:
    """Each kind on the table -> the colours it comes in there."""
    out: dict[str, set[str]] = {}
    for o in scene.objects:
        out.setdefault(o.kind, set()).add(o.color)
    return out


def _spacing(members: list[SceneObject]) -> float:
    """A line's median spacing between neighbours, centre to centre (its one wider gap does not count)."""
    gaps = sorted(min(math.dist(o.position[:2], q.position[:2]) for q in members if q is not o) for o in members)
    return gaps[(len(gaps) - 1) // 2]


def _line_as_seen(scene: Scene, ids: tuple[int, ...]) -> list[int]:
    """A line's members carried on past a wider gap by like objects (landmark_points.continued): the
    same kind, and the same colour where all its members share one."""
    objs = [scene.by_id(i) for i in ids]
    colours = {o.color for o in objs}
    alike = [o.id for o in scene.objects if o.kind in {m.kind for m in objs}
             and (len(colours) > 1 or o.color in colours)]
    return landmark_points.continued(scene, ids, alike)


def _coloured(scene: Scene, words: list[str], members: tuple[int, ...] | list[int]) -> tuple[int, ...]:
    """A structure's members, or, when its words name a colour its members lack ("the blue row" grounded
    to a red one), the objects of that colour: the landmark a destination is measured from must be the
    one named."""
    own = list(words)
    cut = next((k for k, w in enumerate(own) if k and w in RELATION_WORDS and w != "of"), len(own))
    named = {COLOR_WORDS[w] for w in own[:cut] if w in COLOR_WORDS}  # not a landmark's ("the row by the red mug")
    if not named or all(scene.by_id(i).color in named for i in members):
        return tuple(members)
    alike = tuple(o.id for o in scene.objects if o.color in named)
    return alike if len(alike) >= 2 else tuple(members)


def _region_point(scene: Scene, direction: str, frame: str) -> list[float]:
    return space.clamp_to_reach(*space.region_point(direction, scene.user, frame))


def _between_point(scene: Scene, ids: tuple[int, ...]) -> list[float] | None:
    """The midpoint of the pair (a plural's two farthest apart); None for fewer than two objects."""
    mid = space.midpoint([scene.by_id(i).position[:2] for i in ids])
    return space.clamp_to_reach(*mid) if mid is not None else None


def _phrase_tree(h: Hyp) -> PhraseGrounding:
    return PhraseGrounding(label=h.phrase.label, text=h.phrase.text(), span=h.phrase.span, grounding=str(h.g),
                           probability=float(h.p), children=tuple(_phrase_tree(c) for c in h.children))


__all__ = ["AdcgGrounder"]

"""What people add to a move's destination that names no other place, read as the plain form.

A correction in the same line ("two spaces to the right, no, just one space") replaces the
destination it corrects, and the object stays (`repair`).

"put it next to the mug on its left" is "put it left of the mug"; "in front of the bottle, in
front meaning toward me" and "... from my point of view" say the convention both grounders already
use (directions are the user's); "with a little gap", "about a centimetre away", "keeping the same
spacing as the others" say how a careful person sets it down, which is how the grounders place it
anyway (world/landmark_points.py, grounders/adcg/destinations.py); so do "touching it", "near to
it", "a hair apart" after a place already named. What the move makes ("so the row is five long",
"so it's three high"), a caution ("it shouldn't bump the bowl") and a stacking place said twice
("on the short tower, on top of the blue block there": the tower's top) add no place. "move X over
to the group and set it on Y" is "set X on Y"; "into", "inside of", "between of", "at right of",
"to top of" are the grammar's "in", "between", "right of", "on top of"; "the short one" after a
tower named is "the short tower". `tidy(text)` returns the plain text and a note per change; text
that is no place instruction comes back as it was. Input is normalized text (grounders/normalize.py:
lower case, no punctuation) or the raw line, whose commas (and dashes, where no self-repair needs
them as breaks) become spaces. Both grounders call it.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders.lexicon import ACTION_WORDS, CONTAINER_WORDS
from grounders.move_forms import command

_GAP_WORDS = r"(?:gap|space|room|bit\s+of\s+space)"
_SMALL = r"(?:a\s+)?(?:little|small|tiny|slight|narrow|bit\s+of\s+a|wee)?\s*"
_CM = (r"(?:about\s+|roughly\s+|around\s+|approximately\s+|just\s+)?(?:a|one|1|half\s+a|a\s+couple\s+of|a\s+few|two|2|couple\s+of)\s*"
       r"(?:centimetres?|centimeters?|cms?)")
_PLACED = re.compile(r"\b(?:in\s+front\s+of|behind|(?:left|right)\s+of|next\s+to|beside|on|onto|near|by|in)\s+\S")


# what names a place in a remark after one ("so it's touching the mug", "so it's two spaces left"): such a remark stays
_PLACE_WORD = re.compile(r"\b(?:on|onto|in|into|at|next|beside|behind|front|left|right|between|near|by|against|touch\w*|end|top|"
                         r"edge|corner|middle|centre|center|high|tall|long|gap|spaces?|blocks?|cm|line|row|column|stack|tower|"
                         r"level|square|straight|flush|apart|away|closer|nearer|further|farther|over|past|beyond|toward\w*)\b")


def _after_distance(m: re.Match) -> str:
    """A remark after a distance ("... past the end of its row") goes: the distance says where."""
    return "" if _DISTANCE.search(m.string[:m.start()]) else m.group(0)


def _if_placed(m: re.Match) -> str:
    """A remark that restates closeness ("near to it", "touching it") goes only after a place already named."""
    return "" if _PLACED.search(m.string[:m.start()]) else m.group(0)


# Each (pattern, replacement, note): applied in order, each once over the whole text; a callable
# replacement is re.sub's.
_RULES: list[tuple[re.Pattern, object, str]] = [
    # the gap the move leaves, said as its outcome ("so there's a little gap")
    (re.compile(r"\s+so\s+(?:that\s+)?there(?:'s|\s+is)\s+(?:a\s+)?(?:small\s+|little\s+|tiny\s+|bit\s+of\s+a\s+)?(?:gap|space)"
                r"(?:\s+\w+){0,3}$"), "", "a small gap"),
    # closeness said again after the place: a careful person sets it down touching or about a centimetre off
    (re.compile(r"\s+(?:a\s+)?(?:hair|whisker|tiny\s+bit|little\s+bit|bit|touch)\s+(?:apart|away|off)(?:\s+not\s+touching)?$|"
                r"\s+(?:but\s+)?not\s+(?:quite\s+)?touching(?:\s+(?:it|them))?$"), _if_placed, "a small gap"),
    (re.compile(r"(?<!corner)(?<!corners)\s+(?:and\s+)?(?:just\s+|lightly\s+|gently\s+)?(?:(?:nearly|almost|not\s+quite|just\s+about)\s+)?"
                r"(?:touching|touch)(?:\s+(?:to\s+)?(?:it|them|each\s+other|that\s+one))?(?:\s+or\s+(?:nearly|almost)(?:\s+so)?)?$"),
     _if_placed, "touching"),
    (re.compile(r"\s+(?:(?:quite|very|really)\s+)?(?:near|close|next)(?:\s+to)?\s+(?:it|them|that\s+one)$"), _if_placed, "close to it"),
    # what the move makes, said after the place ("so the row is five long", "so it's three high")
    (re.compile(r"\s+so\s+(?:that\s+)?(?:it|they|the\s+\w+|both\s+\w+|that\s+(?:little\s+)?\w+|the\s+(?:little\s+|short\s+|tall\s+)?\w+)"
                r"(?:'s|\s+is|\s+are|\s+becomes?|\s+ends?\s+up|\s+will\s+be|\s+gets?)\s+(?:now\s+|then\s+)?(?:\w+\s+)?"
                r"(?:blocks?\s+)?(?:high|tall|long)$"), "", "what the move makes"),
    (re.compile(r"\s+it's\s+already\s+\w+\s+(?:blocks?\s+)?(?:high|tall|long)(?=\s|$)"), "", "what the move makes"),
    (re.compile(r"\s+(?:so\s+(?:that\s+)?there(?:'s|\s+is)\s+no\s+(?:big\s+|more\s+)?gap(?:\s+any\s*more)?|(?:and\s+)?closing\s+the\s+gap)$"),
     "", "what the move makes"),
    (re.compile(r"\s+(?:like|as|i\s+mean|so)?\s*(?:in\s+)?(?:the\s+)?next\s+(?:slot|spot|space|place|position)(?:\s+(?:over|along|on|up|down))?$|"
                r"\s+(?:like|as)\s+(?:the\s+)?next\s+(?:one|block)(?:\s+(?:of|in)\s+the\s+(?:row|line|column))?$|"
                r"\s+(?:the\s+)?next\s+(?:one|block)\s+(?:of|in)\s+the\s+(?:row|line|column)$"), "", "the line's spacing"),
    # "between the bottle and the mug, halfway": between is halfway
    (re.compile(r"(\bbetween\s+.+?)\s+(?:(?:right|exactly|just)\s+)?(?:halfway|half\s+way|midway|in\s+the\s+(?:middle|centre|center)"
                r"(?:\s+of\s+them)?|equally\s+(?:spaced|apart)|evenly(?:\s+spaced)?)(?=\s|$)"), r"\1", "between is halfway"),
    # why, said after the place: "so it's keeping them both company", "so it can see the others"
    (re.compile(r"\s+so\s+(?:that\s+)?(?:it|they|he|she)(?:'s|\s+is|\s+are|\s+can|\s+will|\s+won't|\s+doesn't|\s+isn't)?\s+(?P<tail>.+)$"),
     lambda m: "" if re.search(rf"{_PLACED.pattern}|\bbetween\s+\S", m.string[:m.start()]) and not _PLACE_WORD.search(m["tail"])
     else m.group(0), "why, not where"),
    # how to set it down, said after the place: "nice and square", "neatly", "good and straight on top"
    (re.compile(r"(?:\s+(?:and\s+)?(?:(?:nice|good|nice\s+and|good\s+and|all)\s+(?:square|neat|straight|tidy|snug|gentle|gently|easy|slow|"
                r"flush)|neatly|squarely|tidily|snugly|carefully|gently|softly|slowly|nicely|dead\s+straight|square\s+on)"
                r"(?:\s+(?:on\s+(?:it|top)|please|now|like\s+that|there))?)+$"), "", "how to set it down"),
    # politeness after the place ("..., if you please", "if you would", "if you don't mind"; "please" itself the normalizer drops)
    (re.compile(r"\s+if\s+you(?:\s+(?:please|would|will|could|can|don't\s+mind|do\s+not\s+mind|wouldn't\s+mind|would\s+be\s+so\s+kind))?$"),
     "", ""),
    # a caution, not a place: "just a nudge, it shouldn't bump the bowl"
    (re.compile(r"\s+(?:just\s+)?a\s+(?:little\s+|tiny\s+|small\s+)?(?:nudge|bit)(?=\s|$)|\s+(?:it|but|and)\s+(?:should\s*n't|shouldn't|"
                r"should\s+not|must\s*n't|mustn't|must\s+not|does\s*n't|doesn't|do\s+not|don't|can't|cannot)\s+\w+.*$"), "", "a caution"),
    # "two blocks' worth further right, out past the end of its row": the distance says where
    (re.compile(r"\b(blocks?|spaces?|cubes?)'?\s*(?:'s\s+)?worth\b"), r"\1", ""),
    (re.compile(r"\s+(?:out\s+)?(?:past|beyond)\s+the\s+end(?:\s+of\s+(?:its|the|that)\s+\w+)?$"), _after_distance, "the distance says where"),
    (re.compile(r"\s+so\s+(?:that\s+)?(?:it|the\s+(?:\w+\s+)?\w+)\s+(?:has|have|holds|makes|gets)\s+\w+(?:\s+(?:blocks?|in\s+it))?$"), "",
     "what the move makes"),
    (re.compile(r"(\bend\s+of\s+.+?)\s+(?:(?:so\s+(?:that\s+)?it\s+)?(?:sits|is|'s)\s+)?(?:flush\s+|up\s+)?(?:touching|against)\s+"
                r"(?!(?:the|that|this|its)\s+(?:[\w-]+\s+){0,2}?end\s+of\b).+$"), r"\1", "the line's spacing"),
    # "move X so it's right beside Y": the place after "so it is"
    (re.compile(r"\bso\s+(?:that\s+)?(?:it|they)(?:'s|\s+is|\s+are|\s+sits|\s+ends\s+up|\s+stands|\s+lies)\s+(?=(?:right\s+|just\s+|"
                r"directly\s+)?(?:in\s+front\s+of|behind|(?:to\s+the\s+)?(?:left|right)\s+of|next\s+to|beside|on\s+top\s+of|between|"
                r"(?:at|on|against|up\s+against)\s+the\s+(?:[\w-]+\s+){0,2}?end\s+of)\b)"),
     "", ""),
    # "at the far end of the diagonal, one step past the last red": the end's next slot, said again
    (re.compile(r"(\bend\s+of\s+.+?)\s+(?:just\s+)?(?:one|a|1)\s+(?:step|space|slot|spot|block|place)\s+(?:on\s+)?(?:past|beyond|after|"
                r"from|on\s+from)\s+(?:the\s+)?(?:last|end|final|end\s+one)\b.*$"), r"\1", "the line's spacing"),
    # the place words people use for the grammar's: "into" and "inside of" are in, "between of" is between
    (re.compile(r"\binto\b"), "in", ""),
    (re.compile(r"\b(between|behind|beside)\s+of\b"), r"\1", ""),
    (re.compile(r"\binside(?:\s+of)?\b"), "in", ""),
    (re.compile(r"\bat\s+(?:the\s+)?(left|right)\s+of\b"), r"\1 of", ""),
    (re.compile(r"\b(?:to|on)\s+the\s+top\s+of\b|\bto\s+top\s+of\b"), "on top of", ""),
    # "one space backward, away from me", "forward one block, toward me": the direction said twice
    (re.compile(r"\b(?:backwards?|back|forwards?)\s+(?=(?:away\s+from|towards?|closer\s+to)\s+me$)"), "", ""),
    (re.compile(r"\b(?:backwards?|forwards?)\s+(?=(?:by\s+)?(?:\d+|one|two|three|a|half\s+a)\s+(?:spaces?|blocks?|cm|steps?|spots?)\s+"
                r"(?:away\s+from|towards?|closer\s+to)\s+me$)"), "", ""),
    # "toward the front edge of the table", "towards the back left corner": to that part of the table
    (re.compile(r"\btowards?\s+(?=the\s+(?:(?:far|near|front|back|rear|top|bottom|left|right)[\s-]+){1,2}(?:hand\s+)?(?:edge|side|corner)\b)"),
     "to ", ""),
    # a stacking place said again: "on the short tower, on top of the blue block there" is the tower's top
    (re.compile(r"(?P<first>\b(?:on\s+top\s+of|onto|on)\s+(?:the|that)\s+(?:\w+\s+){0,3}?(?:tower|stack|pile))\s+"
                r"(?:(?:like\s+|i\s+mean\s+)?(?:right|just)\s+(?:on\s+top\s+of|onto|on)\s+.+|(?:on\s+top\s+of|onto|on)\s+(?:the|that)\s+.+\s+there)$"),
     r"\g<first>", "the stack's top"),
    (re.compile(r"\b(?P<rel>on\s+top\s+of|onto|on)\s+the\s+(?:\w+\s+){1,2}?ones\s+(?P<s>the\s+(?:\w+\s+)?(?:tower|stack|pile))$"),
     r"\g<rel> \g<s>", "the stack's top"),
    # the gap a careful person leaves anyway
    (re.compile(rf"\s+(?:with|leaving|and\s+leave|leave)\s+{_SMALL}{_GAP_WORDS}(?:\s+between\s+(?:them|the\s+two|it\s+and\s+\w+))?"
                rf"(?:\s+{_CM})?(?=\s|$)"), "", "a small gap"),
    (re.compile(rf"\s+(?:with|leaving)\s+{_CM}(?:\s+(?:gap|of\s+space|between\s+them|away))?(?=\s|$)"), "", "a centimetre's gap"),
    (re.compile(rf"\s+{_CM}\s+(?:away|apart|gap|off)(?:\s+(?:from\s+)?(?:it|them))?(?!\s+from\b)(?=\s|$)"), "", "a centimetre's gap"),
    (re.compile(rf"\s+(?:a\s+)?(?:little|small|tiny|slight|narrow)\s+gap(?:\s+{_CM})?$"), "", "a small gap"),
    (re.compile(rf"\s+{_CM}$"), "", "a centimetre's gap"),
    # the line's own spacing is how a line's next slot is measured
    (re.compile(r"\s+(?:keeping|with|at|using|in)\s+(?:(?:roughly|about|approximately|more\s+or\s+less)\s+)?the\s+same\s+(?:spacing|gaps?|distance)(?:\s+as\s+(?:the\s+)?others?)?"
                r"(?:\s+(?:blocks|ones))?(?=\s|$)"), "", "the line's spacing"),
    # "keeping the spacing", "at the usual spacing", "at its spacing", "at the same sort of spacing"
    (re.compile(r",?\s+(?:and\s+)?(?:keeping|with|at|using|to)\s+(?:(?:roughly|about|approximately|more\s+or\s+less)\s+)?"
                r"(?:the|its|their)\s+(?:same\s+(?:sort\s+of\s+|kind\s+of\s+)?|usual\s+|normal\s+|regular\s+|own\s+|even\s+)?"
                r"spacing(?:\s+as\s+(?:the\s+)?others?)?(?=\s|$|[,.;])"), "", "the line's spacing"),
    (re.compile(r"\s+(?:so\s+(?:that\s+)?it\s+)?continu(?:ing|es)\s+the\s+(?:row|line|column|stack)"
                r"(?:\s+with\s+the\s+same\s+spacing)?(?=\s|$)"), "", "the line's spacing"),
    # the user's frame, said out loud
    (re.compile(r"\s+(?:from|by)\s+my\s+(?:point\s+of\s+view|perspective|view|side)|"
                r"(?:\s+(?:left|right|behind|in\s+front|front|back))?\s+(?:as\s+i\s+(?:see|look\s+at)\s+it|the\s+way\s+i\s+see\s+it)"
                r"(?:\s+from\s+(?:back\s+|over\s+|down\s+)?(?:here|there|where\s+i\s+(?:am|stand|sit)))?"), "", "your point of view"),
    (re.compile(r"(\b(?:to\s+the\s+)?(?:left|right)\s+of\s+(?:the\s+)?\w+(?:\s+\w+){0,3}?)\s+(?:my|your)\s+(?:left|right)(?=\s|$)"), r"\1",
     "your point of view"),
    (re.compile(r"\s+(?:in\s+front|front)\s+(?:meaning|means|as\s+in|i\s+mean)\s+(?:toward|towards|closer\s+to|nearer)\s+me"
                r"(?:\s+(?:the|on\s+the)\s+side\s+(?:nearer|nearest|closer|closest|near)(?:\s+to)?\s+(?:your\s+base|the\s+robot|me|you)\b)?"), "",
     "'in front' is toward you"),
    (re.compile(r"\s+by\s+(?:behind|back)\s+i\s+mean\s+(?:on\s+)?the\s+far\s+side(?:\s+of\s+it)?(?:\s+from\s+me)?"), "",
     "'behind' is away from you"),
    # "behind the teddy, on the side away from me": the side said again
    (re.compile(r"(\b(?:behind|in\s+front\s+of)\s+.+?)\s+on\s+the\s+(?:side|one)\s+(?:away\s+from|farthest\s+from|furthest\s+from|"
                r"(?:farther|further)\s+from|toward|towards|nearest(?:\s+to)?|closest(?:\s+to)?|nearer(?:\s+to)?|closer\s+to)\s+me\b"), r"\1",
     "the side said again"),
    (re.compile(r"(\bin\s+front\s+of\s+(?:the\s+)?\w+(?:\s+\w+){0,4}?)\s+(?:toward|towards|closer\s+to)\s+me(?=\s|$)"), r"\1",
     "'in front' is toward you"),
    (re.compile(r"(\bbehind\s+(?:the\s+)?\w+(?:\s+\w+)??)\s+away\s+from\s+me(?=\s|$)"), r"\1", "'behind' is away from you"),
    # "until it touches X": beside X, on the side it comes from
    (re.compile(r"\buntil\s+(?:it|they)(?:'s|\s+is|\s+are)?\s+(?:touch(?:es|ing)?|against|(?:right\s+)?next\s+to)\s+"), "next to ",
     "touching"),
    # the careful writer's words for the plain places: "adjacent to", "flush against", "to the immediate left of",
    # "at the midpoint between"
    (re.compile(r"\b(?:directly\s+|immediately\s+)?(?:adjacent\s+to|adjoining|abutting|alongside\s+of)\b"), "next to", ""),
    (re.compile(r"\bflush\s+(?:up\s+)?(?:against|with|to)\b"), "against", "touching"),
    (re.compile(r"\bto\s+the\s+(?:immediate|direct)\s+(left|right)\s+of\b"), r"\1 of", ""),
    (re.compile(r"\b(?:directly\s+|immediately\s+)(?=in\s+front\s+of\b|behind\b)"), "", ""),
    (re.compile(r"\b(?:at|to|in|on)\s+(?:the\s+)?(?:exact\s+)?(?:midpoint|mid-point|middle\s+point|halfway\s+point|half-way\s+point|"
                r"centre\s+point|center\s+point|point\s+halfway|position\s+halfway|spot\s+halfway)\s+(?:between|of)\b"), "between", ""),
    # "next to the mug, on the side toward me" is in front of it; "... on the side away from me" behind it
    (re.compile(r"\b(?:right\s+)?(?:next\s+to|beside|by)\s+(?P<lm>(?:the|that|this)\s+.+?)\s+(?:on|at)\s+the\s+(?:side|one)\s+"
                r"(?P<way>toward|towards|nearest|closest|nearer|closer|facing|near|away\s+from|farthest\s+from|furthest\s+from|"
                r"(?:farther|further)\s+from)(?:\s+to)?\s+(?P<who>me|you|the\s+robot)$"),
     lambda m: f"{'behind' if (m['who'] == 'me') == bool(re.match(r'away|farthest|furthest|farther|further', m['way'])) else 'in front of'} {m['lm']}",
     "the named side"),
    # "over by the pair of blue ones, like behind them": the second place says on which side of the first
    (re.compile(r"\b(?:over\s+)?(?:by|near|next\s+to|beside|to|towards?)\s+(?P<lm>(?:the|those|that|these)\s+.+?)\??\s+(?:(?:like|i\s+mean|"
                r"more\s+like|so|just)\s+)?(?P<rel>behind|in\s+front\s+of|(?:to\s+the\s+)?(?:left|right)\s+of|beside|next\s+to|"
                r"on\s+top\s+of|on)\s+(?:them|it|that|those|that\s+one)(?=\s|$)"), lambda m: f"{m['rel']} {m['lm']}", "the side said after"),
    (re.compile(r"(\bbehind\s+(?:the|those|that)\s+.+?)\s+(?:farther|further|far|away)\s+from\s+me$"), r"\1", "'behind' is away from you"),
    (re.compile(r"(\bin\s+front\s+of\s+(?:the|those|that)\s+.+?)\s+(?:closer|nearer|close|near)\s+to\s+me$"), r"\1", "'in front' is toward you"),
    # "up against the left side of X" is left of it, touching; "between the mug and me" is in front of it
    (re.compile(r"\b(?:right\s+|just\s+)?(?:up\s+)?against\s+(?:the\s+)?(?P<side>left|right|front|near|back|far)(?:\s+(?:hand\s+)?side)?"
                r"\s+of\b"), lambda m: _SIDE_RELATION[m["side"]], "touching"),
    (re.compile(r"\b(?:right\s+|just\s+)?(?:up\s+)?against\s+(?P<lm>(?:the|that|this)\s+(?:\w+\s+){0,3}?\w+)'s\s+(?P<side>left|right|front|"
                r"near|back|far)(?:\s+(?:hand\s+)?side)?(?=\s|$)"), lambda m: f"{_SIDE_RELATION[m['side']]} {m['lm']}", "touching"),
    (re.compile(r"(\bin\s+front\s+of\s+.+?)\s+between\s+(?:it|them|that\s+one|the\s+(?:\w+\s+){0,2}?\w+)\s+and\s+(?:me|myself)$"),
     r"\1", "'in front' is toward you"),
    (re.compile(r"\bbetween\s+(?P<lm>(?:the|that|this)\s+(?:\w+\s+){0,2}?\w+)\s+and\s+(?:me|myself)$|"
                r"\bbetween\s+me\s+and\s+(?P<lm2>(?:the|that|this)\s+.+)$"),
     lambda m: f"in front of {m['lm'] or m['lm2']}", "'between it and me' is in front of it"),
    (re.compile(r"\bbetween\s+(?P<lm>(?:the|that|this)\s+(?:\w+\s+){0,2}?\w+)\s+and\s+(?:you|the\s+robot|your\s+base)$"),
     lambda m: f"behind {m['lm']}", "'between it and you' is behind it"),
    # "between the pair of mugs", "behind the pair of blue ones": the two of them as the landmark
    (re.compile(r"\b(?P<rel>between|behind|in\s+front\s+of|next\s+to|beside|by|near|(?:left|right)\s+of)\s+(?:the|that|this)\s+"
                r"pair\s+of\s+(?!(?:the|them|those)\b)"), r"\g<rel> the two ", ""),
    # "in with the red ones", "among the others", "alongside the group": beside them
    (re.compile(r"\b(?:in\s+with|in\s+among|among(?:st)?|amid(?:st)?|together\s+with|along\s+with)\s+(?=(?:the|those|these|that)\s)"),
     "next to ", "beside them"),
    # "to a spot two blocks left of X", "in the place right behind X": the place is what follows
    (re.compile(r"\b(?:to|into|in|at|onto)\s+(?:a|the|some)\s+(?:spot|place|position|point)\s+(?:that(?:'s|\s+is)\s+|which\s+is\s+)?"
                r"(?=(?:\S+\s+(?:spaces?|blocks?|cm|centimet(?:re|er)s?|inch(?:es)?|block\s+widths?)\b)|(?:just\s+|right\s+)?"
                r"(?:(?:to\s+the\s+)?left|(?:to\s+the\s+)?right|behind|in\s+front|next\s+to|beside|between|near|by)\b)"), "", ""),
    # what the move makes, said as an order ("make it three high"), and a gap it leaves ("so there's a gap")
    (re.compile(r"\s+(?:and\s+|to\s+)?make\s+(?:it|that|them|the\s+\w+)\s+(?:\w+\s+)?(?:blocks?\s+|levels?\s+)?(?:high|tall|long)$"),
     "", "what the move makes"),
    (re.compile(r"(\b(?:on|onto|on\s+top\s+of)\s+.*\b(?:tower|stack|pile|one)\b.*?)\s+(?:and\s+)?make\s+(?:it|that)\s+"
                r"(?:two|three|four|five|six|seven|\d)$"), r"\1", "what the move makes"),
    (re.compile(r"\s+(?:that's|that\s+is|i\s+mean|meaning)\s+(?:\S+\s+){1,4}?(?:and\s+)?(?:not|no)\s+(?:more|further|farther|less)"
                r"(?:\s+than\s+that)?$|\s+(?:and\s+|but\s+)?(?:not|no)\s+(?:more|further|farther)(?:\s+than\s+that)?$"),
     "", "the distance says where"),
    # "next to X on its left" names the side ("on mug left side": the landmark's noun for 'its')
    (re.compile(r"\b(?:right\s+)?(?:next\s+to|beside|by|(?:up\s+)?against|touching)\s+(?P<lm>.+?)\s+(?:to\s+its|on\s+(?:its|my|the|his|her|\w+(?='?s?\s+\w+\s+side)))'?s?\s+(?P<side>left|right|far|"
                r"near|back|front)(?:\s+(?:hand\s+)?side)?(?:\s+of\s+(?:it|them|(?P=lm)))?(?=\s|$)"), "SIDE", "the named side"),
    # "beside the bowl on my side (of it)" is in front of it, toward me; "on your side" behind it
    (re.compile(r"\b(?:right\s+)?(?:next\s+to|beside|by|(?:up\s+)?against|touching)\s+(?P<lm>.+?)\s+on\s+(?P<who>my|your|the\s+robot's)\s+side"
                r"(?:\s+of\s+(?:it|them|(?P=lm)))?$"), lambda m: f"{'in front of' if m['who'] == 'my' else 'behind'} {m['lm']}", "the named side"),
    # "in front of the mug, a block's width away from it": the distance on that side
    (re.compile(r"\b(?P<rel>in\s+front\s+of|behind|(?:to\s+the\s+)?(?:left|right)\s+of)\s+(?P<lm>.+?)\s+(?:about\s+|roughly\s+)?"
                r"(?P<amt>(?:a|one|two|three|\d+(?:\.\d+)?)\s*(?:block's\s+width|block\s+widths?|cm|centimet(?:re|er)s?|"
                r"spaces?|blocks?|block\s+lengths?))\s+(?:away|apart)(?:\s+from\s+it)?$"), "AMOUNT", "the distance on that side"),
    # "the end of the row on the right side", "the end of the green row, the right end": its right end
    (re.compile(r"\bend\s+of\s+(?P<line>.+?)\s+on\s+(?:the|its)\s+(?P<w>left|right|far|near)(?:\s+(?:hand\s+)?side)?$"),
     "END", "the named end"),
    (re.compile(r"\bend\s+of\s+(?P<line>.+?)\s+(?:the|its)\s+(?P<w>left|right|far|near)(?:\s+hand)?\s+end$"), "END",
     "the named end"),
    # "directly in front of", "immediately left of": the careful spot is the plain one
    (re.compile(r"\b(?:directly|immediately|exactly|just|right|square|squarely|dead|bang|straight)\s+(?=in\s+front\s+of|behind|to\s+the\s+(?:left|right)\s+of|"
                r"(?:left|right)\s+of|next\s+to|beside|on\s+top\s+of)"), "", ""),
]
# A self-repair: what follows the last of these replaces what it corrects ("two spaces right, no, one space").
_REPAIR = re.compile(r"\s(?:hmm\s+)?(?:no|nope|nah|sorry|oops|wait|actually|rather|or\s+rather|i\s+mean|scratch\s+that|"
                     r"i(?:'ve|\s+have)?\s+changed\s+my\s+mind)(?:\s+(?:no|wait|actually|sorry|i(?:'ve|\s+have)?\s+changed"
                     r"\s+my\s+mind|i\s+mean|make\s+(?:it|that)|there's\s+no\s+room(?:\s+there)?|that\s+won't\s+fit))*\s")
_COUNT = r"(?:\d+(?:\.\d+)?|one|two|three|four|five|a|a\s+couple\s+of|half\s+a)"
_DISTANCE = re.compile(rf"\b{_COUNT}\s*(?:spaces?|blocks?|spots?|steps?|cm|centimet(?:re|er)s?|mm|inch(?:es)?|"
                       r"block's\s+width|block\s+widths?|block\s+lengths?|(?:hand|finger)(?:'s|s)?\s+(?:width|breadth))\b")
_RELATION = re.compile(r"\b(?:so\s+(?:that\s+)?it\b|on\s+top\s+of|onto|on|into|inside|in\s+front\s+of|in|next\s+to|beside|"
                       r"behind|between|(?:to\s+the\s+)?(?:left|right)\s+of|at|to|diagonally|near)\b")
_RETOLD = re.compile(r"^(?:.*?\s)?(?:put|place|move|set|drop|slide|shift|stick)\s+(?:it|that|this|that\s+one|this\s+one)\s+(?P<d>.+)$")


_TOUCHING = re.compile(r"\s+so\s+(?:that\s+)?it\s+(?:ends\s+up\s+|is\s+)?(?:touching|touches|against)\s+.+$")
_OFF = re.compile(r"\boff\s+(?:of\s+)?(?=the\b)")
_INSIDE = re.compile(r"\binside\s+(?:of\s+)?(?=the\b)")


def _destination_start(head: str) -> int | None:
    """Where a place instruction's destination begins: 'so it ...', a distance, else its last relation word."""
    so = re.search(r"\bso\s+(?:that\s+)?it\b", head)
    if so:
        return so.start()
    dist = _DISTANCE.search(head)
    if dist:
        return dist.start()
    starts = [m.start() for m in _RELATION.finditer(head) if m.start() > len(head.split()[0])]
    return starts[-1] if starts else None


def repair(text: str) -> str:
    """'move X two spaces right no one space right' -> 'move X one space right'; '... no, put it on Y' ->
    '... on Y' (the object stays); text without a repair of its destination comes back as it was."""
    marks = list(_REPAIR.finditer(f" {text} "))
    if not marks:
        return text
    m = marks[-1]
    first, fix = text[:max(m.start() - 1, 0)].strip(), f" {text} "[m.end():].strip()
    fix = re.sub(r"\binstead\b", "", fix).strip()
    fix = re.sub(r"^(?:(?:just|only|actually|rather|more\s+like|make\s+(?:it|that))\s+)+", "", fix)  # "no, just one space"
    retold = _RETOLD.match(fix)
    fix = retold["d"] if retold else fix
    if not first or not fix or not (_DISTANCE.match(fix) or _RELATION.match(fix)):
        return text
    cut = _destination_start(first)
    return f"{first[:cut].strip()} {fix}" if cut else text


_SIDE_RELATION = {"left": "left of", "right": "right of", "far": "behind", "back": "behind", "near": "in front of",
                  "front": "in front of"}


# "move X over to the group and set it on top of the block nearest me": the second place says where
_MOVE_AND = re.compile(r"^(?P<obj>\w+\s+.+?)\s+(?:(?:over|across|back)\s+)?(?:(?P<src>out\s+of|off(?:\s+of)?|from|away\s+from)|"
                       r"to|toward|towards|into|in)\s+(?P<first>.+?)\s+and\s+(?:then\s+)?(?P<verb>\w+)\s+(?:it|that|this|them)\s+"
                       r"(?:(?:right|just|directly)\s+)?(?P<rest>.+)$")


def _second_place(text: str) -> str:
    """'move X to the group and set it on Y' -> 'set X on Y'; 'move X out of the group and set it on Y' ->
    'set X from the group on Y' (where it stands says which); else `text`."""
    m = _MOVE_AND.match(text)
    if not m or ACTION_WORDS.get(m["verb"]) != "place" or not _PLACED.match(m["rest"]) \
            or ACTION_WORDS.get(text.split()[0]) != "place":
        return text
    source = f" from {m['first']}" if m["src"] else ""
    return f"{m['verb']} {m['obj'].split(' ', 1)[1]}{source} {m['rest']}"


_OPENING = {"please", "pls", "could", "can", "would", "will", "you", "now", "ok", "okay", "robot", "hey", "kindly", "then"}
_TAKE_AND = re.compile(r"^(?:take|grab|pick|get|lift|fetch|grasp)\s.+?\sand\s+(?:then\s+)?(?P<verb>\w+)\s+(?:it|that|this)\b")


def _structure_named(words: list[str], at: int) -> bool:
    """Whether a place verb that is also a structure's noun names the structure ("stack on my right, middle
    one", "stack, top block"): a comma after it, or a place word with no object between."""
    word, after = words[at], (words[at + 1] if at + 1 < len(words) else None)
    return word.strip(",") in CONTAINER_WORDS and (word.endswith(",") or after in _STRUCTURE_PLACE)


_STRUCTURE_PLACE = {"on", "at", "by", "near", "nearest", "closest", "in", "to", "of", "left", "right", "furthest",
                    "farthest", "over", "behind"}


def _is_place(text: str) -> bool:
    """A place instruction: a place verb first (after a polite opening), or 'take X and put it ...'."""
    words = text.split()
    lead = next((w for w in words if w.strip(",") not in _OPENING), None)
    if lead is not None and ACTION_WORDS.get(lead) == "place":
        return not _structure_named(words, words.index(lead))
    m = _TAKE_AND.match(" ".join(w for w in words if w.strip(",") not in _OPENING))
    return bool(m) and ACTION_WORDS.get(m["verb"]) == "place"


# "put the tall tower's top on the short one": a structure's size word with 'one' stands for that structure
_ONE_FOR_STRUCTURE = re.compile(
    r"^(?P<pre>.*\b(?P<noun>tower|stack|pile|row|column|line)(?:s|'s)?\b.*\b(?:on|onto|on\s+top\s+of|next\s+to|beside|to|end\s+of|"
    r"behind|in\s+front\s+of|left\s+of|right\s+of)\s+the\s+(?:short|shorter|shortest|tall|taller|tallest|long|longer|longest|low|"
    r"lower|high|higher|other)\s+)one$")


_KINDS = lx.alternation((w for w, k in lx.KIND_WORDS.items() if k != "block"))
_SAYS = lx.alternation({*lx.COLOR_WORDS, *lx.SIZE_WORDS})
# "set the orange duck in front of the yellow one": 'one' in the place is the moved object's kind, the yellow duck
_ONE_FOR_KIND = re.compile(rf"^(?P<verb>\w+)\s+(?:the|that|this|a|an|my)\s+(?:\w+\s+){{0,3}}?(?P<kind>{_KINDS})\b(?P<mid>.*\b"
                           rf"(?:on|onto|on\s+top\s+of|next\s+to|beside|by|behind|in\s+front\s+of|left\s+of|right\s+of|near|"
                           rf"between|against)\s+the\s+(?:(?:{_SAYS})\s+){{1,2}})one(?P<rest>(?:\s+and\s+.+)?)$")


def one_for_kind(text: str, colours_of: dict[str, set[str]]) -> tuple[str, tuple[str, ...]]:
    """'set the orange duck in front of the yellow one' -> '... the yellow duck' (and a note), where the
    scene has a duck of each colour said (`colours_of`: kind -> the colours it comes in there); else `text`.
    A place naming a structure keeps its 'one' ("the short one" is the other tower, below)."""
    m = _ONE_FOR_KIND.match(text)
    if m is None or lx.ACTION_WORDS.get(m["verb"]) != "place" or re.search(rf"\b(?:{'|'.join(lx.CONTAINER_WORDS)})\b", text):
        return text, ()
    kind = lx.KIND_WORDS[m["kind"]]
    said = {lx.COLOR_WORDS[w] for w in m["mid"].split()[-3:] if w in lx.COLOR_WORDS}
    if not said <= colours_of.get(kind, set()):
        return text, ()
    return f"{text[:m.end('mid')]}{m['kind']}{m['rest']}", ("read 'one' in the place as the moved object's kind",)


# "move X from the left end of the back row over to the other end": the other end of that row
_OTHER_END = re.compile(r"^(?P<pre>.*\bend\s+of\s+(?P<line>(?:the|that)\s+(?:\w+\s+){0,2}?(?:row|line|column)s?)\b.*\bto\s+the\s+"
                        r"(?:other|opposite)\s+end)(?:\s+(?:just\s+)?(?:past|beyond|after)\s+(?:the\s+)?(?:\S+\s+){0,2}\S+)?$")


def tidy(text: str, keep_asides: bool = False) -> tuple[str, tuple[str, ...]]:
    """(plain text, notes) for a place instruction; `text` unchanged otherwise (see the module docstring).
    `keep_asides`: an aside set off by a pair of dashes ("X - the one on my left - and put it ...") stays
    marked, for the readers of asides that run after this."""
    text, formed = command(text)  # "would you mind moving X ...", "at the end of the row, put X"
    if not _is_place(text):
        return text, formed
    notes: list[str] = []
    text = _unpunctuated(text, keep_asides and len(_DASH.findall(text)) >= 2)
    text, said = _second_place(text), text
    if text != said:
        notes.append("the second place")
    text, notes = _apply(text, notes)  # the glosses first: "by behind I mean ..." is no correction
    touching = _TOUCHING.search(text)
    if touching and _DISTANCE.search(text[:touching.start()]):  # "one space left, so it ends up touching the 1"
        text = text[:touching.start()]
        notes.append("the distance says where")
    fixed = repair(text)
    corrected = fixed != text
    text = _OFF.sub("from ", fixed)  # "put the T off the end of the row on the tower": where it stands now
    text = _INSIDE.sub("in ", text)
    text, notes = _apply(text, notes)
    other = _OTHER_END.match(text)
    if other:
        text = f"{other['pre']} of {other['line']}"
        notes.append(f"the other end of {other['line']}")
    structure = _ONE_FOR_STRUCTURE.match(text)
    if structure:  # "onto": "top on the short tower" would read as that tower's top (grounders/adcg/structure_words.py)
        text = re.sub(r"\bon\s+the\s+(\w+)\s+$", r"onto the \1 ", structure["pre"]) + structure["noun"]
        notes.append(f"'one' is the other {structure['noun']}")
    said = tuple(f"read the place as a careful person sets it down ({n})" for n in notes)
    return text, formed + (("read your correction as the place to put it",) if corrected else ()) + said


# A comma inside a move marks a remark ("next to the mug, on its left, touching"); one before a
# self-repair word ("..., no, one space") and the sentence and clause breaks stay for grounders/discourse.py.
_SOFT_COMMA = re.compile(r"\s*,\s*(?!(?:hmm|um|uh|oh|no|nope|nah|oops|sorry|wait|actually)\b)")
_END_STOP = re.compile(r"\s*[.!?]+\s*$")


_DASH = re.compile(r"\s*[\u2014\u2013]+\s*|\s+-+\s+|\s+-+$")
_REPAIRED = re.compile(r"(?:[\u2014\u2013;,.!]|\s-+\s)\s*(?:(?:hmm|um|uh|oh)[\s,]+)?(?:no|nope|oops|sorry)\b")


def _unpunctuated(text: str, keep_dashes: bool = False) -> str:
    """Commas (and dashes, where no self-repair or aside needs them as breaks) as spaces, no full stop at the end."""
    if not keep_dashes and not _REPAIRED.search(text):
        text = _DASH.sub(" ", text)
    return " ".join(_END_STOP.sub("", _SOFT_COMMA.sub(" ", text)).split())


def _apply(text: str, notes: list[str]) -> tuple[str, list[str]]:
    """Every rule of _RULES once over `text`, each change's note added to `notes`."""
    for pattern, replacement, note in _RULES:
        if replacement == "SIDE":
            new = pattern.sub(lambda m: f"{_SIDE_RELATION[m['side']]} {m['lm']}", text)
        elif replacement == "END":
            new = pattern.sub(lambda m: f"{m['w']} end of {m['line']}", text)
        elif replacement == "AMOUNT":
            new = pattern.sub(lambda m: f"{m['amt']} {m['rel']} {m['lm']}", text)
        else:
            new = pattern.sub(replacement, text)  # a string, or a callable such as _if_placed
        if new != text:
            text = " ".join(new.split())
            if note and note not in notes:
                notes.append(note)
    return text, notes


__all__ = ["tidy", "repair", "one_for_kind"]

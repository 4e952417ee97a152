"""The one lexicon: words for kinds, colours, sizes, directions, relations and actions, and
their synonyms, for every reader of language in the project.

Sections, by reader (a reader's table may differ from another's on purpose: the ADCG
tables decide which words ADCG claims to know, so the router sends the rest to the neural
grounder, and widening them would change routing):
    ADCG            what each content word *names* (so that "cube" and "box" share the
                    block concept, "2nd" and "second" the ordinal 2) and the Penn tag of
                    closed-class words the tagger has never seen;
    describers      the phrases the question writers say (POSITION_PHRASES, ...);
    answer reading  the claims a short description makes (chatbot/clarify);
    commands        the relation and region phrases of a place (chatbot/intent.py);
    neural          the relation marks that split an INGRESS expression.
Relation names ("next to", "left of", ...) are world/space.py's identifiers; geometry is there.
Everything here is data, no logic beyond small look-ups.
"""

from __future__ import annotations

from collections.abc import Iterable

from world.scene import COLORS

KIND_WORDS = {
    "block": "block", "blocks": "block", "cube": "block", "cubes": "block", "box": "block", "boxes": "block",
    "mug": "mug", "mugs": "mug", "cup": "mug", "cups": "mug",
    "can": "can", "cans": "can", "tin": "can", "tins": "can",
    "bottle": "bottle", "bottles": "bottle",
    "bowl": "bowl", "bowls": "bowl", "dish": "bowl",
    "ball": "ball", "balls": "ball",
    "duck": "duck", "ducks": "duck", "duckie": "duck",
    "teddy": "teddy", "bear": "teddy", "teddies": "teddy", "bears": "teddy",
    "lego": "lego", "legos": "lego", "brick": "lego", "bricks": "lego",
}
GENERIC_NOUNS = {"one", "ones", "thing", "things", "object", "objects", "item", "items", "piece", "pieces"}
PLURAL_NOUNS = {w for w in KIND_WORDS if w.endswith("s") and w not in {"box"}} | {
    "ones", "things", "objects", "items", "pieces", "rows", "lines", "columns", "groups", "towers", "stacks"}
CONTAINER_WORDS = {
    "row": "row", "line": "row", "rows": "row", "lines": "row",
    "column": "column", "columns": "column", "file": "column", "files": "column",
    # a row and a file as a drill sergeant or a chess player says them; a lane is a line either way
    "rank": "row", "ranks": "row", "lane": "row", "lanes": "row",
    "group": "group", "cluster": "group", "bunch": "group", "heap": "group", "groups": "group", "clusters": "group",
    "clump": "group", "clumps": "group",
    "tower": "tower", "stack": "tower", "pile": "tower", "towers": "tower", "stacks": "tower", "piles": "tower",
}
COLOR_WORDS = {c: c for c in COLORS} | {"grey": "black", "violet": "purple", "gold": "yellow"}
SIZE_WORDS = {"small": "small", "little": "small", "tiny": "small", "medium": "medium",
              "large": "large", "big": "large", "huge": "large"}
SIZE_SUPERLATIVES = {"smallest": "small", "largest": "large", "biggest": "large",
                     "smaller": "small", "larger": "large", "bigger": "large"}  # "the smaller one" of two

# Direction words -> direction symbol. front = toward the person, back = away from them.
DIRECTION_WORDS = {
    "left": "left", "leftmost": "left", "right": "right", "rightmost": "right",
    "front": "front", "nearest": "front", "closest": "front", "near": "front", "close": "front",
    "back": "back", "rear": "back", "far": "back", "farthest": "back", "furthest": "back", "behind": "back",
    "middle": "middle", "center": "middle", "centre": "middle", "central": "middle",
    "top": "top", "topmost": "top", "highest": "top", "upper": "top",
    "bottom": "bottom", "lowest": "bottom", "bottommost": "bottom", "lower": "bottom",
}
SUPERLATIVE_DIRECTIONS = {"leftmost", "rightmost", "nearest", "closest", "farthest", "furthest", "topmost",
                          "highest", "bottommost", "lowest"}
OPPOSITE = {"left": "right", "right": "left", "front": "back", "back": "front", "top": "bottom", "bottom": "top",
            "middle": "middle"}

NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
                "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "both": 2, "pair": 2}
ORDINAL_WORDS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
                 "eighth": 8, "ninth": 9, "tenth": 10, "eleventh": 11, "twelfth": 12, "last": -1,
                 "1st": 1, "2nd": 2, "3rd": 3, "4th": 4, "5th": 5, "6th": 6, "7th": 7, "8th": 8, "9th": 9,
                 "10th": 10, "11th": 11, "12th": 12,
                 # counted from the far end: -2 is the one before the last
                 "penultimate": -2, "next_to_last": -2, "second_to_last": -2, "last_but_one": -2,
                 "third_to_last": -3, "fourth_to_last": -4}
# "the nearest-but-one block of the column": the second counted from that side (not in DIRECTION_WORDS,
# so the word adds no pull toward the extreme itself).
BUT_ONE_WORDS = {"nearest_but_one": "front", "closest_but_one": "front", "farthest_but_one": "back",
                 "furthest_but_one": "back", "leftmost_but_one": "left", "rightmost_but_one": "right",
                 "top_but_one": "top", "highest_but_one": "top", "lowest_but_one": "bottom"}
# "line" runs either way: across the person's view (a row) or toward them (a column).
LINE_WORDS = {"line", "lines", "lane", "lanes"}
# Nouns people (a bricklayer, a typesetter) use for a line of blocks: read as "line" where said as a noun
# ("the six-block run", "the back course of red blocks"), never as a verb or "of course" (grounders/phrasing.py).
LINE_NOUN_SYNONYMS = {"run": "line", "runs": "lines", "course": "line", "courses": "lines"}
# Words that name a container's orientation in the person's view: a row runs across it.
ORIENTATION_WORDS = {"horizontal": "row", "vertical": "column"}
# A structure's size or spacing, read only on a container noun ("the long line", "the short tower",
# "the biggest group", "the touching row", "the loose group"): long = most members, short = fewest,
# tight = the least space between members, loose = the most. On an object they stay sizes.
EXTENT_WORDS = {"long": "long", "longest": "long", "longer": "long", "tall": "long", "tallest": "long",
                "taller": "long", "high": "long", "higher": "long", "highest": "long", "big": "long",
                "biggest": "long", "bigger": "long", "large": "long", "largest": "long", "larger": "long",
                "huge": "long",
                "short": "short", "shortest": "short", "shorter": "short", "low": "short", "lower": "short",
                "lowest": "short", "little": "short", "small": "short", "smallest": "short", "smaller": "short",
                "tiny": "short", "stubby": "short", "stumpy": "short", "squat": "short",
                "tight": "tight", "tighter": "tight", "tightest": "tight", "touching": "tight", "packed": "tight",
                "compact": "tight", "dense": "tight",
                "loose": "loose", "looser": "loose", "loosest": "loose", "spread": "loose", "sparse": "loose",
                "spaced": "loose"}
# On objects, "touching" narrows a description to the ones that touch another like them ("the two
# red blocks that touch", "the middle one of the blue ones pushed together").
TOUCH_WORDS = {"touching"}
# On objects, "apart" narrows a description to the one standing clearly farther from the others than
# any of them from its nearest ("the one sitting apart", "the lone block of the row"; structure_words.py).
APART_WORDS = {"apart", "lone", "lonely", "solitary", "isolated"}
# Adjectives for an object standing on its own ("the lone green block", "the stray cube", "the loose red
# one", "the separate block"): with no structure named they mean what "the block on its own" means, in
# no row, column, group or tower (grounders/adcg/negation.py); said of a structure's member ("the lone
# block of the row") they are APART_WORDS, and "loose" said of a structure is its spacing (EXTENT_WORDS).
LONER_WORDS = frozenset("lone lonely solitary isolated stray loose separate standalone".split())
# Height words that size a tower ("the highest stack"); on a row or column they stay board words
# ("the lower row" is the one nearer the person).
TOWER_ONLY_EXTENT = {"higher", "highest", "lower", "lowest"}
# How a hand-laid structure looks ("the leaning tower", "the crooked line"): every structure people
# build is a little off, so these name no different one and change nothing (known words, read as no attribute).
SHAPE_WORDS = {"leaning", "crooked", "wobbly", "wonky", "skewed", "slanted", "slanting", "tilted", "tilting", "bent",
               "curved", "curvy", "wavy", "uneven", "messy", "sloppy", "jagged", "lopsided", "diagonal", "angled",
               "irregular", "rough", "shaky", "unsteady", "off-centre", "off-center"}
# Nouns for a part of a structure or of the table that name a place, not an object ("the right end").
PLACE_NOUNS = {"end", "ends", "corner", "corners", "side", "edge"}
# The room a line leaves where one member is missing, as a move's destination ("put X in the gap in the row",
# "fill the empty spot with X"): grounders/adcg/moves.py reads them (split_gap).
GAP_WORDS = {"gap": "NN", "gaps": "NNS", "hole": "NN", "holes": "NNS", "opening": "NN", "empty": "JJ", "missing": "JJ",
             "vacant": "JJ", "fill": "VB", "plug": "VB"}
# Words for the whole layout ("the top left block of the grid"): every object, so they add nothing
# (grounders/adcg/board.py); a tower's "level" is one of its blocks ("the second level of the stack").
LAYOUT_NOUNS = {"grid": "NN", "board": "NN", "layout": "NN", "arrangement": "NN", "setup": "NN", "formation": "NN"}
LEVEL_NOUNS = {"level": "NN", "levels": "NNS", "layer": "NN", "layers": "NNS", "tier": "NN", "tiers": "NNS",
               "storey": "NN"}
# Words of counting from an end that grounders/adcg/counting.py reads ("the one before the last",
# "counting from the left", "two in from the far end", "no. 2 from the left").
COUNTING_WORDS = {"counting": "VB", "counted": "VB", "count": "VB", "starting": "VB", "beginning": "VB",
                  "going": "VB", "no": "NN", "number": "NN",
                  "nr": "NN"}

# Verbs -> action. Multi-word verbs are joined by the tokenizer ("point_at").
ACTION_WORDS = {
    "pick": "pick", "grab": "pick", "take": "pick", "lift": "pick", "get": "pick", "fetch": "pick",
    "grasp": "pick", "hand": "pick", "give": "pick", "bring": "pick", "raise": "pick",
    "put": "place", "place": "place", "set": "place", "move": "place", "drop": "place", "stack": "place",
    "lay": "place", "leave": "place", "position": "place", "slide": "place", "shift": "place", "push": "place",
    "nudge": "place", "drag": "place", "pop": "place", "scoot": "place", "shove": "place", "plonk": "place",
    "add": "place", "tuck": "place", "park": "place", "stick": "place", "relocate": "place", "reposition": "place",
    "transfer": "place", "stash": "place", "toss": "place", "throw": "place", "lob": "place",
    "pile": "place", "dump": "place", "spawn": "place",  # a gamer's "spawn it at the end of the line"
    "point": "point", "point_at": "point", "point_to": "point", "show": "point", "show_me": "point",
    "indicate": "point", "touch": "point", "tap": "point",
    "give_me": "pick", "hand_me": "pick", "bring_me": "pick", "pass_me": "pick",
}
ME_WORDS = {"me", "i", "myself", "user"}
YOU_WORDS = {"you", "robot", "yourself", "base"}

# A side said as a comparison with the landmark ("further back than the duck", "closer to me than the mug",
# "more to the left than the can"): the side relation it is, in the person's view (grounders/phrasing.py).
COMPARED_SIDES = (
    (r"(?:further|farther)\s+(?:back|away|from\s+me|off)", "behind"),
    (r"(?:closer|nearer)(?:\s+(?:to\s+)?me)?|(?:further|farther)\s+(?:forward|front|toward\s+me|towards\s+me)", "in front of"),
    (r"(?:further|farther|more)\s+(?:to\s+(?:the|my)\s+)?left", "left of"),
    (r"(?:further|farther|more)\s+(?:to\s+(?:the|my)\s+)?right", "right of"),
)
# A side left open ("across from the 2", "opposite the mug", "level with the blue one"): the landmark's side
# where an object of the description stands straight out from it (grounders/adcg/either_side.py), each phrase
# with the sides it may be. Across: over the gap from the landmark's own line. Level / even / abreast: at the same
# distance from the person, so left or right.
EITHER_SIDES = (
    (r"(?:across\s+(?:the\s+(?:way|gap|table)\s+)?from|opposite(?:\s+(?:to|from|of))?|facing|over\s+from)",
     ("in front of", "behind", "left of", "right of")),
    (r"(?:level\s+with|even\s+with|abreast\s+of|side\s+by\s+side\s+with|alongside)", ("left of", "right of")),
)
# Multi-word expressions the tokenizer joins (NLTK MWETokenizer) so that the grammar sees
# one preposition or verb, tagged IN or VB.
MWES = [
    ("to", "the", "left", "of"), ("to", "the", "right", "of"), ("in", "front", "of"), ("on", "top", "of"),
    ("next", "to"), ("left", "of"), ("right", "of"), ("close", "to"), ("on", "the", "left", "of"),
    ("on", "the", "right", "of"), ("point", "at"), ("point", "to"), ("show", "me"), ("in", "back", "of"),
    ("away", "from"), ("behind", "of"), ("give", "me"), ("hand", "me"), ("bring", "me"), ("pass", "me"), ("in", "between"),
    *(tuple(p.split("_")) for p in ("up_against", "right_up_against", "flush_against", "pressed_against",
                                    "pushed_against", "butting_up_against", "snug_against")),
    ("next", "to", "last"), ("second", "to", "last"), ("third", "to", "last"), ("fourth", "to", "last"), ("last", "but", "one"),
    *((w.split("_")[0], "but", "one") for w in BUT_ONE_WORDS),
]
RELATION_WORDS = {
    "on": "on", "onto": "on", "upon": "on", "on_top_of": "on", "atop": "on",
    "in": "in", "inside": "in", "within": "in", "of": "of", "from": "from", "at": "at", "to": "to",
    "next_to": "next_to", "beside": "next_to", "by": "next_to", "near": "next_to", "close_to": "next_to",
    "left_of": "left_of", "to_the_left_of": "left_of", "on_the_left_of": "left_of",
    "right_of": "right_of", "to_the_right_of": "right_of", "on_the_right_of": "right_of",
    "in_front_of": "front_of", "behind": "behind", "in_back_of": "behind", "behind_of": "behind",  # "behind of the 1"
    "away_from": "from",
    "among": "in", "along": "in", "off": "from", "above": "on", "over": "on",
    "between": "between", "in_between": "between", "betwixt": "between",
    "around": "next_to", "round": "next_to",  # "the blocks around the mug": about it, so near it
    # touching a landmark is being next to it ("the block up against the can")
    "against": "next_to", "up_against": "next_to", "right_up_against": "next_to", "flush_against": "next_to",
    "pressed_against": "next_to", "pushed_against": "next_to", "butting_up_against": "next_to",
    "snug_against": "next_to",
}
# "between" relates an object to a pair (a conjunction or a plural: an abstract symbol).
RELATIONS = ("on", "in", "of", "from", "at", "to", "next_to", "left_of", "right_of", "front_of", "behind", "between")
CONJUNCTIONS = {"and"}
# English closed-class words and discourse markers: they carry no attribute of an object, so an
# unknown one is never "a word I don't know" (grounders/adcg/checks.py), only noted as ignored.
FUNCTION_WORDS = frozenset("""
i me my mine myself you your yours yourself he him his she her hers it its itself we us our ours they them
their theirs what which who whom whose am is are was were be been being have has had having do does did
doing done would should could can cannot will shall may might must ought and or if because as until while
of at by for with about through during then once here there when where why how such nor than too very just
now also still even ever yet already maybe perhaps really quite rather pretty kinda sorta like want wanna
need see look find get got mean meant think guess know say said tell let lets please pls thanks thank ok
okay alright alrighty yes yeah yep sure well oh ooh ah um umm uh hmm hm er erm hey hi hiya hello yo wow
oops whichever whatever thing things stuff way
though although again sorry either anyhow since meaning
""".split())

FILLER_PHRASES = [
    ("could", "you", "please"), ("can", "you", "please"), ("would", "you", "please"), ("could", "you"),
    ("can", "you"), ("would", "you"), ("will", "you"), ("i", "want", "you", "to"), ("i", "would", "like", "you", "to"),
    ("i'd", "like", "you", "to"), ("go", "ahead", "and"), ("now",), ("please",), ("pls",), ("plz",), ("kindly",),
    ("robot",), ("ok",), ("okay",), ("hey",), ("just",), ("thanks",), ("thank", "you"),
    # people's informal phrasing (issue 13): greetings, hedges, thanks
    ("could", "you", "maybe"), ("can", "you", "maybe"), ("would", "you", "mind"), ("if", "you", "can"),
    ("for", "me", "please"), ("real", "quick"), ("pretty", "please"), ("maybe",), ("yo",), ("hi",), ("hello",),
    ("thx",), ("ty",), ("cheers",), ("pleas",), ("thank", "u"), ("kthx",),
    # discourse markers and hedges: they say how the person feels, never which object
    ("i", "mean"), ("no", "worries"), ("no", "problem"), ("you", "know"), ("kind", "of"), ("sort", "of"),
    ("if", "possible"), ("if", "you", "would"), ("when", "you", "can"), ("um",), ("umm",), ("uh",), ("erm",),
    ("hmm",), ("kinda",), ("sorta",),
    # a tag question asking the robot to agree ("the one closest to you, wouldn't you say?"): its "you" is no landmark
    ("would", "you", "say"), ("wouldn't", "you", "say"), ("wouldnt", "you", "say"), ("would", "you", "agree"),
    ("wouldn't", "you", "agree"), ("don't", "you", "agree"), ("do", "you", "agree"), ("don't", "you", "think"),
    ("dont", "you", "think"), ("do", "you", "think"), ("you", "reckon"), ("don't", "you", "reckon"),
    ("if", "you", "ask", "me"), ("wouldn't", "you"), ("go", "on", "then"), ("go", "on", "and"), ("go", "on"), ("go", "and"),
    ("come", "and"), ("come", "on"), ("a", "little", "bit"), ("a", "bit"), ("for", "me"), ("be", "a", "pal", "and"),
    ("while", "you're", "at", "it"), ("yeah",), ("lol",), ("righto",), ("right", "then"), ("oh", "and"),
    # vocatives and requests that name no object ("can i get the red one" is a bare description)
    ("mate",), ("buddy",), ("pal",), ("dude",), ("bro",), ("haha",), ("asap",), ("rn",), ("kk",),
    # endearments and asides about how to do it ("gently now", "careful", "take hold of"): never which object
    ("dear",), ("my", "dear"), ("be", "a", "dear", "and"), ("hon",), ("honey",), ("sweetheart",), ("sweetie",),
    ("darling",), ("luv",), ("love",), ("petal",), ("ducky",), ("bless", "it"), ("bless", "you"), ("bless", "him"),
    ("bless", "her"), ("bless",), ("ha",), ("hah",), ("heh",), ("hehe",),
    ("there's", "a", "love"), ("there's", "a", "dear"), ("there's", "a", "good", "robot"), ("that's", "a", "love"),
    ("gently", "now"), ("careful", "now"), ("easy", "now"), ("steady", "now"), ("be", "careful"), ("careful",),
    ("take", "care"), ("hold", "of"),  # a lone "gently", "carefully" is noted by grounders/adcg/checks.py
    ("a", "tiny", "bit"), ("a", "wee", "bit"), ("a", "teeny", "bit"), ("a", "little", "bit"), ("tiny", "bit"),
    ("can", "i", "get"), ("can", "i", "have"), ("could", "i", "get"), ("could", "i", "have"), ("may", "i", "have"),
    ("i'd", "like"), ("i", "would", "like"), ("i", "want"), ("i", "need"), ("let", "me", "have"),
    # "any mug is fine", "either would do": any will do, which "any" / "either" already say
    ("is", "fine"), ("would", "be", "fine"), ("will", "be", "fine"), ("is", "ok"), ("is", "okay"), ("would", "do"),
    ("will", "do"), ("is", "good"), ("is", "alright"),
    # the speaker framing the request or hedging it ("I'll have the duck", "I think", "I'd say") and
    # interjections ("gosh", "goodness me"): how they talk, never which object
    ("i'll", "have"), ("i'll", "take"), ("i", "will", "have"), ("i", "will", "take"), ("i'd", "have"), ("i'd", "take"),
    ("i", "would", "have"), ("i", "would", "take"), ("i'll", "go", "with"), ("let's", "have"), ("let's", "take"),
    ("let", "us", "have"), ("i", "think"), ("i", "guess"), ("i", "reckon"), ("i", "suppose"), ("i", "believe"),
    ("i'd", "say"), ("i", "would", "say"), ("goodness", "me"), ("oh", "my"), ("gosh",), ("goodness",), ("golly",),
    ("blimey",), ("crikey",), ("jeez",), ("heavens",), ("wow",), ("oops",), ("whoops",),
    # chat slang for how sure or how keen the speaker is ("ngl", "lowkey", "gg", "tbh"), and the polite
    # "be good enough to", "be so kind as to": never which object
    ("ngl",), ("lowkey",), ("highkey",), ("gg",), ("tbh",), ("imo",), ("fr",), ("btw",), ("lmao",), ("lmfao",),
    ("rofl",), ("bruh",), ("fam",), ("smh",), ("omg",), ("pog",), ("ez",), ("for", "real"),
    ("be", "good", "enough", "to"), ("be", "so", "good", "as", "to"), ("good", "enough", "to"),
    ("be", "so", "kind", "as", "to"), ("be", "kind", "enough", "to"), ("would", "you", "be", "so", "kind", "as", "to"),
]
# A cleft's opening ("it's the green bottle I'm after", "that's the one: the red mug"), dropped only at the start.
CLEFT_OPENERS = (("it's",), ("it", "is"), ("that's",), ("that", "is"))
# Discourse openers, dropped only at the start ("so grab the cube", "well, the red one"); elsewhere
# they may carry meaning ("so it sits on ...", "well away from").
DISCOURSE_OPENERS = frozenset("so well alright oh ah anyway actually basically".split())
# How a hand-laid line looks ("the bendy row", "the slanted line", "the wonky stack"): every line people
# lay is a little so, and a structure is recognised whatever its wobble, so these pick nothing out
HAND_SHAPE_WORDS = frozenset("bendy wavy wobbly wonky crooked curvy curved wiggly slanted slanting skewed "
                             "leaning tilted uneven messy again askew aslant skew lopsided".split())
# Nouns for the table or the whole scene ("on the table", "of the board", "in the layout"): every
# object is there, so a phrase with one as its landmark changes no referent (grounders/normalize.py).
SETTING_NOUNS = frozenset("table tabletop board layout scene surface workspace desk setup arrangement "
                          "workbench".split())
# Verbs of where a thing is ("the block that sits left of ...", "the cube lying in front"): they say
# "is", nothing more.
POSTURE_VERBS = frozenset("sit sits sitting sat stand stands standing stood lie lies lying rest rests resting "
                          "located situated positioned placed parked kept stuck perched nestled wedged "
                          "sandwiched stay stays staying stayed".split())  # "stuck" is no typo of "stack" or "stick"
# Verbs of the person's or the hand's going somewhere ("go to the longer row and take ...", "the
# one that comes first"): what follows says where; the verb never says which object.
MOTION_VERBS = frozenset("go goes going went come comes coming came".split())
# How a hand-laid line runs, said as a verb ("the column that bends off to my right", "it climbs away as it goes",
# "not lined up quite straight"): like HAND_SHAPE_WORDS, every line people lay does a little of it.
HAND_SHAPE_VERBS = frozenset("bend bends bending bent curve curves curving curl curls curling climb climbs climbing "
                             "slant slants veer veers veering drift drifts drifting sag sags sagging kink kinks "
                             "wobble wobbles wobbling wander wanders wandering slanting slope slopes sloping tilt "
                             "tilts tilting zigzag zigzags zigzagging snakes snaking arcs arcing curved lean leans leaning "
                             "straight lined hangs hanging overhangs overhanging juts jutting".split())
# How a line runs, said with where it runs to ("the column that comes toward me", "the row running away from
# you"): every column runs toward the person and every row across, so the clause picks nothing out (grounders/asides.py).
LINE_RUN_VERBS = frozenset("run runs running come comes coming go goes going head heads heading lead leads leading "
                           "extend extends extending stretch stretches stretching point points pointing".split())
# What is left of a contraction once its apostrophe is gone ("it's", "I've" -> "it s", "i ve"), and the
# speaker's hedges ("the yellow one, I believe", "unless I've miscounted").
CLITICS = frozenset("s ve ll re m d t".split())
HEDGE_WORDS = frozenset("believe suppose reckon assume unless another".split())
# Words that say the description fits one object ("the single red block", "the only mug", "its sole
# neighbour"): if it fits several the grounding asks anyway, so they pick nothing out of their own; and
# intensifiers of a place ("dead centre", "smack in the middle", "bang on the end"): the place says it.
UNIQUENESS_WORDS = frozenset("single sole only unique".split())
INTENSIFIERS = frozenset("dead smack bang slap plumb".split())
# The speaker's remarks about themselves, the moment or the job ("don't worry about that", "goodness no",
# "silly me", "we'd call that the top row", "close enough"): how they
# feel or talk, never which object.
REMARK_WORDS = frozenset("worry worried bother fuss goodness gosh golly heavens jeez blimey crikey silly "
                         "enough call remember remembered forget forgot forgotten "
                         "hope wonder imagine bet trust lovely great perfect cool nice".split())
# One table of the words that change nothing, by class: a grounder that did not use one notes it and
# acts (grounders/adcg/checks.py), the router never takes one for open vocabulary (grounders/router.py),
# and the typo matcher never corrects one (grounders/normalize.py).
NO_REFERENT_CLASSES = {
    "function word": FUNCTION_WORDS, "discourse opener": DISCOURSE_OPENERS, "setting": SETTING_NOUNS,
    "verb of place": POSTURE_VERBS, "verb of going": MOTION_VERBS, "hand-laid shape": HAND_SHAPE_WORDS | HAND_SHAPE_VERBS,
    "clitic": CLITICS, "hedge": HEDGE_WORDS, "remark": REMARK_WORDS,
    "uniqueness": UNIQUENESS_WORDS, "intensifier": INTENSIFIERS,
}
NO_REFERENT_WORDS = frozenset().union(*NO_REFERENT_CLASSES.values())
# Height words said of an object, not a structure ("the short bottle", "the taller of the two cans"): an
# object's height grows with its size, so they are size words there (grounders/phrasing.py).
HEIGHT_AS_SIZE = {"short": "small", "shorter": "smaller", "shortest": "smallest", "tall": "big", "taller": "bigger",
                  "tallest": "biggest"}
# Irregular comparatives the suffix rules of grounders/wordforms.py cannot undo.
IRREGULAR_FORMS = {"farther": "far", "further": "far"}
# Informal spellings and contractions people type -> what the grammar reads (grounders/normalize.py).
INFORMAL_WORDS = {"w": "with", "k": "ok", "lil": "little", "ta": "thanks", "n": "and", "us": "me", "gimmie": "give me",
                  "ya": "you", "yer": "your", "dat": "that", "dis": "this", "em": "them", "r": "are", "thanx": "thanks",
                  "thnx": "thanks", "tnx": "thanks", "pleez": "please", "plox": "please", "cud": "could", "wud": "would",
                  "into": "in",  # "into the bowl": the grammar's word for it is "in"
                  "guy": "one", "guys": "ones", "fellow": "one", "fella": "one", "chap": "one", "something": "thing",  # "the green guy", "a small yellow something"
                  "pop": "put", "plonk": "put", "scoot": "slide",  # "pop it in the bowl", "scoot it over"
                  "chuck": "put", "bung": "put", "plop": "put",  # "chuck it in the bowl"
                  "ontop": "on top", "infront": "in front", "nextto": "next to", "inbetween": "in between",  # run together
                  "slap": "put", "plunk": "put", "dump": "put", "whack": "put",  # "slap it on top"
                  "gimme": "give me", "lemme": "let me", "u": "you", "ur": "your", "da": "the", "teh": "the",
                  "isnt": "is not", "isn't": "is not", "aint": "is not", "arent": "are not", "aren't": "are not",
                  "dont": "do not", "don't": "do not", "thats": "that is", "that's": "that is",
                  "whats": "what is", "theres": "there is", "wheres": "where is", "tho": "though", "outta": "out of", "rn": "now", "offa": "off of", "wanna": "want to", "gotta": "have to", "pls": "please", "plz": "please"}
# What speech-to-text writes for a word said to the robot (grounders/homophones.py): never a word a
# command needs in that place ("the read mug", "on the write end", "blew blocks", "the forth one").
# "read" and "write" stay verbs where a verb stands (the first word, after "and" / "then").
HOMOPHONES = {"read": "red", "write": "right", "rite": "right", "wright": "right", "blew": "blue",
              "bowel": "bowl", "bowels": "bowls", "forth": "fourth", "fith": "fifth", "weight": "wait",
              "peace": "piece", "pare": "pair", "pear": "pair"}
# Number words speech-to-text writes as other words ("put the to between the for and the 1"): read as
# the digit only where the scene has a block labelled with it and the word stands where a name would.
NUMBER_HOMOPHONES = {"to": "2", "too": "2", "for": "4", "fore": "4", "ate": "8", "won": "1"}
# Shorthand that always means one word (grounders/abbreviations.py reads "blk", "L"/"R" and "w/o" in context).
ABBREVIATIONS = {"blks": "blocks",
                 "col": "column", "cols": "columns", "clmn": "column", "stk": "stack", "twr": "tower",
                 "grn": "green", "blu": "blue", "wht": "white",
                 "ylw": "yellow", "yel": "yellow", "yllw": "yellow", "org": "orange", "orng": "orange",
                 "prpl": "purple", "purp": "purple", "pnk": "pink", "brn": "brown", "gry": "grey",
                 "btm": "bottom", "mid": "middle", "ctr": "centre", "cntr": "centre",
                 "rt": "right", "rgt": "right", "frnt": "front", "bck": "back",
                 "nxt": "next", "btwn": "between", "betw": "between", "thru": "through",
                 "sm": "small", "sml": "small", "med": "medium", "lg": "large", "lrg": "large",
                 "diag": "diagonal", "tippy": "very", "tippity": "very",
                 "mv": "move", "plc": "place", "bhd": "behind", "bhnd": "behind", "bw": "between", "twd": "toward",
                 "twds": "towards", "spc": "space", "spcs": "spaces", "sp": "space"}
# Common English words that are not typos of a lexicon word one edit away ("bit" is not "big",
# "let" not "left"): the typo corrector leaves them alone.
NOT_TYPOS = frozenset(
    "bit smack bang slap dead let sit sits lit lot so is as if or be by we us no yes do does did done go goes went sat set put "
    "bin lid cap tip top hit hat cat dog man men way ways end ends see saw look looks like make made keep "
    "kept then than them they there their these those thin thing long tall short wide high low lowest "
    "bar bag bet bed bat pan pen pot pin pit red rod rid ran run rub rug mud mum mag map mat mop bug bud "
    "got get gets what which who whom whose where when why how can cant won't wont will would should "
    "could shall may might must ever even every very much many more most less least few lots some "
    "one ones done gone none bone cone tone zone lone line lime fine five fire hire wire lift gift "
    "sort sorts part parts side sides edge edges corner corners spot spots space spaces step steps "
    "bend bends leg legs arm arms elbow "
    "mind kind find bind wind slide slides shift push pull nudge drag same else also both "
    "alone loner own itself odd read write tidy tidying messy mess leaving including aside love "
    "good spacing spaced gap gaps".split())  # "be good enough": not "gold"
# Words for an object with nothing printed on it ("the plain red block", "the unlabelled one", "the blank
# cube"): among labelled look-alikes they name the ones without a label (grounders/adcg/negation.py);
# never typos of "labelled".
UNLABELLED_WORDS = frozenset("plain unlabelled unlabeled unmarked unnumbered unlettered blank unbranded".split())
NOT_TYPOS = NOT_TYPOS | UNLABELLED_WORDS
# Negation: what follows these names the objects NOT meant (grounders/adcg/negation.py), longest first.
EXCEPT_PHRASES = ("but not", "except for", "other than", "apart from", "aside from", "and not", "not counting",
                  "not including", "leaving out", "but", "except", "excluding", "besides", "not")
# Words that negate part of a description; the router sends them to ADCG, whose negation reading
# removes the excluded objects (the neural grounder's captions have no "not"). "but one" is an ordinal.
NEGATION_WORDS = frozenset({"not", "except", "excluding", "neither", "nor", "besides", "but", "non"})  # "non-red"
NEGATION_PHRASES = (("other", "than"), ("apart", "from"), ("rather", "than"), ("aside", "from"), ("leaving", "out"))
# A label is named after these words ("box 6", "block number twelve", "the block labelled A",
# "the one with the bmw logo"), and may be followed by the others (grounders/labels.py).
LABEL_NUMBER_NOUNS = ("number", "no", "num", "#", "nr", "letter", "numeral")
# Number words past twelve, for labels ("the block numbered thirty", "number twenty one").
LABEL_NUMBER_WORDS = {"thirteen": 13, "fourteen": 14, "fifteen": 15, "sixteen": 16, "seventeen": 17,
                      "eighteen": 18, "nineteen": 19, "twenty": 20, "thirty": 30, "forty": 40, "fifty": 50,
                      "sixty": 60, "seventy": 70, "eighty": 80, "ninety": 90, "zero": 0}
LABEL_CUES = (("with", "the", "label"), ("with", "the", "number"), ("with", "label"), ("with", "number"),
              ("that", "says"), ("labelled",), ("labeled",), ("marked",), ("saying",),
              ("with", "the", "word"), ("with", "the", "writing"), ("with", "writing"), ("that", "reads"),
              ("lettered",), ("numbered",), ("that", "has"), ("that", "has", "the"), ("that", "has", "a"),
              ("with", "the"), ("with", "a"), ("with",), ("tagged",), ("showing",), ("that", "shows"))
LABEL_AFTER = (("on", "the", "side"), ("on", "its", "side"), ("printed", "on", "it"), ("written", "on", "it"), ("printed", "on", "them"), ("on", "it"), ("on", "them"),
               ("printed",), ("written",), ("logo",), ("sticker",), ("label",),
               ("sign",), ("print",), ("brand",), ("badge",), ("emblem",), ("one",))
# Distances in a move ("two spaces right of X", "one block toward me"): units and directions.
DISTANCE_UNITS = {"space": 1.0, "spaces": 1.0, "block": 1.0, "blocks": 1.0, "block length": 1.0,
                  "block lengths": 1.0, "spot": 1.0, "spots": 1.0, "step": 1.0, "steps": 1.0,
                  "cube": 1.0, "cubes": 1.0, "square": 1.0, "squares": 1.0}
DISTANCE_DIRECTIONS = {"left": "left", "right": "right", "to the left": "left", "to the right": "right",
                       "toward me": "front", "towards me": "front", "closer to me": "front", "forward": "back",
                       "forwards": "back", "away from me": "back", "away": "back", "back": "back",
                       "backward": "back", "backwards": "back", "further away": "back", "farther away": "back",
                       "in front": "front", "toward you": "back", "towards you": "back", "behind": "back",
                       "in front of": "front", "left of": "left", "right of": "right", "to the left of": "left",
                       "to the right of": "right", "closer": "front", "nearer": "front"}
# Measured distances (metres): "5 cm left of the mug", "a block's width from it" (grounders/adcg/moves.py).
DISTANCE_METRES = {**dict.fromkeys(("cm", "cms", "centimeter", "centimeters", "centimetre", "centimetres"), 0.01),
                   **dict.fromkeys(("mm", "millimeter", "millimeters", "millimetre", "millimetres"), 0.001),
                   **dict.fromkeys(("inch", "inches"), 0.0254),
                   **dict.fromkeys(("block's width", "blocks' width", "block width", "block widths", "cube's width",
                                    "cube width", "width", "widths", "block's length", "cube's length"), 0.05),
                   # a person's hand laid flat across the knuckles, and a finger: the rough rulers people use
                   **dict.fromkeys(("hand's width", "hand width", "hands width", "hand's breadth", "hand breadth"), 0.09),
                   **dict.fromkeys(("finger's width", "finger width", "fingers width"), 0.02)}
DISTANCE_DIRECTIONS.update({"to my left": "left", "to my right": "right", "over to the left": "left",
                            "over to the right": "right", "nearer to me": "front", "nearer me": "front",
                            "toward the robot": "back", "towards the robot": "back", "up": "back", "down": "front",
                            "further from me": "back", "farther from me": "back", "further back": "back",
                            "farther back": "back", "forward toward me": "front",
                            # normalize.py reads "further" as "far": "one block further from me" arrives so
                            "far from me": "back", "far away": "back", "in my direction": "front",
                            "toward myself": "front", "towards myself": "front"})
DISTANCE_COUNTS = {"a": 1.0, "an": 1.0, "half": 0.5, "a couple of": 2.0, "couple": 2.0, "few": 2.0, "a few": 2.0}
# Which end of a line a word picks ("the far end of the row"): a direction in the user's frame,
# or "other" (the end away from the moved object). Far / top = away from the person.
LINE_END_WORDS = {"left": "left", "leftmost": "left", "right": "right", "rightmost": "right", "front": "front",
                  "near": "front", "back": "back", "far": "back", "top": "back", "bottom": "front", "other": "other"}

# Penn tags for closed-class words the tagger may not have seen in training.
CLOSED_TAGS = {
    "the": "DT", "a": "DT", "an": "DT", "this": "DT", "that": "DT", "these": "DT", "those": "DT", "all": "DT",
    "every": "DT", "each": "DT", "any": "DT",
    "it": "PRP", "them": "PRP", "me": "PRP", "you": "PRP", "i": "PRP", "myself": "PRP",
    "my": "PRP$", "your": "PRP$", "its": "PRP$", "up": "RP", "down": "RP",
    "to": "TO", "and": "CC", "whole": "JJ", "entire": "JJ", "other": "JJ", "same": "JJ",
    "penultimate": "JJ", "next_to_last": "JJ", "second_to_last": "JJ", "third_to_last": "JJ", "fourth_to_last": "JJ",
    "last_but_one": "JJ",
    "horizontal": "JJ", "vertical": "JJ", "end": "NN", "corner": "NN",
    **{w: "JJS" for w in BUT_ONE_WORDS},
}
TAGSET = ("DT", "JJ", "JJS", "NN", "NNS", "CD", "IN", "TO", "VB", "RP", "PRP", "PRP$", "CC")


# --- ADCG's vocabulary, as the router and the Grounder protocol read it -------------------------
VOCABULARY_TABLES = (KIND_WORDS, GENERIC_NOUNS, CONTAINER_WORDS, COLOR_WORDS, SIZE_WORDS, SIZE_SUPERLATIVES,
                     BUT_ONE_WORDS, ORIENTATION_WORDS, EXTENT_WORDS, APART_WORDS, SHAPE_WORDS, PLACE_NOUNS, GAP_WORDS, LAYOUT_NOUNS, LEVEL_NOUNS,
                     COUNTING_WORDS,
                     DIRECTION_WORDS, SUPERLATIVE_DIRECTIONS, NUMBER_WORDS, ORDINAL_WORDS, ACTION_WORDS, ME_WORDS,
                     YOU_WORDS, RELATION_WORDS, CLOSED_TAGS)


def alternation(words: Iterable[str]) -> str:
    """`words` as a regex alternation, longest first, so that "blocks" is tried before "block"."""
    return "|".join(sorted(words, key=len, reverse=True))


def verb_alternation(exclude: frozenset[str] | set[str] = frozenset()) -> str:
    """The one-word command verbs of ACTION_WORDS ("grab", "put", ...), longest first, as a regex
    alternation, leaving out `exclude` (CONTAINER_WORDS where "stack" must stay a noun)."""
    return alternation(w for w in ACTION_WORDS if w.isalpha() and w not in exclude)


def symbol_vocabulary() -> frozenset[str]:
    """Every word the ADCG tables name, multi-word entries split ("point_at" -> point, at)."""
    return frozenset(part for table in VOCABULARY_TABLES for word in table for part in str(word).lower().split("_"))


# --- ADCG symbols -> the phrase a reply or the ground --json "relation" says ----------------------
SYMBOL_RELATIONS = {"on": "on", "next_to": "next to", "left_of": "left of", "right_of": "right of",
                    "front_of": "in front of", "behind": "behind", "at": "at", "in": "in", "to": "next to",
                    "of": "at", "from": "away from", "between": "between"}
SIDE_SYMBOLS = {"left_of": "left of", "right_of": "right of", "front_of": "in front of", "behind": "behind"}

# --- describers: what the question writers say ----------------------------------------------------
POSITION_WORDS = ("left", "right", "front", "back", "middle")
POSITION_PHRASES = {"left": "on the left", "right": "on the right", "front": "in front",
                    "back": "at the back", "middle": "in the middle"}
DESCRIBED_RELATIONS = ("next to", "left of", "right of", "in front of", "behind")
NEXT_TO_SYNONYMS = ("next to", "near", "beside", "by")  # all mean world.space.NEXT_TO
SIDE_WORDING = {"left of": "to the left of", "right of": "to the right of", "in front of": "in front of",
                "behind": "behind"}  # ADCG's describer: "the red block to the left of the blue mug"
EXTREME_PHRASES = (("on the left", "left"), ("on the right", "right"), ("at the front", "front"),
                   ("at the back", "back"))  # ADCG's describer, most telling first

# --- answer reading (chatbot/clarify): a short description's claims -------------------------------
# Word -> position word, for reading descriptions back.
POSITION_SYNONYMS = {"left": "left", "leftmost": "left", "right": "right", "rightmost": "right",
                     "front": "front", "near": "front", "nearest": "front", "closest": "front", "closer": "front",
                     "back": "back", "rear": "back", "far": "back", "farthest": "back", "furthest": "back",
                     "further": "back", "behind": "back", "middle": "middle", "center": "middle",
                     "centre": "middle", "between": "middle"}
KIND_SYNONYMS = {"cup": "mug", "mugs": "mug", "cups": "mug", "cube": "block", "blocks": "block", "brick": "lego",
                 "tin": "can", "cans": "can", "bottles": "bottle", "bowls": "bowl", "balls": "ball",
                 "bear": "teddy", "teddies": "teddy", "ducks": "duck", "rubber": "duck", "legos": "lego",
                 "sphere": "ball", "spheres": "ball", "stuffed": "teddy", "bears": "teddy", "cubes": "block",
                 "tins": "can", "bricks": "lego"}
SIZE_SYNONYMS = {"small": "small", "little": "small", "tiny": "small", "smaller": "small", "smallest": "small",
                 "medium": "medium", "large": "large", "big": "large", "bigger": "large", "biggest": "large",
                 "larger": "large", "largest": "large", "huge": "large"}
# Relation phrases as token runs, longest first so "in front of" wins over "front".
RELATION_PHRASES = ((("in", "front", "of"), "in front of"), (("to", "the", "left", "of"), "left of"),
                    (("to", "the", "right", "of"), "right of"), (("on", "the", "left", "of"), "left of"),
                    (("on", "the", "right", "of"), "right of"), (("left", "of"), "left of"),
                    (("right", "of"), "right of"), (("next", "to"), "next to"), (("close", "to"), "next to"),
                    (("near",), "next to"), (("beside",), "next to"), (("by",), "next to"),
                    (("behind",), "behind"), (("on", "top", "of"), "on"), (("on",), "on"), (("under",), "under"))

# --- commands (chatbot/intent.py): a place's relation and region ----------------------------------
# Relation words for a place as regular expressions, longest first, so that "to the left of" wins over "left of".
RELATION_PATTERNS = [
    ("left of", r"(?:to\s+the\s+|on\s+the\s+)?left\s+(?:side\s+)?of"),
    ("right of", r"(?:to\s+the\s+|on\s+the\s+)?right\s+(?:side\s+)?of"),
    ("in front of", r"in\s+front\s+of"),
    ("on", r"on\s+top\s+of|onto|on\s+to|on|atop|upon"),
    # "move the red block to the blue block": "to" an object puts it beside it (never "closest to me")
    ("next to", r"next\s+to|beside|besides|alongside|by|near|close\s+to|closer\s+to|"
                r"(?<!closest\s)(?<!nearest\s)(?:over\s+)?to(?:wards?)?(?=\s+(?:the|a|an|that|this)\s)"),
    ("behind", r"behind|in\s+back\s+of|at\s+the\s+back\s+of"),
    ("between", r"in\s+between|between"),
    ("in", r"in|into|inside"),
]
SIDE_RELATIONS = ("left of", "right of", "in front of", "behind")  # the relations that name a side
# A place's destination can be a table region: "put it on the left"; each word -> its region.
REGION_WORDS = ("left", "right", "front", "back", "middle", "centre", "center", "near side", "far side")
PLACE_REGIONS = {"left": "left", "right": "right", "front": "front", "near side": "front", "back": "back",
                 "far side": "back", "middle": "middle", "centre": "middle", "center": "middle"}

# --- the neural grounder's instruction splitting (grounders/neural/language.py) -------------------
NEURAL_DIRECTION_WORDS = {"leftmost", "rightmost", "closest", "farthest", "left", "right", "front", "back", "middle"}
# Where a place instruction's destination starts, longest first; those in ON_PHRASES mean "on".
DESTINATION_PHRASES = ("on top of", "onto", "on", "into", "in", "next to", "beside", "near", "left of", "right of",
                       "in front of", "behind")
ON_PHRASES = ("on top of", "onto", "on", "into", "in")
RELATION_MARKS = ("left of", "right of", "in front of", "behind", "next to", "beside", "near", "close to",
                  "on top of", "on", "above", "under", "below", "in front", "at the back", "in the middle")


def stem(word: str) -> str:
    """A crude lemma for feature names: the concept a word names, else the word itself."""
    for table in (KIND_WORDS, CONTAINER_WORDS, COLOR_WORDS, SIZE_WORDS, DIRECTION_WORDS, ACTION_WORDS,
                  RELATION_WORDS):
        if word in table:
            return table[word]
    return word


def number_of(word: str) -> int | None:
    """1..12 for 'three' or '3', else None."""
    if word.isdigit() and 0 < int(word) <= 40:
        return int(word)
    return NUMBER_WORDS.get(word) if word not in {"one", "pair"} else None


def ordinal_of(word: str) -> int | None:
    """1..12 for 'second' or '2nd', -1 for 'last', else None."""
    return ORDINAL_WORDS.get(word)


__all__ = ["KIND_WORDS", "GENERIC_NOUNS", "PLURAL_NOUNS", "GAP_WORDS", "CONTAINER_WORDS", "COLOR_WORDS", "SIZE_WORDS",
           "SIZE_SUPERLATIVES", "DIRECTION_WORDS", "SUPERLATIVE_DIRECTIONS", "OPPOSITE", "NUMBER_WORDS",
           "ORDINAL_WORDS", "BUT_ONE_WORDS", "LINE_NOUN_SYNONYMS", "ORIENTATION_WORDS", "EXTENT_WORDS", "TOUCH_WORDS", "APART_WORDS", "LINE_WORDS", "TOWER_ONLY_EXTENT", "SHAPE_WORDS", "PLACE_NOUNS", "LAYOUT_NOUNS", "LEVEL_NOUNS", "COUNTING_WORDS", "ACTION_WORDS", "ME_WORDS", "YOU_WORDS", "MWES", "COMPARED_SIDES", "EITHER_SIDES", "RELATION_WORDS", "RELATIONS", "LONER_WORDS", "LINE_RUN_VERBS", "UNLABELLED_WORDS", "UNIQUENESS_WORDS", "INTENSIFIERS",
           "FILLER_PHRASES", "HOMOPHONES", "NUMBER_HOMOPHONES", "FUNCTION_WORDS", "CLOSED_TAGS", "CONJUNCTIONS", "TAGSET", "stem", "number_of", "ordinal_of",
           "VOCABULARY_TABLES", "alternation", "symbol_vocabulary", "SYMBOL_RELATIONS", "SIDE_SYMBOLS", "POSITION_WORDS",
           "POSITION_PHRASES", "DESCRIBED_RELATIONS", "NEXT_TO_SYNONYMS", "SIDE_WORDING", "EXTREME_PHRASES", "POSITION_SYNONYMS",
           "KIND_SYNONYMS", "SIZE_SYNONYMS", "RELATION_PHRASES", "RELATION_PATTERNS", "SIDE_RELATIONS",
           "REGION_WORDS", "PLACE_REGIONS", "NEURAL_DIRECTION_WORDS", "DESTINATION_PHRASES", "ON_PHRASES",
           "RELATION_MARKS", "INFORMAL_WORDS", "ABBREVIATIONS", "DISCOURSE_OPENERS", "SETTING_NOUNS", "POSTURE_VERBS",
           "IRREGULAR_FORMS", "NOT_TYPOS", "HAND_SHAPE_WORDS", "EXCEPT_PHRASES", "NEGATION_WORDS", "NEGATION_PHRASES", "LABEL_NUMBER_NOUNS", "LABEL_NUMBER_WORDS", "LABEL_CUES",
           "LABEL_AFTER", "DISTANCE_UNITS", "DISTANCE_DIRECTIONS", "DISTANCE_COUNTS", "LINE_END_WORDS",
           "DISTANCE_METRES", "MOTION_VERBS", "HAND_SHAPE_VERBS", "CLITICS", "HEDGE_WORDS",
           "REMARK_WORDS", "CLEFT_OPENERS", "HEIGHT_AS_SIZE", "NO_REFERENT_CLASSES", "NO_REFERENT_WORDS"]

"""Transcript YAML v1: the schema, loading with line-numbered errors, and the recorder's text.

Format (DESIGN.md), with three optional recorded keys per turn (`robot`, the reply text,
compared exactly when present; `digest`, the world's state digest after the turn;
`events`, kept for reading, not compared) and one more turn form, `set`, for settings
changed outside the words of the conversation (the TUI's /policy, /grounder, /user):

    version: 1
    scene: {generator: tabletop, seed: 7, objects: 8}   # or {file: x.json} or inline {objects: [...]}
    user_position: front      # optional, else the scene's
    grounder: auto            # auto | adcg | neural
    policy: pomdp             # pomdp | heuristic | generic
    continues: talk.yaml      # optional: this file is a later part of that recording (same folder);
                              # loading it gives the first part's scene and every part's turns
    description: what this transcript shows     # optional
    turns:
      - user: pick up the cup
        expect: {asks: true, says: "blue cup"}
      - set: {policy: heuristic}
      - user: no, the red one
        expect: {picks: 3}

Errors:
    TranscriptError       a file that cannot be used; the message names the file, the
                          line and the key, and says what is allowed.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from chatbot.clarify.policies import DEFAULT_POLICY, POLICIES
from chatbot.transcripts.bounded_yaml import YAMLLimitError, compose
from grounders.router import DEFAULT_MODE, GROUNDER_NAMES, MODES
from world.scene import USER_POSITIONS, Scene, SceneError, load_scene, read_limited, scene_from_dict

EXPECT_KEYS = ("asks", "says", "picks", "places", "refuses", "grounder", "after")
# `after:` facts about the world once the turn is done: pairs [A, B], lists of ids, or the held object.
AFTER_PAIRS = ("rests_on", "left_of", "right_of", "in_front_of", "behind", "next_to")
AFTER_LISTS = ("on_table", "moved", "unmoved")
AFTER_KEYS = AFTER_PAIRS + AFTER_LISTS + ("held",)
MAX_BYTES = 2_000_000  # a transcript is a conversation, not a data set
MAX_PARTS = 64  # a recording past MAX_BYTES continues in a new part; a chain this long is 128 MB of turns


class TranscriptError(ValueError):
    """A transcript file that cannot be used, with the file, the line and the problem."""


@dataclass(frozen=True)
class Expect:
    """What a turn must do (all optional): see DESIGN.md for each key."""

    asks: bool | None = None
    says: tuple[str, ...] = ()
    picks: int | tuple[int, ...] | None = None  # a list: these picks, in this order
    places: dict[str, Any] | tuple[dict[str, Any], ...] | None = None  # a list: these places, in this order
    refuses: bool | None = None
    grounder: str | None = None
    after: dict[str, Any] | None = None  # facts about the world after the turn (AFTER_KEYS)


@dataclass(frozen=True)
class Turn:
    """One turn: a user utterance (or a `set` of settings), what to expect, what was recorded."""

    user: str | None
    line: int
    expect: Expect = field(default_factory=Expect)
    robot: str | None = None
    digest: str | None = None
    settings: dict[str, str] | None = None


@dataclass(frozen=True)
class Transcript:
    """A loaded, validated transcript. `scene` is already built; `path` may be None for text."""

    scene: Scene
    turns: tuple[Turn, ...]
    grounder: str = DEFAULT_MODE
    policy: str = DEFAULT_POLICY
    user_position: str | None = None
    description: str = ""
    path: Path | None = None
    continues: str | None = None  # the file this one continues (a recording past MAX_BYTES rolls over)


class _Checker:
    """Walks the composed YAML node tree so that every error can name its line."""

    def __init__(self, where: str, loader: yaml.SafeLoader):
        self.where = where
        self.loader = loader
        self.seen: set[int] = set()

    def fail(self, node: yaml.Node | None, message: str) -> TranscriptError:
        line = f" line {node.start_mark.line + 1}" if node is not None else ""
        return TranscriptError(f"{self.where}:{line}: {message}")

    def value(self, node: yaml.Node) -> Any:
        try:
            return self.loader.construct_object(node, deep=True)
        except (ValueError, OverflowError, yaml.YAMLError) as exc:  # a 5000-digit number, a bad timestamp
            raise self.fail(node, f"a value YAML cannot read: {str(exc)[:120]}") from None

    def mapping(self, node: yaml.Node, what: str, allowed: Iterable[str]) -> dict[str, yaml.Node]:
        if id(node) in self.seen:
            raise self.fail(node, f"{what} reuses a YAML anchor; write the value out instead of an alias")
        self.seen.add(id(node))
        if not isinstance(node, yaml.MappingNode):
            raise self.fail(node, f"{what} must be a mapping of keys to values, got {self._kind(node)}")
        out: dict[str, yaml.Node] = {}
        allowed = tuple(allowed)
        for key, val in node.value:
            if not isinstance(key, yaml.ScalarNode) or key.tag != "tag:yaml.org,2002:str":
                hint = " (YAML reads bare on/off/yes/no as booleans: quote it)" if key.tag.endswith("bool") else ""
                raise self.fail(key, f"{what} has a key {key.value!r} that is not text{hint}")
            if key.value not in allowed:
                raise self.fail(key, f"unknown key {key.value!r} in {what}; allowed: {', '.join(allowed)}")
            if key.value in out:
                raise self.fail(key, f"key {key.value!r} appears twice in {what}")
            out[key.value] = val
        return out

    def text(self, node: yaml.Node, what: str, choices: tuple[str, ...] | None = None) -> str:
        if not isinstance(node, yaml.ScalarNode) or node.tag != "tag:yaml.org,2002:str":
            got = self._kind(node)
            hint = "; YAML reads bare yes/no/on/off/true/false as booleans: quote the text" if "boolean" in got else ""
            raise self.fail(node, f"{what} must be text, got {got}{hint}")
        if choices is not None and node.value not in choices:
            raise self.fail(node, f"{what} is {node.value!r}; choose one of {', '.join(choices)}")
        return node.value

    def integer(self, node: yaml.Node, what: str, meaning: str = "object ids", top: int = 10**6) -> int:
        if not isinstance(node, yaml.ScalarNode) or node.tag != "tag:yaml.org,2002:int":
            raise self.fail(node, f"{what} must be a whole number ({meaning} are 0..{top - 1}), got {self._kind(node)}")
        try:
            number = self.value(node)
        except ValueError:  # more than 4300 digits: Python refuses to read it
            number = None
        if number is None or not 0 <= number < top:
            shown = node.value if len(node.value) <= 20 else f"a {len(node.value)}-character number"
            raise self.fail(node, f"{what} is {shown}; {meaning} are 0..{top - 1}")
        return number

    def boolean(self, node: yaml.Node, what: str) -> bool:
        if not isinstance(node, yaml.ScalarNode) or node.tag != "tag:yaml.org,2002:bool":
            raise self.fail(node, f"{what} must be true or false, got {self._kind(node)}")
        return bool(self.value(node))

    def point(self, node: yaml.Node, what: str) -> list[float]:
        ok = isinstance(node, yaml.SequenceNode) and len(node.value) in (2, 3) and all(
            isinstance(v, yaml.ScalarNode) and v.tag in ("tag:yaml.org,2002:int", "tag:yaml.org,2002:float")
            for v in node.value)
        values = [float(self.value(v)) for v in node.value] if ok else []
        if not ok or not all(abs(v) < 10 for v in values):
            raise self.fail(node, f"{what} must be [x, y] or [x, y, z] in metres, got {self._kind(node)}")
        return values

    @staticmethod
    def _kind(node: yaml.Node) -> str:
        if isinstance(node, yaml.MappingNode):
            return "a mapping"
        if isinstance(node, yaml.SequenceNode):
            return "a list"
        names = {"bool": "a boolean", "int": "a number", "float": "a number", "null": "nothing (null)", "str": "text"}
        kind = names.get(node.tag.rsplit(":", 1)[-1], node.tag)
        return f"{kind} {node.value!r}"


def _expect(c: _Checker, node: yaml.Node, what: str) -> Expect:
    keys = c.mapping(node, what, EXPECT_KEYS)
    says: tuple[str, ...] = ()
    if "says" in keys:
        n = keys["says"]
        if isinstance(n, yaml.SequenceNode):
            says = tuple(c.text(v, f"{what} 'says' item") for v in n.value)
        else:
            says = (c.text(n, f"{what} 'says'"),)
    places = None
    if "places" in keys:
        n = keys["places"]
        if isinstance(n, yaml.SequenceNode):
            if not n.value:
                raise c.fail(n, f"{what} 'places' is an empty list; give at least one place")
            places = tuple(_place(c, v, f"{what} 'places' item {i + 1}") for i, v in enumerate(n.value))
        else:
            places = _place(c, n, f"{what} 'places'")
    picks = None
    if "picks" in keys:
        n = keys["picks"]
        if isinstance(n, yaml.SequenceNode):
            if not n.value:
                raise c.fail(n, f"{what} 'picks' is an empty list; give at least one object id")
            picks = tuple(c.integer(v, f"{what} 'picks' item") for v in n.value)
        else:
            picks = c.integer(n, f"{what} 'picks'")
    return Expect(
        asks=c.boolean(keys["asks"], f"{what} 'asks'") if "asks" in keys else None,
        says=says,
        picks=picks,
        places=places,
        refuses=c.boolean(keys["refuses"], f"{what} 'refuses'") if "refuses" in keys else None,
        grounder=c.text(keys["grounder"], f"{what} 'grounder'", GROUNDER_NAMES) if "grounder" in keys else None,
        after=_after(c, keys["after"], f"{what} 'after'") if "after" in keys else None,
    )


def _place(c: _Checker, node: yaml.Node, what: str) -> dict[str, Any]:
    p = c.mapping(node, what, ("object", "onto", "near"))
    if "object" not in p or ("onto" in p) == ("near" in p):
        raise c.fail(node, f"{what} needs 'object' and exactly one of 'onto' or 'near'")
    place: dict[str, Any] = {"object": c.integer(p["object"], f"{what} object")}
    if "onto" in p:
        place["onto"] = c.integer(p["onto"], f"{what} onto")
    else:
        place["near"] = c.point(p["near"], f"{what} near")
    return place


def _after(c: _Checker, node: yaml.Node, what: str) -> dict[str, Any]:
    """`after: {rests_on: [[A, B]], on_table: [ids], held: id | null, left_of: [[A, B]], moved: [ids], ...}`."""
    keys = c.mapping(node, what, AFTER_KEYS)
    if not keys:
        raise c.fail(node, f"{what} is empty; give at least one of {', '.join(AFTER_KEYS)}")
    out: dict[str, Any] = {}
    for key, n in keys.items():
        if key == "held":
            if isinstance(n, yaml.ScalarNode) and n.tag.endswith("null"):
                out[key] = None
            else:
                out[key] = c.integer(n, f"{what} 'held' (an object id, or null for an empty hand)")
            continue
        if not isinstance(n, yaml.SequenceNode):
            shape = "a list of [A, B] pairs" if key in AFTER_PAIRS else "a list of object ids"
            raise c.fail(n, f"{what} {key!r} must be {shape}, got {c._kind(n)}")
        if key in AFTER_LISTS:
            out[key] = tuple(c.integer(v, f"{what} {key!r} item") for v in n.value)
            continue
        pairs = []
        for v in n.value:
            if not isinstance(v, yaml.SequenceNode) or len(v.value) != 2:
                raise c.fail(v, f"{what} {key!r} items must be pairs [A, B] of object ids, got {c._kind(v)}")
            a, b = (c.integer(x, f"{what} {key!r} pair item") for x in v.value)
            if a == b:
                raise c.fail(v, f"{what} {key!r} pair [{a}, {b}] names one object twice")
            pairs.append((a, b))
        out[key] = tuple(pairs)
    return out


def _turn(c: _Checker, node: yaml.Node, index: int) -> Turn:
    what = f"turn {index + 1}"
    keys = c.mapping(node, what, ("user", "expect", "robot", "digest", "events", "set"))
    line = node.start_mark.line + 1
    if ("user" in keys) == ("set" in keys):
        raise c.fail(node, f"{what} needs exactly one of 'user' (what the person typed) or 'set' (a settings change)")
    settings = None
    if "set" in keys:
        s = c.mapping(keys["set"], f"{what} 'set'", ("policy", "grounder", "user", "target"))
        choices = {"policy": POLICIES, "grounder": MODES, "user": USER_POSITIONS, "target": None}
        settings = {k: c.text(v, f"{what} 'set' {k}", choices[k]) if k != "target" else str(v.value)
                    for k, v in s.items()}
        if not settings:
            raise c.fail(keys["set"], f"{what} 'set' is empty; give at least one of policy, grounder or user")
    user = c.text(keys["user"], f"{what} 'user'") if "user" in keys else None
    if user is not None and len(user) > 20_000:
        raise c.fail(keys["user"], f"{what} 'user' is {len(user)} characters; at most 20000")
    return Turn(
        user=user, line=line, settings=settings,
        expect=_expect(c, keys["expect"], f"{what} 'expect'") if "expect" in keys else Expect(),
        robot=c.text(keys["robot"], f"{what} 'robot'") if "robot" in keys else None,
        digest=c.text(keys["digest"], f"{what} 'digest'") if "digest" in keys else None,
    )


def _scene(c: _Checker, node: yaml.Node, base: Path | None) -> Scene:
    keys = c.mapping(node, "'scene'", ("generator", "seed", "objects", "file", "user", "version", "structures", "name"))
    try:
        if "file" in keys:
            if len(keys) > 1:
                raise c.fail(node, "'scene' with 'file' takes no other keys")
            name = c.text(keys["file"], "'scene' file")
            return load_scene((base or Path.cwd()) / name)
        if "generator" in keys:
            from world.generate import generate

            extra = sorted(set(keys) - {"generator", "seed", "objects"})
            if extra:
                raise c.fail(node, f"'scene' with 'generator' takes only 'seed' and 'objects', not "
                                   f"{', '.join(map(repr, extra))} (those belong to an inline scene)")
            n_objects = c.integer(keys["objects"], "'scene' objects", "object counts", 201) if "objects" in keys else 8
            seed = c.integer(keys["seed"], "'scene' seed", "seeds", 2**32) if "seed" in keys else 0
            return generate(c.text(keys["generator"], "'scene' generator"), seed=seed, n_objects=n_objects)
        if "objects" not in keys:
            raise c.fail(node, "'scene' needs 'generator' (with seed, objects), 'file', or inline 'objects'")
        return scene_from_dict(c.value(node), f"{c.where}: line {node.start_mark.line + 1}: scene")
    except TranscriptError:
        raise
    except SceneError as exc:
        raise c.fail(node, f"the scene cannot be used: {exc}") from None
    except (ValueError, KeyError) as exc:
        raise c.fail(node, f"the scene cannot be generated: {exc}") from None


SAFE_TAGS = {f"tag:yaml.org,2002:{t}" for t in ("str", "int", "float", "bool", "null", "map", "seq", "timestamp")}


def _refuse_tags(c: _Checker, root: yaml.Node | None) -> None:
    """Refuse any explicit tag beyond YAML's plain types (!!python/..., !custom, !!binary, !!set)
    before anything is built, naming its line: nothing in a transcript is ever constructed as an object."""
    stack, seen = [root] if root is not None else [], set()
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        if node.tag not in SAFE_TAGS:
            tag = node.tag.replace("tag:yaml.org,2002:", "!!")
            raise c.fail(node, f"the YAML tag {tag} is not allowed; a transcript holds only plain text, numbers, "
                               "true/false, lists and mappings (robochat never builds objects from a file)")
        if isinstance(node, yaml.MappingNode):
            stack.extend(v for pair in node.value for v in pair)
        elif isinstance(node, yaml.SequenceNode):
            stack.extend(node.value)


def parse_transcript(text: str, where: str = "<transcript>", base: Path | None = None) -> Transcript:
    """Validate transcript YAML text and build its scene. Raises TranscriptError naming the line."""
    try:
        root, loader = compose(text)  # aliases counted as they expand; raw control bytes named by line
    except YAMLLimitError as exc:
        raise TranscriptError(f"{where}: {exc}") from None
    c = _Checker(where, loader)
    _refuse_tags(c, root)
    if root is None:
        raise TranscriptError(f"{where}: the file is empty; a transcript needs 'version', 'scene' and 'turns'")
    keys = c.mapping(root, "the transcript", ("version", "scene", "user_position", "grounder", "policy",
                                              "description", "recorded", "continues", "turns"))
    for required in ("version", "scene", "turns"):
        if required not in keys:
            raise c.fail(root, f"missing key {required!r}; a transcript needs 'version', 'scene' and 'turns'")
    if c.integer(keys["version"], "'version'", "versions") != 1:
        raise c.fail(keys["version"], "'version' must be 1; this robochat reads transcript version 1")
    turns_node = keys["turns"]
    if isinstance(turns_node, yaml.ScalarNode) and turns_node.tag.endswith("null"):
        turn_nodes: list[yaml.Node] = []  # a recording with no turns yet
    elif isinstance(turns_node, yaml.SequenceNode):
        turn_nodes = turns_node.value
    else:
        raise c.fail(turns_node, f"'turns' must be a list of turns, got {c._kind(turns_node)}")
    turns = tuple(_turn(c, n, i) for i, n in enumerate(turn_nodes))
    scene = _scene(c, keys["scene"], base)
    return Transcript(
        scene=scene, turns=turns, path=None,
        grounder=c.text(keys["grounder"], "'grounder'", MODES) if "grounder" in keys else DEFAULT_MODE,
        policy=c.text(keys["policy"], "'policy'", POLICIES) if "policy" in keys else DEFAULT_POLICY,
        user_position=c.text(keys["user_position"], "'user_position'", USER_POSITIONS) if "user_position" in keys else None,
        description=c.text(keys["description"], "'description'") if "description" in keys else "",
        continues=_continues(c, keys["continues"]) if "continues" in keys else None,
    )


def _continues(c: _Checker, node: yaml.Node) -> str:
    name = c.text(node, "'continues'")
    if not name or "/" in name or "\\" in name or name in (".", "..") or not name.endswith(".yaml"):
        raise c.fail(node, f"'continues' is {name!r}; it names the earlier part, a .yaml file in the same folder")
    return name


def load_transcript(path: str | Path) -> Transcript:
    """Read and validate a transcript file. Raises TranscriptError (never a traceback) for a bad file.

    A file with `continues: NAME` is a later part of one recording: the parts before it are read
    (the same folder, links not followed, at most MAX_PARTS), and the result holds the first
    part's scene and settings and every part's turns in order, so it replays from the start."""
    path = Path(path)
    t = _load_one(path, follow_links=True)
    parts, seen = [t], {path.name}
    while parts[0].continues is not None:
        name = parts[0].continues
        if name in seen or len(parts) >= MAX_PARTS:
            why = "names itself or a later part" if name in seen else f"is more than {MAX_PARTS} parts long"
            raise TranscriptError(f"{path}: the chain of 'continues' parts {why}; replay the first part instead")
        seen.add(name)
        parts.insert(0, _load_one(path.parent / name, follow_links=False))
    first = parts[0]
    turns = tuple(turn for part in parts for turn in part.turns)
    return Transcript(first.scene, turns, first.grounder, first.policy, first.user_position,
                      t.description or first.description, path, t.continues)


def _load_one(path: Path, follow_links: bool) -> Transcript:
    try:
        text = read_limited(path, MAX_BYTES, "transcript", follow_links)  # refuses /dev/zero, pipes and directories unread
    except FileNotFoundError:
        raise TranscriptError(f"{path}: no such transcript file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise TranscriptError(f"{path}: cannot read the transcript: {exc}") from None
    except ValueError as exc:
        raise TranscriptError(str(exc)) from None
    t = parse_transcript(text, str(path), base=path.parent)
    return Transcript(t.scene, t.turns, t.grounder, t.policy, t.user_position, t.description, path, t.continues)


def _dump(data: Any) -> str:
    return yaml.safe_dump(data, sort_keys=False, allow_unicode=True, width=1000, default_flow_style=None)


def header_text(scene: Scene, grounder: str, policy: str, user: str | None, recorded: str) -> str:
    """The top of a recorded transcript, ending with 'turns:' so that turns can be appended."""
    head = {"version": 1, "recorded": recorded, "scene": scene.to_dict(), "grounder": grounder, "policy": policy}
    if user is not None:
        head["user_position"] = user
    return _dump(head) + "turns:\n"


def continuation_header(header: str, previous: str) -> str:
    """`header` (from header_text) for a later part of the same recording, continuing `previous`
    (a file name in the same folder): the scene and settings stay those the recording began with."""
    assert header.endswith("turns:\n")
    return header[: -len("turns:\n")] + yaml.safe_dump({"continues": previous}, default_flow_style=False) + "turns:\n"


def turn_text(turn: dict[str, Any]) -> str:
    """One turn as a YAML list item, at the indentation the header's 'turns:' takes."""
    return _dump([turn])


__all__ = ["EXPECT_KEYS", "TranscriptError", "Expect", "Turn", "Transcript", "parse_transcript", "load_transcript",
           "header_text", "continuation_header", "turn_text", "MAX_BYTES", "MAX_PARTS"]

"""Malformed transcript YAML files: `transcript_cases(rng, n)` yields `Case`s every loader must refuse.

Families: bad YAML, empty, binary, a top level that is no mapping, missing and unknown keys, wrong
types, unknown choices, YAML booleans where text belongs (bare yes/no/on/off), bad `places`,
huge numbers, NaN, broken inline scenes, missing or broken scene files, Python object tags
(which must be refused, never built), alias bombs, deep nesting, duplicate keys, overlong
turns and several documents in one file.
"""

from __future__ import annotations

import copy
import json
import random
from collections.abc import Callable, Iterator

import yaml

from chatbot.clarify.policies import POLICIES
from chatbot.evaluation.stress.bad_scenes import SPECIAL_WORDS, SPECIALS, Case, valid_scene
from grounders.router import ADCG

Made = tuple[bytes, tuple[str, ...]] | tuple[bytes, tuple[str, ...], tuple[tuple[str, bytes], ...]]


def valid_transcript(rng: random.Random) -> dict:
    """A small valid transcript on a generated scene (so loading it builds a real scene)."""
    return {"version": 1, "scene": {"generator": rng.choice(("tabletop", "blocks", "row")), "seed": rng.randrange(50),
                                    "objects": rng.randint(4, 9)},
            "policy": rng.choice(POLICIES), "grounder": ADCG,
            "turns": [{"user": "pick up the red block", "expect": {"asks": False}},
                      {"user": "put it down", "expect": {"places": {"object": 1, "near": [0.5, 0.0, 0.02]}}}]}


def _dump(data: object) -> bytes:
    return yaml.safe_dump(data, sort_keys=False).encode()


def _missing(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    key = rng.choice(("version", "scene", "turns"))
    del data[key]
    return _dump(data), (key, "missing")


def _unknown_key(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    where = rng.choice(("top", "turn", "expect", "scene", "places"))
    key = rng.choice(("Version", "turn", "scenes", "speed") + (("user", "version") if where == "scene" else ()))
    target = {"top": data, "turn": data["turns"][0], "expect": data["turns"][0]["expect"], "scene": data["scene"],
              "places": data["turns"][1]["expect"]["places"]}[where]
    target[key] = "x"
    return _dump(data), ("unknown",)


WRONG = (("version", ("top",), (2, "1", True, 1.5, None, [1])),
         ("turns", ("top",), (5, "x", {"a": 1}, True)),
         ("policy", ("top",), (5, [], None)), ("grounder", ("top",), (1, {})), ("description", ("top",), (5, [1])),
         ("user", ("turn",), (5, [], None, 1.5)), ("expect", ("turn",), ([1], "x", 3)),
         ("robot", ("turn",), (5, [])), ("digest", ("turn",), (5, None)), ("set", ("turn",), ("policy", {"policy": 5})),
         ("picks", ("expect",), ("three", 1.5, True, -1, 10**9, [1])), ("asks", ("expect",), ("maybe", 1, None)),
         ("refuses", ("expect",), ("no way", 0)), ("says", ("expect",), (5, [1], {"a": 1})),
         ("seed", ("scene",), ("x", 1.5, [])), ("objects", ("scene",), ("many", 1.5)), ("generator", ("scene",), (5, [])))


def _wrong_type(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    key, (where,), values = rng.choice(WRONG)
    target = {"top": data, "turn": data["turns"][0], "expect": data["turns"][0]["expect"], "scene": data["scene"]}[where]
    if key == "set":
        target.pop("user")
    target[key] = copy.deepcopy(rng.choice(values))
    return _dump(data), (key,)


def _unknown_choice(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    key, value = rng.choice((("policy", "greedy"), ("grounder", "gpt"), ("user_position", "north"),
                             ("set", "up"), ("expect grounder", "auto"), ("generator", "forest")))
    if key == "set":
        data["turns"].append({"set": {"user": value}})
    elif key == "expect grounder":
        data["turns"][0]["expect"]["grounder"] = value
    elif key == "generator":
        data["scene"]["generator"] = value
    else:
        data[key] = value
    return _dump(data), (value, "choose")


def _yaml_boolean(rng: random.Random) -> Made:
    text = _dump(valid_transcript(rng)).decode()
    word = rng.choice(("yes", "no", "on", "off", "true", "False", "Yes", "NO"))
    line = rng.choice((f"- user: {word}\n", f"user_position: {word}\n", f"description: {word}\n",
                       f"- set: {{policy: {word}}}\n", f"- user: x\n  expect: {{says: {word}}}\n"))
    if line.startswith("- "):
        text = text.replace("turns:\n", "turns:\n" + line, 1)
    else:
        text = line + text
    return text.encode(), ("boolean", "text")


def _places(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    bad = rng.choice(({"near": [0.5, 0, 0]}, {"object": 1, "onto": 2, "near": [0.5, 0]}, {"object": 1},
                      {"object": 1, "near": [1, 2, 3, 4]}, {"object": 1, "near": [100, 0]},
                      {"object": 1, "near": "left"}, {"object": 1, "onto": "the cup"}, [1, 2]))
    data["turns"][1]["expect"]["places"] = bad
    return _dump(data), ("places", "near", "onto", "object")


def _huge(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    where = rng.choice(("seed", "objects", "picks", "onto", "version"))
    marker = "__HUGE__"
    if where in ("seed", "objects"):
        data["scene"][where] = marker
    elif where == "picks":
        data["turns"][0]["expect"]["picks"] = marker
    elif where == "onto":
        data["turns"][1]["expect"]["places"] = {"object": 1, "onto": marker}
    else:
        data["version"] = marker
    number = rng.choice(("9" * 30, "9" * 5000, "-" + "9" * 400, "1e400", "0x" + "f" * 40))
    return _dump(data).decode().replace(f"'{marker}'", number).replace(marker, number).encode(), (
        where, "number", "digits")


def _nan(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    value = rng.choice((".nan", ".inf", "-.inf", ".NaN"))
    if rng.random() < 0.5:
        data["turns"][1]["expect"]["places"]["near"] = ["__N__", 0.0]
        words: tuple[str, ...] = ("near",)
    else:
        data["scene"] = {"objects": [dict(valid_scene(rng)["objects"][0], position=["__N__", 0.0, 0.02])]}
        words = ("position",)
    return _dump(data).decode().replace("'__N__'", value).encode(), words


def _inline_scene(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    scene = valid_scene(rng)
    fault = rng.choice(("overlap", "kind", "huge", "color", "missing"))
    words: tuple[str, ...]
    if fault == "overlap":
        scene["objects"][1]["position"] = list(scene["objects"][0]["position"])
        words = ("overlap",)
    elif fault == "kind":
        scene["objects"][0]["kind"] = "unicorn"
        words = ("kind",)
    elif fault == "huge":
        scene["objects"][0]["position"][0] = 10**400
        words = ("position",)
    elif fault == "color":
        scene["objects"][0]["color"] = True
        words = ("color", "boolean")
    else:
        del scene["objects"][0]["position"]
        words = ("position",)
    data["scene"] = scene
    return _dump(data), words


def _scene_file(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    how = rng.choice(("missing", "broken", "not text", "with others", "directory"))
    if how == "missing":
        data["scene"] = {"file": "no-such-scene.json"}
        return _dump(data), ("no-such-scene.json",)
    if how == "broken":
        data["scene"] = {"file": "broken-scene.json"}
        return _dump(data), ("broken-scene.json",), (("broken-scene.json", b'{"version": 1, "objects": [}'),)
    if how == "directory":
        data["scene"] = {"file": "."}
        return _dump(data), ("directory", "read")
    data["scene"] = {"file": 5} if how == "not text" else {"file": "x.json", "seed": 3}
    return _dump(data), ("file",)


def _python_tag(rng: random.Random) -> Made:
    text = _dump(valid_transcript(rng)).decode()
    tag = rng.choice(("!!python/object/apply:os.system ['touch PWNED']", "!!python/name:os.system",
                      "!!python/object/new:builtins.exec ['open(\"PWNED\", \"w\")']", "!!python/module:os",
                      "!!python/tuple [1, 2]", "!!binary aGVsbG8=", "!custom x", "!!set {a, b}"))
    where = rng.choice(("scene", "user", "policy", "turn", "inline"))
    if where == "scene":
        text = text.replace("scene:\n", f"scene: {tag}\nold_scene:\n", 1)
    elif where == "user":
        text = text.replace("- user: pick up the red block", f"- user: {tag}", 1)
    elif where == "policy":
        text = text.replace("policy:", f"policy: {tag}\nold_policy:", 1)
    elif where == "turn":
        text = text.replace("turns:\n", f"turns:\n- {tag}\n", 1)
    else:
        obj = json.dumps(valid_scene(rng)["objects"][0])
        text = text.replace("scene:\n", f"scene: {{objects: [{obj}, {tag}]}}\nold_scene:\n", 1)
    return text.encode(), ("tag",)


def _alias(rng: random.Random) -> Made:
    body = _dump(valid_transcript(rng)).decode()
    if rng.random() < 0.5:  # a "billion laughs" of lists, where text belongs
        turns = ["- user: a\n  expect: {says: &a0 [x, x, x, x, x, x, x, x, x]}\n"]
        for i in range(1, rng.randint(4, 9)):
            turns.append(f"- user: a\n  expect: {{says: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]}\n")
        # refused by the alias bound (the expansion names aliases) or, when small, as a list where text goes
        return body.replace("turns:\n", "turns:\n" + "".join(turns), 1).encode(), ("says", "text", "alias")
    turn = rng.choice(("- &t {user: hi}\n- *t\n", "- &t {user: hi, expect: &e {asks: true}}\n- {user: b, expect: *e}\n"))
    return body.replace("turns:\n", "turns:\n" + turn, 1).encode(), ("anchor", "alias")


def _syntax(rng: random.Random) -> Made:
    text = _dump(valid_transcript(rng)).decode()
    how = rng.choice(("unclosed", "tab", "colons", "quote", "indent", "truncate", "several documents"))
    if how == "unclosed":
        text = text.replace("turns:", "turns: [", 1)
    elif how == "tab":
        text = text.replace("  ", "\t", 1)
    elif how == "colons":
        text = text + "policy: : : pomdp\n"
    elif how == "quote":
        text = text.replace("pick up", '"pick up', 1)
    elif how == "indent":
        text = text.replace("\n  generator", "\n      generator", 1)
    elif how == "truncate":
        text = text.replace("- user: put it down", "- user: put it down\n  expect: {places: {object: 1, near: [0.5,")
    else:
        text = text + "---\nversion: 1\n"
    return text.encode(), ("yaml", "twice", "unknown")


def _top_level(rng: random.Random) -> Made:
    return rng.choice((b"- a\n- b\n", b"42\n", b"just some text\n", b"[version, 1]\n", b"true\n")), (
        "mapping", "transcript")


def _empty(rng: random.Random) -> Made:
    return rng.choice((b"", b"\n\n", b"# only a comment\n", b"---\n", b"~\n", b"null\n", b"   ")), ("empty", "nothing")


def _binary(rng: random.Random) -> Made:
    return b"\xff\xfe" + bytes(rng.randrange(256) for _ in range(rng.randint(1, 1500))), ("utf-8", "read", "text")


def _deep(rng: random.Random) -> Made:
    depth = rng.choice((3_000, 30_000))
    inner = ("[" * depth + "]" * depth) if rng.random() < 0.5 else ("{a: " * depth + "1" + "}" * depth)
    return f"version: 1\nscene: {inner}\nturns: []\n".encode(), ("yaml", "deep", "nest", "recursion", "scene")


def _duplicate(rng: random.Random) -> Made:
    text = _dump(valid_transcript(rng)).decode()
    line = rng.choice(("policy: generic\n", "version: 1\n", "turns: []\n"))
    return (text + line).encode(), ("twice",)


def _long_turn(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    data["turns"][0]["user"] = "pick up the red block " * (1000 + rng.randrange(500))
    return _dump(data), ("characters",)


def _turn_shape(rng: random.Random) -> Made:
    data = valid_transcript(rng)
    bad = rng.choice(({"expect": {"asks": True}}, {"user": "hi", "set": {"policy": "generic"}}, "pick up the block",
                      None, [1, 2], {"set": {}}, {"set": {"speed": "fast"}}))
    data["turns"].insert(rng.randrange(3), bad)
    return _dump(data), ("turn",)


TRANSCRIPT_FAMILIES: dict[str, Callable[[random.Random], Made]] = {
    "missing key": _missing, "unknown key": _unknown_key, "wrong type": _wrong_type, "unknown choice": _unknown_choice,
    "yaml boolean": _yaml_boolean, "places": _places, "huge number": _huge, "nan": _nan, "inline scene": _inline_scene,
    "scene file": _scene_file, "python tag": _python_tag, "alias": _alias, "bad yaml": _syntax, "top level": _top_level,
    "empty": _empty, "binary": _binary, "deep nesting": _deep, "duplicate key": _duplicate, "long turn": _long_turn,
    "turn shape": _turn_shape,
}


def transcript_cases(rng: random.Random, n: int) -> Iterator[Case]:
    """`n` malformed transcript files, cycling through every family."""
    families = list(TRANSCRIPT_FAMILIES.items()) + [("special file", None)]
    for i in range(n):
        family, make = families[i % len(families)]
        if make is None:
            yield Case(family, ".yaml", b"", SPECIAL_WORDS, special=rng.choice(SPECIALS))
            continue
        made = make(rng)
        yield Case(family, ".yaml", made[0], made[1], made[2] if len(made) > 2 else ())


__all__ = ["TRANSCRIPT_FAMILIES", "transcript_cases", "valid_transcript"]

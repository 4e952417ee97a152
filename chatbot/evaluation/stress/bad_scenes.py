"""Malformed scene JSON files: `scene_cases(rng)` yields `Case`s that every loader must refuse.

Each case is one family of fault (bad JSON, wrong types, missing fields, unknown kinds, huge
numbers, NaN, overlapping objects, unknown keys, booleans where text belongs, deep nesting,
binary garbage, empty files, ...) applied to a freshly drawn valid scene, with the words a
clear refusal must contain (any one of them, case-insensitive) besides the file's name.
"""

from __future__ import annotations

import copy
import json
import random
from collections.abc import Callable, Iterator
from dataclasses import dataclass


@dataclass(frozen=True)
class Case:
    """One malformed file: its family, its bytes, and the words that name its problem."""

    family: str
    suffix: str
    content: bytes
    problem_words: tuple[str, ...]
    side_files: tuple[tuple[str, bytes], ...] = ()  # (name, bytes) written beside it first
    special: str = ""  # "fifo", "devzero" (a link to /dev/zero) or "dir": made instead of a file


def valid_scene(rng: random.Random) -> dict:
    """A small valid scene: three objects spaced along y, so no mutation overlaps by accident."""
    kinds = ("block", "mug", "can", "ball", "duck", "lego")
    colors = ("red", "green", "blue", "yellow", "white")
    objects = []
    for i, y in enumerate((-0.25, 0.0, 0.25)):
        kind = rng.choice(kinds)
        objects.append({"id": i + 1, "kind": kind, "color": rng.choice(colors), "size": "small",
                        "position": [round(rng.uniform(0.4, 0.6), 3), y, 0.02]})
    return {"version": 1, "user": rng.choice(("front", "behind", "left", "right")), "objects": objects}


def _dump(data: object) -> bytes:
    return json.dumps(data, indent=1).encode()


def _obj(rng: random.Random, data: dict) -> dict:
    return rng.choice(data["objects"])


WRONG = {"id": ("1", 1.5, True, None, [1], {"n": 1}, -3),
         "kind": (3, True, None, ["block"], {"kind": "block"}),
         "color": (False, 0, None, ["red"], {"r": 1}),
         "size": (1, True, None, ["small"], "tiny"),
         "position": ("0.5, 0, 0.02", [0.5, 0.0], [0.5, 0.0, 0.02, 1.0], {"x": 0.5}, None, 0.5, [True, 0.0, 0.02],
                      ["0.5", "0", "0.02"]),
         "yaw": ("north", None, True, [0.1]),
         "label": (5, True, ["a"], "x" * 41)}


def _missing(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    key = rng.choice(("id", "kind", "color", "position"))
    del _obj(rng, data)[key]
    return _dump(data), (key,)


def _wrong_type(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    key = rng.choice(sorted(WRONG))
    _obj(rng, data)[key] = copy.deepcopy(rng.choice(WRONG[key]))
    return _dump(data), (key,)


def _unknown_value(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    key = rng.choice(("kind", "color", "size"))
    value = rng.choice(("unicorn", "Red", "", "blocks", "red ", "BLOCK", "cup", "huge", "magenta", "🤖"))
    _obj(rng, data)[key] = value
    return _dump(data), (key, "unknown")


def _huge(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    obj = _obj(rng, data)
    key = rng.choice(("position", "id", "yaw"))
    marker = "__HUGE__"
    if key == "position":
        obj["position"][rng.randrange(3)] = marker
    else:
        obj[key] = marker
    number = rng.choice(("1e308", "-1e308", "1e400", "9" * 400, "-" + "9" * 401, "9" * 5000, "1" + "0" * 20))
    text = _dump(data).decode().replace(f'"{marker}"', number)
    return text.encode(), (key, "number", "digits", "json")


def _nan(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    obj = _obj(rng, data)
    key = rng.choice(("position", "yaw"))
    value = rng.choice((float("nan"), float("inf"), float("-inf")))
    if key == "position":
        obj["position"][rng.randrange(3)] = value
    else:
        obj["yaw"] = value
    return json.dumps(data).encode(), (key,)


def _overlap(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    a, b = rng.sample(data["objects"], 2)
    b["position"] = [a["position"][0] + rng.uniform(-0.005, 0.005), a["position"][1], a["position"][2]]
    return _dump(data), ("overlap",)


def _off_table(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    axis, value = rng.choice(((0, 5.0), (0, -0.3), (1, 2.0), (1, -0.9), (2, 3.0), (2, -0.5)))
    _obj(rng, data)["position"][axis] = value
    return _dump(data), ("position",)


def _unknown_key(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    key = rng.choice(("colour", "weight", "Position", "", "id ", "mass", "shape"))
    if rng.random() < 0.5:
        _obj(rng, data)[key] = 1
    else:
        data[key or "objs"] = 1
    return _dump(data), ("unknown",)


def _duplicate_id(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    data["objects"][2]["id"] = data["objects"][0]["id"]
    return _dump(data), ("duplicate",)


def _scene_field(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    key, values = rng.choice((("version", (2, 0, "1", True, None, 1.5, [1])), ("user", ("north", True, 3, "", None)),
                              ("objects", ({}, "x", 5, None)), ("name", (5, [], {"a": 1})),
                              ("structures", ({"row": [1, 2]}, {"row": [[99]]}, "row", [[1, 2]], {"row": [["1"]]}))))
    data[key] = rng.choice(values)
    return _dump(data), (key,)


def _too_many(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    data["objects"] = [dict(data["objects"][0], id=i) for i in range(201 + rng.randrange(50))]
    return _dump(data), ("objects", "at most")


def _top_level(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    text = rng.choice(("[]", "3", '"scene"', "null", "true", '[{"version": 1}]', "1e999"))
    return text.encode(), ("object",)


def _bad_json(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    text = _dump(valid_scene(rng)).decode()
    how = rng.choice(("truncate", "trailing comma", "single quotes", "comment", "unquoted key", "yaml yes"))
    if how == "truncate":
        text = text[: rng.randrange(1, len(text) - 1)]
    elif how == "trailing comma":
        text = text.replace("]\n}", "],\n}", 1)
    elif how == "single quotes":
        text = text.replace('"', "'")
    elif how == "comment":
        text = "// a scene\n" + text
    elif how == "unquoted key":
        text = text.replace('"kind"', "kind", 1)
    else:
        text = text.replace('"red"', "yes").replace('"green"', "yes").replace('"blue"', "yes").replace(
            '"yellow"', "yes").replace('"white"', "yes")
    return text.encode(), ("json",)


def _bool_text(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    data = valid_scene(rng)
    key = rng.choice(("kind", "color", "size", "label", "user", "name"))
    target = data if key in ("user", "name") else _obj(rng, data)
    target[key] = rng.choice((True, False))
    return _dump(data), (key,)


def _empty(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    return rng.choice((b"", b"   \n", b"\n\n", "\ufeff".encode(), b"\t")), ("json", "empty")


def _binary(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    blob = bytes(rng.randrange(256) for _ in range(rng.randint(1, 2000)))
    return b"\xff\xfe\x00" + blob, ("utf-8", "read", "binary", "text")


def _deep(rng: random.Random) -> tuple[bytes, tuple[str, ...]]:
    depth = rng.choice((2_000, 20_000, 200_000))
    if rng.random() < 0.5:
        return ("[" * depth + "]" * depth).encode(), ("json", "object", "nest", "deep", "recursion")
    inner = '{"a":' * depth + "1" + "}" * depth
    return ('{"version": 1, "objects": [' + inner + "]}").encode(), ("json", "object", "nest", "deep", "recursion")


SPECIALS = ("fifo", "devzero", "dir")
SPECIAL_WORDS = ("regular file", "directory")


SCENE_FAMILIES: dict[str, Callable[[random.Random], tuple[bytes, tuple[str, ...]]]] = {
    "missing field": _missing, "wrong type": _wrong_type, "unknown value": _unknown_value, "huge number": _huge,
    "nan": _nan, "overlap": _overlap, "off table": _off_table, "unknown key": _unknown_key,
    "duplicate id": _duplicate_id, "scene field": _scene_field, "too many": _too_many, "top level": _top_level,
    "bad json": _bad_json, "boolean text": _bool_text, "empty": _empty, "binary": _binary, "deep nesting": _deep,
}


def scene_cases(rng: random.Random, n: int) -> Iterator[Case]:
    """`n` malformed scene files, cycling through every family so that each is represented."""
    families = list(SCENE_FAMILIES.items()) + [("special file", None)]
    for i in range(n):
        family, make = families[i % len(families)]
        if make is None:  # a file that never ends or blocks: must be refused before it is read
            yield Case(family, ".json", b"", SPECIAL_WORDS, special=rng.choice(SPECIALS))
            continue
        content, words = make(rng)
        yield Case(family, ".json", content, words)


__all__ = ["Case", "SCENE_FAMILIES", "SPECIALS", "SPECIAL_WORDS", "scene_cases", "valid_scene"]

"""Score the grounders on the people-written evaluation set (tests/data/people; never trained or tuned on).

    python -m grounders.evaluate_people --json [--set DIR] [--grounder auto] [--failures FILE]

Every `DIR/<style>/instructions.jsonl` line (id, scene, text, action, gold_referents,
gold_destination, category, style) is grounded by "auto" (the router), "adcg" and "neural",
each model loaded once and each scene once (`grounders.batch`). Per grounder:

    referent_accuracy           the predicted referent set equals the gold set
    over_asking_rate            share of lines (all unambiguous) where the grounding says ambiguous
    destination_within_1_block  over lines with a gold destination: the predicted destination lies
                                within one block length (0.05 m) of the gold in x-y; an
                                {"object": id} on either side counts as that object's position
    action_accuracy             the predicted action equals the gold; no action word means "pick",
                                as the dialog reads a bare description
    categories, styles          {name: {n, referent_accuracy}}
    errors                      lines where the grounder raised (each counted as a miss)

Progress goes to stderr; the last stdout line is `{"n": ..., "auto": {...}, "adcg": {...},
"neural": {...}}`. `--failures FILE` writes every miss as JSONL (id, grounder, text, gold,
got, reason) for whoever works on the grounding.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from grounders.base import Grounding
from grounders.batch import Batch, LineError
from world.files import read_limited
from world.scene import Scene

DEFAULT_SET = Path(__file__).resolve().parent.parent / "tests" / "data" / "people"
MODES = ("auto", "adcg", "neural")
BLOCK_LENGTH = 0.05  # m: a medium block, the "one block" a person means
_FIELDS = ("id", "scene", "text", "action", "gold_referents", "gold_destination", "category", "style")


@dataclass(frozen=True)
class Item:
    """One gold instruction of the set, with its scene file resolved."""

    id: str
    scene_path: Path
    text: str
    action: str
    referents: frozenset[int]
    destination: dict[str, Any] | None
    category: str
    style: str


@dataclass(frozen=True)
class Outcome:
    """How one grounder did on one item: each check, and what it said."""

    referent_ok: bool
    asked: bool
    action_ok: bool
    destination_ok: bool | None  # None: the item has no gold destination
    got: dict[str, Any]
    reason: str | None
    raised: bool = False

    @property
    def missed(self) -> bool:
        return not (self.referent_ok and self.action_ok and not self.asked and self.destination_ok is not False)


def read_set(root: Path) -> list[Item]:
    """Every item under `root` (each `*/instructions.jsonl`, sorted). Raises ValueError naming a bad line."""
    files = sorted(root.glob("*/instructions.jsonl"))
    if not files:
        raise ValueError(f"no */instructions.jsonl under {root}; give --set the folder that holds the style folders")
    items = []
    for path in files:
        for number, raw in enumerate(read_limited(path, 50_000_000, "instructions file").splitlines(), start=1):
            if not raw.strip():
                continue
            try:
                rec = json.loads(raw)
            except json.JSONDecodeError as exc:
                raise ValueError(f"{path}:{number}: bad JSON: {exc}") from None
            missing = [f for f in _FIELDS if f not in rec]
            if missing:
                raise ValueError(f"{path}:{number}: missing field(s) {', '.join(missing)}")
            items.append(Item(rec["id"], path.parent / rec["scene"], rec["text"], rec["action"],
                              frozenset(rec["gold_referents"]), rec["gold_destination"], rec["category"], rec["style"]))
    return items


def destination_xy(destination: dict[str, Any] | None, scene: Scene) -> tuple[float, float] | None:
    """The x-y point a destination names: a position's (or a bare [x, y, z]), or the named object's; None if neither."""
    if not destination:
        return None
    if isinstance(destination, (list, tuple)):  # a bare [x, y] or [x, y, z], as a set's writer may give a position
        return (float(destination[0]), float(destination[1])) if len(destination) >= 2 else None
    if destination.get("position") is not None:
        x, y = destination["position"][:2]
        return float(x), float(y)
    if destination.get("object") is not None:
        by_id = {o.id: o for o in scene.objects}
        obj = by_id.get(destination["object"])
        return (obj.position[0], obj.position[1]) if obj is not None else None
    return None


def score(item: Item, grounding: Grounding, scene: Scene) -> Outcome:
    """Check one grounding against the item's gold."""
    action = grounding.action or "pick"
    dest_ok = None
    if item.destination is not None:
        gold, got = destination_xy(item.destination, scene), destination_xy(grounding.destination, scene)
        dest_ok = gold is not None and got is not None and math.dist(gold, got) <= BLOCK_LENGTH + 1e-9
    got = {"referents": sorted(grounding.referents), "action": grounding.action, "destination": grounding.destination,
           "ambiguous": grounding.ambiguous, "grounder": grounding.grounder}
    return Outcome(set(grounding.referents) == item.referents, grounding.ambiguous, action == item.action, dest_ok,
                   got, grounding.reason)


def raised(exc: Exception, item: Item) -> Outcome:
    """A grounder that raised on an item: a miss on every check."""
    why = f"{type(exc).__name__}: {exc}"
    return Outcome(False, False, False, None if item.destination is None else False, {"error": why}, why, raised=True)


def run(items: list[Item], modes: tuple[str, ...], batch: Batch) -> dict[str, list[Outcome]]:
    """Ground every item with every mode; progress on stderr."""
    outcomes: dict[str, list[Outcome]] = {m: [] for m in modes}
    for index, item in enumerate(items, start=1):
        try:
            scene = batch.scenes.get(item.scene_path)
        except LineError as exc:
            for mode in modes:
                print(f"{item.id}: {exc}", file=sys.stderr)
                outcomes[mode].append(raised(exc, item))
            continue
        for mode in sorted(modes, key=lambda m: m == "auto"):  # auto last: it reuses the others' answers
            try:
                outcomes[mode].append(score(item, batch.ground(item.text, scene, mode), scene))
            except Exception as exc:  # one grounder's failure is a miss for that line, not the end of the run
                print(f"{item.id}: {mode} raised {type(exc).__name__}: {exc} (counted as a miss)", file=sys.stderr)
                outcomes[mode].append(raised(exc, item))
        if index % 50 == 0 or index == len(items):
            print(f"{index}/{len(items)} instructions", file=sys.stderr)
    return outcomes


def _share(hits: int, n: int) -> float | None:
    return round(hits / n, 4) if n else None


def _by(items: list[Item], outcomes: list[Outcome], key: str) -> dict[str, dict[str, Any]]:
    groups: dict[str, list[bool]] = defaultdict(list)
    for item, out in zip(items, outcomes):
        groups[getattr(item, key)].append(out.referent_ok)
    return {name: {"n": len(oks), "referent_accuracy": _share(sum(oks), len(oks))} for name, oks in sorted(groups.items())}


def summarize(items: list[Item], outcomes: list[Outcome]) -> dict[str, Any]:
    """One grounder's metrics (see the module docstring)."""
    n = len(outcomes)
    dests = [o.destination_ok for o in outcomes if o.destination_ok is not None]
    return {
        "referent_accuracy": _share(sum(o.referent_ok for o in outcomes), n),
        "over_asking_rate": _share(sum(o.asked for o in outcomes), n),
        "destination_within_1_block": _share(sum(dests), len(dests)),
        "n_destinations": len(dests),
        "action_accuracy": _share(sum(o.action_ok for o in outcomes), n),
        "errors": sum(o.raised for o in outcomes),
        "categories": _by(items, outcomes, "category"),
        "styles": _by(items, outcomes, "style"),
    }


def write_failures(path: Path, items: list[Item], outcomes: dict[str, list[Outcome]]) -> int:
    """Every miss as one JSON line; returns how many."""
    count = 0
    with path.open("w", encoding="utf-8") as out:
        for mode, results in outcomes.items():
            for item, res in zip(items, results):
                if not res.missed:
                    continue
                failed = [name for name, bad in (("referents", not res.referent_ok), ("asked", res.asked),
                                                 ("action", not res.action_ok),
                                                 ("destination", res.destination_ok is False)) if bad]
                gold = {"referents": sorted(item.referents), "action": item.action, "destination": item.destination}
                out.write(json.dumps({"id": item.id, "grounder": mode, "category": item.category, "style": item.style,
                                      "text": item.text, "failed": failed, "gold": gold, "got": res.got,
                                      "reason": res.reason}) + "\n")
                count += 1
    return count


def evaluate(root: Path, modes: tuple[str, ...] = MODES, batch: Batch | None = None,
             failures: Path | None = None) -> dict[str, Any]:
    """`{"n": ..., mode: metrics, ...}` for the set under `root`."""
    items = read_set(root)
    outcomes = run(items, modes, batch or Batch(remember=True))
    if failures is not None:
        print(f"{write_failures(failures, items, outcomes)} misses written to {failures}", file=sys.stderr)
    return {"n": len(items), **{mode: summarize(items, outcomes[mode]) for mode in modes}}


def _print_table(result: dict[str, Any]) -> None:
    for mode in (m for m in MODES if m in result):
        r = result[mode]
        print(f"{mode:<7} referents {r['referent_accuracy']}  asks {r['over_asking_rate']}  "
              f"destination {r['destination_within_1_block']}  action {r['action_accuracy']}  errors {r['errors']}")
        for name, c in r["categories"].items():
            print(f"          {name:<18} n={c['n']:<4} referents {c['referent_accuracy']}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="Score the grounders on the people-written evaluation set.")
    ap.add_argument("--set", dest="root", type=Path, default=DEFAULT_SET,
                    help="folder holding <style>/instructions.jsonl (default: tests/data/people of this checkout)")
    ap.add_argument("--grounder", choices=MODES, help="score only this one (default: auto, adcg and neural)")
    ap.add_argument("--failures", type=Path, metavar="FILE", help="write every miss here as JSONL")
    ap.add_argument("--json", action="store_true", help="print the result as one JSON line (else a table, then the line)")
    args = ap.parse_args(argv)
    modes = (args.grounder,) if args.grounder else MODES
    try:
        result = evaluate(args.root, modes, failures=args.failures)
    except (OSError, ValueError) as exc:
        print(f"evaluate_people: {exc}", file=sys.stderr)
        return 2
    if not args.json:
        _print_table(result)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())

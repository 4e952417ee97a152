"""Rendered training data: region crops, boxes and expressions from generated scenes.

`python -m grounders.neural.dataset` renders `world.generate` scenes (tabletop and
blocks) with the head camera, takes the segmentation proposals as regions, and writes per
split (`train`, `val`) one `.npz` of crops, boxes and depth geometry (geometry.py) and
one `.json` of expressions:

    self:  [region, text]                   "the blue cup"          (S-LSTM)
    pairs: [region, context, text]          "the cup left of the bowl"; context -1 = the
                                            whole image, "the leftmost cup" (R-LSTM)
    pair_peers: [region, ...] per pair      the look-alikes a whole-image relation was
                                            judged against (empty for region contexts)

Training scenes have the held-out colour x kind pairs recoloured away, so the test
scenes of `evaluate` hold colours the networks never saw on those kinds.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from grounders.neural.encoder import crop_region, normalised_box, whole_image
from grounders.neural.expressions import (
    HELD_OUT_COMBOS,
    RegionFact,
    image_expression,
    image_relations_with_peers,
    relational_expression,
    relations,
    self_expression,
)
from grounders.neural.geometry import GEOM_DIM, region_geometry
from world.files import open_regular, read_limited
from world.scene import COLORS, USER_POSITIONS, Scene

DEFAULT_DIR = Path("data/neural")
SPLIT_SEEDS = {"train": 0, "val": 100_000, "test": 200_000}  # disjoint scene seeds per split
SELF_PER_REGION = 3
PAIRS_PER_SCENE = 24
IMAGE_PER_REGION = 2
MAX_DATA_BYTES = 500_000_000  # the index of the default 2,000-scene split is a few MB
FORMAT = 2  # bumped when the files change shape; `python -m grounders.neural.train` re-renders older ones


@dataclass
class SplitData:
    """Arrays and expressions of one split, grown scene by scene."""

    crops: list[np.ndarray] = field(default_factory=list)
    boxes: list[tuple[float, ...]] = field(default_factory=list)
    geometry: list[np.ndarray] = field(default_factory=list)
    region_scene: list[int] = field(default_factory=list)
    region_kind: list[str] = field(default_factory=list)
    region_color: list[str] = field(default_factory=list)
    region_size: list[str] = field(default_factory=list)
    images: list[np.ndarray] = field(default_factory=list)
    self_items: list[list] = field(default_factory=list)
    pair_items: list[list] = field(default_factory=list)
    pair_peers: list[list[int]] = field(default_factory=list)


def scene_for(split: str, index: int) -> Scene:
    """The `index`-th scene of a split: tabletop and block generators alternate, sizes 2..14."""
    from world.generate import generate

    seed = SPLIT_SEEDS[split] + index
    rng = random.Random(seed)
    generator = ("tabletop", "blocks", "tabletop", "mixed" if rng.random() < 0.3 else "blocks")[index % 4]
    n = rng.randint(2, 12 if generator == "tabletop" else 14)
    scene = generate(generator, seed=seed, n_objects=n, user=rng.choice(USER_POSITIONS))
    return recolour(scene) if split != "test" else scene


def recolour(scene: Scene) -> Scene:
    """Move every held-out colour x kind pair to the next colour that is not held out."""
    objects = []
    for o in scene.objects:
        color = o.color
        while (color, o.kind) in HELD_OUT_COMBOS:
            color = COLORS[(COLORS.index(color) + 1) % len(COLORS)]
        objects.append(replace(o, color=color))
    return scene.with_objects(objects)


def region_facts(scene: Scene, proposals) -> list[RegionFact]:
    """A RegionFact per proposal that names an object and has a depth centroid."""
    facts = []
    for p in proposals:
        if p.object_id is None or p.centroid is None:
            continue
        o = scene.by_id(p.object_id)
        facts.append(RegionFact(o.id, o.kind, o.color, o.size, p.centroid, o.height))
    return facts


def add_scene(data: SplitData, scene: Scene, scene_index: int, rng: random.Random) -> None:
    """Render `scene`, crop its regions and write its expressions into `data`."""
    from world.camera import proposals_seg, render

    r = render(scene)
    props = [p for p in proposals_seg(r) if p.object_id is not None and p.centroid is not None]
    facts = region_facts(scene, props)
    base = len(data.crops)
    geometry = region_geometry(r, props)
    for p, fact, geo in zip(props, facts, geometry):
        data.crops.append(crop_region(r.rgb, p.box))
        data.boxes.append(normalised_box(p.box, r.width, r.height))
        data.geometry.append(geo)
        data.region_scene.append(scene_index)
        data.region_kind.append(fact.kind)
        data.region_color.append(fact.color)
        data.region_size.append(fact.size)
    data.images.append(whole_image(r.rgb))
    for i, fact in enumerate(facts):
        for _ in range(SELF_PER_REGION):
            data.self_items.append([base + i, self_expression(fact, rng)])
        others = [f for f in facts if f.object_id != fact.object_id]
        rels, peers = image_relations_with_peers(fact, others)
        peer_rows = [base + facts.index(o) for o in peers]
        for rel in rels[:1]:
            twin = any(o.kind == fact.kind and o.color == fact.color for o in others)
            for _ in range(IMAGE_PER_REGION):
                text = image_expression(fact, rel, rng, with_color=twin or rng.random() < 0.5)
                data.pair_items.append([base + i, -1, text])
                data.pair_peers.append(peer_rows)
    pairs = [(i, j) for i in range(len(facts)) for j in range(len(facts)) if i != j]
    rng.shuffle(pairs)
    for i, j in pairs[:PAIRS_PER_SCENE]:
        rels = relations(facts[i], facts[j])
        if rels:
            rel = rels[0] if rng.random() < 0.6 else rng.choice(rels)
            data.pair_items.append([base + i, base + j, relational_expression(facts[i], facts[j], rel, rng)])
            data.pair_peers.append([])


def save(data: SplitData, out_dir: Path, split: str) -> None:
    out_dir.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(out_dir / f"{split}.npz", crops=np.stack(data.crops), boxes=np.asarray(data.boxes, np.float32),
                        geometry=np.asarray(data.geometry, np.float32).reshape(-1, GEOM_DIM),
                        region_scene=np.asarray(data.region_scene, np.int32), images=np.stack(data.images))
    meta = {"format": FORMAT, "self": data.self_items, "pairs": data.pair_items, "pair_peers": data.pair_peers,
            "region_kind": data.region_kind, "region_color": data.region_color, "region_size": data.region_size}
    (out_dir / f"{split}.json").write_text(json.dumps(meta))


def is_current(out_dir: Path, split: str = "train") -> bool:
    """Whether `out_dir` holds a split written by this version of `save`."""
    try:
        return json.loads(read_limited(out_dir / f"{split}.json", MAX_DATA_BYTES, "dataset index")).get("format") == FORMAT
    except (OSError, ValueError, AttributeError):
        return False


def load(out_dir: Path, split: str) -> tuple[dict[str, np.ndarray], dict]:
    """The arrays and the expressions of one split written by `save`."""
    fd = open_regular(out_dir / f"{split}.npz")  # a FIFO or a device in its place is refused, never read
    with os.fdopen(fd, "rb") as f, np.load(f, allow_pickle=False) as npz:
        arrays = dict(npz)
    meta = json.loads(read_limited(out_dir / f"{split}.json", MAX_DATA_BYTES, "dataset index"))
    return arrays, meta


def build(split: str, n_scenes: int, seed: int = 0, progress: bool = True) -> SplitData:
    """Render `n_scenes` scenes of `split` into a SplitData."""
    data = SplitData()
    rng = random.Random(seed + SPLIT_SEEDS[split])
    for k in range(n_scenes):
        add_scene(data, scene_for(split, k), k, rng)
        if progress and (k + 1) % 50 == 0:
            print(f"{split}: {k + 1}/{n_scenes} scenes, {len(data.crops)} regions", file=sys.stderr)
    return data


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m grounders.neural.dataset", description=__doc__.split("\n")[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_DIR, help="folder for train/val .npz and .json")
    parser.add_argument("--train-scenes", type=int, default=2000, help="training scenes to render")
    parser.add_argument("--val-scenes", type=int, default=150, help="validation scenes (calibration, early checks)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the expression sampler")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    summary: dict[str, object] = {"dataset": "neural", "out": str(args.out), "seed": args.seed}
    for split, n in (("train", args.train_scenes), ("val", args.val_scenes)):
        data = build(split, n, args.seed)
        save(data, args.out, split)
        summary.update({f"{split}_scenes": n, f"{split}_regions": len(data.crops),
                        f"{split}_self": len(data.self_items), f"{split}_pairs": len(data.pair_items)})
    seconds = time.perf_counter() - start
    summary.update({"seconds": round(seconds, 1),
                    "seconds_per_scene": round(seconds / max(1, args.train_scenes + args.val_scenes), 4)})
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

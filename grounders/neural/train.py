"""Train S-LSTM and R-LSTM on the rendered dataset, on the CPU, and write the shipped weights.

`python -m grounders.neural.train` renders the data if it is missing
(grounders/neural/dataset.py), trains both networks by teacher forcing with a
negative-bag margin (UMD RefExp's idea, which INGRESS used for R-LSTM: the expression
must be likelier for its own region than for a look-alike in the same scene) and word
dropout (a tenth of the words become <unk>, as unseen words do at grounding), fits the
grounding temperatures on validation scenes, and writes `weights/neural.pt` with
`weights/manifest.json` (command, seeds, data sizes, accuracies, sha256). A dataset
missing or of an older format (dataset.FORMAT) is rendered first, within the time budget.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import math
import os
import random
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import torch

from grounders.neural import dataset
from grounders.neural.encoder import N_COLORS, N_KINDS, N_SIZES, WHOLE_IMAGE_BOX, ModelConfig, to_tensor
from grounders.neural.geometry import GEOM_DIM, centroids, peer_layout
from grounders.neural.rlstm import RLSTM
from grounders.neural.slstm import SLSTM
from grounders.neural.vocab import Vocab
from world.scene import COLORS, KINDS, SIZES

WEIGHTS_DIR = Path(__file__).parent / "weights"
WEIGHTS_FILE = "neural.pt"
MANIFEST_FILE = "manifest.json"
REBUILD = "python -m grounders.neural.train"
UNK_INDEX = 3  # Vocab.unk
CALIBRATION_RESERVE_S = 150  # time kept back from training for calibration and saving


@dataclass(frozen=True)
class TrainConfig:
    """Optimiser settings; the defaults train both networks in about ten minutes on two cores."""

    epochs: int = 40
    scenes_per_batch: int = 16  # every region of these scenes is encoded once per step
    pairs_per_scene: int = 12  # R-LSTM items drawn per scene per step
    lr: float = 3e-3
    margin: float = 2.0  # nats by which the true region must beat a look-alike (negative-bag margin)
    margin_weight: float = 0.5
    attribute_weight: float = 0.5  # the encoders' auxiliary colour / kind / size heads
    word_dropout: float = 0.1  # share of words replaced by <unk>, so an unseen word does not derail the LSTM
    seed: int = 0
    threads: int = 1  # on a shared CPU, OpenMP threads spin waiting for each other: one is 5x faster
    max_minutes: float = 14.0  # stop early (and say so) rather than run past the 15-minute budget


def pad_tokens(vocab: Vocab, texts: list[str]) -> torch.Tensor:
    """(N, T) word indices ending in <eos>, right-padded with <pad>."""
    encoded = [vocab.encode(t) for t in texts]
    out = torch.zeros(len(encoded), max(map(len, encoded)), dtype=torch.long)
    for i, e in enumerate(encoded):
        out[i, : len(e)] = torch.tensor(e)
    return out


class Tensors:
    """One split as tensors, indexed by scene: regions, whole images, S items and R items."""

    def __init__(self, arrays: dict[str, np.ndarray], meta: dict, vocab: Vocab) -> None:
        self.crops = to_tensor(arrays["crops"])  # (R, 3, 32, 32)
        geometry = arrays["geometry"].astype(np.float32)  # (R, GEOM_DIM)
        self.layouts = torch.cat([torch.from_numpy(arrays["boxes"]), torch.from_numpy(geometry)], dim=1)  # (R, 11)
        self.centroids = centroids(geometry)  # (R, 3) metres
        self.images = to_tensor(arrays["images"])  # (S, 3, 32, 32)
        self.region_scene = arrays["region_scene"].astype(np.int64)
        self.kinds = meta["region_kind"]
        sizes = meta.get("region_size") or ["medium"] * len(self.kinds)
        self.attributes = torch.tensor([[COLORS.index(c), KINDS.index(k), SIZES.index(z)]
                                        for c, k, z in zip(meta["region_color"], self.kinds, sizes)])  # (R, 3)
        self.s_tokens = pad_tokens(vocab, [t for _, t in meta["self"]])
        self.r_tokens = pad_tokens(vocab, [t for _, _, t in meta["pairs"]])
        self.r_items = [(r, c) for r, c, _ in meta["pairs"]]
        self.r_peers: list[list[int]] = meta["pair_peers"]
        n_scenes = len(self.images)
        self.scene_regions: list[list[int]] = [[] for _ in range(n_scenes)]
        for i, sc in enumerate(self.region_scene.tolist()):
            self.scene_regions[sc].append(i)
        self.self_by_region: list[list[int]] = [[] for _ in range(len(self.crops))]
        for k, (r, _) in enumerate(meta["self"]):
            self.self_by_region[r].append(k)
        self.scene_pairs: list[list[int]] = [[] for _ in range(n_scenes)]
        for k, (r, _, _) in enumerate(meta["pairs"]):
            self.scene_pairs[int(self.region_scene[r])].append(k)

    def look_alike(self, region: int, exclude: set[int], rng: random.Random, differ: bool = False) -> int:
        """Another region of the same scene, of the same kind where there is one; `region` if none.

        With `differ`, never an exact twin (same colour, kind and size): S-LSTM cannot and must not
        tell twins apart (that is stage 2's job), so a twin is no negative for it.
        """
        others = [i for i in self.scene_regions[int(self.region_scene[region])] if i != region and i not in exclude]
        if differ:
            others = [i for i in others if not bool((self.attributes[i] == self.attributes[region]).all())]
        alike = [i for i in others if self.kinds[i] == self.kinds[region]]
        pool = alike if alike and rng.random() < 0.7 else others
        return rng.choice(pool) if pool else region


@dataclass
class Batch:
    """One step's scenes: their regions (encoded once) and the S and R rows drawn from them."""

    regions: torch.Tensor  # (U,) region indices
    scenes: torch.Tensor  # (S,) scene indices
    s_rows: torch.Tensor  # (U,) positions in `regions` (every region once)
    s_neg: torch.Tensor  # (U,) positions of a look-alike
    s_tokens: torch.Tensor  # (U, T)
    r_pos: torch.Tensor  # (P,) positions of referred regions
    r_ctx: torch.Tensor  # (P,) positions in regions + scenes (>= U: a whole image)
    r_neg: torch.Tensor  # (P,)
    r_tokens: torch.Tensor  # (P, T)
    r_image: torch.Tensor  # (P,) bool: the context is the whole image
    r_pos_peers: torch.Tensor  # (P, GEOM_DIM) the referred region's place among its look-alikes
    r_neg_peers: torch.Tensor  # (P, GEOM_DIM) the look-alike's place among the others


def drop_words(tokens: torch.Tensor, rate: float, unk: int, generator: torch.Generator) -> torch.Tensor:
    """`tokens` (B, T) with a `rate` share of the words (not <eos>, not padding) replaced by <unk>.

    At grounding an unseen word is scored as <unk> and fed back in; a model that met <unk>
    in training keeps its place in the sentence instead of losing the words after it.
    """
    if rate <= 0 or tokens.numel() == 0:
        return tokens
    hit = (torch.rand(tokens.shape, generator=generator) < rate) & (tokens > unk)
    return torch.where(hit, torch.full_like(tokens, unk), tokens)


def _peer_rows(data: Tensors, region: int, peers: list[int]) -> np.ndarray:
    return peer_layout(data.centroids[region], data.centroids[[p for p in peers if p != region]])


def make_batch(data: Tensors, scenes: list[int], cfg: TrainConfig, rng: random.Random,
               generator: torch.Generator | None = None) -> Batch:
    regions = [r for sc in scenes for r in data.scene_regions[sc]]
    pos = {r: k for k, r in enumerate(regions)}
    scene_pos = {sc: len(regions) + k for k, sc in enumerate(scenes)}
    s_items = [rng.choice(data.self_by_region[r]) for r in regions]
    s_neg = [pos[data.look_alike(r, set(), rng, differ=True)] for r in regions]
    picked = [k for sc in scenes for k in rng.sample(data.scene_pairs[sc], min(cfg.pairs_per_scene,
                                                                               len(data.scene_pairs[sc])))]
    r_pos, r_ctx, r_neg, pos_peers, neg_peers = [], [], [], [], []
    for k in picked:
        r, c = data.r_items[k]
        n = data.look_alike(r, {c}, rng)
        r_pos.append(pos[r])
        r_ctx.append(scene_pos[int(data.region_scene[r])] if c < 0 else pos[c])
        r_neg.append(pos[n])
        peers = data.r_peers[k]
        pos_peers.append(_peer_rows(data, r, peers))
        neg_peers.append(_peer_rows(data, n, [*peers, r]))  # the look-alike judged against the same group

    def t(x):
        return torch.tensor(x, dtype=torch.long)

    generator = generator or torch.Generator().manual_seed(cfg.seed)
    s_tokens = drop_words(data.s_tokens[t(s_items)], cfg.word_dropout, UNK_INDEX, generator)
    r_tokens = drop_words(data.r_tokens[t(picked)] if picked else data.r_tokens[:0], cfg.word_dropout,
                          UNK_INDEX, generator)
    is_image = torch.tensor([data.r_items[k][1] < 0 for k in picked], dtype=torch.bool)
    return Batch(t(regions), t(scenes), t(list(range(len(regions)))), t(s_neg), s_tokens,
                 t(r_pos), t(r_ctx), t(r_neg), r_tokens, is_image,
                 torch.from_numpy(np.asarray(pos_peers, np.float32).reshape(-1, GEOM_DIM)),
                 torch.from_numpy(np.asarray(neg_peers, np.float32).reshape(-1, GEOM_DIM)))


def _margin_loss(total: torch.Tensor, mean: torch.Tensor, same: torch.Tensor, cfg: TrainConfig) -> torch.Tensor:
    """Mean NLL of the true rows plus the hinge against their look-alikes (rows [b:])."""
    b = len(same)
    hinge = torch.relu(cfg.margin - (total[b:] - total[:b]))[~same]
    return mean[:b].mean() + cfg.margin_weight * (hinge.mean() if len(hinge) else 0.0)


def attribute_loss(logits: torch.Tensor, targets: torch.Tensor) -> torch.Tensor:
    """Cross-entropy of colour, kind and size from the encoder's auxiliary heads."""
    parts = torch.split(logits, [N_COLORS, N_KINDS, N_SIZES], dim=1)
    return sum(torch.nn.functional.cross_entropy(p, targets[:, i]) for i, p in enumerate(parts))


def s_loss(model: SLSTM, f: torch.Tensor, batch: Batch, cfg: TrainConfig) -> torch.Tensor:
    """S-LSTM: the expressions of every region, with the margin against a look-alike."""
    rows = torch.cat([batch.s_rows, batch.s_neg])
    total, mean = model.nll(f[rows], torch.cat([batch.s_tokens, batch.s_tokens]))
    return _margin_loss(total, mean, batch.s_neg == batch.s_rows, cfg)


def r_loss(model: RLSTM, every: torch.Tensor, batch: Batch, cfg: TrainConfig) -> torch.Tensor:
    """R-LSTM: (region, context) pairs; `every` holds the regions' then the whole images' features."""
    if len(batch.r_pos) == 0:
        return every.sum() * 0.0
    fc = every[batch.r_ctx]
    image = batch.r_image.unsqueeze(1)
    # A whole-image context carries the referred region's place among its look-alikes (geometry.py).
    fc_pos = torch.cat([fc[:, :-GEOM_DIM], torch.where(image, batch.r_pos_peers, fc[:, -GEOM_DIM:])], dim=1)
    fc_neg = torch.cat([fc[:, :-GEOM_DIM], torch.where(image, batch.r_neg_peers, fc[:, -GEOM_DIM:])], dim=1)
    vec = model.pair(torch.cat([every[batch.r_pos], every[batch.r_neg]]), torch.cat([fc_pos, fc_neg]))
    total, mean = model.nll(vec, torch.cat([batch.r_tokens, batch.r_tokens]))
    return _margin_loss(total, mean, batch.r_neg == batch.r_pos, cfg)


def joint_loss(s_model: SLSTM, r_model: RLSTM, data: Tensors, batch: Batch,
               cfg: TrainConfig) -> tuple[torch.Tensor, float, float]:
    """One pass of the shared encoder over the step's regions and whole images, then both losses."""
    n = len(batch.regions)
    crops = torch.cat([data.crops[batch.regions], data.images[batch.scenes]])
    image_layout = torch.tensor(WHOLE_IMAGE_BOX + (0.0,) * GEOM_DIM)
    layouts = torch.cat([data.layouts[batch.regions], image_layout.expand(len(batch.scenes), -1)])
    every, logits = s_model.encoder.with_attributes(crops, layouts)  # (U + S, D)
    s = s_loss(s_model, s_model.self_view(every[:n]), batch, cfg)
    r = r_loss(r_model, every, batch, cfg)
    aux = attribute_loss(logits[:n], data.attributes[batch.regions])
    return s + r + cfg.attribute_weight * aux, s.item(), r.item()


def learning_rate(peak: float, progress: float) -> float:
    """Linear warm-up over the first 5 % of training, then cosine down to zero."""
    if progress < 0.05:
        return peak * max(0.05, progress / 0.05)
    return peak * 0.5 * (1 + math.cos(math.pi * min(1.0, (progress - 0.05) / 0.95)))


def fit(s_model: SLSTM, r_model: RLSTM, data: Tensors, cfg: TrainConfig, deadline: float) -> dict:
    """Both networks over shuffled scene batches for `cfg.epochs` or until `deadline`."""
    rng = random.Random(cfg.seed)
    generator = torch.Generator().manual_seed(cfg.seed)  # word dropout
    params = list({id(p): p for m in (s_model, r_model) for p in m.parameters()}.values())  # shared encoder once
    opt = torch.optim.Adam(params, lr=cfg.lr)
    total_steps = cfg.epochs * -(-len(data.images) // cfg.scenes_per_batch)
    began = time.perf_counter()
    history: dict[str, list[float]] = {"slstm": [], "rlstm": []}
    stopped, n_steps = False, 0
    for epoch in range(cfg.epochs):
        s_model.train(), r_model.train()
        order = np.random.default_rng(cfg.seed + epoch).permutation(len(data.images)).tolist()
        losses: dict[str, list[float]] = {"slstm": [], "rlstm": []}
        for start in range(0, len(order), cfg.scenes_per_batch):
            if time.perf_counter() > deadline:
                stopped = True
                break
            batch = make_batch(data, order[start:start + cfg.scenes_per_batch], cfg, rng, generator)
            # Progress is steps done or time used, whichever is further: on a busy machine the
            # learning rate still anneals to zero by the deadline.
            progress = max(n_steps / total_steps, (time.perf_counter() - began) / max(1.0, deadline - began))
            for group in opt.param_groups:
                group["lr"] = learning_rate(cfg.lr, progress)
            loss, s_value, r_value = joint_loss(s_model, r_model, data, batch, cfg)
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(params, 5.0)
            opt.step()
            losses["slstm"].append(s_value)
            losses["rlstm"].append(r_value)
            n_steps += 1
        if losses["slstm"]:
            for name in history:
                history[name].append(round(float(np.mean(losses[name])), 4))
            print(f"epoch {epoch + 1}/{cfg.epochs} ({len(losses['slstm'])} steps): S-LSTM loss "
                  f"{history['slstm'][-1]:.3f}, R-LSTM loss {history['rlstm'][-1]:.3f}", file=sys.stderr)
        if stopped:
            print(f"time budget reached in epoch {epoch + 1}", file=sys.stderr)
            break
    s_model.eval(), r_model.eval()
    return {"loss": history, "epochs": len(history["slstm"]), "steps": n_steps, "stopped_early": stopped}


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog=REBUILD, description=__doc__.split("\n")[0])
    parser.add_argument("--data", type=Path, default=dataset.DEFAULT_DIR, help="dataset folder (rendered if missing)")
    parser.add_argument("--out", type=Path, default=WEIGHTS_DIR, help="where neural.pt and manifest.json go")
    parser.add_argument("--train-scenes", type=int, default=2000, help="scenes to render when the data is missing")
    parser.add_argument("--val-scenes", type=int, default=150, help="validation scenes when the data is missing")
    parser.add_argument("--epochs", type=int, default=TrainConfig.epochs, help="passes over the training scenes")
    parser.add_argument("--seed", type=int, default=0, help="torch, numpy and sampler seed")
    parser.add_argument("--max-minutes", type=float, default=TrainConfig.max_minutes, help="wall-clock budget")
    parser.add_argument("--calibration-scenes", type=int, default=80, help="validation scenes to fit the temperature")
    args = parser.parse_args(argv)
    cfg = TrainConfig(epochs=args.epochs, seed=args.seed, max_minutes=args.max_minutes)
    return run(cfg, args)


def run(cfg: TrainConfig, args) -> int:
    start, cpu_start, load_start = time.perf_counter(), time.process_time(), os.getloadavg()[0]
    torch.set_num_threads(cfg.threads)
    torch.manual_seed(cfg.seed)
    if not (args.data / "train.npz").exists() or not dataset.is_current(args.data):
        print(f"no dataset of format {dataset.FORMAT} in {args.data}; rendering it", file=sys.stderr)
        with contextlib.redirect_stdout(sys.stderr):  # its summary is progress here: one JSON line ends this command
            dataset.main(["--out", str(args.data), "--train-scenes", str(args.train_scenes),
                          "--val-scenes", str(args.val_scenes), "--seed", str(cfg.seed)])
    arrays, meta = dataset.load(args.data, "train")
    vocab = Vocab.build([t for _, t in meta["self"]] + [t for _, _, t in meta["pairs"]])
    data = Tensors(arrays, meta, vocab)
    mcfg = ModelConfig(n_vocab=len(vocab))
    deadline = start + 60 * cfg.max_minutes - CALIBRATION_RESERVE_S
    s_model = SLSTM(mcfg)
    r_model = RLSTM(mcfg, encoder=s_model.encoder)
    hist = fit(s_model, r_model, data, cfg, deadline)
    args.out.mkdir(parents=True, exist_ok=True)
    weights = args.out / WEIGHTS_FILE
    (args.out / MANIFEST_FILE).unlink(missing_ok=True)  # its sha256 is of the old weights: calibration loads these
    state = {"vocab": list(vocab.words), "model_config": asdict(mcfg), "temperature": 1.0,
             "slstm": s_model.state_dict(), "rlstm": r_model.state_dict()}
    torch.save(state, weights)
    from grounders.neural.evaluate import calibrate

    calibration = calibrate(weights, n_scenes=args.calibration_scenes)
    state["temperature"] = calibration["temperature"]
    state["temperature_relational"] = calibration["temperature_relational"]
    torch.save(state, weights)
    seconds = time.perf_counter() - start
    manifest = {
        "command": " ".join([REBUILD] + (sys.argv[1:] if args is not None else [])),
        "seeds": {"torch": cfg.seed, "dataset": cfg.seed, "scene_seeds": dataset.SPLIT_SEEDS},
        "train_config": asdict(cfg), "model_config": asdict(mcfg),
        "data": {"train_regions": len(data.crops), "train_self": len(data.s_tokens),
                 "train_pairs": len(data.r_tokens), "train_scenes": len(data.images), "vocab": len(vocab)},
        "history": hist,
        "validation": calibration, "wall_seconds": round(seconds, 1), "threads": cfg.threads,
        # How much of the machine this run had: the step count depends on it (the CPU is shared).
        "process_cpu_seconds": round(time.process_time() - cpu_start, 1),
        "load_average": [round(load_start, 2), round(os.getloadavg()[0], 2)],
        "files": {WEIGHTS_FILE: {"sha256": sha256(weights), "bytes": weights.stat().st_size}},
    }
    (args.out / MANIFEST_FILE).write_text(json.dumps(manifest, indent=1) + "\n")
    print(json.dumps({"train": "neural", "wall_seconds": round(seconds, 1), "vocab": len(vocab),
                      "epochs": hist["epochs"], "steps": hist["steps"], "slstm_loss": hist["loss"]["slstm"][-1],
                      "rlstm_loss": hist["loss"]["rlstm"][-1],
                      "weights_bytes": weights.stat().st_size, **{k: v for k, v in calibration.items()}}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())

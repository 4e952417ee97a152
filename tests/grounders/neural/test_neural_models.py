"""Model shapes, one training step, and the dataset on a small seed."""

import json
import random

import numpy as np
import torch

from grounders.neural import dataset
from grounders.neural.encoder import CROP, LAYOUT_DIM, ModelConfig, crop_region, normalised_box
from grounders.neural.expressions import HELD_OUT_COMBOS
from grounders.neural.rlstm import RLSTM
from grounders.neural.slstm import SLSTM
from grounders.neural.train import Tensors, TrainConfig, joint_loss, make_batch
from grounders.neural.vocab import Vocab


def test_shapes_of_both_networks():
    torch.manual_seed(0)
    config = ModelConfig(n_vocab=30, max_len=6)
    s, r = SLSTM(config), RLSTM(config)
    crops, boxes = torch.rand(4, 3, CROP, CROP), torch.rand(4, LAYOUT_DIM)
    f = s.features(crops, boxes)
    assert f.shape == (4, config.d_cnn + LAYOUT_DIM)
    tokens = torch.randint(4, 30, (4, 7))
    total, mean = s.nll(f, tokens)
    assert total.shape == mean.shape == (4,) and bool((total >= mean).all())
    assert s.caption(f).shape == (4, 6)
    g = r.features(crops, boxes)
    pairs = r.pair(g, g.flip(0))
    assert pairs.shape == (4, 2 * (config.d_cnn + LAYOUT_DIM))
    assert r.nll(pairs, tokens)[0].shape == (4,) and r.caption(pairs).shape == (4, 6)


def test_crop_and_box_encoding():
    rgb = np.zeros((40, 60, 3), np.uint8)
    rgb[10:20, 50:60] = 255  # a white patch at the right edge
    crop = crop_region(rgb, (50, 10, 60, 20))
    assert crop.shape == (CROP, CROP, 3) and crop.mean() > 100
    assert normalised_box((0, 0, 30, 20), 60, 40) == (0.0, 0.0, 0.5, 0.5, 0.25)


def test_dataset_on_a_small_seed_and_one_training_step(tmp_path):
    data = dataset.build("train", 3, seed=0, progress=False)
    assert len(data.images) == 3 and len(data.crops) >= 6
    assert all(c.shape == (CROP, CROP, 3) for c in data.crops)
    assert data.self_items and data.pair_items
    assert all(0 <= r < len(data.crops) and text for r, text in data.self_items)
    assert all((c, kind) not in HELD_OUT_COMBOS for kind, c in zip(data.region_kind, data.region_color))
    dataset.save(data, tmp_path, "train")
    arrays, meta = dataset.load(tmp_path, "train")
    assert arrays["crops"].shape[0] == len(meta["region_kind"]) == len(arrays["geometry"])
    assert len(meta["pair_peers"]) == len(meta["pairs"])
    assert all(peers == [] for (_, c, _), peers in zip(meta["pairs"], meta["pair_peers"]) if c >= 0)
    assert dataset.is_current(tmp_path)
    (tmp_path / "train.json").write_text(json.dumps({**meta, "format": 1}))  # an older dataset is re-rendered
    assert not dataset.is_current(tmp_path) and not dataset.is_current(tmp_path / "missing")
    (tmp_path / "train.json").write_text(json.dumps(meta))

    vocab = Vocab.build([t for _, t in meta["self"]] + [t for _, _, t in meta["pairs"]])
    tensors = Tensors(arrays, meta, vocab)
    torch.manual_seed(0)
    config = ModelConfig(n_vocab=len(vocab))
    s = SLSTM(config)
    r = RLSTM(config, encoder=s.encoder)
    cfg = TrainConfig()
    batch = make_batch(tensors, [0, 1, 2], cfg, random.Random(0))
    params = list({id(p): p for m in (s, r) for p in m.parameters()}.values())
    opt = torch.optim.Adam(params, lr=1e-2)
    _, s_before, r_before = joint_loss(s, r, tensors, batch, cfg)
    for _ in range(5):
        loss, _, _ = joint_loss(s, r, tensors, batch, cfg)
        opt.zero_grad()
        loss.backward()
        opt.step()
    _, s_after, r_after = joint_loss(s, r, tensors, batch, cfg)
    assert s_after < s_before and r_after < r_before

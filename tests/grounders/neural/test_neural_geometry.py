"""Depth geometry of regions, the whole-image peer slots, word dropout and the temperature fit."""

import numpy as np
import pytest
import torch

from grounders.neural.evaluate import calibration_error, fit_temperature
from grounders.neural.expressions import SELF_TEMPLATES
from grounders.neural.geometry import GEOM_DIM, centroids, peer_layout, region_geometry
from grounders.neural.train import drop_words
from world.scene import Scene, SceneObject


@pytest.fixture(scope="module")
def blocks_view():
    """A small red block near the camera and a large one farther away: the far one looks no bigger."""
    from world.camera import proposals_seg, render

    scene = Scene(objects=(SceneObject(1, "block", "red", (0.40, 0.10, 0.02), size="small"),
                           SceneObject(2, "block", "red", (0.70, -0.10, 0.03), size="large")))
    r = render(scene)
    return scene, r, proposals_seg(r)


def test_region_geometry_reads_size_and_place_from_depth(blocks_view):
    scene, r, props = blocks_view
    geo = region_geometry(r, props)
    assert geo.shape == (2, GEOM_DIM) and geo.dtype == np.float32
    small, large = (geo[[p.object_id for p in props].index(i)] for i in (1, 2))
    assert large[2] > small[2] * 1.2  # taller in metres, though it is farther from the camera
    for p, row in zip(props, centroids(geo)):
        x, y, _ = scene.by_id(p.object_id).position
        assert abs(row[0] - x) < 0.03 and abs(row[1] - y) < 0.03


def test_region_geometry_without_a_mask_is_zero(blocks_view):
    from dataclasses import replace

    _, r, props = blocks_view
    geo = region_geometry(r, [replace(props[0], mask=None), props[1]])
    assert not geo[0].any() and geo[1].any()


def test_peer_layout_says_which_side_is_clear():
    peers = np.array([[0.5, 0.0, 0.02], [0.6, -0.1, 0.02]])
    left = peer_layout(np.array([0.55, 0.2, 0.02]), peers)  # +y: further left than both
    assert left[0] > 0 and left[1] < 0 and left[4] == pytest.approx(0.4) and left[5] == 1.0
    alone = peer_layout(np.array([0.5, 0.0, 0.0]), np.zeros((0, 3)))
    assert not alone[:5].any() and alone[5] == 1.0


def test_word_dropout_keeps_eos_and_padding():
    tokens = torch.tensor([[5, 6, 7, 2, 0, 0]] * 200)
    dropped = drop_words(tokens, 0.3, 3, torch.Generator().manual_seed(0))
    assert (dropped[:, 3:] == tokens[:, 3:]).all()
    share = float((dropped[:, :3] == 3).float().mean())
    assert 0.2 < share < 0.4
    assert torch.equal(drop_words(tokens, 0.0, 3, torch.Generator()), tokens)


def test_held_out_self_phrasings_stay_out_of_training():
    assert not set(SELF_TEMPLATES["test"][:2]) & set(SELF_TEMPLATES["train"])


def test_temperature_cools_a_model_that_is_sure_and_wrong():
    sure_right = {"log_posterior": {0: 0.0, 1: -30.0}, "true_region": 0}
    sure_wrong = {"log_posterior": {0: 0.0, 1: -30.0}, "true_region": 1}
    assert fit_temperature([sure_right] * 9) == pytest.approx(1.0)  # never sharper than the likelihoods
    t = fit_temperature([sure_right] * 8 + [sure_wrong] * 2)
    assert t > 5.0
    assert calibration_error([sure_right] * 8 + [sure_wrong] * 2, t) < calibration_error(
        [sure_right] * 8 + [sure_wrong] * 2, 1.0)

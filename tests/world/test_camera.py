"""Camera renders and region proposals on the project's fixed scenes."""

import numpy as np
import pytest

from world.camera import iou, pixels_to_points, proposals_rgb, proposals_seg, render
from world.scene import load_scene


@pytest.fixture
def four(data_dir):
    return load_scene(data_dir / "scenes" / "four_front.json")


def test_render_shapes_and_mask_ids(four):
    r = render(four, width=160, height=120)
    assert r.rgb.shape == (120, 160, 3) and r.rgb.dtype == np.uint8
    assert r.depth.shape == (120, 160) and r.depth.dtype == np.float32
    assert set(np.unique(r.seg)) == {-1, 1, 2, 3, 4}


def test_head_camera_sees_the_robots_left_on_the_image_left(four):
    boxes = {p.object_id: p.box for p in proposals_seg(render(four))}
    # Object 1 is at y = +0.15 (the robot's left), object 2 at y = -0.15.
    assert boxes[1][0] < boxes[2][0]
    # Object 4 (x = 0.38) is nearer the robot than object 3 (x = 0.65): lower in the image.
    assert boxes[4][3] > boxes[3][3]


def test_top_camera_puts_the_far_edge_at_the_top(four):
    boxes = {p.object_id: p.box for p in proposals_seg(render(four, view="top"))}
    assert boxes[3][1] < boxes[4][1] and boxes[1][0] < boxes[2][0]


def test_centroids_from_depth_are_near_the_objects(four):
    for p in proposals_seg(render(four)):
        obj = four.by_id(p.object_id)
        assert np.linalg.norm(np.array(p.centroid[:2]) - obj.position[:2]) < 0.03


def test_rgb_proposals_map_to_the_right_ids(four):
    r = render(four)
    truth = {p.object_id: p.box for p in proposals_seg(r)}
    found = proposals_rgb(r)
    assert sorted(p.object_id for p in found) == [1, 2, 3, 4]
    for p in found:
        assert iou(p.box, truth[p.object_id]) >= 0.5


def test_empty_table_has_no_proposals(four):
    r = render(four.with_objects([]))
    assert proposals_rgb(r) == [] and proposals_seg(r) == []


def test_pixels_to_points_finds_the_table_plane(four):
    r = render(four.with_objects([]))
    pts = pixels_to_points(r, np.array([200, 220]), np.array([160, 100]))
    assert np.allclose(pts[:, 2], 0.0, atol=0.005)


def test_bad_view_is_a_clear_error(four):
    with pytest.raises(ValueError, match="unknown camera view 'side'"):
        render(four, view="side")

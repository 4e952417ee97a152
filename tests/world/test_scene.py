"""Scene JSON v1: round trips, the convention scenes as valid inputs, and every validation
error with a message that names the file, the object and the field."""

import copy
import json
from pathlib import Path

import pytest

from world.scene import Scene, SceneError, SceneObject, load_scene, scene_from_dict

GOOD = {"version": 1, "user": "front", "objects": [
    {"id": 1, "kind": "block", "color": "red", "size": "small", "position": [0.55, 0.10, 0.02]},
    {"id": 2, "kind": "mug", "color": "blue", "position": [0.60, -0.15, 0.045], "yaw": 1.57},
    {"id": 3, "kind": "can", "color": "white", "size": "large", "position": [0.40, 0.0, 0.066], "label": "7"}]}


def write(tmp_path: Path, data, name="scene.json") -> Path:
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else json.dumps(data))
    return path


def broken(change) -> dict:
    data = copy.deepcopy(GOOD)
    change(data)
    return data


def set_obj(index, key, value):
    def change(data):
        data["objects"][index][key] = value
    return change


def drop_obj(index, key):
    def change(data):
        del data["objects"][index][key]
    return change


def test_convention_scenes_load(data_dir):
    paths = sorted((data_dir / "scenes").glob("*.json"))
    assert len(paths) >= 5
    for path in paths:
        scene = load_scene(path)
        assert scene.name == path.stem and scene.objects
        assert scene_from_dict(scene.to_dict()).to_dict() == scene.to_dict()


def test_save_load_round_trip(tmp_path):
    scene = scene_from_dict(GOOD)
    scene = Scene(objects=scene.objects, user="left", structures={"row": [[1, 3]]}, name="")
    path = tmp_path / "round.json"
    scene.save(path)
    again = load_scene(path)
    assert again.objects == scene.objects
    assert (again.user, again.structures, again.name) == ("left", {"row": [[1, 3]]}, "round")
    assert again.by_id(3).label == "7" and again.by_id(2).yaw == pytest.approx(1.57)
    assert again.by_id(2).size == "medium", "size defaults to medium"


def test_scene_object_helpers():
    block = SceneObject(1, "block", "red", (0.5, 0.0, 0.02), "small")
    assert block.radius == pytest.approx(0.02) and block.height == pytest.approx(0.04)
    assert block.describe() == "small red block"
    assert block.moved((0.6, 0.1, 0.02)).position == (0.6, 0.1, 0.02)
    with pytest.raises(SceneError, match="unknown user position 'up'"):
        scene_from_dict(GOOD).with_user("up")


OBJECT_ERRORS = [
    (set_obj(0, "kind", "blok"), ["object 1", "field 'kind'", "unknown kind 'blok'", "known kinds: block"]),
    (set_obj(1, "color", "mauve"), ["object 2", "field 'color'", "unknown colour 'mauve'", "red"]),
    (set_obj(0, "size", "huge"), ["object 1", "field 'size'", "unknown size 'huge'", "small, medium, large"]),
    (drop_obj(2, "position"), ["object 3", "missing field 'position'"]),
    (drop_obj(0, "kind"), ["object 1", "missing field 'kind'"]),
    (set_obj(0, "position", [0.5, float("nan"), 0.02]), ["object 1", "field 'position'", "finite numbers"]),
    (set_obj(0, "position", ["0.5", "0.1", "0.02"]), ["object 1", "field 'position'", "'0.5'"]),
    (set_obj(0, "position", [0.5, 0.1, 0.02, 1.0]), ["object 1", "field 'position'", "[0.5, 0.1, 0.02, 1.0]"]),
    (set_obj(0, "position", "0.5, 0.1, 0.02"), ["object 1", "field 'position'"]),
    (set_obj(1, "id", 1), ["duplicate id 1", "field 'id'"]),
    (set_obj(1, "id", "two"), ["object two", "field 'id'", "whole number"]),
    (set_obj(0, "position", [1.5, 0.1, 0.02]), ["object 1", "field 'position'", "off the table"]),
    (set_obj(0, "position", [0.55, 0.1, -0.5]), ["object 1", "field 'position'", "z -0.5"]),
    (set_obj(0, "position", [0.60, -0.13, 0.02]), ["object 1 overlaps object 2", "field 'position'"]),
    (set_obj(0, "colour", "red"), ["object 1", "unknown field(s) 'colour'", "known: color"]),
    (set_obj(1, "yaw", "north"), ["object 2", "field 'yaw'"]),
    (set_obj(2, "label", 7), ["object 3", "field 'label'", "text"]),
]


@pytest.mark.parametrize("change,expected", OBJECT_ERRORS, ids=[e[1][-1] for e in OBJECT_ERRORS])
def test_object_errors_name_file_object_and_field(tmp_path, change, expected):
    path = write(tmp_path, broken(change), "bad_scene.json")
    with pytest.raises(SceneError) as err:
        load_scene(path)
    message = str(err.value)
    assert message.startswith(f"{path}:"), message
    for part in expected:
        assert part in message, message


SCENE_ERRORS = [
    ('{"version": 1, "objects": [', ["bad JSON", "line 1"]),
    ("[1, 2, 3]", ["a scene must be a JSON object", "got list"]),
    ('"scene"', ["a scene must be a JSON object", "got str"]),
    (broken(lambda d: d.update(version=2)), ["field 'version' is 2", "version 1"]),
    (broken(lambda d: d.update(version="1")), ["field 'version' is '1'"]),
    (broken(lambda d: d.update(robot="panda")), ["unknown field(s) 'robot'", "known:"]),
    (broken(lambda d: d.update(user="above")), ["field 'user' is 'above'", "front, behind, left, right"]),
    (broken(lambda d: d.update(objects={"1": {}})), ["field 'objects' must be a list"]),
    (broken(lambda d: d["objects"].append("block")), ["objects[3] must be an object", "got str"]),
    (broken(lambda d: d.update(structures={"row": [[1, 9]]})), ["field 'structures'", "existing object ids"]),
    (broken(lambda d: d.update(structures={"row": [[[1]]]})), ["field 'structures'"]),
    (broken(lambda d: d.update(name=3)), ["field 'name' must be text"]),
]


@pytest.mark.parametrize("data,expected", SCENE_ERRORS, ids=[e[1][0] for e in SCENE_ERRORS])
def test_scene_errors_name_file_and_field(tmp_path, data, expected):
    path = write(tmp_path, data, "whole.json")
    with pytest.raises(SceneError) as err:
        load_scene(path)
    assert str(err.value).startswith(f"{path}:")
    for part in expected:
        assert part in str(err.value), str(err.value)


YAML_BOOLEANS = [
    (broken(lambda d: d.update(version=True)), "field 'version' is True"),
    (broken(lambda d: d.update(user=False)), "field 'user' is False"),
    (broken(set_obj(0, "kind", True)), "unknown kind True"),
    (broken(set_obj(0, "color", "yes")), "unknown colour 'yes'"),
    (broken(set_obj(0, "size", "on")), "unknown size 'on'"),
    (broken(set_obj(0, "id", True)), "field 'id' must be a whole number"),
    (broken(set_obj(0, "position", [True, 0.1, 0.02])), "field 'position'"),
    (broken(set_obj(0, "label", False)), "field 'label' must be text"),
    (broken(lambda d: d.update(structures={"row": [[True, 2]]})), "field 'structures'"),
]


@pytest.mark.parametrize("data,expected", YAML_BOOLEANS, ids=[e[1] for e in YAML_BOOLEANS])
def test_yaml_ish_booleans_are_not_values(tmp_path, data, expected):
    path = write(tmp_path, data, "yamlish.json")
    with pytest.raises(SceneError, match=expected.replace("(", r"\(").replace(")", r"\)")):
        load_scene(path)


def test_json_nan_and_infinity_literals_are_rejected(tmp_path):
    text = json.dumps(GOOD).replace("0.55", "NaN", 1)
    with pytest.raises(SceneError, match="object 1: field 'position' must be \\[x, y\\] or \\[x, y, z\\], finite numbers"):
        load_scene(write(tmp_path, text))
    text = json.dumps(GOOD).replace("0.55", "Infinity", 1)
    with pytest.raises(SceneError, match="object 1: field 'position'"):
        load_scene(write(tmp_path, text))


def test_unreadable_files_are_clear_errors(tmp_path):
    with pytest.raises(SceneError, match="no such scene file"):
        load_scene(tmp_path / "missing.json")
    binary = tmp_path / "binary.json"
    binary.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(SceneError, match="binary.json: cannot read the scene file"):
        load_scene(binary)
    with pytest.raises(SceneError, match="bad JSON"):
        load_scene(write(tmp_path, "[" * 100000, "deep.json"))


def test_stacked_objects_are_not_overlapping():
    data = broken(lambda d: d["objects"].append(
        {"id": 4, "kind": "block", "color": "green", "size": "small", "position": [0.55, 0.10, 0.06]}))
    assert len(scene_from_dict(data).objects) == 4
    for z in (0.02, 0.03):  # beside it, or sunk into it: no bottom above the middle of block 1
        sunk = broken(lambda d, z=z: d["objects"].append(
            {"id": 4, "kind": "block", "color": "green", "size": "small", "position": [0.555, 0.10, z]}))
        with pytest.raises(SceneError, match="object 1 overlaps object 4"):
            scene_from_dict(sunk, "inline")


def test_a_rough_z_settles_on_what_is_below_and_is_reported():
    rough = broken(lambda d: d["objects"].append(
        {"id": 4, "kind": "block", "color": "green", "size": "small", "position": [0.55, 0.10, 0.05]}))
    scene = scene_from_dict(rough, "inline")
    assert scene.by_id(4).position[2] == pytest.approx(0.06)
    assert scene.notes == ("inline: object 4: z 0.05 moved to 0.060 to rest on object 1",)
    floating = broken(lambda d: d["objects"].append(
        {"id": 4, "kind": "block", "color": "green", "size": "small", "position": [0.40, -0.30, 0.5]}))
    scene = scene_from_dict(floating, "inline")
    assert scene.by_id(4).position[2] == pytest.approx(0.02)
    assert scene.notes == ("inline: object 4: z 0.5 moved to 0.020 to rest on the table",)


def test_exact_heights_are_kept_and_not_reported():
    scene = scene_from_dict(GOOD, "inline")
    assert [o.position for o in scene.objects] == [tuple(o["position"]) for o in GOOD["objects"]]
    assert scene.notes == ()


def test_touching_blocks_and_two_d_positions_make_a_row_and_a_tower():
    row = [{"id": i, "kind": "block", "color": "red", "size": "small", "position": [0.5, -0.1 + 0.04 * i]}
           for i in range(1, 6)]  # faces meet: 4 cm cubes 4 cm apart
    tower = [{"id": 10 + i, "kind": "block", "color": "blue", "size": "medium", "position": [0.62, 0.1]}
             for i in range(3)]  # listed bottom to top, no z given
    scene = scene_from_dict({"version": 1, "objects": row + tower}, "hand.json")
    assert all(scene.by_id(i).position[2] == pytest.approx(0.02) for i in range(1, 6))
    assert [round(scene.by_id(10 + i).position[2], 3) for i in range(3)] == [0.025, 0.075, 0.125]
    assert scene.notes == ()  # nothing was given a z, so nothing was moved


def test_what_is_written_inside_a_bowl_rests_on_its_floor():
    def bowl_with(*inside):
        return scene_from_dict({"version": 1, "user": "left", "objects": [
            {"id": 7, "kind": "bowl", "color": "green", "position": [0.65, -0.2, 0.03]}, *inside]}, "bowl.json")
    floor = 0.006  # the bowl's base
    ball = {"id": 8, "kind": "ball", "color": "yellow", "position": [0.65, -0.2, 0.04]}  # a rough z inside it
    scene = bowl_with(ball)
    assert scene.by_id(8).position[2] == pytest.approx(floor + 0.03)
    assert scene.notes == ()  # 4 mm: within what the loader keeps quiet about
    assert bowl_with({**ball, "position": [0.65, -0.2]}).by_id(8).position[2] == pytest.approx(floor + 0.03)
    low = bowl_with({**ball, "position": [0.65, -0.2, 0.02]})  # sunk through the floor: lifted onto it
    assert low.notes == ("bowl.json: object 8: z 0.02 moved to 0.036 to rest in object 7",)
    two = bowl_with({"id": 8, "kind": "ball", "color": "red", "size": "small", "position": [0.65, -0.175]},
                    {"id": 9, "kind": "ball", "color": "blue", "size": "small", "position": [0.65, -0.225]})
    assert [round(two.by_id(i).position[2], 3) for i in (8, 9)] == [0.03, 0.03]
    on_rim = bowl_with({**ball, "position": [0.65, -0.2, 0.09]})  # written on top: kept, physics drops it in
    assert on_rim.by_id(8).position[2] == pytest.approx(0.09)
    with pytest.raises(SceneError, match="object 7 overlaps object 8"):  # too wide to go in: it cuts the wall
        bowl_with({"id": 8, "kind": "teddy", "color": "brown", "size": "large", "position": [0.65, -0.2, 0.072]})
    with pytest.raises(SceneError, match="object 7 overlaps object 8"):  # beside the bowl, not in it
        bowl_with({**ball, "position": [0.65, -0.12, 0.03]})


def test_interpenetration_beyond_two_millimetres_is_refused():
    def pair(gap):
        return {"version": 1, "objects": [
            {"id": 1, "kind": "block", "color": "red", "size": "small", "position": [0.5, 0.0, 0.02]},
            {"id": 2, "kind": "block", "color": "red", "size": "small", "position": [0.5, 0.04 + gap, 0.02]}]}
    assert len(scene_from_dict(pair(-0.0015)).objects) == 2
    with pytest.raises(SceneError, match="object 1 overlaps object 2"):
        scene_from_dict(pair(-0.003))


def test_objects_out_of_reach_load_with_a_note():
    far = broken(lambda d: d["objects"].append(
        {"id": 4, "kind": "block", "color": "green", "size": "small", "position": [0.85, 0.40, 0.02]}))
    scene = scene_from_dict(far, "inline")
    assert any("object 4" in n and "out of the arm's reach" in n for n in scene.notes)


def test_positions_round_trip_at_full_precision():
    data = broken(lambda d: d["objects"][0].update(position=[0.500501, 0.150007, 0.02], yaw=0.123456789))
    scene = scene_from_dict(data)
    again = scene_from_dict(json.loads(scene.to_json()))
    assert again.by_id(1).position == (0.500501, 0.150007, 0.02)
    assert again.by_id(1).yaw == 0.123456789


def test_an_object_hanging_over_a_corner_is_refused_and_infinity_is_named():
    corner = broken(lambda d: d["objects"][0].update(position=[0.2, 0.5, 0.02]))
    with pytest.raises(SceneError, match="hangs over the table's edge"):
        scene_from_dict(corner, "inline")
    with pytest.raises(SceneError, match="inf"):
        scene_from_dict(json.loads(json.dumps(GOOD).replace("0.55", "Infinity", 1), parse_constant=float))

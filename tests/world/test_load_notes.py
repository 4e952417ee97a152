"""What a person hears when a hand-written scene loads: settled heights, reach, and no room."""

from world.load_notes import load_notes
from world.scene import scene_from_dict


def test_notes_name_settled_out_of_reach_and_crowded_objects():
    scene = scene_from_dict({"version": 1, "objects": [
        {"id": 1, "kind": "block", "color": "red", "size": "small", "position": [0.5, -0.06]},
        {"id": 3, "kind": "mug", "color": "white", "position": [0.62, 0.15, 0.06]},
        {"id": 5, "kind": "block", "color": "green", "position": [0.78, 0.3, 0.025]},
        {"id": 6, "kind": "bottle", "color": "green", "size": "large", "position": [0.4, 0.2]},
        {"id": 7, "kind": "can", "color": "red", "size": "small", "position": [0.4, 0.265]},
        {"id": 8, "kind": "bottle", "color": "blue", "size": "large", "position": [0.4, 0.33]}]}, "hand.json")
    notes = load_notes(scene)
    assert any("object 3: z 0.06 moved to 0.045 to rest on the table" in n for n in notes)
    assert any("object 5" in n and "out of the arm's reach" in n for n in notes)
    assert any(n.startswith("7 (red can) has no room for my hand") for n in notes), notes
    assert not any("object 1" in n or n.startswith("1 (") for n in notes)

"""Training smoke run (slow tier): the real command on a tiny dataset writes loadable weights."""

import json

import pytest

from grounders.neural import NeuralGrounder, dataset, train


@pytest.mark.slow
def test_training_smoke_run_writes_weights_and_manifest(tmp_path):
    data_dir, out = tmp_path / "data", tmp_path / "weights"
    assert dataset.main(["--out", str(data_dir), "--train-scenes", "12", "--val-scenes", "3"]) == 0
    assert train.main(["--data", str(data_dir), "--out", str(out), "--epochs", "2",
                       "--calibration-scenes", "2", "--max-minutes", "5"]) == 0
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["data"]["train_scenes"] == 12 and manifest["history"]["epochs"] == 2
    assert len(manifest["files"]["neural.pt"]["sha256"]) == 64
    from world.scene import Scene, SceneObject

    scene = Scene(objects=(SceneObject(1, "block", "red", (0.5, 0.0, 0.025)),))
    assert NeuralGrounder.load(out / "neural.pt").ground("the red block", scene).referents == (1,)

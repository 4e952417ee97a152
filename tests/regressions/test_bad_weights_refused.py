"""Silent bad models (issue 17, class 6): NaN in neural.pt made every turn "Something went wrong
(OpenCV kmeans ...)", NaN in factors.json picked without asking, a temperature of 0 printed
`{"1": NaN}`, and the manifest's sha256 was never checked. Now each is refused at load with a
GrounderError naming the file and the command that rebuilds it.
"""

from __future__ import annotations

import json
import shutil

import pytest

from grounders.adcg.factors import TRAIN_COMMAND
from grounders.adcg.model import WEIGHTS_DIR, Model
from grounders.base import GrounderError


@pytest.fixture
def adcg_copy(tmp_path):
    out = tmp_path / "adcg"
    shutil.copytree(WEIGHTS_DIR, out)
    return out


def _edit_factors(folder, change, keep_manifest=False):
    path = folder / "factors.json"
    data = json.loads(path.read_text())
    change(data)
    path.write_text(json.dumps(data))
    if not keep_manifest:
        (folder / "manifest.json").unlink()


def test_shipped_adcg_weights_match_their_manifest():
    manifest = json.loads((WEIGHTS_DIR / "manifest.json").read_text())
    assert set(manifest["files"]) == {"factors.json", "tagger.json", "grammar.pcfg"}
    Model.load()


def test_a_changed_adcg_file_fails_the_manifest_hash(adcg_copy):
    _edit_factors(adcg_copy, lambda d: d["weights"].update({"o:color_match": 0.0}), keep_manifest=True)
    with pytest.raises(GrounderError) as err:
        Model.load(adcg_copy)
    assert "factors.json" in str(err.value) and "sha256" in str(err.value) and TRAIN_COMMAND in str(err.value)


@pytest.mark.parametrize("value", ["NaN", "Infinity", "-Infinity"])
def test_non_finite_factor_is_refused(adcg_copy, value):
    name = next(iter(json.loads((adcg_copy / "factors.json").read_text())["weights"]))
    path = adcg_copy / "factors.json"
    _edit_factors(adcg_copy, lambda d: None)
    path.write_text(path.read_text().replace(f'"{name}": ', f'"{name}": {value}, "was": ', 1))
    with pytest.raises(GrounderError) as err:
        Model.load(adcg_copy)
    assert "factors.json" in str(err.value) and name in str(err.value) and TRAIN_COMMAND in str(err.value)


def test_urandom_as_tagger_is_refused_unread(adcg_copy):
    (adcg_copy / "tagger.json").unlink()
    (adcg_copy / "tagger.json").symlink_to("/dev/urandom")
    with pytest.raises(GrounderError, match="tagger.json.*not a regular file.*python -m grounders.adcg.train"):
        Model.load(adcg_copy)


def test_missing_and_truncated_adcg_files_name_the_command(adcg_copy):
    (adcg_copy / "grammar.pcfg").unlink()
    with pytest.raises(GrounderError, match="grammar.pcfg is missing.*python -m grounders.adcg.train"):
        Model.load(adcg_copy)
    shutil.copy(WEIGHTS_DIR / "grammar.pcfg", adcg_copy / "grammar.pcfg")
    text = (adcg_copy / "tagger.json").read_text()
    (adcg_copy / "tagger.json").write_text(text[: len(text) // 2])
    with pytest.raises(GrounderError, match="tagger.json|sha256"):
        Model.load(adcg_copy)


torch = pytest.importorskip("torch")


@pytest.fixture
def neural_copy(tmp_path):
    from grounders.neural.grounder import WEIGHTS

    out = tmp_path / "neural"
    shutil.copytree(WEIGHTS.parent, out)
    return out / "neural.pt"


def _edit_state(path, change):
    state = torch.load(path, map_location="cpu", weights_only=True)
    change(state)
    torch.save(state, path)
    (path.parent / "manifest.json").unlink()


def test_nan_tensor_is_refused_naming_it(neural_copy):
    from grounders.neural.grounder import REBUILD, load_two_stage

    def poison(state):
        name = next(k for k, v in state["slstm"].items() if v.is_floating_point())
        state["slstm"][name].view(-1)[0] = float("nan")

    _edit_state(neural_copy, poison)
    with pytest.raises(GrounderError) as err:
        load_two_stage(neural_copy)
    assert "NaN" in str(err.value) and "slstm." in str(err.value) and REBUILD in str(err.value)


@pytest.mark.parametrize("value", [0.0, -1.0, float("nan")])
def test_bad_temperature_is_refused(neural_copy, value):
    from grounders.neural.grounder import REBUILD, load_two_stage

    _edit_state(neural_copy, lambda s: s.update(temperature=value))
    with pytest.raises(GrounderError, match=f"temperature.*{REBUILD}"):
        load_two_stage(neural_copy)


def test_neural_weights_not_matching_the_manifest_are_refused(neural_copy):
    from grounders.neural.grounder import load_two_stage

    data = bytearray(neural_copy.read_bytes())
    data[-100] ^= 0xFF
    neural_copy.write_bytes(bytes(data))
    with pytest.raises(GrounderError, match="sha256"):
        load_two_stage(neural_copy)


def test_fifo_as_neural_weights_is_refused_without_blocking(neural_copy):
    import os

    from grounders.neural.grounder import load_two_stage

    neural_copy.unlink()
    os.mkfifo(neural_copy)
    with pytest.raises(GrounderError, match="named pipe"):
        load_two_stage(neural_copy)

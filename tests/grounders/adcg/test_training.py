"""Training smoke run: a tiny corpus trains, saves readable weights, and loads back."""

import json

import pytest

from grounders.adcg import AdcgGrounder
from grounders.adcg.train import main


@pytest.mark.slow
def test_training_smoke(tmp_path, capsys):
    assert main(["--examples", "120", "--out", str(tmp_path), "--no-eval"]) == 0
    line = capsys.readouterr().out.strip().splitlines()[-1]
    assert json.loads(line)["examples"] == 120
    weights = json.loads((tmp_path / "factors.json").read_text())["weights"]
    assert "o:color_match" in weights and weights["o:color_match"] > 0
    assert AdcgGrounder.load(tmp_path).name == "adcg"

"""`python -m chatbot.tasks`: episodes are generated with facts that the untouched world fails, and a
short run prints the JSON keys the issue names."""

import json

from chatbot.evaluation.tasks import KINDS, _extra_facts, episodes, main
from chatbot.transcripts.replay import check_after


def test_every_kind_is_generated_and_its_facts_need_the_moves():
    eps = episodes(len(KINDS) * 2)
    assert {e.kind for e in eps} == set(KINDS)
    for e in eps:
        start = {o.id: o.position for o in e.scene.objects}
        untouched = check_after(e.after, e.scene, None, start) + _extra_facts(e, e.scene, start)
        if e.kind != "put_back":  # a put-back's facts are the start itself
            assert untouched, f"{e.kind} {e.turns}: the facts already hold before anything moved"


def test_a_short_run_prints_the_json_line(capsys):
    assert main(["--json", "--episodes", "3", "--quiet"]) == 0
    line = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert line["episodes"] == 3
    assert {"success", "step_success", "seconds_per_step", "partial_kept"} <= set(line)
    assert 0.0 <= line["success"] <= 1.0 and line["seconds_per_step"] > 0

"""Disk full or a file-size limit (issue 17, class 2): a half-written turn (`expect:\\n    grounde`)
made the whole autosave unreadable, the later `/save` held only the turns after the failure
under the original header while saying "Saved the transcript so far", and the warning went to
stderr only. Now a failed write is cut back (the file ends on its last whole turn and replays),
the reply says so, the turn stays pending and is written once there is room, and `/save` writes
the whole conversation from memory.

The limit is a real RLIMIT_FSIZE in a child process (SIGXFSZ ignored, as CPython does), raised
again later in the same child as a disk that was cleared would be.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

from chatbot.transcripts.format import load_transcript
from chatbot.transcripts.replay import replay_files
from tests.chatbot.dialog_support import ScriptedGrounder

ROOT = Path(__file__).resolve().parents[2]

CHILD = textwrap.dedent("""
    import json, resource, signal, sys
    from pathlib import Path
    from chatbot.dialog import DialogManager
    from tests.chatbot.dialog_support import SCENE, ScriptedGrounder

    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    out = Path(sys.argv[1])
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder()}, grounder="adcg", transcript=out / "auto.yaml")
    replies = []
    said = ["pick up the blue block", "put it down", "pick up the green mug", "put it down", "what do you see"]
    for i, text in enumerate(said * 2):
        if i == 2:
            size = (out / "auto.yaml").stat().st_size
            resource.setrlimit(resource.RLIMIT_FSIZE, (size + 300, resource.RLIM_INFINITY))
        if i == 7:  # room again
            resource.setrlimit(resource.RLIMIT_FSIZE, (resource.RLIM_INFINITY, resource.RLIM_INFINITY))
        replies.append(dm.handle(text).text)
        if i == 5:
            (out / "during.yaml").write_text((out / "auto.yaml").read_text())
            try:
                dm.save_transcript(out / "blocked.yaml")
                replies.append("SAVED")
            except OSError as exc:
                replies.append("SAVE FAILED: " + str(exc))
    dm.save_transcript(out / "saved.yaml")
    dm.close()
    print(json.dumps(replies))
""")


def test_file_size_limit_loses_no_turn(tmp_path):
    child = subprocess.run([sys.executable, "-c", CHILD, str(tmp_path)], cwd=ROOT, capture_output=True, text=True,
                           timeout=600)
    assert child.returncode == 0, child.stderr[-2000:]
    replies = json.loads(child.stdout.strip().splitlines()[-1])
    warned = [r for r in replies if "Autosave:" in r]
    assert warned and "not written" in warned[0] and "file-size limit" in warned[0]
    assert any(r.startswith("SAVE FAILED") for r in replies)  # said, not "Saved the transcript so far"
    assert not (tmp_path / "blocked.yaml").exists()  # a failed /save leaves nothing half-written
    during = load_transcript(tmp_path / "during.yaml")  # mid-failure, the autosave still parses
    assert 2 <= len(during.turns) < 6
    grounders = {"adcg": ScriptedGrounder()}
    assert replay_files([str(tmp_path / "during.yaml")], grounders=grounders) == 0
    auto, saved = load_transcript(tmp_path / "auto.yaml"), load_transcript(tmp_path / "saved.yaml")
    assert len(auto.turns) == len(saved.turns) == 10  # the pending turns caught up once there was room
    assert [t.user for t in auto.turns] == [t.user for t in saved.turns]
    assert replay_files([str(tmp_path / "auto.yaml"), str(tmp_path / "saved.yaml")], grounders=grounders) == 0

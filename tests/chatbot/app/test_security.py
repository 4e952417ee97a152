"""Security (issue 7): YAML only through the safe loader, weights only with weights_only=True, and
`/save`, `/load`, `--scene` that never write outside what the user named, never overwrite unasked
and never execute file content. End to end: Session and the CLI over a real DialogManager and sim.
"""

from __future__ import annotations

import ast
import contextlib
import io
import sys
from pathlib import Path

import pytest

from chatbot.app.cli import main
from chatbot.app.commands import Session
from chatbot.dialog import DialogManager
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder

ROOT = Path(__file__).resolve().parents[3]
PACKAGES = ("chatbot", "grounders", "world")
UNSAFE_YAML = {"load", "load_all", "unsafe_load", "unsafe_load_all", "full_load", "full_load_all"}
UNSAFE_NAMES = {"Loader", "UnsafeLoader", "FullLoader", "CLoader", "CUnsafeLoader", "CFullLoader"}
EVIL = "version: 1\nscene: !!python/object/apply:os.system ['touch PWNED']\nturns: []\n"


def _calls(tree: ast.AST):
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            yield node


def _offences(path: Path) -> list[str]:
    """Every unsafe deserialisation in one source file, as 'file:line: what'."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            names = [a.name for a in node.names] + [getattr(node, "module", None) or ""]
            if any(n.split(".")[0] in ("pickle", "marshal", "shelve", "dill", "cloudpickle") for n in names):
                found.append(f"{path}:{node.lineno}: imports a pickle-like module")
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id == "yaml" \
                and node.attr in UNSAFE_NAMES:
            found.append(f"{path}:{node.lineno}: yaml.{node.attr}")
    for call in _calls(tree):
        func = call.func
        owner = func.value.id if isinstance(func, ast.Attribute) and isinstance(func.value, ast.Name) else None
        if owner == "yaml" and func.attr in UNSAFE_YAML:
            found.append(f"{path}:{call.lineno}: yaml.{func.attr} (use yaml.safe_load or yaml.SafeLoader)")
        if owner == "torch" and func.attr == "load":
            ok = any(k.arg == "weights_only" and isinstance(k.value, ast.Constant) and k.value.value is True
                     for k in call.keywords)
            if not ok:
                found.append(f"{path}:{call.lineno}: torch.load without weights_only=True")
        if isinstance(func, ast.Name) and func.id in ("eval", "exec", "compile", "__import__"):
            found.append(f"{path}:{call.lineno}: {func.id}()")
    return found


def test_no_unsafe_deserialisation_anywhere_in_the_tree():
    files = [p for pkg in PACKAGES for p in sorted((ROOT / pkg).rglob("*.py"))]
    assert len(files) > 50  # the scan really sees the packages
    offences = [o for f in files for o in _offences(f)]
    assert offences == []


def test_the_scan_catches_what_it_should(tmp_path):
    bad = tmp_path / "bad.py"
    bad.write_text("import yaml, torch, pickle\nyaml.load(open('x'))\nyaml.unsafe_load('a')\n"
                   "torch.load('w.pt')\ntorch.load('w.pt', weights_only=False)\neval('1')\nyaml.Loader\n")
    assert len(_offences(bad)) == 7


@pytest.fixture(scope="module")
def session():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, grounder="adcg", transcript=False)
    dm.handle("pick up the blue block")
    yield Session(dm)
    dm.close()


def _listing(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


@pytest.mark.parametrize("name", ["dialog.yaml", "scene.json"])
def test_save_onto_an_existing_file_is_refused_and_says_so(session, tmp_path, name):
    target = tmp_path / name
    target.write_text("precious\n")
    outcome = session.run(f"/save {target}")
    assert not outcome.ok
    assert str(target) in outcome.text and "already exists" in outcome.text and "--overwrite" in outcome.text
    assert target.read_text() == "precious\n" and _listing(tmp_path) == {name: b"precious\n"}
    assert session.run(f"/save {target} --overwrite").ok  # said explicitly: then it replaces it
    assert target.read_text() != "precious\n"


@pytest.mark.parametrize("name", ["dialog.yaml", "scene.json"])
def test_save_with_dotdot_writes_exactly_where_named(session, tmp_path, name):
    (tmp_path / "a" / "b").mkdir(parents=True)
    outcome = session.run(f"/save {tmp_path}/a/b/../../{name}")
    assert outcome.ok, outcome.text
    assert list(_listing(tmp_path)) == [name]  # tmp/a/b/../../name is tmp/name, and nothing else appeared


def test_save_into_a_missing_folder_or_onto_a_link_writes_nothing(session, tmp_path):
    outcome = session.run(f"/save {tmp_path}/no/such/dir/x.yaml")
    assert not outcome.ok and "does not exist" in outcome.text
    victim = tmp_path / "victim.txt"
    victim.write_text("keep")
    (tmp_path / "link.yaml").symlink_to(victim)
    outcome = session.run(f"/save {tmp_path}/link.yaml --overwrite")
    assert not outcome.ok and "symbolic link" in outcome.text
    assert victim.read_text() == "keep" and sorted(_listing(tmp_path)) == ["link.yaml", "victim.txt"]


def test_load_and_replay_never_write_and_never_execute(session, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    scene = tmp_path / "scene.json"
    scene.write_text(SCENE.to_json())
    evil = tmp_path / "evil.yaml"
    evil.write_text(EVIL)
    before = _listing(tmp_path)
    assert session.run(f"/load {scene}").ok
    outcome = session.run(f"/replay {evil}")
    assert not outcome.ok and "tag" in outcome.text and "evil.yaml" in outcome.text
    assert _listing(tmp_path) == before and not (tmp_path / "PWNED").exists()


def _cli(argv: list[str], stdin: str = "") -> tuple[int, str]:
    out, err = io.StringIO(), io.StringIO()
    old = sys.stdin
    sys.stdin = io.StringIO(stdin)
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            code = main(argv)
    finally:
        sys.stdin = old
    return code, out.getvalue() + err.getvalue()


def test_cli_scene_writes_only_the_autosave_under_robochat_home(tmp_path, monkeypatch):
    home, work = tmp_path / "home", tmp_path / "work"
    work.mkdir()
    monkeypatch.setenv("ROBOCHAT_HOME", str(home))
    monkeypatch.chdir(work)
    scene = work / "scene.json"
    scene.write_text(SCENE.to_json())
    before = _listing(work)
    code, text = _cli(["--scene", str(scene), "--no-tui", "--grounder", "adcg"], "what do you see\n")
    assert code == 0, text
    assert _listing(work) == before  # the scene file and its folder are untouched
    saved = list(home.rglob("*"))
    assert [p.suffix for p in saved if p.is_file()] == [".yaml"]  # the transcript, where the status says


def test_cli_refuses_an_existing_transcript_and_an_evil_one(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    existing = tmp_path / "t.yaml"
    existing.write_text("mine\n")
    code, text = _cli(["--no-tui", "--transcript", str(existing)])
    assert code == 2 and "already exists" in text and existing.read_text() == "mine\n"
    evil = tmp_path / "evil.yaml"
    evil.write_text(EVIL)
    code, text = _cli(["replay", str(evil)])
    assert code == 1 and "tag" in text and not (tmp_path / "PWNED").exists()


def test_dialog_refuses_to_autosave_over_an_existing_file(tmp_path):
    existing = tmp_path / "t.yaml"
    existing.write_text("mine\n")
    with pytest.raises(FileExistsError, match="t.yaml"):
        DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, transcript=existing)
    assert existing.read_text() == "mine\n"


class _Evil:
    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (Path.touch, (self.marker,))


def test_weights_that_would_run_code_are_refused(tmp_path):
    torch = pytest.importorskip("torch")
    neural = pytest.importorskip("grounders.neural.grounder")
    from grounders.base import GrounderError

    marker = tmp_path / "PWNED"
    evil = tmp_path / "neural.pt"
    torch.save({"vocab": ["a"], "slstm": _Evil(marker)}, evil)
    with pytest.raises(GrounderError, match="neural.pt"):
        neural.load_two_stage(evil)
    assert not marker.exists()

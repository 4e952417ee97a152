"""The grounder seam: each grounder states its vocabulary, a grounder that breaks says so
(logged, raised as GroundingFailed) instead of answering "nothing found", the registry holds
the names, every word table has one home, and grounders/ has no import circle and no
cross-file private access."""

import ast
import importlib
import logging
from pathlib import Path

import pytest

import grounders
from grounders import ADCG, GROUNDERS, NEURAL, lexicon
from grounders.base import Grounder, GrounderError, GroundingFailed
from world.scene import Scene, SceneObject

ROOT = Path(grounders.__file__).parent
SCENE = Scene((SceneObject(1, "mug", "red", (0.5, 0.1, 0.045)), SceneObject(2, "block", "blue", (0.5, -0.1, 0.025))),
              user="front")


@pytest.fixture(scope="module", params=[ADCG, NEURAL])
def built(request) -> Grounder:
    return GROUNDERS[request.param]()


def test_registry_names_are_the_grounders_own(built):
    assert set(GROUNDERS) == {ADCG, NEURAL}
    assert built.name in GROUNDERS and isinstance(built, Grounder)


def test_vocabulary_is_lower_case_words_without_markers(built):
    words = built.vocabulary()
    assert isinstance(words, frozenset) and {"red", "mug", "block"} <= words
    assert all(w == w.lower() and not w.startswith("<") and " " not in w for w in words)


def test_adcg_vocabulary_is_its_lexicon_and_neural_its_networks():
    adcg = GROUNDERS[ADCG]()
    assert adcg.vocabulary() == lexicon.symbol_vocabulary()
    assert {"cube", "left", "between", "point", "at"} <= adcg.vocabulary()  # "point_at" is split
    neural = GROUNDERS[NEURAL]()
    assert neural.vocabulary() == {w for w in neural.model.vocab.words if not w.startswith("<")}


def test_a_grounder_that_breaks_is_logged_and_raised_not_nothing_found(built, caplog, monkeypatch):
    def broken(*args, **kwargs):
        raise ZeroDivisionError("scripted fault")

    monkeypatch.setattr(built, "_ground", broken)
    with caplog.at_level(logging.ERROR, logger=f"grounders.{built.name}"):
        with pytest.raises(GroundingFailed, match=f"the {built.name} grounder failed on 'the red mug'.*scripted fault") \
                as info:
            built.ground("the red mug", SCENE)
    assert isinstance(info.value, GrounderError) and info.value.grounder == built.name
    assert info.value.text == "the red mug"
    assert any(r.exc_info and r.exc_info[0] is ZeroDivisionError for r in caplog.records)


def test_bad_input_still_comes_back_with_a_reason(built):
    grounding = built.ground("", SCENE)
    assert grounding.reason and not grounding.referents


def _modules():
    for path in sorted(ROOT.rglob("*.py")):
        parts = path.relative_to(ROOT.parent).with_suffix("").parts
        yield ".".join(parts[:-1] if parts[-1] == "__init__" else parts), path


def _imports(tree: ast.AST) -> set[str]:
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
            out.update(f"{node.module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


def test_no_import_circle_in_grounders():
    mods = dict(_modules())
    graph = {m: {t for t in _imports(ast.parse(p.read_text())) if t in mods and t != m} for m, p in mods.items()}
    state: dict[str, int] = {}

    def visit(m, trail):
        state[m] = 1
        for t in graph[m]:
            if state.get(t) == 1 and not m.startswith(t + "."):  # a module may import its own package
                pytest.fail("import circle: " + " -> ".join(trail[trail.index(t):] + [t]))
            if t not in state:
                visit(t, trail + [t])
        state[m] = 2

    for m in graph:
        if m not in state:
            visit(m, [m])


def test_no_cross_file_private_access_in_grounders():
    found = []
    for name, path in _modules():
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                found += [f"{name}: {a.name}" for a in node.names if a.name.startswith("_") and a.name[1:2] != "_"]
            if (isinstance(node, ast.Attribute) and node.attr.startswith("_") and node.attr[1:2] != "_"
                    and isinstance(node.value, ast.Name) and node.value.id not in ("self", "cls")):
                found.append(f"{name}: {node.value.id}.{node.attr}")
    assert not found


@pytest.mark.parametrize("package", ["grounders", "grounders.adcg", "grounders.neural"])
def test_exported_names_exist(package):
    module = importlib.import_module(package)
    assert module.__all__ and all(hasattr(module, n) for n in module.__all__)


def test_lexicon_and_space_export_what_they_define():
    from world import space

    for module in (lexicon, space):
        tree = ast.parse(Path(module.__file__).read_text())
        defined = {t.id for node in tree.body if isinstance(node, ast.Assign) for t in node.targets
                   if isinstance(t, ast.Name)} | {t.id for node in tree.body if isinstance(node, ast.Assign)
                                                  for tup in node.targets if isinstance(tup, ast.Tuple)
                                                  for t in tup.elts}
        defined |= {node.name for node in tree.body if isinstance(node, ast.FunctionDef)}
        public = {n for n in defined if not n.startswith("_")}
        assert public == set(module.__all__), module.__name__

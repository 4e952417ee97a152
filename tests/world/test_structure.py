"""The shape of the world package: no module reads another's `_private` names, no import circle,
and every `__all__` (the package's and each module's) lists names that exist."""

from __future__ import annotations

import ast
import importlib
from pathlib import Path

import pytest

import world

ROOT = Path(world.__file__).parent
MODULES = {("world." + ".".join(p.relative_to(ROOT).with_suffix("").parts)).removesuffix(".__init__"): p
           for p in sorted(ROOT.rglob("*.py"))}


def private(attr: str) -> bool:
    return attr.startswith("_") and not attr.startswith("__")


def target(module: str, node: ast.ImportFrom) -> str:
    if node.level == 0:
        return node.module or ""
    package = module if MODULES[module].name == "__init__.py" else module.rsplit(".", 1)[0]
    for _ in range(node.level - 1):
        package = package.rsplit(".", 1)[0]
    return f"{package}.{node.module}" if node.module else package


def world_imports(module: str) -> set[str]:
    """The world modules `module` imports anywhere in its body (lazy and TYPE_CHECKING imports count)."""
    out = set()
    for node in ast.walk(ast.parse(MODULES[module].read_text())):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = target(module, node)
            out.update(f"{base}.{a.name}" if f"{base}.{a.name}" in MODULES else base for a in node.names)
    return {m for m in out if m in MODULES and m != "world"}  # every submodule imports the package itself


@pytest.mark.parametrize("module", sorted(MODULES))
def test_no_private_names_from_other_files(module):
    bad = []
    for node in ast.walk(ast.parse(MODULES[module].read_text())):
        if isinstance(node, ast.Attribute) and private(node.attr):
            if not (isinstance(node.value, ast.Name) and node.value.id in ("self", "cls")):
                bad.append(f"line {node.lineno}: .{node.attr}")
        elif isinstance(node, ast.ImportFrom):
            bad += [f"line {node.lineno}: import {a.name}" for a in node.names if private(a.name)]
    assert not bad, f"{module} reaches into private names: {', '.join(bad)}"


def test_no_import_circle():
    graph = {m: world_imports(m) for m in MODULES}
    state: dict[str, str] = {}

    def visit(m: str, path: list[str]) -> None:
        state[m] = "open"
        for n in sorted(graph[m]):
            if state.get(n) == "open":
                raise AssertionError("import circle: " + " -> ".join(path[path.index(n):] + [m, n]))
            if n not in state:
                visit(n, path + [m])
        state[m] = "done"

    for m in sorted(graph):
        if m not in state:
            visit(m, [])


def test_the_old_circle_is_gone():
    assert "world.sim" not in world_imports("world.picking") | world_imports("world.placing")


@pytest.mark.parametrize("module", sorted(MODULES))
def test_every_all_is_true(module):
    mod = importlib.import_module(module)
    names = getattr(mod, "__all__", [])
    assert len(names) == len(set(names)), f"{module}.__all__ repeats a name"
    missing = [n for n in names if not hasattr(mod, n)]
    assert not missing, f"{module}.__all__ lists names it does not define: {missing}"


def test_package_exports():
    assert set(world.__all__) >= {"Scene", "SceneObject", "load_scene", "ActionResult", "Reason", "fail", "Sim",
                                  "SimConfig", "Handles"}
    from world.sim import Sim

    assert world.Sim is Sim and world.Reason.TOO_CLOSE == "too close to another object"
    with pytest.raises(AttributeError, match="no attribute 'Simm'"):
        world.Simm  # noqa: B018 - the lazy lookup must still fail on a typo

"""The shape of the code, checked by walking its syntax trees: no import circles, the arrows
chatbot -> grounders -> world, no file reading another file's `_private` names, and a true
`__all__` in every package (httpx's exported-members test)."""

from __future__ import annotations

import ast
import importlib
import pkgutil
from functools import cache
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("world", "grounders", "chatbot")


def module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


@cache
def modules() -> dict[str, Path]:
    found = {}
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            found[module_name(path)] = path
    return found


@cache
def tree(name: str) -> ast.Module:
    return ast.parse(modules()[name].read_text(encoding="utf-8"), filename=str(modules()[name]))


def is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")


def import_nodes(name: str):
    """Every import statement of a module, at any depth, except under `if TYPE_CHECKING:`."""
    stack: list[ast.AST] = [tree(name)]
    while stack:
        node = stack.pop()
        if isinstance(node, ast.If) and is_type_checking(node):
            stack.extend(node.orelse)
            continue
        if isinstance(node, ast.Import | ast.ImportFrom):
            yield node
        stack.extend(ast.iter_child_nodes(node))


def resolve_from(name: str, node: ast.ImportFrom) -> str:
    if not node.level:
        return node.module or ""
    base = name.split(".")
    if modules()[name].name != "__init__.py":
        base = base[:-1]
    base = base[: len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def imported_modules(name: str) -> set[str]:
    """The project modules a module imports (a `from pkg import sub` names the submodule)."""
    known, out = modules(), set()
    for node in import_nodes(name):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names if a.name in known)
            continue
        target = resolve_from(name, node)
        for alias in node.names:
            sub = f"{target}.{alias.name}"
            if sub in known:
                out.add(sub)
            elif target in known:
                out.add(target)
    out.discard(name)
    return out


def cycles() -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan)."""
    graph = {m: imported_modules(m) for m in modules()}
    index, low, on_stack, stack, found = {}, {}, set(), [], []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in graph:
        if v not in index:
            visit(v)
    return found


def test_no_import_circles():
    assert cycles() == [], "import circles (each line one strongly connected set of modules)"


@pytest.mark.parametrize("package, forbidden", [("world", ("grounders", "chatbot")), ("grounders", ("chatbot",))])
def test_arrows_point_one_way(package, forbidden):
    bad = [(m, i) for m in modules() if m.split(".")[0] == package
           for i in imported_modules(m) if i.split(".")[0] in forbidden]
    assert bad == []


def test_only_the_tui_imports_textual():
    bad = []
    for m in modules():
        if m.startswith("chatbot.tui"):
            continue
        for node in import_nodes(m):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else [node.module or ""]
            if not node.__dict__.get("level") and any(n.split(".")[0] == "textual" for n in names):
                bad.append(m)
    assert bad == []


def own_private_names(module: ast.Module) -> set[str]:
    """Underscore names a file defines itself: functions, classes, attributes it assigns, parameters."""
    names = set()
    for node in ast.walk(module):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.Attribute) and isinstance(node.ctx, ast.Store):
            names.add(node.attr)
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            names.add(node.id)
        elif isinstance(node, ast.arg):
            names.add(node.arg)
        elif isinstance(node, ast.alias):
            names.add(node.asname or node.name.split(".")[-1])
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute | ast.Name) and len(node.args) >= 2
              and getattr(node.func, "attr", getattr(node.func, "id", "")) in ("setattr", "__setattr__")
              and isinstance(node.args[1], ast.Constant) and isinstance(node.args[1].value, str)):
            names.add(node.args[1].value)  # object.__setattr__(self, "_index", ...) in a frozen dataclass
    return {n for n in names if n.startswith("_") and not n.startswith("__")}


@cache
def project_private_names() -> dict[str, set[str]]:
    """Each file's own underscore names, for telling a project private from a library's."""
    return {m: own_private_names(tree(m)) for m in modules()}


def private_reads(name: str) -> list[str]:
    """`from x import _y` of a project module, and `obj._y` where this file never defines `_y` but
    another project file does (a library's privates, such as Textual's, are that library's business)."""
    module, bad = tree(name), []
    for node in import_nodes(name):
        if isinstance(node, ast.ImportFrom) and resolve_from(name, node).split(".")[0] in PACKAGES:
            bad += [f"{name}:{node.lineno} imports {a.name}" for a in node.names
                    if a.name.startswith("_") and not a.name.startswith("__")]
    own = project_private_names()[name]
    elsewhere = set().union(*(v for m, v in project_private_names().items() if m != name))
    for node in ast.walk(module):
        if (isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__")
                and node.attr not in own and node.attr in elsewhere):
            bad.append(f"{name}:{node.lineno} reads .{node.attr}")
    return bad


def test_no_file_reads_another_files_private_names():
    bad = [b for m in modules() for b in private_reads(m)]
    assert bad == []


def bound_names(module: ast.Module) -> set[str]:
    """Names a module binds at its top level (defs, classes, assignments, imports, and inside if/try)."""
    names, stack = set(), list(module.body)
    while stack:
        node = stack.pop()
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            names.add(node.name)
        elif isinstance(node, ast.Assign | ast.AnnAssign | ast.AugAssign):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            for t in targets:
                names |= {n.id for n in ast.walk(t) if isinstance(n, ast.Name)}
        elif isinstance(node, ast.Import | ast.ImportFrom):
            names |= {a.asname or a.name.split(".")[0] for a in node.names}
        elif isinstance(node, ast.If | ast.Try):
            stack += node.body + node.orelse + getattr(node, "finalbody", []) + [
                n for h in getattr(node, "handlers", []) for n in h.body]
    return names


def declared_all(module: ast.Module) -> list[str] | None:
    for node in module.body:
        if isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets):
            return [e.value for e in node.value.elts] if isinstance(node.value, ast.List | ast.Tuple) else None
    return None


@pytest.mark.parametrize("name", sorted(modules()))
def test_every_modules_all_names_what_it_binds(name):
    """Statically, without importing: a lazily exporting package (module `__getattr__`) may name its
    submodules' names instead."""
    module = tree(name)
    exported = declared_all(module)
    if exported is None:
        return
    assert len(set(exported)) == len(exported), f"{name}.__all__ repeats a name"
    if "__getattr__" in bound_names(module):
        return  # checked by importing, in test_package_exports_are_true
    missing = sorted(set(exported) - bound_names(module))
    assert missing == [], f"{name}.__all__ names what the module does not bind"


def packages() -> list[str]:
    return [m for m, p in modules().items() if p.name == "__init__.py"]


@pytest.mark.parametrize("package", packages())
def test_package_exports_are_true(package):
    """`__all__` lists exactly the public names the package binds, and each one exists (a package
    that binds nothing, only holding modules, needs none)."""
    mod = importlib.import_module(package)
    submodules = {info.name for info in pkgutil.iter_modules(mod.__path__)}
    bound = {n for n, v in vars(mod).items()
             if not n.startswith("_") and n not in submodules and n != "TYPE_CHECKING"
             and not isinstance(v, type(importlib)) and getattr(v, "__module__", package).split(".")[0] in PACKAGES}
    exported = getattr(mod, "__all__", None)
    if exported is None:
        assert bound == set(), f"{package}/__init__.py binds public names but has no __all__"
        return
    assert len(set(exported)) == len(exported), f"{package}.__all__ repeats a name"
    missing = [n for n in exported if not hasattr(mod, n)]
    assert missing == [], f"{package}.__all__ names what it does not bind"
    assert bound - set(exported) == set(), f"{package} binds public names it does not export"

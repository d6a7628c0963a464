"""camctl's imports: no cycle, and the light modules import none of the heavy libraries."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import camctl

PACKAGE = Path(camctl.__file__).parent
HEAVY = ("mujoco", "pinocchio", "pandas", "matplotlib", "qpsolvers", "scipy", "dask")


def _module_name(path: Path, package: Path) -> str:
    parts = path.relative_to(package.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph(package: Path = PACKAGE) -> dict[str, set[str]]:
    """Module -> the camctl modules it imports anywhere (top level, TYPE_CHECKING, functions).

    Importing ``a.b.c`` runs ``a`` and ``a.b`` first, so a module also depends on the packages
    above every module it imports (but not on its own packages).
    """
    modules = {_module_name(p, package): p for p in package.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        targets: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                targets.update(alias.name for alias in node.names)
            elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
                targets.add(node.module)
                targets.update(f"{node.module}.{alias.name}" for alias in node.names)
        deps: set[str] = set()
        for target in targets:
            parts = target.split(".")
            for i in range(1, len(parts) + 1):
                dep = ".".join(parts[:i])
                if dep in modules and dep != name and not name.startswith(dep + "."):
                    deps.add(dep)
        graph[name] = deps
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str]:
    """One import cycle of the graph (its modules in order), or [] if there is none."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done
    path: list[str] = []

    def visit(node: str) -> list[str]:
        state[node] = 1
        path.append(node)
        for dep in sorted(graph[node]):
            if state.get(dep) == 1:
                return [*path[path.index(dep) :], dep]
            if dep not in state and (cycle := visit(dep)):
                return cycle
        state[node] = 2
        path.pop()
        return []

    for node in sorted(graph):
        if node not in state and (cycle := visit(node)):
            return cycle
    return []


def test_camctl_has_no_import_cycle():
    assert find_cycle(import_graph()) == []


def test_the_cycle_finder_finds_a_cycle(tmp_path):
    root = tmp_path / "camctl"
    (root / "sub").mkdir(parents=True)
    (root / "__init__.py").write_text("")
    (root / "sub" / "__init__.py").write_text("def f():\n    from camctl.sub.b import x\n")
    (root / "sub" / "b.py").write_text("from typing import TYPE_CHECKING\nx = 1\n")
    assert find_cycle(import_graph(root)) == []  # the parent's lazy import alone is no cycle
    (root / "a.py").write_text("if False:\n    import camctl.sub.b\n")
    (root / "sub" / "b.py").write_text("from camctl import a\nx = 1\n")
    assert find_cycle(import_graph(root)) == ["camctl.a", "camctl.sub", "camctl.sub.b", "camctl.a"]


def _imported_by(statement: str) -> list[str]:
    """The heavy libraries and camctl modules a fresh interpreter has after ``statement``."""
    probe = f"{statement}; import sys; print(' '.join(sorted(sys.modules)))"
    done = subprocess.run(
        [sys.executable, "-c", probe], capture_output=True, text=True, check=True, timeout=120
    )
    return done.stdout.split()


@pytest.mark.parametrize("module", ["camctl.cli", "camctl.config", "camctl.schema"])
def test_the_command_line_and_the_configuration_import_no_heavy_library(module):
    loaded = _imported_by(f"import {module}")
    assert [m for m in HEAVY if m in loaded] == []
    assert [m for m in loaded if m.startswith(("camctl.controllers.", "camctl.walker"))] in (
        [],
        ["camctl.controllers.registry"],
    )

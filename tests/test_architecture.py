"""The package's layers point one way, and the facts written once stay written once."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from gesticulate.models.kinds import KINDS

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "gesticulate"
# package -> the packages and modules it must not import (what sits above it)
FORBIDDEN = {
    "models": ("training", "generation", "pipeline", "evaluation", "synth", "render", "cli", "bundle"),
    "evaluation": ("synth", "training"),
    "training": ("generation", "pipeline"),
    "bundle": ("training", "generation", "pipeline"),
    "data": ("training", "generation", "pipeline", "evaluation", "synth"),
    "export": ("models", "training", "generation", "pipeline", "evaluation", "synth", "cli", "bundle"),
}


def _modules(package: str) -> list[Path]:
    return sorted((PACKAGE / package).rglob("*.py"))


def _imports(path: Path) -> set[str]:
    """Every gesticulate module a file imports, at any depth (lazy imports in functions too)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(alias.name for alias in node.names)
    return {m for m in out if m.startswith("gesticulate.")}


@pytest.mark.parametrize("package", sorted(FORBIDDEN))
def test_layers_point_one_way(package: str) -> None:
    below = [f"gesticulate.{name}" for name in FORBIDDEN[package]]
    wrong = {f"{path.relative_to(PACKAGE)}: {module}" for path in _modules(package) for module in _imports(path)
             if any(module == b or module.startswith(b + ".") or module.startswith(b + "_") for b in below)}
    assert not wrong, sorted(wrong)


def test_no_code_compares_a_model_kind_with_a_string() -> None:
    """Kinds are looked up in models.kinds.KINDS, not spelled out in `kind == "body"` tests."""
    names = set(KINDS)
    found = []
    for path in PACKAGE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.Compare):
                continue
            sides = [node.left, *node.comparators]
            kind_named = any(isinstance(s, ast.Name) and "kind" in s.id for s in sides)
            literals = [s for s in sides if isinstance(s, ast.Constant) and s.value in names]
            literals += [e for s in sides if isinstance(s, (ast.Tuple, ast.List, ast.Set)) for e in s.elts
                         if isinstance(e, ast.Constant) and e.value in names]
            if kind_named and literals:
                found.append(f"{path.relative_to(PACKAGE)}:{node.lineno}")
    assert not found, found

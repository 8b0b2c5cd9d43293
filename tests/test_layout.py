"""The house rules of the package layout (shared/DESIGN.md), checked on the source."""

from __future__ import annotations

import ast
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _imports(path: pathlib.Path) -> set[str]:
    tree = ast.parse(path.read_text(), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module.split(".")[0])
    return names


def test_guidance_imports_only_numerics():
    allowed = {
        "numpy",
        "scipy",
        "control",
        "guidance",
        "__future__",
        "dataclasses",
        "math",
        "typing",
        "enum",
        "functools",
        "collections",
        "warnings",
        "itertools",
        "collections.abc",
    }
    for path in (ROOT / "guidance").rglob("*.py"):
        bad = _imports(path) - allowed
        assert not bad, f"{path.relative_to(ROOT)} imports {sorted(bad)}"


def test_nothing_imports_cosim_but_itself():
    for pkg in ("guidance", "plant"):
        for path in (ROOT / pkg).rglob("*.py"):
            assert "cosim" not in _imports(path), f"{path.relative_to(ROOT)} imports cosim"


def test_cli_help_runs():
    out = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "--help"], capture_output=True, text=True, check=False
    )
    assert out.returncode == 0, out.stderr
    assert "cosim" in out.stdout


def test_cli_unknown_command_is_usage_error():
    out = subprocess.run(
        [sys.executable, "-m", "cosim.cli", "no-such-command"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert out.returncode == 2
    assert "Traceback" not in out.stderr

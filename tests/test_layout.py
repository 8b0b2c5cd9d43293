"""The house rules of the package layout, checked on the source."""

from __future__ import annotations

import ast
import pathlib
import subprocess
import sys

import pytest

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


PACKAGES = ("cosim", "guidance", "plant")


def _module_name(path: pathlib.Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _project_modules() -> dict[str, pathlib.Path]:
    return {
        _module_name(path): path for pkg in PACKAGES for path in sorted((ROOT / pkg).rglob("*.py"))
    }


def _type_checking_nodes(tree: ast.AST) -> set[int]:
    """ids of the nodes under ``if TYPE_CHECKING:`` (annotations only, never run)."""
    out: set[int] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.If) and ast.unparse(node.test).endswith("TYPE_CHECKING"):
            for child in node.body:
                out.update(id(n) for n in ast.walk(child))
    return out


def _project_imports(name: str, path: pathlib.Path, modules: dict[str, pathlib.Path]):
    """(imported module, imported names, line) for every project import in the file,
    at module level and inside functions alike."""
    tree = ast.parse(path.read_text(), filename=str(path))
    skip = _type_checking_nodes(tree)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    for node in ast.walk(tree):
        if id(node) in skip:
            continue
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name in modules:
                    yield alias.name, (), node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if mod.split(".")[0] not in PACKAGES:
                continue
            names = tuple(a.name for a in node.names)
            sub = [f"{mod}.{n}" for n in names if f"{mod}.{n}" in modules]
            if mod in modules:
                yield mod, tuple(n for n in names if f"{mod}.{n}" not in modules), node.lineno
            for s in sub:
                yield s, (), node.lineno


def import_graph() -> dict[str, set[str]]:
    modules = _project_modules()
    graph: dict[str, set[str]] = {m: set() for m in modules}
    for name, path in modules.items():
        for target, _, _ in _project_imports(name, path, modules):
            if target != name:
                graph[name].add(target)
    return graph


def import_cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components with more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return out


def test_no_import_cycles_counting_imports_inside_functions():
    cycles = import_cycles(import_graph())
    assert not cycles, "import cycles: " + "; ".join(" <-> ".join(c) for c in cycles)


def test_cycle_finder_finds_a_cycle_through_a_function_import(tmp_path):
    """The check above could fail: the finder sees a circle closed by an import that
    sits inside a function body."""
    graph = import_graph()
    graph["cosim.scenario"].add("cosim.run")  # as if scenario.py imported run in a function
    cycles = import_cycles(graph)
    assert any("cosim.scenario" in c and "cosim.run" in c for c in cycles)


def test_no_private_name_imported_from_another_module():
    modules = _project_modules()
    bad = []
    for name, path in modules.items():
        for target, names, line in _project_imports(name, path, modules):
            if target == name:
                continue
            bad.extend(
                f"{path.relative_to(ROOT)}:{line} imports {n} from {target}"
                for n in names
                if n.startswith("_") and not n.startswith("__")
            )
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("pkg", PACKAGES)
def test_every_module_declares_all_and_stays_under_800_lines(pkg):
    problems = []
    for path in sorted((ROOT / pkg).rglob("*.py")):
        if path.name == "__main__.py":
            continue
        text = path.read_text()
        if len(text.splitlines()) > 800:
            problems.append(f"{path.relative_to(ROOT)}: {len(text.splitlines())} lines")
        declared = set()
        for node in ast.parse(text).body:
            targets = (
                node.targets if isinstance(node, ast.Assign) else [getattr(node, "target", None)]
            )
            declared.update(t.id for t in targets if isinstance(t, ast.Name))
        if "__all__" not in declared:
            problems.append(f"{path.relative_to(ROOT)}: no __all__")
    assert not problems, "\n".join(problems)


def test_public_face():
    import cosim

    for name in cosim.__all__:
        assert getattr(cosim, name) is not None, name
    for sub in (
        "cosim.slaves",
        "cosim.log",
        "cosim.studies",
        "cosim.lookahead",
        "cosim.controller",
    ):
        mod = __import__(sub, fromlist=["__all__"])
        for name in mod.__all__:
            assert getattr(mod, name) is not None, f"{sub}.{name}"


def test_reader_does_not_import_the_master_or_the_writer():
    out = subprocess.run(
        [
            sys.executable,
            "-c",
            "import sys, cosim.log.reader, cosim.analysis; "
            "print(sorted(m for m in ('cosim.master', 'cosim.log.writer', 'foxglove') "
            "if m in sys.modules))",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    assert out.stdout.strip() == "[]", out.stdout


def test_nothing_points_outside_the_repository():
    bad = []
    for folder in ("cosim", "guidance", "plant", "docs", "scenarios", "examples"):
        for path in sorted((ROOT / folder).rglob("*")):
            if path.suffix in (".py", ".md", ".yaml", ".c", ".h", ".xml"):
                text = path.read_text(errors="replace")
                if "shared/paper" in text or "../shared" in text or "NOTES.md" in text:
                    bad.append(str(path.relative_to(ROOT)))
    readme = (ROOT / "README.md").read_text()
    if "shared/paper" in readme or "../shared" in readme:
        bad.append("README.md")
    assert not bad, bad


WINGS = ("slaves", "log", "kernel", "controller", "lookahead", "studies", "cli")


def wing_of(module: str) -> str | None:
    """The cosim sub-package ('wing') a module belongs to; None for the core and for the
    other packages."""
    parts = module.split(".")
    if len(parts) >= 2 and parts[0] == "cosim" and parts[1] in WINGS:
        return parts[1]
    return None


def wing_pairs(graph: dict[str, set[str]]) -> list[tuple[str, str]]:
    """Pairs of wings that import each other (in either direction, any of their modules,
    inside functions too)."""
    edges: set[tuple[str, str]] = set()
    for src, targets in graph.items():
        a = wing_of(src)
        for dst in targets:
            b = wing_of(dst)
            if a and b and a != b:
                edges.add((a, b))
    return sorted((a, b) for a, b in edges if a < b and (b, a) in edges)


def test_no_two_wings_import_each_other():
    pairs = wing_pairs(import_graph())
    assert not pairs, "wings that import each other: " + "; ".join(
        f"cosim.{a} <-> cosim.{b}" for a, b in pairs
    )


def test_wing_check_finds_a_mutual_import():
    """The check above could fail: two wings made to import each other are found."""
    graph = import_graph()
    graph["cosim.log.reader"].add("cosim.studies.table")
    graph["cosim.studies.table"].add("cosim.log.reader")
    assert ("log", "studies") in wing_pairs(graph)

"""Reading input files safely: bounded reads, bounded YAML, bounded quotes in messages.

Every file the toolchain reads as input (a scenario, a port map, a gains file, a sweep
file) goes through :func:`read_input_text`, which reads at most ``MAX_INPUT_BYTES``
(a scenario pointing at ``/dev/zero`` is refused at once instead of filling the memory),
and every YAML document through :func:`load_yaml`, which refuses:

- a syntax error (with the line and column);
- a document nested deeper than ``MAX_YAML_DEPTH`` levels;
- a document whose anchors and aliases expand to more than ``MAX_YAML_NODES`` nodes
  (a "billion laughs" alias bomb of a few hundred bytes would otherwise expand to
  billions of values as soon as anything walks it);
- a key given twice in one mapping (YAML itself keeps the last one silently).

:func:`short_repr` quotes a value in a message with bounded work and length, whatever
its size or nesting; :func:`apply_overrides` applies dotted-key overrides to a copy of a
mapping.
"""

from __future__ import annotations

import copy
import difflib
import pathlib
import re
import reprlib
from typing import Any

import yaml
from pydantic import BaseModel

from cosim.errors import InputError

__all__ = [
    "MAX_INPUT_BYTES",
    "MAX_YAML_DEPTH",
    "MAX_YAML_NODES",
    "SafeLoader",
    "apply_overrides",
    "describe_error",
    "duplicate_keys",
    "key_path",
    "load_yaml",
    "model_at",
    "read_input_bytes",
    "read_input_text",
    "short_repr",
    "yaml_line",
]

#: Largest input file read as text (a scenario with 16 targets is about 3 kB).
MAX_INPUT_BYTES = 1 << 20
#: Deepest nesting of mappings and lists a YAML input may have.
MAX_YAML_DEPTH = 32
#: Most nodes a YAML input may expand to, counting every alias as a copy of its anchor.
MAX_YAML_NODES = 100_000


class SafeLoader(yaml.SafeLoader):
    """PyYAML's safe loader, reading ``1e-3`` and ``1e11`` as numbers (YAML 1.2 does;
    PyYAML's YAML 1.1 rules want a dot, ``1.0e-3``, and read the others as text)."""


SafeLoader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*|\.[0-9]+|[0-9][0-9_]*\.[0-9_]*)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)


def read_input_bytes(path: pathlib.Path, what: str, limit: int = MAX_INPUT_BYTES) -> bytes:
    """The bytes of an input file, at most ``limit`` of them; else InputError.

    Devices and pipes are read up to the limit too, so ``/dev/zero`` or
    ``/dev/urandom`` give a clear error instead of a read that never ends.
    """
    try:
        with open(path, "rb") as f:
            data = f.read(limit + 1)
    except FileNotFoundError:
        raise InputError(f"{path}: {what} file not found") from None
    except IsADirectoryError:
        raise InputError(f"{path}: cannot read {what} file (it is a directory)") from None
    except OSError as exc:
        raise InputError(f"{path}: cannot read {what} file ({exc.strerror or exc})") from None
    if len(data) > limit:
        raise InputError(
            f"{path}: the {what} file is larger than the limit of {_size(limit)} an input "
            "file may have (is it the file you meant?)"
        )
    return data


def read_input_text(path: pathlib.Path, what: str, limit: int = MAX_INPUT_BYTES) -> str:
    """An input file as UTF-8 text, at most ``limit`` bytes (see :func:`read_input_bytes`)."""
    data = read_input_bytes(path, what, limit)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(
            f"{path}: cannot read {what} file (it is not UTF-8 text: byte {exc.start})"
        ) from None


def _size(n: int) -> str:
    return f"{n / (1 << 20):g} MiB" if n >= 1 << 20 else f"{n:,} bytes"


def load_yaml(
    text: str, origin: str, *, limit: int = MAX_INPUT_BYTES
) -> tuple[Any, yaml.Node | None]:
    """Parse one YAML document; return its data and its composed node tree.

    Raises InputError naming ``origin`` for a syntax error, a document over ``limit``
    characters, nested deeper than ``MAX_YAML_DEPTH``, expanding past ``MAX_YAML_NODES``
    nodes, or with a key given twice in one mapping (each with its line).
    """
    if len(text) > limit:
        raise InputError(f"{origin}: the document is larger than the limit of {_size(limit)}")
    try:
        node = yaml.compose(text, Loader=SafeLoader)
    except yaml.YAMLError as exc:
        raise _syntax_error(exc, origin) from None
    except RecursionError:
        raise _too_deep(origin) from None
    if node is None:
        return None, None
    _check_size(node, origin)
    problems = duplicate_keys(node)
    if problems:
        if len(problems) == 1:
            raise InputError(f"{origin}: {problems[0]}")
        body = "\n".join(f"  - {p}" for p in problems)
        raise InputError(f"{origin}: {len(problems)} problems:\n{body}")
    try:
        data = SafeLoader(text).get_single_data()
    except yaml.YAMLError as exc:  # e.g. a tag the safe loader does not construct
        raise _syntax_error(exc, origin) from None
    except RecursionError:  # pragma: no cover - the depth is checked above
        raise _too_deep(origin) from None
    return data, node


def _syntax_error(exc: yaml.YAMLError, origin: str) -> InputError:
    mark = getattr(exc, "problem_mark", None)
    where = f" line {mark.line + 1}, column {mark.column + 1}" if mark else ""
    problem = getattr(exc, "problem", None) or str(exc)
    context, start = getattr(exc, "context", None), getattr(exc, "context_mark", None)
    if context and start is not None and (mark is None or start.line != mark.line):
        problem += f" ({context} that starts on line {start.line + 1})"
    return InputError(f"{origin}:{where}: YAML syntax error: {problem}")


def _too_deep(origin: str) -> InputError:
    return InputError(
        f"{origin}: YAML nested too deeply (more than {MAX_YAML_DEPTH} levels of lists and "
        "mappings); no input of this toolchain nests that deep"
    )


def _check_size(root: yaml.Node, origin: str) -> None:
    """Refuse a node graph deeper than MAX_YAML_DEPTH or expanding past MAX_YAML_NODES.

    Aliases make the composed tree a graph whose nodes are shared; the expanded size is
    computed once per node (memoised), so the check itself is linear in the document.
    """
    size: dict[int, int] = {}
    depth: dict[int, int] = {}
    # iterative post-order walk: (node, children visited?)
    stack: list[tuple[yaml.Node, bool]] = [(root, False)]
    on_path: set[int] = set()
    while stack:
        node, done = stack.pop()
        nid = id(node)
        if done:
            on_path.discard(nid)
            children = _children(node)
            total = 1 + sum(size[id(c)] for c in children)
            deep = 1 + max((depth[id(c)] for c in children), default=0)
            size[nid], depth[nid] = total, deep
            if deep > MAX_YAML_DEPTH:
                raise _too_deep(origin)
            if total > MAX_YAML_NODES:
                line = node.start_mark.line + 1
                raise InputError(
                    f"{origin}: line {line}: the YAML anchors and aliases here expand to more "
                    f"than {MAX_YAML_NODES:,} values (an alias bomb?); an input may expand "
                    f"to at most {MAX_YAML_NODES:,}: write the values out, or use fewer "
                    "nested aliases"
                )
            continue
        if nid in size:
            continue
        if nid in on_path:  # a recursive alias (the safe composer does not make these)
            raise InputError(f"{origin}: a YAML alias refers to itself")
        on_path.add(nid)
        stack.append((node, True))
        if len(on_path) > MAX_YAML_DEPTH + 1:
            raise _too_deep(origin)
        stack.extend((c, False) for c in _children(node) if id(c) not in size)


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    return []


def key_path(loc: tuple[Any, ...]) -> str:
    """``('targets', 1, 'semi_axes_m')`` -> ``targets[1].semi_axes_m``."""
    parts: list[str] = []
    for item in loc:
        if isinstance(item, int):
            parts.append(f"[{item}]")
        else:
            parts.append(("." if parts else "") + str(item))
    return "".join(parts) or "(top level)"


def duplicate_keys(node: yaml.Node, loc: tuple[Any, ...] = (), seen=None) -> list[str]:
    """Keys given twice in one mapping (YAML itself keeps the last one silently)."""
    seen = set() if seen is None else seen
    if id(node) in seen:  # an alias: already walked
        return []
    seen.add(id(node))
    problems: list[str] = []
    if isinstance(node, yaml.MappingNode):
        first: dict[Any, int] = {}
        for key, value in node.value:
            name = getattr(key, "value", None)
            if isinstance(key, yaml.ScalarNode) and name != "<<":
                line = key.start_mark.line + 1
                if name in first:
                    problems.append(
                        f"{key_path((*loc, name))} (line {line}): duplicate key (first given "
                        f"on line {first[name]}); give each key once"
                    )
                else:
                    first[name] = line
            problems += duplicate_keys(value, (*loc, name), seen)
    elif isinstance(node, yaml.SequenceNode):
        for i, item in enumerate(node.value):
            problems += duplicate_keys(item, (*loc, i), seen)
    return problems


_REPR = reprlib.Repr()
_REPR.maxlevel = 3
_REPR.maxdict = 4
_REPR.maxlist = _REPR.maxtuple = _REPR.maxset = _REPR.maxfrozenset = _REPR.maxdeque = 6
_REPR.maxstring = 60
_REPR.maxother = 60
_REPR.maxlong = 40


def short_repr(value: Any, limit: int = 80) -> str:
    """``repr(value)`` cut to ``limit`` characters, with bounded work whatever the value.

    Containers are quoted a few items and levels deep (``reprlib``), so a value that
    expands to billions of items costs no more to quote than a short one.
    """
    try:
        text = _REPR.repr(value)
    except Exception:  # a value whose repr fails: say what it is
        text = f"<{type(value).__name__}>"
    return text if len(text) <= limit else text[: limit - 4] + " ..."


# --------------------------------------------------------------------------- errors


def model_at(root: type[BaseModel], loc: tuple[Any, ...]) -> type[BaseModel] | None:
    """The pydantic model class under ``root`` that owns the last key of ``loc``."""
    model: Any = root
    for item in loc[:-1]:
        if isinstance(item, int):
            continue
        fld = model.model_fields.get(item) if hasattr(model, "model_fields") else None
        if fld is None:
            return None
        found = None
        stack = [fld.annotation]
        while stack:
            ann = stack.pop()
            if isinstance(ann, type) and issubclass(ann, BaseModel):
                found = ann
                break
            stack.extend(getattr(ann, "__args__", ()))
        if found is None:
            return None
        model = found
    return model


def yaml_line(node: yaml.Node | None, loc: tuple[Any, ...]) -> int | None:
    """Line number (1-based) of the key at ``loc`` in the composed YAML tree."""
    line = None
    for item in loc:
        if isinstance(node, yaml.MappingNode):
            for key, value in node.value:
                if key.value == item:
                    line = key.start_mark.line + 1
                    node = value
                    break
            else:
                return line
        elif isinstance(node, yaml.SequenceNode) and isinstance(item, int):
            if item >= len(node.value):
                return line
            node = node.value[item]
            line = node.start_mark.line + 1
        else:
            return line
    return line


def describe_error(err: dict[str, Any], root: type[BaseModel]) -> str:
    """One pydantic error of a model under ``root`` as a line for people."""
    loc = tuple(err["loc"])
    kind = err["type"]
    if kind == "extra_forbidden":
        model = model_at(root, loc)
        valid = sorted(model.model_fields) if model else []
        close = difflib.get_close_matches(str(loc[-1]), valid, n=1)
        hint = f"; did you mean '{close[0]}'?" if close else ""
        return f"unknown key{hint} (valid keys here: {', '.join(valid)})"
    if kind == "missing":
        return "required key is missing"
    msg = str(err["msg"])
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    if kind == "literal_error":
        return f"{msg} (got {short_repr(err.get('input'))})"
    if "input" in err and kind not in ("value_error",):
        value = err["input"]
        hint = ""
        if kind in ("float_type", "int_type") and isinstance(value, bool):
            hint = ": a boolean is not a number"
        elif kind in ("float_type", "int_type") and isinstance(value, str) and _numeric(value):
            hint = ": a quoted number is text; write it without quotes"
        return f"{msg} (got {short_repr(value)}){hint}"
    return msg


def _numeric(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def apply_overrides(
    data: dict[str, Any], overrides: dict[str, Any], *, origin: str = "<scenario>"
) -> dict[str, Any]:
    """Return a deep copy of ``data`` with dotted-key ``overrides`` applied (a scenario's
    ``--set`` keys and a sweep's axes, :func:`cosim.scenario.parse_scenario`)."""
    out = copy.deepcopy(data)
    for key, value in overrides.items():
        parts: list[str | int] = []
        for piece in key.split("."):
            m = re.fullmatch(r"([A-Za-z_][A-Za-z0-9_]*)((?:\[\d+\])*)", piece)
            if not m:
                raise InputError(
                    f"{origin}: cannot parse key path '{key}' "
                    "(use dotted keys such as ownship.tau_phi_s or targets[0].appear_s)"
                )
            parts.append(m.group(1))
            parts.extend(int(i) for i in re.findall(r"\[(\d+)\]", m.group(2)))
        node: Any = out
        for i, part in enumerate(parts[:-1]):
            nxt = parts[i + 1]
            if isinstance(part, int):
                if not isinstance(node, list) or part >= len(node):
                    raise InputError(f"{origin}: key path '{key}': no item [{part}]")
                node = node[part]
            else:
                if not isinstance(node, dict):
                    raise InputError(f"{origin}: key path '{key}': '{part}' is not a section")
                node = node.setdefault(part, [] if isinstance(nxt, int) else {})
        last = parts[-1]
        if isinstance(last, int):
            if not isinstance(node, list) or last >= len(node):
                raise InputError(f"{origin}: key path '{key}': no item [{last}]")
            node[last] = value
        else:
            if not isinstance(node, dict):
                raise InputError(f"{origin}: key path '{key}': parent is not a section")
            node[last] = value
    return out

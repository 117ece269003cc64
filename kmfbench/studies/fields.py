"""Field paths into a study's raw data (``tasks[0].chain_fractions``, ``controllers[*].params.step``):
a sweep's values set at them, and an error of a swept study placed at the field it belongs to."""

from __future__ import annotations

import copy
import re
from typing import Any

from kmfbench import inputs
from kmfbench.errors import KmfbenchError

_PART = re.compile(r"([^.\[\]]+)|\[(\*|\d+)\]")


def _parts(path: str) -> list[str | int]:
    parts: list[str | int] = []
    pos = 0
    for m in _PART.finditer(path):
        if m.start() != pos and path[pos:m.start()] != ".":
            raise ValueError(f"malformed path '{path}'")
        pos = m.end()
        if m.group(1) is not None:
            parts.append(m.group(1))
        else:
            parts.append("*" if m.group(2) == "*" else int(m.group(2)))
    if pos != len(path) or not parts:
        raise ValueError(f"malformed path '{path}'")
    return parts


def set_path(data: Any, path: str, value: Any) -> None:
    """Set ``value`` at a field path in raw study data (``[*]`` = every element)."""

    def go(node: Any, parts: list, where: str) -> None:
        head, rest = parts[0], parts[1:]
        if head == "*":
            if not isinstance(node, list):
                raise ValueError(f"'{where}' is not a list")
            keys = list(range(len(node)))
        elif isinstance(head, int):
            if not isinstance(node, list) or head >= len(node):
                raise ValueError(f"'{where}' has no element [{head}]")
            keys = [head]
        else:
            if not isinstance(node, dict):
                raise ValueError(f"'{where}' is not a mapping")
            keys = [head]
        for k in keys:
            if not rest:
                node[k] = copy.deepcopy(value)
                continue
            if isinstance(node, dict) and (k not in node or node[k] is None):
                if isinstance(rest[0], int) or rest[0] == "*":  # an element of a list the study lacks
                    name = f"{where}.{k}" if where else k
                    raise ValueError(f"no list '{name}' to index" + inputs.did_you_mean(k, node))
                node[k] = {}
            go(node[k], rest, f"{where}[{k}]" if isinstance(k, int) else (f"{where}.{k}" if where else k))

    go(data, _parts(path), "")


def _prefix(a: list, b: list) -> bool:
    """Whether the field path parts ``a`` lead to ``b`` (``*`` matches any index)."""
    return len(a) <= len(b) and all(x == y or "*" in (x, y) for x, y in zip(a, b))


def _at_sweep(e: KmfbenchError, axes: list, combo: tuple, source: str, where: str) -> KmfbenchError:
    """An error of a study with a sweep's values set, at the field that is wrong: an unknown
    key that a sweep's path names (beneath the error's field) is that path's error (``sweep.NAME.path``);
    a bad value at or below a sweep's path is the values' (``sweep.NAME.values``); else the
    study's field."""
    try:
        field = _parts(e.field) if e.field else []
    except ValueError:  # a field that is no study path (``--device``): the error as it is
        return KmfbenchError(f"{e.message} (with sweep {where})", source=source, field=e.field)
    for (name, axis), (_, value) in zip(axes, combo):
        for path, _v in axis.settings(value):
            parts = _parts(path)
            rest = ".".join(str(x) for x in parts[len(field):])
            said = e.message.split(" (did you mean")[0]
            if "unknown" in said and _prefix(field, parts) and len(field) < len(parts) and f"'{rest}'" in said:
                return KmfbenchError(f"{path}: {e.message}", source=source, field=f"sweep.{name}.path")
            if _prefix(parts, field):
                return KmfbenchError(f"{e.message} (with sweep {where})", source=source, field=f"sweep.{name}.values")
    return KmfbenchError(f"{e.message} (with sweep {where})", source=source, field=e.field)

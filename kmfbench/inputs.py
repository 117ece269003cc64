"""Reading YAML input files into validated pydantic models, with one-line errors.

Every problem becomes a :class:`~kmfbench.errors.KmfbenchError` whose text names the
file and the field path (``joints[1].alpha``) or the line of a YAML syntax error.
"""

from __future__ import annotations

import difflib
import types
import typing
from importlib import resources
from pathlib import Path
from typing import Any, TypeVar

import pydantic
import yaml

from kmfbench.errors import KmfbenchError

M = TypeVar("M", bound=pydantic.BaseModel)


def did_you_mean(word: str, choices: typing.Iterable[str]) -> str:
    """`` (did you mean 'x'?)`` for the closest choice, or ``""``."""
    close = difflib.get_close_matches(str(word), list(choices), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


def load_yaml(path: str | Path) -> Any:
    """Parse a YAML file; a missing file or a syntax error is a :class:`KmfbenchError`."""
    path = Path(path)
    try:
        text = path.read_text()
    except FileNotFoundError:
        raise KmfbenchError("no such file", source=str(path)) from None
    except (IsADirectoryError, PermissionError, UnicodeDecodeError) as e:
        raise KmfbenchError(f"cannot read: {e.strerror or e}", source=str(path)) from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else None
        problem = getattr(e, "problem", None) or str(e)
        raise KmfbenchError(f"YAML syntax error: {problem}", source=str(path), field=where) from None


def field_path(loc: tuple) -> str:
    """``('joints', 1, 'alpha')`` -> ``joints[1].alpha``."""
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + str(part)
    return out


def _models_in(annotation: Any) -> list[type[pydantic.BaseModel]]:
    """The pydantic models an annotation can hold (through Optional, list, dict, Union)."""
    if isinstance(annotation, type) and issubclass(annotation, pydantic.BaseModel):
        return [annotation]
    origin = typing.get_origin(annotation)
    if origin is None and not isinstance(annotation, types.UnionType):
        return []
    out: list[type[pydantic.BaseModel]] = []
    for arg in typing.get_args(annotation):
        out.extend(_models_in(arg))
    return out


def _known_keys(model: type[pydantic.BaseModel], loc: tuple) -> list[str]:
    """Field names (and aliases) allowed at ``loc`` inside ``model``."""
    models = [model]
    for part in loc:
        if isinstance(part, int):
            continue
        nxt: list[type[pydantic.BaseModel]] = []
        for m in models:
            f = m.model_fields.get(str(part))
            if f is not None:
                nxt.extend(_models_in(f.annotation))
        if not nxt:
            break
        models = nxt
    keys: list[str] = []
    for m in models:
        for name, f in m.model_fields.items():
            keys.append(f.alias or name)
    return keys


_TYPE_TAGS = {"float", "int", "str", "bool", "list", "dict", "none", "tuple"}


def _is_union_tag(part: Any) -> bool:
    if isinstance(part, int):
        return False
    p = str(part)
    return p[:1].isupper() or "[" in p or p in _TYPE_TAGS or p.startswith("function-")


def first_error(err: pydantic.ValidationError) -> dict:
    """The error of a pydantic validation to report: an unknown key where there is one (a
    typo gives both "unknown key" and "missing field": the unknown key says more)."""
    errors = err.errors()
    return next((x for x in errors if x["type"] == "extra_forbidden"), errors[0])


def validation_error(err: pydantic.ValidationError, model: type[pydantic.BaseModel],
                     source: str) -> KmfbenchError:
    """The first error of a pydantic validation as a one-line :class:`KmfbenchError`."""
    e = first_error(err)
    kind = e["type"]
    raw = tuple(e["loc"])
    last = raw[-1:] if kind == "extra_forbidden" else ()
    body = raw[:-1] if last else raw
    # pydantic puts the tag of a union member into the location: keep only real keys
    loc = tuple(p for p in body if not _is_union_tag(p)) + last
    if kind == "extra_forbidden":
        key = loc[-1] if loc else "?"
        msg = f"unknown key '{key}'" + did_you_mean(str(key), _known_keys(model, loc[:-1]))
        return KmfbenchError(msg, source=source, field=field_path(loc[:-1]) or None)
    msg = e["msg"]
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, "):]
    if kind == "missing":
        msg = "missing required field"
    elif kind not in ("value_error", "assertion_error") and "input" in e:
        shown = repr(e["input"])
        if len(shown) > 60:
            shown = shown[:57] + "..."
        msg = f"{msg} (got {shown})"
    return KmfbenchError(msg, source=source, field=field_path(loc) or None)


def parse(model: type[M], data: Any, source: str) -> M:
    """Validate ``data`` (from :func:`load_yaml`) as ``model``; errors name ``source``."""
    if data is None:
        raise KmfbenchError("the file is empty", source=source)
    if not isinstance(data, dict):
        raise KmfbenchError(f"expected a mapping at the top level, got {type(data).__name__}",
                            source=source)
    try:
        return model.model_validate(data)
    except pydantic.ValidationError as err:
        raise validation_error(err, model, source) from None


def load(model: type[M], path: str | Path) -> M:
    """:func:`load_yaml` then :func:`parse`."""
    return parse(model, load_yaml(path), str(path))


#: the studies shipped with the package (``kmfbench run NAME`` takes their names)
BUNDLED_STUDIES = Path(str(resources.files("kmfbench") / "data" / "studies"))


def portable_name(source: str | Path) -> str:
    """How to name a study file on another machine: a bundled study by its name (which
    ``kmfbench run`` takes anywhere), any other file as it was given."""
    p = Path(source)
    try:
        bundled = p.parent.resolve() == BUNDLED_STUDIES.resolve() and p.suffix == ".yaml"
    except OSError:
        bundled = False
    return p.stem if bundled else str(source)

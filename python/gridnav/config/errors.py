"""One-line messages for configuration mistakes: where (the file or the command line, and the
``table.key``), what was given, what was expected, and the nearest valid name for a misspelt one."""

from __future__ import annotations

import difflib
import math
import types
import typing
from collections.abc import Callable, Sequence
from typing import Any

from pydantic import BaseModel, ValidationError


class ConfigError(ValueError):
    """A scenario file, a CLI option or a keyword argument that the schema refuses."""


def format_value(value: Any) -> str:
    """A value as the user wrote it: TOML's booleans, numbers without noise, strings quoted."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value) if math.isfinite(value) else str(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "a table"
    return repr(value)


def dotted(loc: Sequence[int | str]) -> str:
    """('planning', 'step') -> planning.step; ('mapping', 'poses', 3, 0) -> mapping.poses[3][0]."""
    text = ""
    for part in loc:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def _model_at(model: type[BaseModel], loc: Sequence[int | str]) -> type[BaseModel] | None:
    """The model class that holds the last element of ``loc`` (None when it is not a model)."""
    current: Any = model
    for part in loc:
        if isinstance(part, int):
            continue
        if not (isinstance(current, type) and issubclass(current, BaseModel)) or part not in current.model_fields:
            return None
        current = _inner_model(current.model_fields[part].annotation)
    return current if isinstance(current, type) and issubclass(current, BaseModel) else None


def _inner_model(annotation: Any) -> Any:
    """The model inside Optional[...], tuple[Model, ...] or list[Model], if any."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    origin = typing.get_origin(annotation)
    if origin in (typing.Union, types.UnionType, tuple, list, typing.Annotated):
        for arg in typing.get_args(annotation):
            found = _inner_model(arg)
            if found is not None:
                return found
    return None


def _tuple_size(model: type[BaseModel], loc: Sequence[int | str]) -> int | str:
    """How many items the fixed-length list at ``loc`` holds ('enough' when it cannot be told)."""
    holder = _model_at(model, loc[:-1]) if isinstance(loc[-1], str) else None
    if holder is None or loc[-1] not in holder.model_fields:
        return "enough"
    annotation = holder.model_fields[loc[-1]].annotation
    while typing.get_origin(annotation) in (typing.Union, types.UnionType, typing.Annotated):
        annotation = next(a for a in typing.get_args(annotation) if a is not type(None))
    args = typing.get_args(annotation)
    return len(args) if typing.get_origin(annotation) is tuple and Ellipsis not in args else "enough"


def suggestion(name: str, valid: Sequence[str]) -> str:
    close = difflib.get_close_matches(name, list(valid), n=1, cutoff=0.6)
    return f" (did you mean {close[0]}?)" if close else ""


def _expected(error: dict[str, Any]) -> str:
    kind, ctx = error["type"], error.get("ctx") or {}
    messages = {
        "float_type": "a number",
        "int_type": "an integer",
        "int_from_float": "an integer",
        "bool_type": "true or false",
        "string_type": "a string",
        "finite_number": "a finite number",
        "tuple_type": "a list",
        "list_type": "a list",
        "model_type": "a table",
        "dict_type": "a table",
        "model_attributes_type": "a table",
    }
    if kind in messages:
        return messages[kind]
    if kind == "literal_error":
        return f"one of {ctx.get('expected', '')}"
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        sign = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<", "less_than_equal": "<="}[kind]
        bound = next(iter(ctx.values()))
        return f"{sign} {bound:g}" if isinstance(bound, (int, float)) else f"{sign} {bound}"
    if kind == "too_short":
        return f"a list of at least {ctx.get('min_length')} items"
    if kind == "too_long":
        return f"a list of at most {ctx.get('max_length')} items"
    if kind == "value_error":
        return str(ctx.get("error", error["msg"]))
    return error["msg"][:1].lower() + error["msg"][1:]


def describe(error: dict[str, Any], model: type[BaseModel], name: Callable[[Sequence[int | str]], str]) -> str:
    """One pydantic error as a phrase: 'planning.step must be > 0, got -1.0'."""
    loc = error["loc"]
    where = name(loc)
    kind = error["type"]
    if kind == "extra_forbidden":
        holder = _model_at(model, loc[:-1])
        valid = list(holder.model_fields) if holder is not None else []
        what = "table" if isinstance(error["input"], dict) else "key"
        if len(loc) == 1:
            return f"[{loc[0]}] is not a table of this file{suggestion(str(loc[-1]), valid)}"
        return f"{where} is not a known {what}{suggestion(str(loc[-1]), valid)}"
    if kind == "missing" and isinstance(loc[-1], int):  # a fixed-length list that is too short
        size = _tuple_size(model, loc[:-1])
        return f"{name(loc[:-1])} must be a list of {size} numbers, got {format_value(error['input'])}"
    if kind == "missing":
        return f"missing {where}"
    if kind == "value_error":
        return f"{where}: {_expected(error)}"
    return f"{where} must be {_expected(error)}, got {format_value(error['input'])}"


def config_error(exc: ValidationError, model: type[BaseModel], source: str,
                 name: Callable[[Sequence[int | str]], str] = dotted) -> ConfigError:
    """The errors of one validation as one ConfigError of one line."""
    # A misspelt key also makes its correct name missing: say the misspelling first.
    errors = sorted(exc.errors(include_url=False), key=lambda e: e["type"] != "extra_forbidden")
    phrases = [describe(e, model, name) for e in errors]
    return ConfigError(f"{source}: " + "; ".join(phrases))

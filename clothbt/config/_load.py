"""Reading robot and scene files: safe YAML, pydantic validation, errors naming the field."""

from __future__ import annotations

import difflib
import functools
import types
import typing
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from ._errors import ConfigError, ConfigProblem
from ._robot import RobotConfig
from ._scene import SceneConfig
from ._types import SourcedModel
from ._yaml import read_yaml_file

ModelT = TypeVar("ModelT", bound=SourcedModel)


def load_robot(path: str | Path) -> RobotConfig:
    """Load and validate a robot file; raise `ConfigError` naming the file and field."""
    return _load(Path(path), RobotConfig)


def load_scene(path: str | Path) -> SceneConfig:
    """Load and validate a scene file; raise `ConfigError` naming the file and field."""
    return _load(Path(path), SceneConfig)


def robot_json_schema() -> dict[str, Any]:
    return RobotConfig.model_json_schema()


def scene_json_schema() -> dict[str, Any]:
    return SceneConfig.model_json_schema()


def _load(path: Path, model: type[ModelT]) -> ModelT:
    shown = str(path)
    data = read_yaml_file(path, shown)
    if not isinstance(data, dict):
        kind = "empty" if data is None else f"a {type(data).__name__}"
        raise ConfigError(shown, [ConfigProblem("", f"expected a mapping of keys, got {kind}")])
    try:
        loaded = model.model_validate(data, context={"base_dir": str(path.resolve().parent)})
    except ValidationError as exc:
        problems = [_problem(model, err) for err in exc.errors()]
        raise ConfigError(shown, problems) from None
    loaded._source_file = shown
    return loaded


def _field_path(loc: tuple[int | str, ...]) -> str:
    text = ""
    for part in loc:
        if isinstance(part, int):
            text += f"[{part}]"
        else:
            text += f".{part}" if text else str(part)
    return text


MAX_SHOWN_INPUT_CHARS = 60


def _shown(value: Any) -> str:
    """repr of a value from the file, cut short (a hostile file's values can be huge)."""
    if isinstance(value, (dict, list, tuple)) and len(value) > 8:
        return f"a {type(value).__name__} of {len(value)} items"
    text = repr(value)
    if len(text) > MAX_SHOWN_INPUT_CHARS:
        text = f"{text[: MAX_SHOWN_INPUT_CHARS - 3]}... ({len(text)} characters)"
    return text


def _problem(model: type[BaseModel], err: Any) -> ConfigProblem:
    loc = tuple(err["loc"])
    kind = err["type"]
    ctx = err.get("ctx") or {}
    got = _shown(err.get("input"))
    if kind == "extra_forbidden":
        return ConfigProblem(_field_path(loc), _unknown_key(model, loc))
    if kind == "missing":
        return ConfigProblem(_field_path(loc), "missing required field")
    if kind in ("greater_than", "greater_than_equal", "less_than", "less_than_equal"):
        allowed = _range_at(model, loc)
        if allowed is None:
            op = {"greater_than": ">", "greater_than_equal": ">=", "less_than": "<"}.get(kind, "<=")
            allowed = f"{op} {_number(next(iter(ctx.values()), '?'))}"
        return ConfigProblem(_field_path(loc), f"must be {allowed} (got {got})")
    if kind == "value_error":
        message = str(ctx.get("error", err["msg"]))
        return ConfigProblem(_field_path(loc), message)
    if kind in ("too_short", "too_long"):
        return ConfigProblem(_field_path(loc), f"{err['msg'].lower()} (got {got})")
    if kind == "finite_number":
        allowed = _range_at(model, loc)
        within = f" {allowed}" if allowed else ""
        return ConfigProblem(_field_path(loc), f"must be a finite number{within} (got {got})")
    if err["msg"].startswith("Input should be "):
        expected = err["msg"].removeprefix("Input should be ").rstrip(".")
        return ConfigProblem(_field_path(loc), f"expected {expected} (got {got})")
    return ConfigProblem(_field_path(loc), f"{err['msg']} (got {got})")


def _number(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _range_at(model: type[BaseModel], loc: tuple[int | str, ...]) -> str | None:
    """'in [low, high]' for the field at `loc`, read from the model's JSON schema (the
    bounds it documents are the bounds it checks)."""
    schema = _json_schema(model)
    definitions = schema.get("$defs", {})
    node: Any = schema
    for part in loc:
        node = _schema_step(node, part, definitions)
        if node is None:
            return None
    node = _numeric(node, definitions)
    if node is None:
        return None
    low, low_open = node.get("minimum"), False
    if low is None and "exclusiveMinimum" in node:
        low, low_open = node["exclusiveMinimum"], True
    high, high_open = node.get("maximum"), False
    if high is None and "exclusiveMaximum" in node:
        high, high_open = node["exclusiveMaximum"], True
    if low is None or high is None:
        return None
    return (f"in {'(' if low_open else '['}{_number(low)}, {_number(high)}"
            f"{')' if high_open else ']'}")  # fmt: skip


@functools.cache
def _json_schema(model: type[BaseModel]) -> dict[str, Any]:
    return model.model_json_schema()


def _resolve(node: Any, definitions: dict[str, Any]) -> Any:
    while isinstance(node, dict) and "$ref" in node:
        node = definitions.get(node["$ref"].rsplit("/", 1)[-1])
    return node


def _alternatives(node: Any, definitions: dict[str, Any]) -> list[Any]:
    node = _resolve(node, definitions)
    if not isinstance(node, dict):
        return []
    options = node.get("anyOf") or node.get("oneOf")
    if options:
        return [_resolve(option, definitions) for option in options]
    return [node]


def _schema_step(node: Any, part: int | str, definitions: dict[str, Any]) -> Any:
    for option in _alternatives(node, definitions):
        if isinstance(part, int):
            items = option.get("prefixItems")
            if items and part < len(items):
                return items[part]
            if isinstance(option.get("items"), dict):
                return option["items"]
        else:
            if part in option.get("properties", {}):
                return option["properties"][part]
            if isinstance(option.get("additionalProperties"), dict):
                return option["additionalProperties"]
    if isinstance(part, str) and part.isdigit():  # a dict keyed by int
        return _schema_step(node, int(part), definitions)
    return None


def _numeric(node: Any, definitions: dict[str, Any]) -> dict[str, Any] | None:
    for option in _alternatives(node, definitions):
        if option.get("type") in ("number", "integer"):
            return option
    return None


def _unknown_key(model: type[BaseModel], loc: tuple[int | str, ...]) -> str:
    key = str(loc[-1])
    valid = _keys_at(model, loc[:-1])
    close = difflib.get_close_matches(key, valid, n=1, cutoff=0.6)
    hint = f"; did you mean '{close[0]}'?" if close else ""
    listing = f" (valid keys: {', '.join(valid)})" if valid and not close else ""
    return f"unknown key '{key}'{hint}{listing}"


def _keys_at(model: type[BaseModel], loc: tuple[int | str, ...]) -> list[str]:
    """Field names of the model found by walking `loc` down from `model`."""
    current: Any = model
    for part in loc:
        current = _step_into(current, part)
        if current is None:
            return []
    if isinstance(current, type) and issubclass(current, BaseModel):
        return list(current.model_fields)
    return []


def _step_into(annotation: Any, part: int | str) -> Any:
    annotation = _unwrap(annotation)
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        if isinstance(part, int) or part not in annotation.model_fields:
            return None
        return _unwrap(annotation.model_fields[part].annotation)
    args = typing.get_args(annotation)
    if isinstance(part, int) and args:
        return _unwrap(args[min(part, len(args) - 1)] if len(args) > 1 else args[0])
    return None


def _unwrap(annotation: Any) -> Any:
    """Strip Optional[...] and Annotated[...] down to the model or container type."""
    while True:
        origin = typing.get_origin(annotation)
        if origin is typing.Annotated:
            annotation = typing.get_args(annotation)[0]
            continue
        args = typing.get_args(annotation)
        if origin in (typing.Union, types.UnionType) and args:
            models = [a for a in args if a is not type(None)]
            annotation = models[0]
            continue
        return annotation

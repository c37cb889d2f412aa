"""Reading a YAML file with bounds: size, nesting depth, aliases (and what they expand
to), scalar length; plain YAML only (no tags, no implicit dates). The file's events are
checked before anything is built, so a hostile file costs nothing but one error."""

from __future__ import annotations

import re
import stat
from pathlib import Path
from typing import Any

import yaml

from ._errors import ConfigError, ConfigProblem

MAX_FILE_BYTES = 1_000_000
MAX_DEPTH = 32  # nested mappings and lists (the shipped files need 5)
MAX_ALIASES = 100
MAX_NODES = 100_000  # values in the file once every alias is expanded
MAX_SCALAR_CHARS = 10_000
MAX_NUMBER_CHARS = 64

_NUMBER = re.compile(r"^[-+]?(\.?[0-9][0-9_.]*)([eE][-+]?[0-9]+)?$")


# libyaml's parser when PyYAML was built with it (about 20x faster), else PyYAML's own
_SafeLoader: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class PlainLoader(_SafeLoader):
    """SafeLoader without implicit timestamps: `2024-01-01` stays the text it is."""


PlainLoader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag != "tag:yaml.org,2002:timestamp"]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()
}


def read_yaml_file(path: str | Path, shown: str | None = None) -> Any:
    """The data of a YAML file within the limits above; `ConfigError` naming the file
    (as `shown`), the line and the limit otherwise."""
    path = Path(path)
    shown = str(path) if shown is None else shown
    text = _read_text(path, shown)
    try:
        _check_events(text)
        return yaml.load(text, Loader=PlainLoader)
    except _Limit as exc:
        raise ConfigError(shown, [ConfigProblem("", str(exc))]) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        reason = getattr(exc, "problem", None) or str(exc)
        if "maximum nesting depth" in reason:  # libyaml's own limit, met while scanning ahead
            reason = f"nested more than {MAX_DEPTH} levels deep"
        raise ConfigError(shown, [ConfigProblem("", f"{where}invalid YAML: {reason}")]) from None
    except (ValueError, TypeError, OverflowError, RecursionError) as exc:
        raise ConfigError(shown, [ConfigProblem("", f"invalid YAML value: {exc}")]) from None


def _read_text(path: Path, shown: str) -> str:
    def problem(message: str) -> ConfigError:
        return ConfigError(shown, [ConfigProblem("", message)])

    try:
        info = path.stat()
    except FileNotFoundError:
        raise problem(f"file not found ({path.absolute()})") from None
    except OSError as exc:
        raise problem(f"cannot read the file: {exc.strerror or exc}") from None
    if not stat.S_ISREG(info.st_mode):
        kind = "a folder" if stat.S_ISDIR(info.st_mode) else "not a regular file"
        raise problem(f"{kind}: give the path of a .yaml file")
    if info.st_size > MAX_FILE_BYTES:
        raise problem(f"the file has {info.st_size} bytes; robot and scene files are limited "
                      f"to {MAX_FILE_BYTES}")  # fmt: skip
    try:
        with path.open("rb") as f:
            data = f.read(MAX_FILE_BYTES + 1)
    except OSError as exc:
        raise problem(f"cannot read the file: {exc.strerror or exc}") from None
    if len(data) > MAX_FILE_BYTES:
        raise problem(f"the file has more than {MAX_FILE_BYTES} bytes")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise problem(f"not UTF-8 text: {exc}") from None


class _Limit(Exception):
    pass


def _check_events(text: str) -> None:
    """Walk the parser's events (no objects built) and enforce the limits."""
    anchors: dict[str, int] = {}  # anchor -> number of values it stands for
    open_anchors: set[str] = set()
    frames: list[list[Any]] = []  # per open collection: [values inside, its anchor]
    total = aliases = 0

    def at(event: Any) -> str:
        mark = event.start_mark
        return f"line {mark.line + 1}, column {mark.column + 1}"

    def add(size: int, event: Any) -> None:
        nonlocal total
        total += size
        if total > MAX_NODES:
            raise _Limit(f"{at(event)}: the file expands to more than {MAX_NODES} values "
                         "(aliases repeating aliases?)")  # fmt: skip
        if frames:
            frames[-1][0] += size

    for event in yaml.parse(text, Loader=PlainLoader):
        if isinstance(event, (yaml.ScalarEvent, yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            tag = event.tag
            if tag is not None:
                shown = tag.replace("tag:yaml.org,2002:", "!!")[:40]
                raise _Limit(f"{at(event)}: YAML tags ({shown}) are not accepted: write the "
                             "plain value")  # fmt: skip
        if isinstance(event, yaml.ScalarEvent):
            value = event.value
            if len(value) > MAX_SCALAR_CHARS:
                raise _Limit(f"{at(event)}: a value of {len(value)} characters (at most "
                             f"{MAX_SCALAR_CHARS})")  # fmt: skip
            plain = not event.style  # None from PyYAML's parser, "" from libyaml's
            if plain and len(value) > MAX_NUMBER_CHARS and _NUMBER.match(value):
                raise _Limit(f"{at(event)}: a number written with {len(value)} characters "
                             f"(at most {MAX_NUMBER_CHARS})")  # fmt: skip
            add(1, event)
            if event.anchor is not None:
                anchors[event.anchor] = 1
        elif isinstance(event, (yaml.SequenceStartEvent, yaml.MappingStartEvent)):
            if len(frames) >= MAX_DEPTH:
                raise _Limit(f"{at(event)}: nested more than {MAX_DEPTH} levels deep")
            add(1, event)
            frames.append([0, event.anchor])
            if event.anchor is not None:
                open_anchors.add(event.anchor)
        elif isinstance(event, (yaml.SequenceEndEvent, yaml.MappingEndEvent)):
            size, anchor = frames.pop()
            if frames:
                frames[-1][0] += size
            if anchor is not None:
                open_anchors.discard(anchor)
                anchors[anchor] = size + 1
        elif isinstance(event, yaml.AliasEvent):
            aliases += 1
            if aliases > MAX_ALIASES:
                raise _Limit(f"{at(event)}: more than {MAX_ALIASES} aliases (*name)")
            if event.anchor in open_anchors:
                raise _Limit(f"{at(event)}: the alias *{event.anchor} refers to a value that "
                             "contains it (a cycle)")  # fmt: skip
            add(anchors.get(str(event.anchor), 1), event)  # an alias always names one

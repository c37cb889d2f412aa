"""Reading blackboard keys (and enum names) from a script."""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from .._blackboard import _MISSING  # an entry's value before its first write
from .._errors import ScriptRuntimeError

if TYPE_CHECKING:
    from collections.abc import Callable

    from ._script import ScriptEnvironment


def reader(key: str) -> Callable[[ScriptEnvironment], Any]:
    def read(env: ScriptEnvironment) -> Any:
        enums = env.enums
        if key in enums:
            return enums[key]
        entry = env.storage.get(key) or env.blackboard.get_entry(key)
        if entry is not None:
            value = entry.value
            if value is not _MISSING:
                return value
        raise unreadable(key, entry)

    return read


def unreadable(key: str, entry: object) -> ScriptRuntimeError:
    if entry is None:
        return ScriptRuntimeError(
            f"variable '{key}' not found: it is neither a blackboard entry nor a "
            "registered enum (create it with ':=')"
        )
    return ScriptRuntimeError(f"blackboard entry '{key}' has no value yet")

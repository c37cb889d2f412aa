"""The blackboard: typed key/value entries shared by the nodes of a tree.

Semantics follow BehaviorTree.CPP 4: a SubTree gets a child blackboard whose keys are
remapped to the parent's (explicitly, or all non-private keys with `_autoremap`); a key
written ``@key`` always names the root blackboard's entry. Entries count their writes
(`sequence_id`), which WasEntryUpdated / SkipUnlessUpdated / WaitValueUpdate read.

Typing: an entry gets a type from a typed port that points at it (or from a SubTree's
numeric literal, which BT.CPP 4.10 stores as an int or a double), never from the first
value written by a script or a node (documented deviation: Python values are dynamic).
Strings written to a typed entry are converted; other values of the wrong type are an
error. As in BT.CPP (xml_parsing.cpp: "the port [k] was initially created with type [int]
and, later type [double] was used somewhere else"), two typed ports of different types on
one entry are a load error; int and float are different types there.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from ._convert import is_instance_of, make_converter, type_name
from ._errors import BlackboardError

_MISSING = object()


class Entry:
    __slots__ = ("sequence_id", "type", "typed_by", "value")

    def __init__(self, type_: Any = None, value: Any = _MISSING, typed_by: object = ""):
        self.type = type_
        self.value = value
        self.sequence_id = 0 if value is _MISSING else 1
        # What gave the entry its type (for load errors): "port 'x' of node 'N' (line 3)",
        # or an object that says it when str() is called (the loader finds lines lazily).
        self.typed_by = typed_by

    @property
    def has_value(self) -> bool:
        return self.value is not _MISSING


class Blackboard:
    """Dict-like store. ``bb["x"] = 1`` writes, ``bb["x"]`` reads, ``"x" in bb`` tests."""

    __slots__ = ("_autoremap", "_parent", "_remap", "_storage")

    def __init__(self, parent: Blackboard | None = None):
        self._storage: dict[str, Entry] = {}
        self._parent = parent
        self._remap: dict[str, str] = {}
        self._autoremap = False

    # -- structure -------------------------------------------------------------------
    @property
    def parent(self) -> Blackboard | None:
        return self._parent

    def root(self) -> Blackboard:
        bb = self
        while bb._parent is not None:
            bb = bb._parent
        return bb

    def add_subtree_remapping(self, internal: str, external: str) -> None:
        self._remap[internal] = external

    def enable_autoremapping(self, enabled: bool = True) -> None:
        self._autoremap = enabled

    # -- entries ---------------------------------------------------------------------
    def get_entry(self, key: str) -> Entry | None:
        entry = self._storage.get(key)
        if entry is not None:
            return entry
        if key[:1] == "@":  # the root's entry; "@@k" is "@k" (BT.CPP recurses), not a loop
            return self.root().get_entry(key.lstrip("@"))
        parent = self._parent
        if parent is not None:
            external = self._remap.get(key)
            if external is not None:
                entry = parent.get_entry(external)
            elif self._autoremap and key[:1] != "_":
                entry = parent.get_entry(key)
            if entry is not None:
                self._storage[key] = entry
        return entry

    def create_entry(self, key: str, type_: Any = None, typed_by: object = "") -> Entry:
        """The entry for `key`, created where remapping says it lives; typed if `type_`.

        `typed_by` says what types it ("port 'x' of node 'N' (line 3)"), for the message
        when a port of another type points at the entry later.
        """
        if key[:1] == "@":
            return self.root().create_entry(key.lstrip("@"), type_, typed_by)
        entry = self._storage.get(key)
        if entry is None:
            parent = self._parent
            external = self._remap.get(key)
            if parent is not None and external is not None:
                entry = parent.create_entry(external, type_, typed_by)
            elif parent is not None and self._autoremap and key[:1] != "_":
                entry = parent.create_entry(key, type_, typed_by)
            else:
                entry = Entry(type_, typed_by=typed_by)
            self._storage[key] = entry
        if type_ is not None:
            if entry.type is None:
                entry.type = type_
                entry.typed_by = typed_by
                if entry.has_value and isinstance(entry.value, str):
                    entry.value = self._converted(key, entry, entry.value)
            elif entry.type != type_:
                raise BlackboardError(_conflict(key, entry, type_, typed_by))
        return entry

    def set_local(self, key: str, value: Any, type_: Any = None, typed_by: object = "") -> None:
        """Store `value` in this blackboard's own storage, never remapped (SubTree literals:
        BT.CPP: "this must not be autoremapped")."""
        self._storage[key] = Entry(type_, value, typed_by)

    def set(self, key: str, value: Any) -> None:
        entry = self.get_entry(key)
        if entry is None:
            entry = self.create_entry(key)
        if entry.type is not None and not is_instance_of(value, entry.type):
            value = self._converted(key, entry, value)
        entry.value = value
        entry.sequence_id += 1

    def get(self, key: str, default: Any = None) -> Any:
        entry = self.get_entry(key)
        if entry is None or entry.value is _MISSING:
            return default
        return entry.value

    def unset(self, key: str) -> None:
        """Remove `key` from this blackboard and, when it is remapped, from where it lives."""
        if key[:1] == "@":
            self.root().unset(key.lstrip("@"))
            return
        self._storage.pop(key, None)
        parent = self._parent
        if parent is not None:
            external = self._remap.get(key)
            if external is not None:
                parent.unset(external)
            elif self._autoremap and key[:1] != "_":
                parent.unset(key)

    def _converted(self, key: str, entry: Entry, value: Any) -> Any:
        if isinstance(value, str):
            try:
                return make_converter(entry.type)(value)
            except (ValueError, TypeError) as exc:
                raise BlackboardError(f"blackboard entry '{key}': {exc}") from None
        raise BlackboardError(
            f"blackboard entry '{key}' has type {type_name(entry.type)}; "
            f"cannot store {type(value).__name__} value {value!r}"
        )

    # -- dict protocol ---------------------------------------------------------------
    def __getitem__(self, key: str) -> Any:
        entry = self.get_entry(key)
        if entry is None or entry.value is _MISSING:
            raise KeyError(key)
        return entry.value

    def __setitem__(self, key: str, value: Any) -> None:
        self.set(key, value)

    def __delitem__(self, key: str) -> None:
        if self.get_entry(key) is None:
            raise KeyError(key)
        self.unset(key)

    def __contains__(self, key: object) -> bool:
        if not isinstance(key, str):
            return False
        entry = self.get_entry(key)
        return entry is not None and entry.value is not _MISSING

    def keys(self) -> list[str]:
        """Keys with a value in this blackboard's own storage (remapped ones included)."""
        return [k for k, e in self._storage.items() if e.value is not _MISSING]

    def items(self) -> list[tuple[str, Any]]:
        return [(k, e.value) for k, e in self._storage.items() if e.value is not _MISSING]

    def __iter__(self) -> Iterator[str]:
        return iter(self.keys())

    def __len__(self) -> int:
        return len(self.keys())

    def __repr__(self) -> str:
        return f"Blackboard({dict(self.items())!r})"


def _conflict(key: str, entry: Entry, type_: Any, typed_by: object) -> str:
    first = f" by {entry.typed_by}" if entry.typed_by else ""
    later = f" {typed_by}" if typed_by else " a port"
    message = (
        f"blackboard entry '{key}' was typed {type_name(entry.type)}{first}, and{later} "
        f"of type {type_name(type_)} points at it (BT.CPP rejects an entry used with two "
        "types)"
    )
    numbers = {entry.type, type_}
    if numbers == {int, float}:
        return message + (
            "; use one type for the entry: declare both ports float, or write a number "
            "meant as float with a decimal point (0.0, not 0)"
        )
    return message + "; point these ports at different entries, or declare them the same type"

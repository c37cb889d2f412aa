"""BLACKBOARD replies: BT.CPP's ExportBlackboardToJSON per SubTree instance, as MessagePack.

What BT.CPP exports of one blackboard: the entries stored in it (not the ones a remapping
reaches in a parent), each as JSON: strings, integers (bool and enums too: BT::Any keeps
them as int64), floats, vectors; anything else as null. clothbt also converts what
BT.CPP users would register a JSON converter for: numpy arrays and scalars, tuples,
dicts with string keys, pydantic models and dataclasses. The reply object has the
requested instance paths as keys, sorted (nlohmann::json objects are std::maps), plus
"ROOT" when a requested blackboard has a root other than itself.
"""

from __future__ import annotations

import dataclasses
import enum
import math
import struct
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import msgpack

from ..bt.loggers.btlog_xml import STATUS_CODES, SubtreeInstance

if TYPE_CHECKING:
    from ..bt import Blackboard

_FLOAT32_MAX = 3.4028234663852886e38


def value_to_json(value: Any) -> Any:
    """The JSON value BT.CPP's JsonExporter gives an entry; None where it has no converter."""
    if value is None or isinstance(value, str):
        return value
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, enum.Enum):
        if value in STATUS_CODES:
            return STATUS_CODES[value]
        return value.value if isinstance(value.value, int) else None
    if isinstance(value, int):
        return value if -(2**63) <= value < 2**64 else float(value)
    if isinstance(value, float):
        return value
    if isinstance(value, (list, tuple)):
        return [_item(v) for v in value]
    if isinstance(value, dict):
        if all(isinstance(k, str) for k in value):
            return {k: value_to_json(v) for k, v in value.items()}
        return None
    tolist = getattr(value, "tolist", None)  # numpy arrays and scalars
    if callable(tolist) and type(value).__module__ == "numpy":
        return value_to_json(tolist())
    dump = getattr(value, "model_dump", None)  # pydantic
    if callable(dump):
        return value_to_json(dump(mode="json"))
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return value_to_json(dataclasses.asdict(value))
    return None


def _item(value: Any) -> Any:
    """Vector elements: std::vector<bool> exports JSON booleans."""
    return value if isinstance(value, bool) else value_to_json(value)


def local_entries(blackboard: Blackboard, port_keys: Iterable[str] = ()) -> list[tuple[str, Any]]:
    """(key, value or MISSING) of the entries BT.CPP would store in this blackboard.

    Own entries, plus remapped keys that a port of the instance points at (BT.CPP creates
    those in the SubTree's blackboard when it builds the nodes).
    """
    storage = list(blackboard._storage.items())  # one atomic copy: the tree may be ticking
    remap = dict(blackboard._remap)
    parent = blackboard._parent
    autoremap = blackboard._autoremap and parent is not None
    wanted = set(port_keys)
    entries = []
    for key, entry in storage:
        remapped = parent is not None and (key in remap or (autoremap and key[:1] != "_"))
        if not remapped or key in wanted:
            entries.append((key, entry))
    return entries


def export_blackboard(blackboard: Blackboard, port_keys: Iterable[str] = ()) -> Any:
    """ExportBlackboardToJSON: {key: value} of the local entries; null when there are none."""
    exported = None
    for key, entry in sorted(local_entries(blackboard, port_keys), key=lambda kv: kv[0]):
        if exported is None:
            exported = {}
        exported[key] = value_to_json(entry.value) if entry.has_value else None
    return exported


def blackboards_dump(names: str, instances: dict[str, SubtreeInstance],
                     port_keys: dict[str, set[str]]) -> bytes:  # fmt: skip
    """The BLACKBOARD reply's payload for `names` (``;``-separated instance paths)."""
    dump: dict[str, Any] | None = None
    for name in names.split(";"):
        instance = instances.get(name)
        if instance is None:
            continue  # BT.CPP skips names it does not know
        if dump is None:
            dump = {}
        blackboard = instance.blackboard
        dump[name] = export_blackboard(blackboard, port_keys.get(name, ()))
        root = blackboard.root()
        if root is not blackboard:
            dump["ROOT"] = export_blackboard(root)
    return to_msgpack(dump)


# -- MessagePack as nlohmann::json::to_msgpack writes it --------------------------------
def to_msgpack(value: Any) -> bytes:
    """Smallest integer forms, objects sorted by key, floats as float32 when exact."""
    out = bytearray()
    packer = msgpack.Packer(use_bin_type=True, autoreset=True)
    _pack(value, out, packer)
    return bytes(out)


def _pack(value: Any, out: bytearray, packer: msgpack.Packer) -> None:
    if isinstance(value, dict):
        out += packer.pack_map_header(len(value))
        for key in sorted(value):
            out += packer.pack(key)
            _pack(value[key], out, packer)
    elif isinstance(value, list):
        out += packer.pack_array_header(len(value))
        for item in value:
            _pack(item, out, packer)
    elif isinstance(value, float):
        if math.isfinite(value) and abs(value) <= _FLOAT32_MAX and _is_float32(value):
            out += b"\xca" + struct.pack(">f", value)
        else:
            out += b"\xcb" + struct.pack(">d", value)
    else:
        out += packer.pack(value)


def _is_float32(value: float) -> bool:
    return struct.unpack(">f", struct.pack(">f", value))[0] == value

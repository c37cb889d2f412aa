"""Ports and helpers shared by the example nodes."""

from __future__ import annotations

from clothbt.bt import InputPort, OutputPort, PortInfo
from clothbt.task import TaskContext


def feature_ids_port() -> PortInfo:
    return InputPort(
        "feature_ids",
        list[int],
        default=[],
        description="feature ids to consider, ';'-separated; empty: every feature of the scene",
    )


def missing_port() -> PortInfo:
    return OutputPort("missing", list[int], description="ids of the features not visible")


def chosen_ids(task: TaskContext, requested: list[int]) -> list[int]:
    """The requested ids, or every feature with a target when none are requested."""
    return list(requested) if requested else task.feature_ids()


def missing_ids(task: TaskContext, ids: list[int]) -> list[int]:
    """Ids among `ids` that the latest frame does not see (unknown ids count as missing)."""
    frame = task.observe()
    seen = {int(i) for i, visible in zip(frame.ids, frame.visible, strict=True) if visible}
    return [i for i in ids if i not in seen]

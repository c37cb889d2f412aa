"""Which feature is farthest from its target? A re-grasp strategy: work where it helps most."""

from __future__ import annotations

import numpy as np

from clothbt.bt import InputPort, NodeStatus, OutputPort, PortInfo, SyncActionNode
from clothbt.task import TaskNode

from ._ports import chosen_ids, feature_ids_port


class SelectFarthestFeature(TaskNode, SyncActionNode):
    """Outputs the visible feature farthest (xy, world frame) from its target.

    FAILURE when no chosen feature is visible, or when even the farthest one is within
    `min_error_m` (nothing left worth a re-grasp).
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            feature_ids_port(),
            InputPort(
                "min_error_m", float, default=0.0,
                description="m; FAILURE when the farthest feature is no farther than this",
            ),
            OutputPort("feature_id", int, description="id of the farthest feature"),
            OutputPort("feature_xy", list[float], description="m, its xy in the world frame"),
            OutputPort("target_xy", list[float], description="m, its target xy, world frame"),
            OutputPort("error_m", float, description="m, its xy distance to the target"),
        ]  # fmt: skip

    def tick(self) -> NodeStatus:
        task = self.task
        ids = chosen_ids(task, self.get_input("feature_ids"))
        frame = task.observe()  # one frame: errors and positions agree
        errors = {i: e for i, e in task.feature_errors(frame).items() if i in ids}
        if not errors:
            return NodeStatus.FAILURE
        farthest = max(sorted(errors), key=errors.__getitem__)  # ties: the lowest id
        if errors[farthest] <= float(self.get_input("min_error_m")):
            return NodeStatus.FAILURE
        self.set_output("feature_id", farthest)
        self.set_output("feature_xy", [float(v) for v in frame.xy_of(farthest)])
        self.set_output("target_xy", [float(v) for v in np.asarray(task.targets[farthest])])
        self.set_output("error_m", float(errors[farthest]))
        return NodeStatus.SUCCESS

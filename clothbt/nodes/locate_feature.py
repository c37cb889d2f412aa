"""LocateFeature: where a feature is now, as a grasp point on the table plane."""

from __future__ import annotations

from clothbt.bt import InputPort, NodeStatus, OutputPort, PortInfo, SyncActionNode
from clothbt.task import TaskNode


class LocateFeature(TaskNode, SyncActionNode):
    """Output the measured position of `feature_id` (xy, z = table top) as `grasp_point`;
    FAILURE if it is not visible now."""

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            InputPort("feature_id", int, description="scene feature id"),
            OutputPort("grasp_point", list[float], description="x;y;z (m, world)"),
        ]

    def tick(self) -> NodeStatus:
        task = self.task
        fid = self.get_input("feature_id")
        if fid not in task.targets:
            raise ValueError(f"feature {fid} is not a feature of the scene "
                             f"(features: {task.feature_ids()})")  # fmt: skip
        frame = task.observe()
        index = list(frame.ids).index(fid)
        if not frame.visible[index]:
            return NodeStatus.FAILURE
        x, y = frame.xyz[index, :2]
        self.set_output("grasp_point", [float(x), float(y), float(task.table_height)])
        return NodeStatus.SUCCESS

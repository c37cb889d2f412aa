"""FindFoldedCorner: a corner folded over the cloth, and how to lay it back."""

from __future__ import annotations

import numpy as np

from clothbt.bt import NodeStatus, OutputPort, PortInfo, SyncActionNode
from clothbt.task import TaskNode, choose_unfold


class FindFoldedCorner(TaskNode, SyncActionNode):
    """From the latest camera frame and the perceived cloth (run it after SurveyCloth): a
    feature that should be in view is not and the perceived region is smaller than the
    spread cloth, its outline cut across the corner by the fold line
    (`clothbt.task.choose_unfold`). SUCCESS with one pass at the fold: where to stand,
    where to grasp the flap (its top layer) and where to lay that point (its mirror image
    in the fold line), or, when the flap lies beyond reach, a drag of the cloth under it
    towards a standing pose. A pass that stops short of the tip lays back part of the flap;
    the next one reaches further, and the end left folded, however small, is grasped at its
    tip while its feature stays hidden.

    FAILURE when nothing looks folded, or when the fold cannot be handled (its passes used
    up, or out of reach: told once as an event), so that spreading goes on.
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            OutputPort("standing_pose", list[float], description="x;y;yaw (m, m, rad) to stand at"),
            OutputPort("grasp_point", list[float], description="x;y;z (m, world) to grasp at"),
            OutputPort("place_point", list[float],
                       description="x;y;z (m, world) to carry the grasped point to"),
            OutputPort("lift", float, description="m to lift it on the way"),
            OutputPort("max_cloth_motion", float,
                       description="m the seen features may move meanwhile, median (0: no limit)"),
        ]  # fmt: skip

    def tick(self) -> NodeStatus:
        task = self.task
        action = choose_unfold(task, task.observe(), task.cloth.cloth())
        if action is None:
            return NodeStatus.FAILURE
        height = float(task.table_height)
        self.set_output("standing_pose", [float(v) for v in action.stop.pose])
        self.set_output("grasp_point", [*map(float, action.grasp_xy), height])
        self.set_output("place_point", [*map(float, action.place_xy), height])
        self.set_output("lift", float(action.lift))
        self.set_output("max_cloth_motion", action.max_cloth_motion)
        what = "pull the cloth under it nearer" if action.pull else "lay the flap back"
        task.log.event(self.clock.now(), f"unfold: feature {action.fold.feature} is folded "
                       f"under; {what}: grasp {np.round(action.grasp_xy, 3).tolist()}, carry to "
                       f"{np.round(action.place_xy, 3).tolist()}")  # fmt: skip
        return NodeStatus.SUCCESS

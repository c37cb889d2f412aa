"""ChooseGrasp: where to stand and where to grasp the cloth next, anywhere on it."""

from __future__ import annotations

import numpy as np

from clothbt.bt import NodeStatus, OutputPort, PortInfo, SyncActionNode
from clothbt.task import NothingToFix, TaskNode, choose_grasp


class ChooseGrasp(TaskNode, SyncActionNode):
    """Choose the next grasp from the latest camera frame and the perceived cloth (run it
    after SurveyCloth, so that the arm hides nothing): any point of the cloth that the arm
    reaches from a standing pose around the table, ranked by how far a drag from there is
    predicted to bring the lagging features home, per second of walking, grasping and
    dragging (`clothbt.task.choose_grasp`). A feature beyond reach from every pose is thereby
    pulled into reach from the reachable cloth point that drags it best. A grasp that made
    no progress is not repeated until the cloth changed.

    FAILURE, told once as an event with the reason, when no reachable grasp is predicted to
    help (every feature seen is home, the cloth lies beyond reach, every useful grasp was
    tried) or when the last grasps made no progress: nothing more can be done.
    """

    @classmethod
    def provided_ports(cls) -> list[PortInfo]:
        return [
            OutputPort("standing_pose", list[float], description="x;y;yaw (m, m, rad) to stand at"),
            OutputPort("grasp_point", list[float], description="x;y;z (m, world) to grasp at"),
            OutputPort("check_feature", int,
                       description="the feature that must follow the grasp (-1: contact)"),
            OutputPort("follow_ratio", float,
                       description="how far it must follow, per metre of the gripper's motion"),
            OutputPort("by_contact", bool,
                       description="check the grasp by the gripper's contact sensing alone"),
            OutputPort("controlled_features", list[int],
                       description="the features to regulate from this grasp"),
            OutputPort("prior", list[float],
                       description="their follow weights: the deformation Jacobian's prior"),
        ]  # fmt: skip

    def tick(self) -> NodeStatus:
        task = self.task
        now = self.clock.now()
        try:
            action = choose_grasp(task, task.observe(), task.cloth.cloth())
        except NothingToFix as exc:
            task.log.event(now, f"nothing more can be done: {exc}")
            return NodeStatus.FAILURE
        plan = action.plan
        self.set_output("standing_pose", [float(v) for v in plan.stop.pose])
        self.set_output("grasp_point", [*map(float, plan.grasp_xy), float(task.table_height)])
        self.set_output("check_feature", action.check_feature)
        self.set_output("follow_ratio", action.follow_ratio)
        self.set_output("by_contact", action.check_feature < 0)
        self.set_output("controlled_features", list(plan.controlled))
        self.set_output("prior", list(plan.weights))
        where = f"feature {plan.at_feature}" if plan.at_feature is not None else "the cloth"
        task.log.event(now, f"grasp {where} at {np.round(plan.grasp_xy, 3).tolist()} from "
                       f"{np.round(plan.stop.pose, 2).tolist()}, drag "
                       f"{np.round(plan.drag_xy, 3).tolist()}: regulate {list(plan.controlled)}"
                       f" (task cost {plan.cost:.4f} -> {plan.predicted_cost:.4f} m^2 "
                       "predicted)")  # fmt: skip
        return NodeStatus.SUCCESS

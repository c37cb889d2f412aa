"""A plugin node that kills its own process (os._exit, no Python clean-up) when the scene's
description contains `word`: the sweep must record that run as an error and go on."""

from __future__ import annotations

import os

from clothbt.bt import ConditionNode, InputPort, NodeStatus
from clothbt.task import TaskNode


class CrashIfScene(TaskNode, ConditionNode):
    @classmethod
    def provided_ports(cls):
        return [InputPort("word", str, description="crash when the description has it")]

    def tick(self) -> NodeStatus:
        if self.get_input("word") in self.task.scene.description:
            print("CrashIfScene: killing this process", flush=True)
            os._exit(3)
        return NodeStatus.SUCCESS

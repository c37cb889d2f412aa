"""Script: run a piece of BT.CPP script (assignments) on the blackboard; always SUCCESS."""

from __future__ import annotations

from .._node import SyncActionNode
from .._ports import InputPort
from .._status import SUCCESS, NodeStatus
from ..scripting import FAILURES


class Script(SyncActionNode):
    @classmethod
    def provided_ports(cls):
        return [InputPort("code", str, script=True, description="Piece of code that can be parsed")]

    def __init__(self, name, config):
        super().__init__(name, config)
        self._env = config.context.script_environment(config.blackboard)
        binding = config.inputs.get("code")
        # A literal script (the usual case) was compiled at load: run it directly.
        self._script = binding.value if binding is not None and binding.key is None else None
        self._run = self._script.runner if self._script is not None else None

    def tick(self) -> NodeStatus:
        run = self._run
        if run is None:
            self.get_script("code").evaluate(self._env)
            return SUCCESS
        try:
            run(self._env)
        except FAILURES as exc:
            raise self._script.failure(exc) from None
        return SUCCESS

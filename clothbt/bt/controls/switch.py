"""Switch2 ... Switch6: tick the child whose case matches `variable`; the last is the default."""

from __future__ import annotations

from .._convert import parse_float
from .._node import ControlNode
from .._ports import InputPort
from .._status import RUNNING, SKIPPED, NodeStatus


def values_equal(a: str, b: str, enums: dict[str, int]) -> bool:
    """BT.CPP's CheckStringEquality: same text, same enum value, or the same number."""
    if a == b:
        return True
    if a in enums or b in enums:
        va = enums.get(a, a)
        vb = enums.get(b, b)
        try:
            return float(va) == float(vb)
        except (TypeError, ValueError):
            return False
    try:
        return parse_float(a) == parse_float(b)
    except ValueError:
        return False


class _Switch(ControlNode):
    cases = 0

    @classmethod
    def provided_ports(cls):
        # Optional, as in BT.CPP (switch_node.h): no variable, or no case, picks the default.
        ports = [InputPort("variable", str, optional=True)]
        ports += [InputPort(f"case_{i}", str, optional=True) for i in range(1, cls.cases + 1)]
        return ports

    def __init__(self, name, config):
        super().__init__(name, config)
        self._running_child = -1
        self._case_keys = [f"case_{i}" for i in range(1, self.cases + 1)]

    def tick(self) -> NodeStatus:
        match = self.cases
        variable = self.get_input("variable", None)
        if variable is not None:
            variable = str(variable)
            enums = self.config.context.enums
            for index, key in enumerate(self._case_keys):
                value = self.get_input(key, None)
                if value is not None and values_equal(variable, str(value), enums):
                    match = index
                    break
        if self._running_child != -1 and self._running_child != match:
            self.halt_child(self._running_child)
        status = self.children[match].execute_tick()
        if status is SKIPPED:
            self._running_child = -1
            return SKIPPED
        if status is RUNNING:
            self._running_child = match
        else:
            self.reset_children()
            self._running_child = -1
        return status

    def halt(self) -> None:
        self._running_child = -1
        super().halt()


def _make_switch(cases: int) -> type[_Switch]:
    return type(
        f"Switch{cases}",
        (_Switch,),
        {
            "cases": cases,
            "children_range": (cases + 1, cases + 1),
            "__doc__": f"Switch over {cases} cases plus a default (last) child.",
            "__module__": __name__,
        },
    )


SWITCH_NODES = [_make_switch(n) for n in range(2, 7)]

"""Every shipped tree (trees/*.xml) is a tree BehaviorTree.CPP 4.10 accepts.

clothbt's loader applies BT.CPP's load-time rules (SubTree literals typed as numbers, one
type per blackboard entry, mandatory SubTree model ports, literals converted by the
port's type), so creating every tree of every file with the cloth nodes registered
checks the XML; the TreeNodesModel of each file must use the type names BT.CPP writes.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from clothbt.bt import BehaviorTreeFactory, ManualClock, TreeLoadError
from clothbt.bt._xml import parse_xml
from clothbt.nodes import register_task_nodes

ROOT = Path(__file__).resolve().parents[2]
TREES = sorted((ROOT / "trees").glob("*.xml"))
# Names BT.CPP 4.10's demangle() gives the types a clothbt port maps to (int, float, bool,
# str, list[int], list[float], NodeStatus); AnyTypeAllowed for untyped ports.
BT_CPP_TYPE_NAMES = {
    "int", "double", "bool", "std::string", "std::vector<int>", "std::vector<double>",
    "BT::NodeStatus", "BT::AnyTypeAllowed",
}  # fmt: skip


def task_factory() -> BehaviorTreeFactory:
    factory = BehaviorTreeFactory()
    register_task_nodes(factory)
    factory.load_entry_point_plugins()
    return factory


@pytest.mark.parametrize("path", TREES, ids=lambda p: p.name)
def test_every_tree_of_the_file_loads(path):
    factory = task_factory()
    tree_ids = factory.register_behavior_tree_from_file(path)
    assert tree_ids
    for tree_id in tree_ids:
        factory.create_tree(tree_id, clock=ManualClock())


@pytest.mark.parametrize("path", TREES, ids=lambda p: p.name)
def test_the_tree_nodes_model_uses_bt_cpp_type_names(path):
    root = parse_xml(path.read_text(encoding="utf-8"), str(path))
    for models in (e for e in root.children if e.tag == "TreeNodesModel"):
        for model in models.children:
            for port in model.children:
                if port.tag.endswith("_port") and "type" in port.attrib:
                    assert port.attrib["type"] in BT_CPP_TYPE_NAMES, (
                        f"{path.name}:{port.line}: type {port.attrib['type']!r}"
                    )


def test_deformation_control_passes_rigidity_as_a_double():
    # BT.CPP 4.10 rejected rigidity="0" (an int entry read by a double port).
    text = (ROOT / "trees" / "deformation_control.xml").read_text(encoding="utf-8")
    assert 'rigidity="0"' not in text
    broken = text.replace('rigidity="0.0"', 'rigidity="0"')
    factory = task_factory()
    with pytest.raises(TreeLoadError, match="rigidity"):
        factory.register_behavior_tree_from_text(broken)
        factory.create_tree(clock=ManualClock())

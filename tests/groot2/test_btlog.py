"""`.btlog` files: the same bytes layout, XML and transitions as BT.CPP 4.10's FileLogger2."""

from __future__ import annotations

import json
import random
import time
import xml.etree.ElementTree as ET

import pytest

from clothbt.bt import ManualClock, NodeStatus
from clothbt.bt.loggers import BtlogFileLogger
from clothbt.bt.loggers.btlog import read_btlog
from clothbt.bt.loggers.btlog_xml import STATUS_CODES, write_tree_xml

from ._reference import (
    BTLOG_DIR,
    BTLOG_TREES,
    models_of,
    need_shared,
    reference_tree,
    tick_protocol,
    trees_of,
)


@pytest.mark.parametrize("name", BTLOG_TREES)
def test_log_matches_the_one_bt_cpp_wrote(name, tmp_path):
    need_shared()
    tree = reference_tree((BTLOG_DIR / f"{name}.xml").read_text())
    with BtlogFileLogger(tree, tmp_path / f"{name}.btlog"):
        tick_protocol(tree)
    ours_xml, _, ours = read_btlog(tmp_path / f"{name}.btlog")
    theirs_xml, _, theirs = read_btlog(BTLOG_DIR / f"{name}.btlog")
    assert theirs_xml == (BTLOG_DIR / f"{name}.logged.xml").read_text()
    assert trees_of(ours_xml) == trees_of(theirs_xml)
    models = "    <TreeNodesModel>"
    assert ours_xml[: ours_xml.index(models)] == theirs_xml[: theirs_xml.index(models)]
    assert models_of(ours_xml) == models_of(theirs_xml)  # port descriptions are our own
    assert ours_xml.startswith('<root BTCPP_format="4">\n    <BehaviorTree ID="Main" _fullpath="">')
    assert ours_xml.endswith("</root>\n")
    assert [(uid, s) for _, uid, s in ours] == [(uid, s) for _, uid, s in theirs]
    decoded = json.loads((BTLOG_DIR / f"{name}.transitions.json").read_text())
    assert [[uid, s] for _, uid, s in ours] == decoded["transitions_uid_status"]


def test_reader_decodes_bt_cpp_files_as_their_digest_says():
    need_shared()
    for name in BTLOG_TREES:
        xml, first, transitions = read_btlog(BTLOG_DIR / f"{name}.btlog")
        decoded = json.loads((BTLOG_DIR / f"{name}.transitions.json").read_text())
        assert len(xml.encode()) == decoded["xml_length"]
        assert first == decoded["first_timestamp_us"]
        offsets = [t for t, _, _ in transitions]
        assert offsets == sorted(offsets)


def test_header_layout_and_timestamps_from_the_tree_clock(tmp_path):
    clock = ManualClock(start=100.0)
    tree = reference_tree(
        '<root BTCPP_format="4"><BehaviorTree ID="Main">'
        '<Sequence><Step name="a" seq="R;R;S"/><Step name="b" seq="S"/></Sequence>'
        "</BehaviorTree></root>",
        clock,
    )
    path = tmp_path / "t.btlog"
    with BtlogFileLogger(tree, path):
        tick_protocol(tree, between=lambda: clock.advance(0.25))
    data = path.read_bytes()
    assert data[:19] == b"BTCPP4-FileLogger2\x01"
    length = int.from_bytes(data[19:23], "little", signed=True)
    assert data[23 : 23 + length].decode() == write_tree_xml(tree)
    _, first, transitions = read_btlog(path)
    assert abs(first / 1e6 - time.time()) < 60  # µs since the Unix epoch at the start
    # tick 1: the sequence and `a` RUNNING; tick 2: nothing changes; tick 3 (0.5 s after
    # the start of the log): a and b succeed, the sequence resets them and succeeds, the
    # tree resets the root
    assert transitions == [
        (0, 1, 1), (0, 2, 1),
        (500_000, 2, 2), (500_000, 3, 2), (500_000, 2, 0), (500_000, 3, 0), (500_000, 1, 2),
        (500_000, 1, 0),
    ]  # fmt: skip
    assert len(data) == 23 + length + 8 + 9 * len(transitions)


def test_everything_is_written_when_the_log_closes(tmp_path):
    # BT.CPP 4.10 can lose the last transitions (its writer thread is not drained)
    tree = reference_tree(
        '<root BTCPP_format="4"><BehaviorTree ID="Main"><Step seq="S"/></BehaviorTree></root>'
    )
    logger = BtlogFileLogger(tree, tmp_path / "x.btlog")
    tree.tick_exactly_once()
    logger.close()
    assert [(u, s) for _, u, s in read_btlog(tmp_path / "x.btlog")[2]] == [(1, 2), (1, 0)]


def test_the_file_must_end_in_btlog(tmp_path):
    tree = reference_tree(
        '<root BTCPP_format="4"><BehaviorTree ID="Main"><Step seq="S"/></BehaviorTree></root>'
    )
    with pytest.raises(ValueError, match=r"run\.log: .*\.btlog"):
        BtlogFileLogger(tree, tmp_path / "run.log")


def test_ports_defaults_conditions_and_named_nested_subtrees_in_the_xml():
    xml = """
    <root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main">
        <Parallel _skipIf="x &gt; 3" _post="y := 1">
          <SubTree ID="Outer" name="outer" v="{x}"/>
          <SubTree ID="Outer" v="{y}" _autoremap="true"/>
        </Parallel>
      </BehaviorTree>
      <BehaviorTree ID="Outer">
        <Sequence><SubTree ID="Inner"/><Step seq="S" count="{c}"/></Sequence>
      </BehaviorTree>
      <BehaviorTree ID="Inner"><Step name="deep" seq="S"/></BehaviorTree>
    </root>"""
    tree = reference_tree(xml)
    text = write_tree_xml(tree)
    root = ET.fromstring(text)
    trees = [e for e in root if e.tag == "BehaviorTree"]
    assert [(t.get("ID"), t.get("_fullpath")) for t in trees] == [
        ("Main", ""), ("Outer", "outer"), ("Inner", "outer/Inner::4"),
        ("Outer", "Outer::7"), ("Inner", "Outer::7/Inner::9"),
    ]  # fmt: skip
    parallel = trees[0][0]
    assert parallel.attrib == {
        "name": "Parallel", "_uid": "1", "success_count": "-1", "failure_count": "1",
        "_skipIf": "x > 3", "_post": "y := 1",
    }  # fmt: skip
    assert [dict(s.attrib) for s in parallel] == [
        {"ID": "Outer", "_fullpath": "outer", "_uid": "2", "v": "{x}"},
        {"ID": "Outer", "_fullpath": "Outer::7", "_uid": "7", "v": "{y}"},
    ]
    step = trees[1][0][1]
    assert step.attrib == {"name": "Step", "_uid": "6", "seq": "S", "count": "{c}"}
    assert "x &gt; 3" in text  # tinyxml2's escaping


def _random_body(rng: random.Random, depth: int, subtrees: list[str]) -> str:
    if depth == 0 or rng.random() < 0.25:
        if subtrees and rng.random() < 0.3:
            name = f' name="s{rng.randrange(1000)}"' if rng.random() < 0.5 else ""
            return f'<SubTree ID="{rng.choice(subtrees)}"{name}/>'
        seq = ";".join(rng.choice("RSF") for _ in range(rng.randint(1, 4)))
        return f'<Step seq="{seq}"/>'
    kind = rng.choice(["Sequence", "Fallback", "ReactiveSequence", "Parallel", "Inverter",
                       "RetryUntilSuccessful"])  # fmt: skip
    if kind == "Inverter":
        return f"<Inverter>{_random_body(rng, depth - 1, subtrees)}</Inverter>"
    if kind == "RetryUntilSuccessful":
        body = _random_body(rng, depth - 1, subtrees)
        return f'<RetryUntilSuccessful num_attempts="2">{body}</RetryUntilSuccessful>'
    children = "".join(_random_body(rng, depth - 1, subtrees) for _ in range(rng.randint(1, 3)))
    return f"<{kind}>{children}</{kind}>"


@pytest.mark.parametrize("seed", range(12))
def test_generated_trees_log_every_transition_with_bt_cpp_numbering(seed, tmp_path):
    rng = random.Random(seed)
    leaf_tree = f"<BehaviorTree ID='Leaf'>{_random_body(rng, 2, [])}</BehaviorTree>"
    mid_tree = f"<BehaviorTree ID='Mid'>{_random_body(rng, 2, ['Leaf'])}</BehaviorTree>"
    main = _random_body(rng, 4, ["Leaf", "Mid"])
    main_tree = f"<BehaviorTree ID='Main'>{main}</BehaviorTree>"
    root = '<root BTCPP_format="4" main_tree_to_execute="Main">'
    xml = f"{root}{main_tree}{mid_tree}{leaf_tree}</root>"
    clock = ManualClock()
    tree = reference_tree(xml, clock)
    seen = []
    tree.subscribe(lambda t, n, p, s: seen.append((round(t * 1e6), n.uid, STATUS_CODES[s])))
    with BtlogFileLogger(tree, tmp_path / "g.btlog"):
        tick_protocol(tree, between=lambda: clock.advance(0.01))
    logged, _, transitions = read_btlog(tmp_path / "g.btlog")
    assert transitions == [t for t in seen if t[2] != STATUS_CODES[NodeStatus.SKIPPED]]
    root = ET.fromstring(logged)
    trees = [e for e in root if e.tag == "BehaviorTree"]
    subtree_nodes = [n for n in tree.nodes if n.registration_id == "SubTree"]
    assert len(trees) == 1 + len(subtree_nodes)
    uids = [int(e.get("_uid")) for t in trees for e in t.iter() if e.get("_uid")]
    assert sorted(uids) == list(range(1, len(tree.nodes) + 1))
    by_uid = {n.uid: n for n in tree.nodes}
    for bt in trees:
        for element in bt.iter():
            if element.tag == "BehaviorTree":
                continue
            node = by_uid[int(element.get("_uid"))]
            assert element.tag == node.registration_id
            if element.tag == "SubTree":
                assert "name" not in element.attrib
                assert element.get("_fullpath") in {t.get("_fullpath") for t in trees}
            else:
                assert element.get("name") == node.name


def test_nodes_model_matches_bt_cpp_for_the_step_node():
    need_shared()
    from ._reference import step_factory

    ours = step_factory().tree_nodes_model_xml()
    theirs = (BTLOG_DIR / "step_nodes_model.xml").read_text()
    assert models_of(ours) == models_of(theirs)
    assert ours.startswith('<root BTCPP_format="4">\n    <TreeNodesModel>\n')

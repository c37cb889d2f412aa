"""Hostile tree files: each is refused at once with a clear message (issue 11, part 3).

Found by fuzzing, each was a traceback, a hang or a MemoryError: SubTrees chained 331
deep, `{@@@...x}` and `json:[[[...` port values 1,000 deep, <include> of a symlink loop,
of /dev/zero, /dev/urandom, /dev/stdin or a FIFO, 7 SubTrees each calling the next 10
times (2.2 million nodes from 1.5 KB), the same through includes, a script doubling a
string 30 times, includes of files outside the tree's folder. Every file is written by
the test (the FIFO and the symlink loop too). Limits: clothbt.bt.LoadLimits.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from clothbt.bt import (
    BehaviorTreeError,
    BehaviorTreeFactory,
    LoadLimits,
    ManualClock,
    ScriptRuntimeError,
    TreeLoadError,
)
from clothbt.bt._limits import MAX_MESSAGE
from clothbt.cli import app

OUTSIDE = LoadLimits(includes_outside_folder=True)


def document(body: str, *extra: str) -> str:
    return (
        '<root BTCPP_format="4" main_tree_to_execute="Main">'
        f'<BehaviorTree ID="Main">{body}</BehaviorTree>{"".join(extra)}</root>'
    )


def calls(tree_id: str, times: int) -> str:
    return f'<SubTree ID="{tree_id}"/>' * times


def including(folder: Path, target: str) -> Path:
    path = folder / "main.xml"
    path.write_text(document("<AlwaysSuccess/>", f'<include path="{target}"/>'), encoding="utf-8")
    return path


def refused(path: Path, says: str, limits: LoadLimits | None = None) -> TreeLoadError:
    """Creating the tree and validating the file both fail at once with `says`."""
    start = time.monotonic()
    with pytest.raises(TreeLoadError) as info:
        BehaviorTreeFactory(limits).create_tree_from_file(path, clock=ManualClock())
    problems = BehaviorTreeFactory(limits).check_file(path)
    assert time.monotonic() - start < 5.0
    assert says in info.value.message, info.value.message
    assert problems and problems[0].describe() == info.value.describe()
    assert len(info.value.describe()) <= MAX_MESSAGE + 200
    return info.value


# ------------------------------------------------------------------- size and depth
def test_subtrees_chained_331_deep_are_refused_before_building(tmp_path):
    chain = [f'<BehaviorTree ID="S{i}"><SubTree ID="S{i + 1}"/></BehaviorTree>' for i in range(331)]
    path = tmp_path / "chain.xml"
    last = '<BehaviorTree ID="S331"><AlwaysSuccess/></BehaviorTree>'
    path.write_text(document('<SubTree ID="S0"/>', *chain, last), encoding="utf-8")
    error = refused(path, "nests nodes 333 deep with its SubTrees expanded")
    assert "more than the limit of 200 (LoadLimits.max_depth); flatten the chain" in error.message
    assert "Main -> S0 -> S1 -> S2 -> ... 327 more ... -> S330 -> S331" in error.message
    assert len(BehaviorTreeFactory().check_file(path)) == 1  # not once per tree of the chain


def test_a_tree_as_deep_as_the_limit_ticks_and_halts(tmp_path):
    # 99 levels of ReactiveSequence + SubTree (with conditions: the slow tick path) = 200.
    chain = [
        f'<BehaviorTree ID="S{i}"><ReactiveSequence _onHalted="@h := {i}">'
        f'<SubTree ID="S{i + 1}" _while="true"/></ReactiveSequence></BehaviorTree>'
        for i in range(99)
    ]
    xml = document('<SubTree ID="S0"/>', *chain,
                   '<BehaviorTree ID="S99"><Sleep msec="1000"/></BehaviorTree>')  # fmt: skip
    tree = BehaviorTreeFactory().create_tree_from_text(xml, clock=ManualClock())
    tree.subscribe(lambda *args: None)
    assert tree.tick_once().name == "RUNNING"
    tree.halt_tree()
    assert tree.root_blackboard["h"] == 98  # the visitor of haltTree goes depth first
    deeper = xml.replace('<Sleep msec="1000"/>', "<Inverter><AlwaysSuccess/></Inverter>")
    with pytest.raises(TreeLoadError, match="nests nodes 201 deep"):
        BehaviorTreeFactory().create_tree_from_text(deeper)


def test_subtrees_that_multiply_are_counted_not_built(tmp_path):
    # 7 SubTrees each calling the next 10 times: 22 million nodes from 1.5 KB.
    trees = [
        f'<BehaviorTree ID="B{i}"><Sequence>{calls(f"B{i + 1}", 10)}</Sequence></BehaviorTree>'
        for i in range(7)
    ]
    path = tmp_path / "bomb.xml"
    last = '<BehaviorTree ID="B7"><AlwaysSuccess/></BehaviorTree>'
    path.write_text(document('<SubTree ID="B0"/>', *trees, last), encoding="utf-8")
    assert path.stat().st_size < 2000
    error = refused(path, "would have 22,222,222 nodes with its SubTrees expanded")
    assert "more than the limit of 200,000 (LoadLimits.max_nodes)" in error.message


def test_subtrees_that_multiply_through_includes_are_counted_not_built(tmp_path):
    for i in range(7):
        (tmp_path / f"level{i}.xml").write_text(
            f'<root BTCPP_format="4"><include path="level{i + 1}.xml"/>'
            f'<BehaviorTree ID="B{i}"><Sequence>{calls(f"B{i + 1}", 10)}'
            "</Sequence></BehaviorTree></root>",
            encoding="utf-8",
        )  # fmt: skip
    (tmp_path / "level7.xml").write_text(
        '<root BTCPP_format="4"><BehaviorTree ID="B7"><AlwaysSuccess/></BehaviorTree></root>',
        encoding="utf-8",
    )
    path = tmp_path / "main.xml"
    path.write_text(
        document('<SubTree ID="B0"/>', '<include path="level0.xml"/>'), encoding="utf-8"
    )
    refused(path, "would have 22,222,222 nodes")


def test_the_node_limit_is_a_factory_setting(tmp_path):
    xml = document("<Sequence>" + "<AlwaysSuccess/>" * 50 + "</Sequence>")
    with pytest.raises(TreeLoadError, match="would have 51 nodes"):
        BehaviorTreeFactory(LoadLimits(max_nodes=50)).create_tree_from_text(xml)
    assert BehaviorTreeFactory(LoadLimits(max_nodes=51)).create_tree_from_text(xml)


# -------------------------------------------------------------------- port values
def test_a_root_pointer_with_a_thousand_at_signs_is_the_root_entry():
    # BT.CPP resolves "@@k" as "@k" (one root lookup per '@'): no recursion here.
    xml = document('<SetBlackboard output_key="copy" value="{' + "@" * 1000 + 'x}"/>')
    tree = BehaviorTreeFactory().create_tree_from_text(xml, clock=ManualClock())
    tree.root_blackboard["x"] = 7
    assert tree.tick_once().name == "SUCCESS"
    assert tree.root_blackboard["copy"] == 7


def test_a_json_value_nested_a_thousand_deep_is_refused():
    xml = document('<SetBlackboard output_key="k" value="json:' + "[" * 1000 + "]" * 1000 + '"/>')
    with pytest.raises(TreeLoadError) as info:
        BehaviorTreeFactory().create_tree_from_text(xml)
    assert "nests 1000 levels deep, more than the limit of 100" in info.value.message
    assert "(2005 characters)" in info.value.message  # the value is shortened, not pasted


def test_a_script_doubling_a_string_thirty_times_stops_at_the_limit():
    doubling = "s := 'ab'; " + "s := s .. s; " * 30
    tree = BehaviorTreeFactory().create_tree_from_text(
        document(f'<Script code="{doubling}"/>'), clock=ManualClock()
    )
    start = time.monotonic()
    with pytest.raises(ScriptRuntimeError, match="longer than the limit of 1,000,000"):
        tree.tick_once()
    assert time.monotonic() - start < 2.0
    assert len(tree.root_blackboard["s"]) <= 1_000_000


def test_error_messages_are_capped():
    name = "N" * 200_000
    with pytest.raises(TreeLoadError) as info:
        BehaviorTreeFactory().create_tree_from_text(document(f"<{name}/>"))
    text = str(info.value)
    assert len(text) < MAX_MESSAGE + 100
    assert "characters ...]" in text and text.endswith("(--plugins DIR)")  # the fix survives


# -------------------------------------------------------------------------- includes
def test_include_of_a_symlink_loop(tmp_path):
    os.symlink("b.xml", tmp_path / "a.xml")
    os.symlink("a.xml", tmp_path / "b.xml")
    refused(including(tmp_path, "a.xml"), "a symlink loop")
    refused(tmp_path / "a.xml", "a symlink loop")  # the tree file itself


def test_include_of_a_fifo_does_not_wait(tmp_path):
    os.mkfifo(tmp_path / "pipe.xml")
    refused(including(tmp_path, "pipe.xml"), "pipe.xml is a FIFO (named pipe), not a regular file")
    refused(tmp_path / "pipe.xml", "is a FIFO (named pipe)")


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/urandom"])
def test_include_of_a_device(tmp_path, device):
    refused(including(tmp_path, device), "outside")  # by default: outside the folder
    refused(including(tmp_path, device), f"{device} is a device, not a regular file", OUTSIDE)
    os.symlink(device, tmp_path / "innocent.xml")
    refused(including(tmp_path, "innocent.xml"), "innocent.xml is a device", OUTSIDE)
    refused(Path(device), "is a device")


def test_include_of_dev_stdin_does_not_wait(tmp_path):
    # stdin is whatever the process got (a pipe here, never written): refused at once.
    path = including(tmp_path, "/dev/stdin")
    code = (
        "from clothbt.bt import BehaviorTreeFactory, LoadLimits\n"
        f"f = BehaviorTreeFactory(LoadLimits(includes_outside_folder=True))\n"
        f"print([p.message for p in f.check_file({str(path)!r})])\n"
        "print([p.message for p in f.check_file('/dev/stdin')])\n"
    )
    with subprocess.Popen(
        [sys.executable, "-c", code], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True
    ) as process:
        out, _ = process.communicate(timeout=60)  # stdin stays open until this returns
    assert out.count("is a FIFO (named pipe), not a regular file") == 2


def test_includes_stay_inside_the_folder_of_the_tree_file(tmp_path):
    inner = tmp_path / "trees"
    (inner / "lib").mkdir(parents=True)
    (inner / "lib" / "x.xml").write_text(
        '<root BTCPP_format="4"><BehaviorTree ID="X"><AlwaysSuccess/></BehaviorTree></root>',
        encoding="utf-8",
    )
    (tmp_path / "outside.xml").write_text(
        '<root BTCPP_format="4"><BehaviorTree ID="Y"><AlwaysSuccess/></BehaviorTree></root>',
        encoding="utf-8",
    )
    main = inner / "main.xml"
    main.write_text(document('<SubTree ID="X"/>', '<include path="lib/x.xml"/>'), encoding="utf-8")
    assert BehaviorTreeFactory().check_file(main) == []
    for target in ["../outside.xml", "../../../../../../../../etc/passwd", "/proc/self/environ"]:
        error = refused(including(inner, target), f'<include path="{target}"> names ')
        assert f"outside {inner}" in error.message
        assert "--allow-include-outside" in error.message
    path = including(inner, "../outside.xml")
    assert BehaviorTreeFactory(OUTSIDE).check_file(path) == []
    refused(including(inner, "/etc/passwd"), "malformed XML", OUTSIDE)  # read, not a tree


def test_an_oversized_tree_file_is_refused(tmp_path):
    path = tmp_path / "big.xml"
    path.write_text(document("<AlwaysSuccess/>") + " " * 2000, encoding="utf-8")
    refused(path, "more than the limit of 1000 bytes", LoadLimits(max_file_bytes=1000))


def test_too_many_includes_are_refused(tmp_path):
    (tmp_path / "x.xml").write_text('<root BTCPP_format="4"/>', encoding="utf-8")
    path = tmp_path / "main.xml"
    path.write_text(document("<AlwaysSuccess/>", '<include path="x.xml"/>' * 5), encoding="utf-8")
    refused(path, "more than 4 <include> elements", LoadLimits(max_includes=4))


def test_a_folder_given_as_tree_file(tmp_path):
    refused(tmp_path, "is a folder, not a regular file")


# ------------------------------------------------------------------------ the CLI
@pytest.mark.parametrize("name", ["chain", "bomb", "fifo", "loop", "outside"])
def test_validate_prints_a_message_not_a_traceback(tmp_path, name):
    if name == "chain":
        trees = [
            f'<BehaviorTree ID="S{i}"><SubTree ID="S{i + 1}"/></BehaviorTree>' for i in range(400)
        ]
        path = tmp_path / "chain.xml"
        path.write_text(document('<SubTree ID="S0"/>', *trees), encoding="utf-8")  # fmt: skip
    elif name == "bomb":
        trees = [f'<BehaviorTree ID="B{i}"><Sequence>{calls(f"B{i + 1}", 10)}'
                 "</Sequence></BehaviorTree>" for i in range(9)]  # fmt: skip
        path = tmp_path / "bomb.xml"
        path.write_text(document('<SubTree ID="B0"/>', *trees), encoding="utf-8")
    elif name == "fifo":
        os.mkfifo(tmp_path / "p.xml")
        path = including(tmp_path, "p.xml")
    elif name == "loop":
        os.symlink("l.xml", tmp_path / "l.xml")
        path = tmp_path / "l.xml"
    else:
        path = including(tmp_path, "/dev/zero")
    result = CliRunner().invoke(app, ["validate", str(path)])
    assert result.exit_code == 1
    assert result.exception is None or isinstance(result.exception, SystemExit)
    assert "Traceback" not in result.output and f"{path}" in result.output
    with pytest.raises(BehaviorTreeError):
        BehaviorTreeFactory().create_tree_from_file(path)


def test_validate_allows_includes_outside_the_folder_only_when_asked(tmp_path):
    inner = tmp_path / "trees"
    inner.mkdir()
    (tmp_path / "lib.xml").write_text(
        '<root BTCPP_format="4"><BehaviorTree ID="Lib"><AlwaysSuccess/></BehaviorTree></root>',
        encoding="utf-8",
    )
    main = inner / "main.xml"
    main.write_text(
        document('<SubTree ID="Lib"/>', '<include path="../lib.xml"/>'), encoding="utf-8"
    )
    denied = CliRunner().invoke(app, ["validate", str(main)])
    assert denied.exit_code == 1 and "--allow-include-outside" in denied.output
    allowed = CliRunner().invoke(app, ["validate", "--allow-include-outside", str(main)])
    assert allowed.exit_code == 0 and f"{main}: OK" in allowed.output

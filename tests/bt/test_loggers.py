"""Observers: console, JSON lines, SQLite and statistics record what the tree did."""

from __future__ import annotations

import io
import json
import sqlite3

from clothbt.bt import BehaviorTreeFactory, ManualClock, NodeStatus
from clothbt.bt.loggers import ConsoleLogger, JsonlFileLogger, SqliteLogger, TreeObserver

XML = """
<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="n := 0"/>
      <Sleep msec="20"/>
      <Fallback>
        <AlwaysFailure _skipIf="n > 0"/>
        <AlwaysSuccess name="ok"/>
      </Fallback>
    </Sequence>
  </BehaviorTree>
</root>
"""


def make_tree():
    return BehaviorTreeFactory().create_tree_from_text(XML, clock=ManualClock())


EXPECTED = [
    ("Main/Sequence", "IDLE", "RUNNING"),
    ("Main/Sequence/Script", "IDLE", "SUCCESS"),
    ("Main/Sequence/Sleep", "IDLE", "RUNNING"),
    ("Main/Sequence/Sleep", "RUNNING", "SUCCESS"),
    ("Main/Sequence/Fallback", "IDLE", "RUNNING"),
    ("Main/Sequence/Fallback/AlwaysFailure", "IDLE", "FAILURE"),
    ("Main/Sequence/Fallback/ok", "IDLE", "SUCCESS"),
    ("Main/Sequence/Fallback/AlwaysFailure", "FAILURE", "IDLE"),
    ("Main/Sequence/Fallback/ok", "SUCCESS", "IDLE"),
    ("Main/Sequence/Fallback", "RUNNING", "SUCCESS"),
    ("Main/Sequence/Script", "SUCCESS", "IDLE"),
    ("Main/Sequence/Sleep", "SUCCESS", "IDLE"),
    ("Main/Sequence/Fallback", "SUCCESS", "IDLE"),
    ("Main/Sequence", "RUNNING", "SUCCESS"),
    ("Main/Sequence", "SUCCESS", "IDLE"),
]


def test_jsonl_logger_records_every_transition_in_order(tmp_path):
    tree = make_tree()
    path = tmp_path / "log.jsonl"
    with JsonlFileLogger(tree, path):
        assert tree.tick_while_running(0.01) is NodeStatus.SUCCESS
    records = [json.loads(line) for line in path.read_text().splitlines()]
    assert [(r["path"], r["prev"], r["status"]) for r in records] == EXPECTED
    assert records[3]["t"] >= 0.02  # Sleep completed after 20 ms of the tree's clock


def test_sqlite_logger_is_queryable_after_the_run(tmp_path):
    tree = make_tree()
    db = tmp_path / "run.db"
    logger = SqliteLogger(tree, db)
    tree.tick_while_running(0.01)
    logger.close()
    con = sqlite3.connect(db)
    rows = con.execute(
        "SELECT n.path, t.prev, t.status FROM transitions t JOIN nodes n USING(uid) ORDER BY t.id"
    ).fetchall()
    assert rows == EXPECTED
    kinds = dict(con.execute("SELECT name, kind FROM nodes").fetchall())
    assert kinds["Sequence"] == "Control" and kinds["ok"] == "Action"
    parent = con.execute(
        "SELECT p.name FROM nodes c JOIN nodes p ON c.parent_uid = p.uid WHERE c.name = 'ok'"
    ).fetchone()
    assert parent == ("Fallback",)


def test_sqlite_logger_commits_while_running(tmp_path):
    tree = make_tree()
    db = tmp_path / "run.db"
    logger = SqliteLogger(tree, db, commit_every=1)
    tree.tick_exactly_once()
    # another connection sees the rows before the logger is closed (crash safety)
    count = sqlite3.connect(db).execute("SELECT COUNT(*) FROM transitions").fetchone()[0]
    assert count == 3
    logger.close()


def test_console_logger_prints_one_line_per_transition():
    tree = make_tree()
    out = io.StringIO()
    with ConsoleLogger(tree, out):
        tree.tick_while_running(0.01)
    lines = out.getvalue().splitlines()
    assert len(lines) == len(EXPECTED)
    assert "Main/Sequence/Fallback/ok" in lines[6] and lines[6].endswith("IDLE -> SUCCESS")


def test_statistics_count_ticks_successes_failures_and_skips():
    tree = make_tree()
    with TreeObserver(tree) as observer:
        tree.tick_while_running(0.01)  # Sleep: 20 ms at 10 ms per tick -> 3 ticks
        tree.root_blackboard["n"] = 5
        tree.tick_while_running(0.01)
    stats = observer.statistics
    assert stats["Main/Sequence/Sleep"].tick_count == 6
    assert stats["Main/Sequence/Sleep"].success_count == 2
    assert stats["Main/Sequence/Fallback/AlwaysFailure"].failure_count == 2
    assert stats["Main/Sequence/Fallback/AlwaysFailure"].skip_count == 0
    assert stats["Main/Sequence/Fallback/ok"].success_count == 2
    assert stats["Main/Sequence"].success_count == 2


def test_skip_is_counted_when_the_precondition_holds():
    xml = """<root BTCPP_format="4"><BehaviorTree ID="Main"><Sequence>
      <AlwaysFailure _skipIf="skip"/><AlwaysSuccess/></Sequence></BehaviorTree></root>"""
    tree = BehaviorTreeFactory().create_tree_from_text(xml, clock=ManualClock())
    tree.root_blackboard["skip"] = True
    with TreeObserver(tree) as observer:
        assert tree.tick_once() is NodeStatus.SUCCESS
    assert observer.statistics["Main/Sequence/AlwaysFailure"].skip_count == 1
    assert observer.statistics["Main/Sequence/AlwaysFailure"].failure_count == 0


def test_unsubscribed_tree_does_no_observer_work():
    tree = make_tree()
    logger = JsonlFileLogger(tree, "/dev/null")
    logger.close()
    assert all(node._observer is None and not node._slow for node in tree.nodes
               if node.config.conditions is None)  # fmt: skip
    # back on the fast path: no per-instance entry point, the inlined loops call tick()
    assert all("execute_tick" not in vars(node) and node._plain == node._plain_kind
               for node in tree.nodes if node.config.conditions is None)  # fmt: skip


def test_a_notification_guard_wraps_every_subscriber_of_each_transition():
    """A runner defers its signal handling there, so that a Ctrl-C cannot fall between two
    loggers of the same transition."""
    import contextlib

    tree = make_tree()
    depth = [0]

    @contextlib.contextmanager
    def guard():
        depth[0] += 1
        try:
            yield
        finally:
            depth[0] -= 1

    seen: list[tuple[str, int]] = []
    tree.subscribe(lambda t, node, prev, new: seen.append(("first", depth[0])))
    tree.set_notification_guard(guard)
    tree.subscribe(lambda t, node, prev, new: seen.append(("second", depth[0])))
    assert tree.tick_while_running(0.01) is NodeStatus.SUCCESS
    assert len(seen) == 2 * len(EXPECTED) and {d for _, d in seen} == {1}
    tree.set_notification_guard(None)
    seen.clear()
    tree.tick_while_running(0.01)
    assert seen and {d for _, d in seen} == {0}

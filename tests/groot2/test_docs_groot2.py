"""docs/groot2.md: its code samples run (the ones that need no robot and no Groot2)."""

from __future__ import annotations

from tests.testing.test_docs import run_doc


def test_groot2_doc_samples_run(tmp_path, monkeypatch):
    run_doc("groot2.md", tmp_path, monkeypatch)

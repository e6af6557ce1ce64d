"""Every result column is declared once (`RunRecord`'s fields, the domains' `result_columns`): the
run's process reports only declared columns and every measured one, and docs/metrics.md's table is
the one made from the declaration."""

from __future__ import annotations

import ast

from tampbench.results.columns_doc import with_table
from tampbench.results.record import measured_metrics, run_keys
from tests.paths import ROOT

CHILD = ROOT / "tampbench" / "execution" / "child.py"


def reported_keys() -> set[str]:
    """The keys of what the run's process reports: the dict `execute` returns, and what `main`
    sets in it (`result[...] = ...`)."""
    tree = ast.parse(CHILD.read_text(encoding="utf-8"))
    keys: set[str] = set()
    for function in (n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)):
        for node in ast.walk(function):
            if (
                function.name == "execute"
                and isinstance(node, ast.Return)
                and isinstance(node.value, ast.Dict)
            ):
                keys |= {k.value for k in node.value.keys if isinstance(k, ast.Constant)}
            target = node.targets[0] if isinstance(node, ast.Assign) else None
            if (
                isinstance(target, ast.Subscript)
                and isinstance(target.value, ast.Name)
                and target.value.id == "result"
                and isinstance(target.slice, ast.Constant)
            ):
                keys.add(target.slice.value)
    return keys


def test_the_run_reports_declared_columns_and_every_measured_one() -> None:
    reported = reported_keys()
    assert set(measured_metrics()) <= reported, set(measured_metrics()) - reported
    assert reported <= run_keys(), f"reported but declared nowhere: {sorted(reported - run_keys())}"


def test_docs_metrics_is_made_from_the_declaration() -> None:
    path = ROOT / "docs" / "metrics.md"
    text = path.read_text(encoding="utf-8")
    assert text == with_table(text), (
        "docs/metrics.md's column table is not the declared one: "
        "run `python -m tampbench.results.columns_doc docs/metrics.md`"
    )

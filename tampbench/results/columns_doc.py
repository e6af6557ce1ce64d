"""The table of result columns in docs/metrics.md, made from their one declaration (the fields of
`RunRecord` and each built-in domain's `result_columns`).

    python -m tampbench.results.columns_doc docs/metrics.md    # rewrite the table in place

`tests/unit/test_metrics_declaration.py` fails when the file's table is not this one.
"""

from __future__ import annotations

import sys
from dataclasses import fields
from pathlib import Path

from tampbench.contract.registry import DOMAINS, make_domain
from tampbench.results.record import RunRecord

BEGIN = "<!-- the columns: made by `python -m tampbench.results.columns_doc docs/metrics.md` -->"
END = "<!-- end of the columns -->"
KIND_TEXT = {
    "str": "str",
    "int": "int",
    "float": "float",
    "bool": "bool",
    "Outcome": "str",
    "int | None": "int or empty",
}


def columns_table() -> str:
    lines = ["| column | type | source | meaning |", "| --- | --- | --- | --- |"]
    for f in fields(RunRecord):
        if f.name == "domain_values":
            continue
        kind = KIND_TEXT.get(str(f.type), str(f.type))
        lines.append(f"| `{f.name}` | {kind} | {f.metadata['source']} | {f.metadata['doc']} |")
    for name in DOMAINS:
        if DOMAINS.entry(name).plugin:
            continue  # a plugin documents its own
        for column in make_domain(name).result_columns:
            kind = f"{column.kind.__name__} or empty"
            lines.append(f"| `{column.name}` | {kind} | `{name}` | {column.doc} |")
    return "\n".join(lines)


def with_table(text: str) -> str:
    """`text` (docs/metrics.md) with the table between its markers made anew."""
    start, end = text.index(BEGIN) + len(BEGIN), text.index(END)
    return f"{text[:start]}\n{columns_table()}\n{text[end:]}"


def main(argv: list[str]) -> int:
    path = Path(argv[1])
    path.write_text(with_table(path.read_text(encoding="utf-8")), encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))

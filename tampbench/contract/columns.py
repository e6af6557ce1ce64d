"""Columns a domain adds to every run's row (its `result_columns`), and their reading from text."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

KINDS = (bool, int, float)


@dataclass(frozen=True)
class ResultColumn:
    """One domain column: empty (None) where a run has no such value (another domain's run, or no
    solution); `doc` is what `docs/metrics.md` says of it."""

    name: str
    kind: type  # bool, int or float
    doc: str

    def __post_init__(self) -> None:
        if self.kind not in KINDS:
            raise ValueError(f"column `{self.name}`: kind must be bool, int or float, not {self.kind!r}")

    def check(self, value: Any) -> str | None:
        """Why `value` does not fit this column, or None (None and numbers of the kind fit)."""
        if value is None:
            return None
        if self.kind is bool:
            ok = isinstance(value, bool)
        elif self.kind is int:
            ok = isinstance(value, int) and not isinstance(value, bool)
        else:
            ok = isinstance(value, (int, float)) and not isinstance(value, bool) and value >= 0
        return None if ok else f"column `{self.name}` expects {self.kind.__name__}, got {value!r}"

    def parse(self, text: Any) -> Any:
        """A stored value (JSON or a CSV cell) as this column's kind; "" and None are empty."""
        return None if text is None or text == "" else parse_value(self.kind, text)


def parse_value(kind: type, text: Any) -> Any:
    """A stored bool, int or float (a JSON value, or a CSV cell's text) as `kind`."""
    if kind is bool:
        return text if isinstance(text, bool) else str(text).lower() == "true"
    return kind(text)

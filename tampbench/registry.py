"""A small registry of named, versioned entries loaded lazily (domains, task and motion planners)."""

from __future__ import annotations

import difflib
import importlib
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, Generic, TypeVar

from tampbench.errors import UnknownNameError

T = TypeVar("T")


@dataclass(frozen=True)
class Entry:
    """One registered name: where its factory lives and the keyword arguments it is built with."""

    name: str
    entry_point: str  # "package.module:attribute"
    kwargs: dict[str, Any] = field(default_factory=dict)
    summary: str = ""

    def load(self) -> Any:
        module_name, _, attribute = self.entry_point.partition(":")
        module = importlib.import_module(module_name)
        return getattr(module, attribute)


class Registry(Generic[T]):
    """Names -> lazily imported factories; a misspelt name gets a "did you mean" suggestion."""

    def __init__(self, kind: str) -> None:
        self.kind = kind
        self._entries: dict[str, Entry] = {}

    def register(self, name: str, entry_point: str, summary: str = "", **kwargs: Any) -> None:
        if name in self._entries:
            raise ValueError(f"{self.kind} `{name}` is already registered")
        self._entries[name] = Entry(name, entry_point, dict(kwargs), summary)

    def entry(self, name: str, *, key: str | None = None, source: str | None = None) -> Entry:
        try:
            return self._entries[name]
        except KeyError:
            raise UnknownNameError(self.unknown_message(name), key=key, source=source) from None

    def make(self, name: str, **overrides: Any) -> T:
        entry = self.entry(name)
        factory = entry.load()
        return factory(name=name, **{**entry.kwargs, **overrides})  # type: ignore[no-any-return]

    def unknown_message(self, name: str) -> str:
        close = difflib.get_close_matches(name, list(self._entries), n=3, cutoff=0.5)
        hint = f" (did you mean {', '.join(f'`{c}`' for c in close)}?)" if close else ""
        known = ", ".join(sorted(self._entries))
        return f"unknown {self.kind} `{name}`{hint}; known: {known}"

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(sorted(self._entries))

    def names(self) -> list[str]:
        return sorted(self._entries)

"""A small registry of named, versioned entries loaded lazily (domains, task and motion planners,
approaches), with plugins from other packages by entry point (cf. pytest and unified-planning).

A package adds an entry by declaring an entry point in the registry's group, e.g. in its
pyproject.toml:

    [project.entry-points."tampbench.task_planners"]
    my-planner = "my_package.planner:MyPlanner"

The name is the one configs use; the value is what the built-in entries name too (the factory
called with `name=`, or for domains the `DomainSpec`). Plugins are found on first use; one that
reuses a built-in name is ignored with a warning, one that cannot be imported is a clear error
when it is used, never at start-up.
"""

from __future__ import annotations

import difflib
import importlib
import warnings
from collections.abc import Iterator
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from typing import Any, Generic, TypeVar

from tampbench.errors import PluginError, UnknownNameError

T = TypeVar("T")


@dataclass(frozen=True)
class Entry:
    """One registered name: where its factory lives and the keyword arguments it is built with."""

    name: str
    entry_point: str  # "package.module:attribute"
    kwargs: dict[str, Any] = field(default_factory=dict)
    summary: str = ""
    plugin: str = ""  # the distribution that declared it by entry point ('' for tampbench's own)

    def load(self) -> Any:
        module_name, _, attribute = self.entry_point.partition(":")
        if not self.plugin:
            return getattr(importlib.import_module(module_name), attribute)
        try:
            return getattr(importlib.import_module(module_name), attribute)
        except Exception as error:  # a plugin's own failure: named, not a traceback of tampbench
            raise PluginError(
                f"`{self.name}` (entry point {self.entry_point} of the package {self.plugin}) cannot "
                f"be loaded: {type(error).__name__}: {error}"
            ) from None


class Registry(Generic[T]):
    """Names -> lazily imported factories; a misspelt name gets a "did you mean" suggestion."""

    def __init__(self, kind: str, plugins: str | None = None) -> None:
        """`plugins`: the entry-point group other packages add entries through."""
        self.kind = kind
        self.plugins = plugins
        self._entries: dict[str, Entry] = {}
        self._discovered = plugins is None

    def _discover(self) -> None:
        if self._discovered:
            return
        self._discovered = True
        for point in entry_points(group=self.plugins or ""):
            package = point.dist.name if point.dist is not None else "an unknown package"
            if point.name in self._entries:
                warnings.warn(
                    f"the {self.kind} plugin `{point.name}` of {package} is ignored: tampbench "
                    "already has one of that name",
                    stacklevel=3,
                )
                continue
            self._entries[point.name] = Entry(point.name, point.value, {}, "", package)

    def summary(self, name: str) -> str:
        """The entry's one-line summary; a plugin's is the first line of its factory's `summary`
        or docstring, and names the package."""
        entry = self.entry(name)
        if not entry.plugin:
            return entry.summary
        try:
            target = entry.load()
        except PluginError as error:
            return f"(plugin of {entry.plugin}) {error}"
        text = getattr(target, "summary", None) or (target.__doc__ or "").strip()
        first = str(text).strip().splitlines()[0] if str(text).strip() else ""
        return f"{first} (plugin of {entry.plugin})" if first else f"(plugin of {entry.plugin})"

    def register(self, name: str, entry_point: str, summary: str = "", **kwargs: Any) -> None:
        if name in self._entries:
            raise ValueError(f"{self.kind} `{name}` is already registered")
        self._entries[name] = Entry(name, entry_point, dict(kwargs), summary)

    def entry(self, name: str, *, key: str | None = None, source: str | None = None) -> Entry:
        self._discover()
        try:
            return self._entries[name]
        except KeyError:
            raise UnknownNameError(self.unknown_message(name), key=key, source=source) from None

    def make(self, name: str, **overrides: Any) -> T:
        entry = self.entry(name)
        factory = entry.load()
        return factory(name=name, **{**entry.kwargs, **overrides})  # type: ignore[no-any-return]

    def unknown_message(self, name: str) -> str:
        self._discover()
        close = difflib.get_close_matches(name, list(self._entries), n=3, cutoff=0.5)
        hint = f" (did you mean {', '.join(f'`{c}`' for c in close)}?)" if close else ""
        known = ", ".join(sorted(self._entries))
        return f"unknown {self.kind} `{name}`{hint}; known: {known}"

    def __contains__(self, name: object) -> bool:
        self._discover()
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        self._discover()
        return iter(sorted(self._entries))

    def names(self) -> list[str]:
        self._discover()
        return sorted(self._entries)

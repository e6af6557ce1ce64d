"""A small reader of nested YAML mappings whose every error names the file and the key path."""

from __future__ import annotations

import difflib
import math
import reprlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

import yaml

from tampbench.errors import ConfigError

_MISSING: Any = object()

_TYPE_NAMES = {
    bool: "a boolean",
    int: "an integer",
    float: "a number",
    str: "a string",
    list: "a list",
    dict: "a mapping",
}


MAX_NODES = 100_000  # values in a document once its aliases (`*name`) are expanded


class _UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML's safe loader, refusing a mapping that names one key twice (the last would win) and
    a document that aliases expand beyond `MAX_NODES` values (a few levels of `*name` lists make
    billions: every later use of the value, an error message's included, would expand them)."""

    def compose_document(self) -> Any:
        node = super().compose_document()  # type: ignore[no-untyped-call]
        sizes: dict[int, int] = {}

        def expanded(item: yaml.Node) -> int:
            known = sizes.get(id(item))
            if known is not None:
                return known
            sizes[id(item)] = 1  # a node that contains itself counts once
            children: list[yaml.Node] = []
            if isinstance(item, yaml.SequenceNode):
                children = list(item.value)
            elif isinstance(item, yaml.MappingNode):
                children = [part for pair in item.value for part in pair]
            total = 1 + sum(expanded(child) for child in children)
            sizes[id(item)] = total
            if total > MAX_NODES:
                raise yaml.composer.ComposerError(
                    None,
                    None,
                    f"its aliases (`*name`) expand to more than {MAX_NODES:,} values",
                    item.start_mark,
                )
            return total

        if node is not None:
            expanded(node)
            _refuse_keys_that_are_not_names(node, [], set())
        return node

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        seen: set[Any] = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)  # type: ignore[no-untyped-call]
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"the key `{key}` appears twice", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


STR_TAG = "tag:yaml.org,2002:str"
_KEY_KINDS = {
    "tag:yaml.org,2002:int": "an integer",
    "tag:yaml.org,2002:float": "a number",
    "tag:yaml.org,2002:bool": "a boolean",
    "tag:yaml.org,2002:null": "nothing",
}


class _KeyNotAName(yaml.YAMLError):
    """A mapping key that is not a string: a number, a boolean (`yes`), nothing, a list, a mapping."""

    def __init__(self, path: str, key: yaml.Node) -> None:
        if isinstance(key, yaml.ScalarNode):
            kind = f"{_KEY_KINDS.get(key.tag, 'a value')} (`{key.value[:40]}`)"
        else:
            kind = "a list" if isinstance(key, yaml.SequenceNode) else "a mapping"
        line = key.start_mark.line + 1
        super().__init__(f"a key must be a name, got {kind} at line {line} (quote it if it is meant as one)")
        self.path = path


def _refuse_keys_that_are_not_names(node: yaml.Node, path: list[str], seen: set[int]) -> None:
    """Raise `_KeyNotAName` for the first mapping key below `node` that is not a string, with the
    key path of the mapping that holds it (every key is a name in tampbench's files)."""
    if id(node) in seen:
        return
    seen.add(id(node))
    if isinstance(node, yaml.MappingNode):
        for key, value in node.value:
            if not (isinstance(key, yaml.ScalarNode) and key.tag == STR_TAG):
                raise _KeyNotAName(" -> ".join(path), key)
            _refuse_keys_that_are_not_names(value, [*path, str(key.value)], seen)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            inner = [*path[:-1], f"{path[-1]}[{index}]"] if path else [f"[{index}]"]
            _refuse_keys_that_are_not_names(item, inner, seen)


def load_yaml(path: str | Path) -> Any:
    path = Path(path)
    if not path.is_file():
        raise ConfigError("file not found", source=str(path))
    try:
        with path.open(encoding="utf-8") as handle:
            return yaml.load(handle, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except UnicodeDecodeError as error:
        raise ConfigError(f"not UTF-8 text (byte {error.start})", source=str(path)) from None
    except RecursionError:
        raise ConfigError("nested too deeply to read", source=str(path)) from None
    except _KeyNotAName as error:
        raise ConfigError(str(error), source=str(path), key=error.path or None) from None
    except yaml.YAMLError as error:
        mark = getattr(error, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(error, "problem", None) or str(error)
        raise ConfigError(f"not valid YAML{where}: {problem}", source=str(path)) from None


class Section:
    """One mapping of a YAML document; `take` values out of it, then `finish` to refuse the rest."""

    def __init__(self, data: Any, source: str, path: str = "") -> None:
        if not isinstance(data, dict):
            raise ConfigError(f"expected a mapping, got {_describe(data)}", source=source, key=path or None)
        self.data = data
        self.source = source
        self.path = path
        self._taken: set[str] = set()

    def key_path(self, key: str) -> str:
        return f"{self.path} -> {key}" if self.path else key

    def error(self, key: str, message: str) -> ConfigError:
        return ConfigError(message, source=self.source, key=self.key_path(key))

    def has(self, key: str) -> bool:
        return key in self.data

    def take(
        self,
        key: str,
        kind: type | tuple[type, ...],
        default: Any = _MISSING,
        check: Callable[[Any], str | None] | None = None,
    ) -> Any:
        """The value at `key`, of type `kind`; `check` returns a message when the value is wrong."""
        self._taken.add(key)
        if key not in self.data or self.data[key] is None:
            if default is _MISSING:
                raise self.error(key, f"missing (expected {_expected(kind)}){self._misspelt(key)}")
            return default
        value = self.data[key]
        kinds = kind if isinstance(kind, tuple) else (kind,)
        if float in kinds and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, kinds) or (isinstance(value, bool) and bool not in kinds):
            raise self.error(key, f"expected {_expected(kind)}, got {_describe(value)}")
        if not _finite(value):
            raise self.error(key, f"expected finite numbers, got {_describe(value)}")
        if check is not None:
            problem = check(value)
            if problem:
                raise self.error(key, problem)
        return value

    def _misspelt(self, key: str) -> str:
        close = difflib.get_close_matches(key, [str(k) for k in self.data], n=1, cutoff=0.7)
        return f"; found `{close[0]}`: did you mean `{key}`?" if close else ""

    def section(self, key: str, required: bool = True) -> Section:
        self._taken.add(key)
        if key not in self.data or self.data[key] is None:
            if required:
                raise self.error(key, "missing (expected a mapping)")
            return Section({}, self.source, self.key_path(key))
        return Section(self.data[key], self.source, self.key_path(key))

    def finish(self) -> None:
        unknown = [k for k in self.data if k not in self._taken]
        if unknown:
            key = str(unknown[0])
            close = difflib.get_close_matches(key, [str(k) for k in self._taken], n=1)
            hint = f" (did you mean `{close[0]}`?)" if close else ""
            known = ", ".join(sorted(self._taken))
            raise self.error(key, f"unknown key{hint}; expected one of: {known}")


def _finite(value: Any) -> bool:
    """False for a NaN or an infinity, also inside lists (of lists) of numbers."""
    if isinstance(value, float):
        return math.isfinite(value)
    if isinstance(value, list):
        return all(_finite(v) for v in value)
    return True


def _expected(kind: type | tuple[type, ...]) -> str:
    kinds = kind if isinstance(kind, tuple) else (kind,)
    return " or ".join(_TYPE_NAMES.get(k, k.__name__) for k in kinds)


_SHORT = reprlib.Repr()  # a bounded repr: a huge value is described by its start
_SHORT.maxlist = _SHORT.maxdict = 4
_SHORT.maxlevel = 3


def _describe(value: Any) -> str:
    if value is None:
        return "nothing"
    if isinstance(value, bool):
        return f"a boolean ({value})"
    for kind, name in _TYPE_NAMES.items():
        if isinstance(value, kind):
            text = _SHORT.repr(value)
            return f"{name} ({text[:40]})"
    return type(value).__name__


# value checks ------------------------------------------------------------------------------
def positive(value: float) -> str | None:
    return None if value > 0 else f"must be > 0, got {value}"


def non_negative(value: float) -> str | None:
    return None if value >= 0 else f"must be >= 0, got {value}"


def number_range(value: Any) -> str | None:
    """A number, or a [low, high] pair with low <= high."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return None
    if (
        isinstance(value, list)
        and len(value) == 2
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
        and value[0] <= value[1]
    ):
        return None
    return f"expected a number or a [low, high] pair with low <= high, got {_SHORT.repr(value)}"


def count_or_range(what: str) -> Callable[[Any], str | None]:
    """A count >= 1, or a [min, max] pair of counts with 1 <= min <= max (of `what`, for the message)."""

    def check(value: Any) -> str | None:
        if isinstance(value, int):
            return None if value >= 1 else f"must be >= 1, got {value}"
        if (
            isinstance(value, list)
            and len(value) == 2
            and all(isinstance(v, int) for v in value)
            and 1 <= value[0] <= value[1]
        ):
            return None
        return f"expected a number of {what} or a [min, max] pair, got {_SHORT.repr(value)}"

    return check


def numbers(length: int) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        if (
            isinstance(value, list)
            and len(value) == length
            and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
        ):
            return None
        return f"expected a list of {length} numbers, got {_SHORT.repr(value)}"

    return check


def one_of(*choices: str) -> Callable[[Any], str | None]:
    def check(value: Any) -> str | None:
        if value in choices:
            return None
        close = difflib.get_close_matches(str(value), choices, n=1)
        hint = f" (did you mean `{close[0]}`?)" if close else ""
        return f"unknown value `{value}`{hint}; expected one of: {', '.join(choices)}"

    return check

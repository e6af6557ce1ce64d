"""Bad input by class, generated: every key and every value of valid run configs, sweep files and
problem files replaced in turn by keys and values of other types.

Each mutated file is checked with `tampbench check`, which must either accept it (some
replacements stay valid: a number for a number) or refuse it with exit code 2 and one located line
(the file, and the key or the line), never a traceback. The shipped files are the starting points,
so a key added to a format is covered without writing a case for it.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml
from click.testing import CliRunner

from tampbench.cli.main import cli
from tests.paths import ROOT

PROBLEMS = ["cluttered_table.yaml", "drawer.yaml", "dinner_layout.yaml", "rearrangement.yaml"]


class ListKey(tuple):  # type: ignore[type-arg]
    """A key written as a YAML sequence (`? [a, b]`)."""


class MappingKey(tuple):  # type: ignore[type-arg]
    """A key written as a YAML mapping (`? {a: 1}`)."""


class _Dumper(yaml.SafeDumper):
    pass


_Dumper.add_representer(
    ListKey, lambda d, v: d.represent_sequence("tag:yaml.org,2002:seq", list(v), flow_style=True)
)
_Dumper.add_representer(
    MappingKey, lambda d, v: d.represent_mapping("tag:yaml.org,2002:map", dict(v), flow_style=True)
)

# values of every YAML type, and the numbers that are wrong in every numeric field
VALUES: list[Any] = [None, True, 0, -1, 2.5, "zz", [], [1, "a"], {}, {"k": 1}, math.nan, math.inf, "1e999"]
KEYS: list[Any] = [1, 2.5, True, None, ListKey(("a", "b")), MappingKey((("a", 1),))]


def _paths(node: Any, prefix: tuple[Any, ...] = ()) -> Iterator[tuple[Any, ...]]:
    """Every position in a document: mapping values and list items, outermost first."""
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else ()
    for key, child in items:
        yield (*prefix, key)
        yield from _paths(child, (*prefix, key))


def _parent(document: Any, path: tuple[Any, ...]) -> Any:
    for step in path[:-1]:
        document = document[step]
    return document


def mutations(document: dict[str, Any]) -> Iterator[tuple[str, dict[str, Any]]]:
    """(what was changed, the changed document) for each value and each key in turn."""
    for path in _paths(document):
        where = " -> ".join(map(str, path))
        original = _parent(document, path)[path[-1]]
        for value in VALUES:
            if type(value) is type(original) and value == original:
                continue
            changed = copy.deepcopy(document)
            _parent(changed, path)[path[-1]] = value
            yield f"{where} = {value!r}", changed
        if isinstance(_parent(document, path), dict):
            for key in KEYS:
                changed = copy.deepcopy(document)
                mapping = _parent(changed, path)
                # the same order, one key of another type in place of a name
                replaced = {(key if k == path[-1] else k): v for k, v in mapping.items()}
                mapping.clear()
                mapping.update(replaced)
                yield f"key {where} -> {key!r}", changed


def _load(path: Path) -> dict[str, Any]:
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    assert isinstance(data, dict)
    return data


def _bases(folder: Path) -> list[tuple[str, Path, dict[str, Any], str | None]]:
    """(name, the file to mutate, its document, the run config that names it or None)."""
    bases: list[tuple[str, Path, dict[str, Any], str | None]] = []
    for name in PROBLEMS:
        problem = _load(ROOT / "problems" / name)
        problem.pop("seeds", None)  # keeps `check` quick: one instance per case
        target = folder / f"problem-{name}"
        bases.append((f"problem {name}", target, problem, f"problem: {target}\ninstance_seeds: [0]\n"))
    run = _load(ROOT / "configs" / "quickstart.yaml")
    run["problem"] = str(ROOT / "problems" / "cluttered_table.yaml")
    run["instance_seeds"] = [0]
    bases.append(("run config", folder / "run.yaml", run, None))
    sweep = _load(ROOT / "configs" / "sweep-small.yaml")
    sweep["problems"][0]["file"] = str(ROOT / "problems" / "cluttered_table.yaml")
    sweep["instance_seeds"] = [0]
    bases.append(("sweep file", folder / "sweep.yaml", sweep, None))
    return bases


def _check(path: Path) -> tuple[int, str, BaseException | None]:
    result = CliRunner().invoke(cli, ["check", str(path)])
    exception = None if isinstance(result.exception, SystemExit) else result.exception
    return result.exit_code, result.output, exception


@pytest.mark.slow
def test_every_key_and_value_of_another_type_is_refused_cleanly(tmp_path: Path) -> None:
    cases = tracebacks = refused = 0
    failures: list[str] = []
    for name, target, document, runner in _bases(tmp_path):
        checked = target if runner is None else tmp_path / "names-it.yaml"
        if runner is not None:
            checked.write_text(runner, encoding="utf-8")
        target.write_text(yaml.dump(document, Dumper=_Dumper, sort_keys=False), encoding="utf-8")
        code, output, exception = _check(checked)
        assert code == 0 and exception is None, f"{name}: the unchanged file must be valid: {output}"
        for change, changed in mutations(document):
            cases += 1
            target.write_text(yaml.dump(changed, Dumper=_Dumper, sort_keys=False), encoding="utf-8")
            code, output, exception = _check(checked)
            if exception is not None or "Traceback" in output:
                tracebacks += 1
                failures.append(f"{name}: {change}: {type(exception).__name__}: {exception}")
            elif code == 2:
                refused += 1
                line = output.strip().splitlines()[-1]
                if not (line.startswith("error: ") and str(target) in line):
                    failures.append(f"{name}: {change}: not located in {target.name}: {line}")
            elif code != 0:
                failures.append(f"{name}: {change}: exit code {code}: {output.strip()[-200:]}")
    print(f"generated bad-input cases: {cases}, refused {refused}, accepted {cases - refused - tracebacks}")
    assert not failures, f"{len(failures)} of {cases} cases:\n" + "\n".join(failures[:40])
    assert refused > cases // 2  # most replacements are wrong, and are refused

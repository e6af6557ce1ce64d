"""Problem files (`problems/*.yaml`): which domain, and the domain's own spec keys."""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from tampbench.contract.domain import DomainSpec
from tampbench.contract.names import path_name_problem
from tampbench.contract.reader import Section, load_yaml
from tampbench.contract.registry import DOMAINS, make_domain
from tampbench.errors import ConfigError


@dataclass(frozen=True)
class ProblemFile:
    path: Path
    name: str
    domain: DomainSpec
    spec: Any  # the domain's typed spec
    raw: dict[str, Any]  # the mapping after overrides (what the spec was read from)
    source: str = ""  # the file, and where its overrides came from, as error messages name it


def merge(base: dict[str, Any], overrides: dict[str, Any]) -> dict[str, Any]:
    """Deep-merge `overrides` into a copy of `base` (mappings merge, everything else replaces)."""
    merged = copy.deepcopy(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def name_from_file(section: Section, key: str, path: Path, stem: str | None = None) -> str:
    """The default of a name key: the file's stem, refused with a located error when it is no plain name."""
    name = path.stem if stem is None else stem
    problem = path_name_problem(name)
    if problem:
        raise section.error(key, f"missing, and the file's name cannot stand in for it: {problem}")
    return name


def load_problem(
    path: Path, overrides: dict[str, Any] | None = None, override_source: str | None = None
) -> ProblemFile:
    data = load_yaml(path)
    source = str(path)
    if not isinstance(data, dict):
        Section(data, source)  # raises the located "expected a mapping" error
    if overrides:
        data = merge(data, overrides)
        source = f"{path} (with overrides from {override_source})" if override_source else source
    section = Section(data, source)
    domain_name = section.take("domain", str)
    if domain_name not in DOMAINS:
        raise section.error("domain", DOMAINS.unknown_message(domain_name))
    domain = make_domain(domain_name)
    name = section.take("name", str, None, path_name_problem) or name_from_file(
        section, "name", path, path.stem.replace("_", "-")
    )
    try:
        spec = domain.read_spec(section, name)
    except ConfigError as error:  # a domain's check of the whole spec names no file of its own
        if error.source:
            raise
        raise ConfigError(error.detail, source=source, key=error.key) from None
    return ProblemFile(path=path, name=name, domain=domain, spec=spec, raw=data, source=source)

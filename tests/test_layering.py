"""The package's layering: no domain package imports another, nothing outside `domains/` imports a
domain (only the registry, which loads them by name), and what domains share lives in
`tampbench.manipulation` and `tampbench.interface`."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "tampbench"
DOMAINS = PACKAGE / "domains"


def imported_modules(path: Path) -> set[str]:
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
            names |= {f"{node.module}.{alias.name}" for alias in node.names}
        elif isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
    return names


def domain_packages() -> list[str]:
    return sorted(p.name for p in DOMAINS.iterdir() if (p / "__init__.py").is_file())


def test_there_are_domain_packages_to_check() -> None:
    assert {"cluttered_table", "drawer", "dinner_layout"} <= set(domain_packages())


def test_no_domain_package_imports_another() -> None:
    offences = []
    for package in domain_packages():
        others = [p for p in domain_packages() if p != package]
        for path in sorted((DOMAINS / package).rglob("*.py")):
            for module in imported_modules(path):
                if any(module.startswith(f"tampbench.domains.{other}") for other in others):
                    offences.append(f"{path.relative_to(PACKAGE)} imports {module}")
    assert not offences, "\n".join(offences)


def test_nothing_outside_the_domains_imports_a_domain() -> None:
    offences = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if DOMAINS in path.parents:
            continue
        for module in imported_modules(path):
            if any(module.startswith(f"tampbench.domains.{p}") for p in domain_packages()):
                offences.append(f"{path.relative_to(PACKAGE)} imports {module}")
    assert not offences, "\n".join(offences)


def test_shared_layers_import_no_domain() -> None:
    for layer in ("manipulation", "interface", "world", "motion", "taskplan"):
        for path in sorted((PACKAGE / layer).rglob("*.py")):
            assert not any(m.startswith("tampbench.domains") for m in imported_modules(path)), path

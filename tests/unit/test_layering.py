"""The package's layering: floors from the shared base up to the command line, each package
importing only its own floor's package and the floors beneath it (`FLOORS`); no domain package
imports another, nothing outside `domains/` imports a domain (the contract's registry loads them by
name), and what domains share lives in `tampbench.manipulation` and `tampbench.interface`."""

from __future__ import annotations

import ast
from pathlib import Path

from tests.paths import ROOT

PACKAGE = ROOT / "tampbench"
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


# bottom to top; a package may import its own modules and those of the floors below, never one of
# its own floor's other packages or of a floor above
FLOORS: tuple[frozenset[str], ...] = (
    frozenset({"tampbench", "errors", "features", "outcomes"}),  # what everything shares
    frozenset({"registry"}),  # named, lazily loaded entries
    frozenset({"taskplan", "motion", "world"}),  # the planners and the geometry
    frozenset({"interface", "contract"}),  # the paper's algorithm; what a domain declares
    frozenset({"manipulation", "approaches"}),  # what domains share; alternatives to the algorithm
    frozenset({"domains"}),  # loaded by name only
    frozenset({"config"}),  # what to run
    frozenset({"results"}),  # where results are kept
    frozenset({"execution"}),  # the experiment spine
    frozenset({"view"}),  # one run seen (tampbench view)
    frozenset({"report", "export", "importers"}),  # reading results; writing problems read elsewhere
    frozenset({"cli"}),  # parse, call the library, print
    frozenset({"__main__"}),
)


def package_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "tampbench"


def floor_of(package: str) -> int:
    for number, floor in enumerate(FLOORS):
        if package in floor:
            return number
    raise AssertionError(f"tampbench.{package} is on no floor of FLOORS: add it")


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


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def import_graph() -> dict[str, set[str]]:
    """Module -> the tampbench modules it imports, at any depth of its code (lazy imports too)."""
    paths = {module_name(p): p for p in PACKAGE.rglob("*.py")}
    graph: dict[str, set[str]] = {}
    for name, path in paths.items():
        graph[name] = {m for m in imported_modules(path) if m in paths and m != name}
    return graph


def test_no_import_cycles() -> None:
    graph = import_graph()
    cycles: list[str] = []
    state: dict[str, int] = {}  # 1: on the current path, 2: done

    def visit(node: str, path: list[str]) -> None:
        state[node] = 1
        for nxt in sorted(graph[node]):
            if state.get(nxt) == 1:
                cycles.append(" -> ".join([*path[path.index(nxt) :], nxt]))
            elif nxt not in state:
                visit(nxt, [*path, nxt])
        state[node] = 2

    for start in sorted(graph):
        if start not in state:
            visit(start, [start])
    assert not cycles, "\n".join(cycles)


def test_domains_use_the_shared_refiner_through_its_public_methods() -> None:
    """A domain's refiner is the shared pick-and-place refiner built with keyword arguments, or
    holds one as `shared`: it neither subclasses it nor calls its private methods."""
    offences = []
    for path in sorted(DOMAINS.rglob("*.py")):
        where = path.relative_to(PACKAGE)
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.ClassDef) and any(
                isinstance(b, ast.Name) and b.id == "PickPlaceRefiner" for b in node.bases
            ):
                offences.append(f"{where}:{node.lineno} subclasses PickPlaceRefiner")
            if not (isinstance(node, ast.Attribute) and node.attr.startswith("_")):
                continue
            owner = node.value
            if isinstance(owner, ast.Call) and isinstance(owner.func, ast.Name) and owner.func.id == "super":
                offences.append(f"{where}:{node.lineno} super().{node.attr}")
            if isinstance(owner, ast.Attribute) and owner.attr == "shared":
                offences.append(f"{where}:{node.lineno} shared.{node.attr}")
    assert not offences, "\n".join(offences)


def test_every_import_goes_down_the_floors() -> None:
    offences = []
    for module, imported in sorted(import_graph().items()):
        package = package_of(module)
        for other in sorted(imported):
            target = package_of(other)
            if target == package:
                continue
            if floor_of(target) >= floor_of(package):
                offences.append(
                    f"{module} (floor {floor_of(package)}) imports {other} (floor {floor_of(target)})"
                )
    assert not offences, "\n".join(offences)


def test_the_floors_name_every_package() -> None:
    packages = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").is_file()}
    modules = {p.stem for p in PACKAGE.glob("*.py") if p.stem != "__init__"}
    for name in packages | modules:
        floor_of(name)


MAX_LINES = 500


def test_modules_are_small_or_say_why() -> None:
    """No module over MAX_LINES lines unless the first lines of its docstring say why it is one."""
    too_long = []
    for path in sorted(PACKAGE.rglob("*.py")):
        text = path.read_text(encoding="utf-8")
        if text.count("\n") > MAX_LINES and "longer than" not in text[:600]:
            too_long.append(f"{path.relative_to(ROOT)}: {text.count(chr(10))} lines")
    assert not too_long, too_long

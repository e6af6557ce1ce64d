"""The domains tampbench knows, by versioned id."""

from __future__ import annotations

from functools import lru_cache

from tampbench.contract.columns import ResultColumn
from tampbench.contract.domain import DomainSpec
from tampbench.registry import Registry

DOMAINS: Registry[DomainSpec] = Registry("domain", plugins="tampbench.domains")
DOMAINS.register(
    "drawer-v0",
    "tampbench.domains.drawer.domain:DOMAIN",
    "get an object out of a drawer that another object may block",
)
DOMAINS.register(
    "dinner-layout-v0",
    "tampbench.domains.dinner_layout.domain:DOMAIN",
    "lay cups and bowls out on a table in another room (tray, stacking, hand costs, handoff)",
)
DOMAINS.register(
    "cluttered-table-v0",
    "tampbench.domains.cluttered_table.domain:DOMAIN",
    "pick a target from a table crowded with cylinders (side grasps only)",
)
DOMAINS.register(
    "rearrangement-v0",
    "tampbench.domains.rearrangement.domain:DOMAIN",
    "objects to their goals past others that must leave theirs and come back (non-monotonic)",
)

DOMAINS.register(
    "tabletop-v0",
    "tampbench.domains.tabletop.domain:DOMAIN",
    "a scene as a problem file: boxes on tables, regions, obstacles (the field's published problems)",
)


def make_domain(name: str, *, source: str | None = None, key: str | None = None) -> DomainSpec:
    """The declaration of the domain registered as `name` (an unknown name: a located error)."""
    domain: DomainSpec = DOMAINS.entry(name, source=source, key=key).load()
    if domain.name != name:
        raise ValueError(f"the domain registered as `{name}` declares itself `{domain.name}`")
    return domain


@lru_cache(maxsize=1)
def result_columns() -> tuple[ResultColumn, ...]:
    """Every registered domain's result columns, by domain id; the row of any run has them all."""
    columns: dict[str, ResultColumn] = {}
    for name in DOMAINS:
        for column in make_domain(name).result_columns:
            if columns.setdefault(column.name, column) != column:
                raise ValueError(f"result column `{column.name}` is declared twice, differently")
    return tuple(columns.values())

"""Small builders shared by the tests."""

from __future__ import annotations

from typing import Any

from tampbench.contract.reader import Section
from tampbench.domains.cluttered_table.spec import ClutteredTableSpec, read_spec


def spec_from(data: dict[str, Any], name: str = "test-table") -> ClutteredTableSpec:
    data = {"table": {}, **data}
    data.setdefault("objects", {})
    return read_spec(Section(data, "test.yaml"), name)

from __future__ import annotations

from pathlib import Path

import pytest

from tests.paths import DATA, ROOT


@pytest.fixture
def data_dir() -> Path:
    return DATA


@pytest.fixture
def root_dir() -> Path:
    return ROOT

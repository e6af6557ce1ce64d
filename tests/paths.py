"""Where the tests' files are, for every room of the suite."""

from __future__ import annotations

from pathlib import Path

TESTS = Path(__file__).resolve().parent
ROOT = TESTS.parent  # the repository
DATA = TESTS / "data"
GOLDEN = TESTS / "golden"

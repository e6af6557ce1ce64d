"""tampbench: a benchmark harness for combined task and motion planning."""

from __future__ import annotations

__version__ = "0.1.0"

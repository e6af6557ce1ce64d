"""Names that become paths or PDDL symbols: one safe pattern each, checked where they are read.

Every name that ends up in a file path (experiment, sweep, problem, run id) must match
`PATH_NAME`: a letter or digit first, then letters, digits, `.`, `_` or `-`, at most 100 characters.
So `.`, `..`, `a/b`, absolute paths, spaces and control characters are refused before anything is
written. Object names also go into PDDL files, where Fast Downward lowercases every symbol, so they
must match the stricter `PDDL_NAME`: a lowercase letter first, then lowercase letters, digits, `_`
or `-`, at most 40 characters.
"""

from __future__ import annotations

import re

PATH_NAME = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}")
PDDL_NAME = re.compile(r"[a-z][a-z0-9_-]{0,39}")


def _shown(value: str) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _mismatch(value: str, pattern: re.Pattern[str], expected: str) -> str | None:
    if isinstance(value, str) and pattern.fullmatch(value):
        return None
    return f"must be {expected}, got {_shown(value)}"


def path_name_problem(value: str) -> str | None:
    """None when `value` is a safe name for a file or folder, else what is wrong with it."""
    return _mismatch(
        value,
        PATH_NAME,
        "a plain name (a letter or digit, then letters, digits, `.`, `_` or `-`; at most 100 characters)",
    )


def pddl_name_problem(value: str) -> str | None:
    """None when `value` is a safe PDDL object name, else what is wrong with it."""
    return _mismatch(
        value,
        PDDL_NAME,
        "a PDDL name (a lowercase letter, then lowercase letters, digits, `_` or `-`; at most 40 characters)",
    )

"""What every command shares: tampbench's errors as one line and exit code 2, the exit code 3
of runs that crashed, and how much to say (`-q`, `-v`)."""

from __future__ import annotations

import sys
from collections.abc import Callable
from functools import wraps
from typing import Any, TypeVar

import click

F = TypeVar("F", bound=Callable[..., Any])
USAGE_ERROR = 2


def reports_errors(command: F) -> F:
    """Turn tampbench's own errors into a one-line message and exit code 2, or the error's own
    `exit_code` (3 for runs left without a result), traceback only with --debug."""

    @wraps(command)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        from tampbench.errors import TampbenchError

        debug = click.get_current_context().find_root().params.get("debug", False)
        try:
            return command(*args, **kwargs)
        except TampbenchError as error:
            if debug:
                raise
            click.echo(f"error: {error}", err=True)
            sys.exit(getattr(error, "exit_code", USAGE_ERROR))

    return wrapper  # type: ignore[return-value]


def exit_for_failures(records: list) -> None:  # type: ignore[type-arg]
    """Exit with code 3 (after saying so) when any run crashed or ended unexplained (the outcomes a
    resumed experiment runs again)."""
    from tampbench.results.store import RETRIED

    bad = [r for r in records if r.outcome in RETRIED]
    if bad:
        click.echo(
            f"{len(bad)} of {len(records)} runs ended `crash` or `unexplained` (exit code 3)", err=True
        )
        sys.exit(3)


def say(message: str, level: int = 1) -> None:
    """Print `message` when the verbosity (0 with -q, 1 by default, 2 with -v) is `level` or more."""
    context = click.get_current_context(silent=True)
    settings = context.find_root().obj if context is not None else None
    verbosity = settings.get("verbosity", 1) if isinstance(settings, dict) else 1
    if verbosity >= level:
        click.echo(message)


def silence() -> None:
    """Nothing more from `say`, at any level (a command printing one JSON document)."""
    context = click.get_current_context(silent=True)
    if context is not None:
        root = context.find_root()
        root.obj = {**(root.obj or {}), "verbosity": -1}


def finish_experiment(result: Any, as_json: bool, resume: str) -> None:
    """The end of `run` and `sweep`: every planned run's row as one JSON document with --json; exit 3
    (with the one line that names them) when runs are left without a result, or when some run
    crashed or ended unexplained."""
    import json

    from tampbench.errors import RunsIncompleteError

    if as_json:
        click.echo(json.dumps([record.to_dict() for record in result.records], indent=2))
    if result.missing:
        raise RunsIncompleteError(result.missing_message(resume))
    exit_for_failures(result.records)

"""Exceptions that tampbench reports to users as clear messages (never tracebacks)."""

from __future__ import annotations


class TampbenchError(Exception):
    """Base class of every error that is shown to the user as a message."""


class ConfigError(TampbenchError):
    """A configuration or problem file is invalid: says which file, which key, what was expected."""

    def __init__(self, message: str, *, source: str | None = None, key: str | None = None) -> None:
        self.source = source
        self.key = key
        self.detail = message
        where = ""
        if source:
            where = f"{source}: "
        if key:
            where += f"{key}: "
        super().__init__(f"{where}{message}")


class UnknownNameError(ConfigError):
    """A registry lookup of a name that is not registered."""


class UnsupportedError(ConfigError):
    """A (domain, planner) pair whose PDDL features do not fit."""


class InstanceGenerationError(TampbenchError):
    """An instance cannot be generated from a problem spec (for example: too many objects)."""


class PlannerNotAvailableError(TampbenchError):
    """A planner's binary or Python package cannot be found."""


class RunsIncompleteError(TampbenchError):
    """Some planned runs have no result (a lost worker or scheduler, a full disk): exit code 3; the
    results written so far stand, and running the same command again resumes."""

    exit_code = 3


class ResultsUnwritableError(TampbenchError):
    """The results folder takes no more writes (a full disk, a quota, a read-only filesystem)."""

    def __init__(self, message: str, *, exit_code: int) -> None:
        super().__init__(message)
        self.exit_code = exit_code


class PluginError(TampbenchError):
    """A plugin (an entry point of another package) that cannot be loaded."""

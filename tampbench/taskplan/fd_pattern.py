"""Fast Downward with a pattern database over the variables of named predicates.

    python -m tampbench.taskplan.fd_pattern DRIVER PREDICATES TEMPLATE PLAIN DOMAIN PROBLEM PLAN MEMORY

A pattern for Fast Downward's `pdb(manual_pattern([...]))` names variables of the translated task,
which only exist after translation; a domain knows its predicates. This runs the driver's
translator, picks every variable with an atom of one of the comma-separated PREDICATES, puts their
indices into the TEMPLATE search string at `{pattern}`, and runs the driver's search on the
translated task (the PLAIN search string where no variable matched). Its exit code is the
driver's, so the caller reads it as Fast Downward's.
"""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

PATTERN_KEY = "pattern_predicates"  # where a problem names them: `Problem.extra[PATTERN_KEY]`
_ATOM = re.compile(r"^(?:Negated)?Atom ([^(]+)\(")


def pattern_variables(sas: str, predicates: frozenset[str]) -> list[int]:
    """The indices of the translated task's variables with an atom of one of `predicates`."""
    found = []
    for index, block in enumerate(sas.split("begin_variable\n")[1:]):
        values = block.split("end_variable")[0].splitlines()
        if any((m := _ATOM.match(v)) and m.group(1) in predicates for v in values):
            found.append(index)
    return found


def search_string(template: str, plain: str, variables: list[int]) -> str:
    """`template` with the pattern in it, or `plain` where no variable matched."""
    if not variables:
        return plain
    return template.replace("{pattern}", ", ".join(map(str, variables)))


def main(argv: list[str]) -> int:
    driver, predicates, template, plain, domain, problem, plan, memory = argv
    translated = subprocess.run([sys.executable, driver, "--translate", domain, problem], check=False)
    if translated.returncode != 0:
        return translated.returncode
    sas = Path("output.sas").read_text(encoding="utf-8")
    variables = pattern_variables(sas, frozenset(p for p in predicates.split(",") if p))
    search = search_string(template, plain, variables)
    print(f"pattern over {predicates}: variables {variables}", flush=True)
    command = [sys.executable, driver, "--plan-file", plan, "--search-memory-limit", memory]
    return subprocess.run([*command, "output.sas", "--search", search], check=False).returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

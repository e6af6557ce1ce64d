"""Fast Downward with a pattern over named predicates (`fd_pattern`): the variables it picks from a
translated task, and the search string it runs."""

from __future__ import annotations

from tampbench.taskplan.fd_pattern import pattern_variables, search_string

SAS = """begin_version
3
end_version
begin_variable
var0
-1
2
Atom robot-in(dining)
Atom robot-in(kitchen)
end_variable
begin_variable
var1
-1
2
Atom placed(a)
NegatedAtom placed(a)
end_variable
begin_variable
var2
-1
3
Atom tray-load(l0)
Atom tray-load(l1)
<none of those>
end_variable
begin_variable
var3
-1
2
Atom empty(left)
NegatedAtom empty(left)
end_variable
"""


def test_the_variables_with_an_atom_of_a_named_predicate() -> None:
    assert pattern_variables(SAS, frozenset({"robot-in", "tray-load", "empty"})) == [0, 2, 3]
    assert pattern_variables(SAS, frozenset({"placed"})) == [1]
    assert pattern_variables(SAS, frozenset({"robot"})) == []  # whole names only


def test_the_pattern_goes_into_the_search_string() -> None:
    template = "astar(pdb(pattern=manual_pattern([{pattern}])))"
    assert (
        search_string(template, "astar(ipdb())", [0, 2, 3]) == "astar(pdb(pattern=manual_pattern([0, 2, 3])))"
    )
    assert search_string(template, "astar(ipdb())", []) == "astar(ipdb())"

"""Survey: what the published pybullet-planning JSON corpus asks of a tabletop domain (issue #25).

    python benchmarks/corpus_survey.py [--corpus ../shared/corpora/pybullet-planning-json]

Reads every problem file (JSON only: nothing is converted or run) and prints one row per family
(the file name without its trailing size): files, movable objects (min-max), their shapes, how
many are too wide for a side grasp of this project's gripper (every horizontal width of the
object's footprint at least the opening less 1 cm), tables and whether they are turned, regions,
and the kinds of goal. Then the totals, and which files a first importer would have to refuse, with
the reason, under the rules written in `refusal`.
"""

from __future__ import annotations

import json
import math
import re
import sys
from collections import Counter
from pathlib import Path
from typing import Any

from common import ROOT, benchmark_parser

GRIPPER_OPENING = 0.08  # metres (tampbench.manipulation.table.GRIPPER_OPENING)
GRASPABLE = GRIPPER_OPENING - 0.01
GOAL_KINDS = ("goal_holding", "goal_poses", "goal_regions", "goal_stackings", "goal_cleaned", "goal_cooked")


def family(name: str) -> str:
    return re.sub(r"(_\d+)+$", "", name)


def shapes(body: dict[str, Any]) -> list[dict[str, Any]]:
    return [shape for link in body["links"] for shape in link]


def footprint_width(body: dict[str, Any]) -> float:
    """The narrowest horizontal width of a one-shape body (a box's smaller side, a cylinder's
    diameter); inf for anything else."""
    (shape,) = shapes(body) if len(shapes(body)) == 1 else (None,)
    if shape is None:
        return math.inf
    if shape["type"] == "box":
        return 2 * min(shape["extents"][0], shape["extents"][1])
    if shape["type"] == "cylinder":
        return 2 * shape["radius"]
    return math.inf


def yaw(quat: dict[str, float]) -> float:
    w, x, y, z = quat["w"], quat["x"], quat["y"], quat["z"]
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def goal_kinds(task: dict[str, Any]) -> list[str]:
    kinds = [k.removeprefix("goal_") for k in GOAL_KINDS if task.get(k) not in (None, [], {}, False)]
    if task.get("goal_config") not in (None, [], {}):
        kinds.append("config")
    return kinds


def goal_objects(task: dict[str, Any]) -> set[str]:
    """The movables a goal names (an object of a class, `goal_holding: [green]`, names none)."""
    named: set[str] = set()
    for key in ("goal_poses", "goal_regions", "goal_stackings"):
        named |= set(task.get(key) or {})
    for key in ("goal_cleaned", "goal_cooked"):
        named |= set(task.get(key) or [])
    holding = task.get("goal_holding")
    if isinstance(holding, str):
        named.add(holding)
    return named & set(task["object_names"])


def refusal(data: dict[str, Any], limit: float = GRASPABLE) -> str | None:
    """Why a first importer (side grasps of boxes and cylinders narrower than `limit`, goals on
    regions, poses, holding, cleaned / cooked, the base's configuration; no pushing) would refuse
    the file, or None. A movable too wide to hold that no goal names stays where it is (a fixed
    obstacle, an approximation the importer would record)."""
    task = data["task"]
    bodies = {b["name"]: b for b in data["bodies"]}
    if task.get("floor_object_names"):
        return "objects on the floor to push aside (NAMO): not a pick-and-place problem"
    if not goal_kinds(task):
        return "no goal"
    for name in sorted(goal_objects(task)):
        body = bodies.get(name)
        if body is None:
            return f"movable `{name}` is not among the bodies"
        kinds = {s["type"] for s in shapes(body)}
        if not kinds <= {"box", "cylinder"} or len(shapes(body)) != 1:
            return f"movable `{name}` is not one box or cylinder ({', '.join(sorted(kinds))})"
        width = footprint_width(body)
        if width >= limit:
            return f"`{name}`, which the goal names, is {width * 100:.1f} cm wide (at most {limit * 100:.1f})"
    return None


def main() -> int:
    parser = benchmark_parser(__doc__, "a few seconds")
    parser.add_argument(
        "--corpus", type=Path, default=ROOT.parent / "shared" / "corpora" / "pybullet-planning-json"
    )
    args = parser.parse_args()
    files = sorted(args.corpus.glob("*.json"))
    if not files:
        print(f"no JSON files in {args.corpus}", file=sys.stderr)
        return 2
    rows: dict[str, dict[str, Any]] = {}
    refused: dict[str, str] = {}
    refused_at_opening: set[str] = set()
    goals: Counter[str] = Counter()
    for path in files:
        data = json.loads(path.read_text(encoding="utf-8"))
        task = data["task"]
        bodies = {b["name"]: b for b in data["bodies"]}
        movables = [bodies[n] for n in task["object_names"] if n in bodies]
        row = rows.setdefault(
            family(path.stem),
            {
                "files": 0,
                "objects": [],
                "shapes": Counter(),
                "wide": 0,
                "tables": set(),
                "turned": 0,
                "regions": set(),
                "goals": Counter(),
            },
        )
        row["files"] += 1
        row["objects"].append(len(movables))
        for body in movables:
            row["shapes"].update(s["type"] for s in shapes(body))
            row["wide"] += footprint_width(body) >= GRASPABLE
        row["tables"].add(len(task["table_names"]))
        turned = [n for n in task["table_names"] if n in bodies and abs(yaw(bodies[n]["quat"])) > 1e-3]
        row["turned"] += bool(turned)
        row["regions"].add(len(task["regions"]))
        kinds = goal_kinds(task)
        row["goals"].update(kinds)
        goals.update(kinds)
        if (reason := refusal(data)) is not None:
            refused[path.stem] = reason
        if refusal(data, GRIPPER_OPENING) is not None:
            refused_at_opening.add(path.stem)
    print(
        f"{'family':<28} {'files':>5} {'objects':>8} {'shapes':<18} {'wide':>4} {'tables':>6} "
        f"{'turned':>6} {'regions':>7} goals"
    )
    for name, row in sorted(rows.items()):
        objects = f"{min(row['objects'])}-{max(row['objects'])}"
        kinds = ",".join(f"{k}:{v}" for k, v in sorted(row["shapes"].items()))
        tables = "/".join(str(t) for t in sorted(row["tables"]))
        regions = "/".join(str(r) for r in sorted(row["regions"]))
        goal_text = ", ".join(f"{k} {v}" for k, v in sorted(row["goals"].items()))
        print(
            f"{name:<28} {row['files']:>5} {objects:>8} {kinds:<18} {row['wide']:>4} {tables:>6} "
            f"{row['turned']:>6} {regions:>7} {goal_text}"
        )
    print(
        f"\n{len(files)} files, {len(rows)} families; goal kinds over all files: "
        + ", ".join(f"{k} {v}" for k, v in goals.most_common())
    )
    print(
        f"holding objects narrower than the opening itself ({GRIPPER_OPENING * 100:.0f} cm), it would "
        f"convert {len(files) - len(refused_at_opening)}; with this project's rule (less 1 cm, as "
        "the cluttered table's), it would"
    )
    print(f"convert {len(files) - len(refused)} and refuse {len(refused)}:")
    for reason, count in Counter(re.sub(r"`[^`]*`", "`...`", r) for r in refused.values()).most_common():
        print(f"  {count:>3}  {reason}")
    for name, reason in sorted(refused.items()):
        print(f"      {name}: {reason}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

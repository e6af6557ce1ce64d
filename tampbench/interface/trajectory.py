"""Trajectories: a refined plan is a list of segments, each moving the base or one arm."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

Vector = tuple[float, ...]

BASE = "base"
BOTH = "both"  # both arms at once (carrying the tray): 14 joint values, left then right


@dataclass(frozen=True)
class Segment:
    """One motion: `part` is "base", "left", "right" or "both"; the path starts where the last one ended.

    `attach` names an object the gripper of `part` takes at the segment's end; `detach` one it lets go.
    """

    action_index: int
    action: str
    label: str
    part: str
    path: tuple[Vector, ...]
    attach: str | None = None
    detach: str | None = None

    def to_dict(self) -> dict[str, Any]:
        data = asdict(self)
        data["path"] = [list(v) for v in self.path]
        return data

    @staticmethod
    def from_dict(data: dict[str, Any]) -> Segment:
        return Segment(
            action_index=int(data["action_index"]),
            action=str(data["action"]),
            label=str(data["label"]),
            part=str(data["part"]),
            path=tuple(tuple(float(x) for x in v) for v in data["path"]),
            attach=data.get("attach"),
            detach=data.get("detach"),
        )


def path_length(segments: list[Segment]) -> float:
    """Sum over segments of the path length in its own space (metres+radians for the base)."""
    total = 0.0
    for segment in segments:
        for a, b in zip(segment.path, segment.path[1:], strict=False):
            total += sum((x - y) ** 2 for x, y in zip(a, b, strict=False)) ** 0.5
    return total

"""The manipulation domains' geometric state: the robot, the objects, what is held, and the
bindings of pose references (the interface layer's `GeoState` protocol)."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field, replace
from typing import Any

from tampbench.interface.refinement import FAILED_PREFIX
from tampbench.world.collision import Attachment
from tampbench.world.robot import RobotConf
from tampbench.world.transforms import Pose


@dataclass(frozen=True)
class ManipulationState:
    """The geometric state between two actions of a robot with two arms (its configuration, the
    objects' poses, what each hand holds), and the values bound to pose references so far: the
    interface layer's `GeoState` of the manipulation domains."""

    conf: RobotConf
    object_poses: Mapping[str, Pose]
    held: tuple[Attachment, ...] = ()
    bindings: Mapping[str, Any] = field(default_factory=dict)

    def bind(self, values: Mapping[str, Any]) -> ManipulationState:
        return replace(self, bindings={**self.bindings, **values})

    def remember_failed(self, values: Mapping[str, Any]) -> ManipulationState:
        """Keep the instantiation whose failure the learned facts describe (Alg. 2 yields it with
        the facts), so that pose generators can offer it again once those facts are dealt with."""
        return self.bind({f"{FAILED_PREFIX}{k}": v for k, v in values.items()})

    def failed(self, reference: str) -> Any:
        """The value of `reference` in the failed instantiation remembered here, or None."""
        return self.bindings.get(f"{FAILED_PREFIX}{reference}")

    def geometry_key(self) -> tuple[Any, ...]:
        return (self.conf, tuple(sorted(self.object_poses.items())), self.held)

    def holding(self, arm: str) -> Attachment | None:
        for attachment in self.held:
            if attachment.arm == arm:
                return attachment
        return None

    def held_object(self, obj: str | None) -> Attachment | None:
        """The attachment by which `obj` is held, or None."""
        return next((h for h in self.held if h.obj == obj), None)

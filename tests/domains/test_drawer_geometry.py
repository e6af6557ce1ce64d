"""The drawer domain's cabinet: a real prismatic drawer that pushes into what stands in front."""

from __future__ import annotations

import pytest

from tampbench.domains.drawer.cabinet import Cabinet, CabinetSpec
from tampbench.world.transforms import IDENTITY_QUAT
from tampbench.world.world import World


def test_pulling_the_drawer_moves_the_handle_and_hits_an_object_in_front() -> None:
    with World() as world:
        spec = CabinetSpec(front_x=1.0, center_y=0.0, base_z=0.55)
        world.add_box("counter", (0.3, 0.5, 0.02), ((0.9, 0.0, 0.53), IDENTITY_QUAT), movable=False)
        cabinet = Cabinet(world, spec)
        outer_x = spec.front_x - 0.25
        can = world.add_cylinder(
            "outer", 0.03, 0.15, ((outer_x, 0.0, 0.55 + 0.077), IDENTITY_QUAT), movable=True
        )
        cabinet.set_pull(0.0)
        assert not cabinet.drawer_contacts(can)
        closed = cabinet.handle()
        cabinet.set_pull(0.15)
        assert cabinet.handle()[0] == pytest.approx(closed[0] - 0.15)
        assert not cabinet.drawer_contacts(can)  # the handle stops short of the object
        cabinet.set_pull(0.30)
        assert cabinet.drawer_contacts(can)  # opened further, the drawer runs into it
        with pytest.raises(ValueError, match="outside"):
            cabinet.set_pull(1.0)

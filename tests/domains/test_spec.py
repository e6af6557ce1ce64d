from __future__ import annotations

from dataclasses import replace

import pytest

from tampbench.domains.cluttered_table.spec import check_instance, generate, instance_from_dict
from tampbench.errors import ConfigError
from tests.helpers import spec_from


def test_same_seed_gives_equal_instances_and_other_seeds_differ() -> None:
    """After Gymnasium's check_reset_seed_determinism: generate twice from one seed, compare."""
    spec = spec_from({"objects": {"count": [5, 12]}})
    first, again = generate(spec, 7), generate(spec, 7)
    assert first == again
    assert first.to_dict() == again.to_dict()
    assert generate(spec, 8) != first


def test_instances_respect_spacing_and_stay_on_the_table() -> None:
    spec = spec_from({"objects": {"count": 25, "min_spacing": 0.09}})
    instance = generate(spec, 3)
    assert len(instance.objects) == 25
    for i, a in enumerate(instance.objects):
        assert abs(a.x - 1.05) <= 0.4 and abs(a.y) <= 0.6
        for b in instance.objects[i + 1 :]:
            assert ((a.x - b.x) ** 2 + (a.y - b.y) ** 2) ** 0.5 >= 0.09


def test_instance_round_trips_through_json() -> None:
    instance = generate(spec_from({"objects": {"count": 6}}), 1)
    assert instance_from_dict(instance.to_dict()) == instance


def test_fixed_objects_are_used_as_given() -> None:
    spec = spec_from({"objects": {"fixed": [{"name": "cup", "x": 0.9, "y": 0.1}]}, "target": "cup"})
    instance = generate(spec, 0)
    assert [o.name for o in instance.objects] == ["cup"] and instance.target == "cup"


def test_too_many_objects_is_a_located_error() -> None:
    with pytest.raises(ConfigError, match="objects -> count: 500 objects .* cannot fit"):
        spec_from({"objects": {"count": 500}})


def test_overlapping_or_off_table_fixed_objects_are_refused_with_their_key() -> None:
    overlapping = [{"name": "a", "x": 0.9, "y": 0.0}, {"name": "b", "x": 0.91, "y": 0.0}]
    with pytest.raises(ConfigError, match=r"objects -> fixed\[1\]: objects `a` and `b` overlap"):
        spec_from({"objects": {"fixed": overlapping}})
    with pytest.raises(ConfigError, match=r"objects -> fixed\[0\]: object `a` .* is not on the table"):
        spec_from({"objects": {"fixed": [{"name": "a", "x": 3.0, "y": 0.0}]}})


def test_an_instance_with_overlapping_objects_is_refused() -> None:
    spec = spec_from({"objects": {"count": 2}})
    instance = generate(spec, 0)
    a, b = instance.objects
    crowded = replace(instance, objects=(a, replace(b, x=a.x + 0.01, y=a.y)))
    with pytest.raises(ConfigError, match="overlap"):
        check_instance(crowded)


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ({"objects": {"radius": 0.05}}, "thinner than the gripper"),
        ({"objects": {"count": 0}}, "must be >= 1"),
        ({"objects": {"count": "many"}}, "expected an integer or a list"),
        ({"objects": {"colour": "red"}}, "objects -> colour: unknown key"),
        ({"target": "middle"}, "unknown value `middle`"),
        ({"table": {"size": [1.0]}}, "expected a list of 2 numbers"),
        ({"grasps": "top"}, "expected one of: side"),
        (
            {"objects": {"fixed": [{"x": 1.0, "y": 0.0, "radius": 0.045}]}, "target": "b1"},
            "objects -> fixed\\[0\\] -> radius: objects must be thinner than the gripper",
        ),
        ({"robot_start": [1.05, 0.0, 0.0]}, "robot_start: .* the base would stand in the table"),
        ({"robot_start": [1.3, -0.8, 0.0]}, "robot_start: .* the base would stand in the table"),
    ],
)
def test_bad_spec_values_name_the_key(data: dict, message: str) -> None:  # type: ignore[type-arg]
    with pytest.raises(ConfigError, match=message):
        spec_from(data)


def test_the_deepest_target_is_farthest_from_every_edge_not_nearest_the_centre() -> None:
    objects = [
        {"name": "b1", "x": 1.0, "y": 0.25, "radius": 0.02, "height": 0.1},  # 0.30 m from the nearest edge
        {"name": "b2", "x": 1.05, "y": 0.0, "radius": 0.02, "height": 0.1},  # nearest the centre, 0.25 m
        {"name": "b3", "x": 0.8, "y": -0.4, "radius": 0.02, "height": 0.1},
    ]
    table = {"center": [1.0, 0.0], "size": [0.6, 1.2]}
    chosen = {
        rule: generate(spec_from({"table": table, "objects": {"fixed": objects}, "target": rule}), 0).target
        for rule in ("center", "deepest", "farthest")
    }
    assert chosen == {"center": "b2", "deepest": "b1", "farthest": "b2"}


@pytest.mark.parametrize(
    ("torso", "table_height", "mount"),
    [
        ("auto", 0.64, 0.72),
        ("auto", 0.80, 0.88),
        ("auto", 1.20, 1.03),
        ("auto", 0.40, 0.72),
        (0.9, 0.64, 0.9),
    ],
)
def test_the_torso_lift_sets_the_arm_mounts(torso: object, table_height: float, mount: float) -> None:
    spec = spec_from({"table": {"height": table_height}, "torso": torso})
    instance = generate(spec, 0)
    assert instance.torso_height == pytest.approx(mount)
    assert instance_from_dict(instance.to_dict()) == instance


def test_without_a_torso_the_spec_keeps_its_form_and_the_torso_follows_the_table() -> None:
    spec = spec_from({"table": {"height": 0.8}})
    assert "torso" not in spec.to_dict()  # the run ids of specs made before the torso lift
    assert generate(spec, 0).torso_height == pytest.approx(0.88)
    old = {k: v for k, v in generate(spec, 0).to_dict().items() if k != "torso_height"}
    assert instance_from_dict(old).torso_height is None  # an instance made before: the fixed mount


@pytest.mark.parametrize("torso", [0.5, 1.2, "high"])
def test_a_torso_out_of_the_lifts_travel_is_refused(torso: object) -> None:
    with pytest.raises(
        ConfigError, match="torso: expected `auto` or a height of the arm mounts between 0.72"
    ):
        spec_from({"torso": torso})


def test_a_start_far_from_the_table_is_accepted_and_widens_where_the_base_may_go() -> None:
    from tampbench.manipulation.scene_toolkit import table_bounds

    spec = spec_from({"robot_start": [4.0, 0.0, 0.0]})
    lower, upper = table_bounds(spec.table, spec.robot_start)
    assert upper[0] == pytest.approx(4.5) and lower[0] == pytest.approx(1.05 - 0.4 - 1.6)
    assert table_bounds(spec.table, (0.15, 0.0, 0.0)) == table_bounds(spec.table)  # inside the band

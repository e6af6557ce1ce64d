"""The viewer draws what the collision checks use: every shape `scene_geometry` gives, placed by
`node_poses`, lies on its pybullet link (sampled mesh vertices within 6 mm of it, box and cylinder
corners inside pybullet's bounding box of the link), for the robot in a bent configuration too."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pybullet as p
import pytest

from tampbench.config.problem import load_problem
from tampbench.view.scene_geometry import node_poses, read_obj, scene_geometry
from tampbench.world.robot import RobotConf
from tests.paths import DATA


def rotate(quaternion: list[float], points: np.ndarray) -> np.ndarray:
    x, y, z, w = quaternion
    matrix = np.array(p.getMatrixFromQuaternion([x, y, z, w])).reshape(3, 3)
    return points @ matrix.T


def corners(shape: dict) -> np.ndarray:  # type: ignore[type-arg]
    if shape["kind"] == "box":
        half = np.array(shape["size"]) / 2
        return np.array(
            [[a * half[0], b * half[1], c * half[2]] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)]
        )
    r, h = shape.get("radius", 0.0), shape.get("height", 2 * shape.get("radius", 0.0)) / 2
    angles = np.linspace(0, 2 * np.pi, 16, endpoint=False)
    return np.array([[r * np.cos(t), r * np.sin(t), z] for t in angles for z in (-h, h)])


@pytest.fixture(scope="module")
def scene():  # type: ignore[no-untyped-def]
    problem = load_problem(DATA / "blocked_table.yaml")
    instance = problem.domain.generate(problem.spec, 0)
    built = problem.domain.build_scene(instance)
    bent = (0.3, -0.6, 0.4, -2.0, 0.5, 1.8, -0.7)
    built.robot.set_conf(RobotConf.tucked(tuple(instance.robot_start)).with_arm("left", bent))
    yield built
    built.close()


def test_every_shape_lies_on_its_link(scene) -> None:  # type: ignore[no-untyped-def]
    client = scene.world.client
    names = {info.body_id: name for name, info in scene.world.bodies.items()}
    geometry = scene_geometry(client, names)
    assert {n["body"] for n in geometry.nodes} >= {"robot", "b1", "b5"}
    assert len(geometry.meshes) >= 8  # the Panda's collision meshes, each kept once
    probe = p.createMultiBody(
        0, p.createCollisionShape(p.GEOM_SPHERE, radius=0.001, physicsClientId=client), physicsClientId=client
    )
    poses = node_poses(client, geometry.ids)
    checked = 0
    for (body, link), node, pose in zip(geometry.ids, geometry.nodes, poses, strict=True):
        low, high = (np.array(v) for v in p.getAABB(body, link, physicsClientId=client))
        for shape in node["shapes"]:
            frame = shape["frame"]
            local = (
                np.array(geometry.meshes[shape["mesh"]]["vertices"]).reshape(-1, 3)[::9]
                if shape["kind"] == "mesh"
                else corners(shape)
            )
            world = rotate(pose[3:], rotate(frame[3:], local) + frame[:3]) + pose[:3]
            assert (world >= low - 0.002).all() and (world <= high + 0.002).all(), node["name"]
            if shape["kind"] != "mesh":
                continue
            for point in world:
                p.resetBasePositionAndOrientation(probe, point.tolist(), [0, 0, 0, 1], physicsClientId=client)
                found = p.getClosestPoints(probe, body, 0.05, linkIndexB=link, physicsClientId=client)
                assert found and min(f[8] for f in found) < 0.006, node["name"]
                checked += 1
    assert checked > 300


def test_an_obj_file_becomes_triangles(tmp_path: Path) -> None:
    obj = tmp_path / "quad.obj"
    obj.write_text(
        "# a square\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1 4//1\nf -4 -3 -2\n"
    )
    mesh = read_obj(obj, (2.0, 1.0, 1.0))
    assert mesh is not None
    assert mesh["vertices"][:6] == [0.0, 0.0, 0.0, 2.0, 0.0, 0.0]
    assert mesh["faces"] == [0, 1, 2, 0, 2, 3, 0, 1, 2]
    assert read_obj(tmp_path / "missing.obj") is None

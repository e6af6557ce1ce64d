"""What a viewer draws of a pybullet scene: every link's collision shapes (the geometry the checks
use), its colour, and where each link is now.

A node is one link of one body (`"<body>/<link>"`, link -1 the base). Shapes are given in the
frame pybullet reports link poses in (the link's centre of mass), so a node's pose places all of
its shapes; `tests/unit/test_view_geometry.py` checks the result against pybullet's own bounding
boxes."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pybullet as p

NodeId = tuple[int, int]  # (pybullet body id, link index; -1 the base)
GREY = (0.6, 0.6, 0.6, 1.0)


@dataclass
class SceneGeometry:
    """The nodes of a scene, their shapes, and the meshes those shapes name (by key)."""

    nodes: list[dict[str, Any]] = field(default_factory=list)
    meshes: dict[str, dict[str, list[float] | list[int]]] = field(default_factory=dict)
    ids: list[NodeId] = field(default_factory=list)


def scene_geometry(client: int, names: dict[int, str]) -> SceneGeometry:
    """Every body of the pybullet `client` with a collision shape; `names` names bodies (others are
    `body<id>`)."""
    geometry = SceneGeometry()
    for body in sorted(
        p.getBodyUniqueId(i, physicsClientId=client) for i in range(p.getNumBodies(physicsClientId=client))
    ):
        body_name = names.get(body, f"body{body}")
        colours = _link_colours(client, body)
        joints = p.getNumJoints(body, physicsClientId=client)
        for link in range(-1, joints):
            shapes = [
                _shape(data, geometry.meshes)
                for data in p.getCollisionShapeData(body, link, physicsClientId=client)
            ]
            shapes = [s for s in shapes if s is not None]
            if not shapes:
                continue
            link_name = (
                "base" if link < 0 else p.getJointInfo(body, link, physicsClientId=client)[12].decode()
            )
            geometry.ids.append((body, link))
            geometry.nodes.append(
                {
                    "name": f"{body_name}/{link_name}",
                    "body": body_name,
                    "colour": list(colours.get(link, GREY)),
                    "shapes": shapes,
                }
            )
    return geometry


def node_poses(client: int, nodes: Iterable[NodeId]) -> list[list[float]]:
    """Each node's pose now, `[x, y, z, qx, qy, qz, qw]`, in the frame its shapes are given in."""
    order = list(nodes)
    links_of: dict[int, list[int]] = {}
    for body, link in order:
        links_of.setdefault(body, []).append(link)
    found: dict[NodeId, list[float]] = {}
    for body, links in links_of.items():
        if -1 in links:
            position, quaternion = p.getBasePositionAndOrientation(body, physicsClientId=client)
            found[(body, -1)] = [*position, *quaternion]
        arm_links = [link for link in links if link >= 0]
        if arm_links:
            states = p.getLinkStates(body, arm_links, computeForwardKinematics=1, physicsClientId=client)
            for link, state in zip(arm_links, states, strict=True):
                found[(body, link)] = [*state[0], *state[1]]
    return [found[node] for node in order]


def _link_colours(client: int, body: int) -> dict[int, tuple[float, ...]]:
    colours: dict[int, tuple[float, ...]] = {}
    for data in p.getVisualShapeData(body, physicsClientId=client):
        colours.setdefault(data[1], tuple(float(c) for c in data[7]))
    return colours


def _shape(data: Any, meshes: dict[str, Any]) -> dict[str, Any] | None:
    """One collision shape as the viewer draws it; None for kinds it does not draw (planes)."""
    kind, dimensions, filename = data[2], data[3], data[4]
    frame = [*data[5], *data[6]]
    if kind == p.GEOM_BOX:
        return {"kind": "box", "size": [float(d) for d in dimensions], "frame": frame}
    if kind in (p.GEOM_CYLINDER, p.GEOM_CAPSULE):
        height, radius = float(dimensions[0]), float(dimensions[1])
        return {"kind": "cylinder", "radius": radius, "height": height, "frame": frame}
    if kind == p.GEOM_SPHERE:
        return {"kind": "sphere", "radius": float(dimensions[0]), "frame": frame}
    if kind == p.GEOM_MESH:
        name = filename.decode() if isinstance(filename, bytes) else str(filename)
        scale = tuple(float(d) for d in dimensions)
        key = f"{Path(name).parent.name}/{Path(name).name}@{scale[0]:g},{scale[1]:g},{scale[2]:g}"
        if key not in meshes:
            mesh = read_obj(Path(name), scale)
            if mesh is None:
                return None
            meshes[key] = mesh
        return {"kind": "mesh", "mesh": key, "frame": frame}
    return None


def read_obj(path: Path, scale: tuple[float, ...] = (1.0, 1.0, 1.0)) -> dict[str, list[Any]] | None:
    """The vertices (scaled, flat) and triangles (flat indices) of a Wavefront OBJ file; None when it
    cannot be read."""
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError:
        return None
    vertices: list[float] = []
    faces: list[int] = []
    for line in text.splitlines():
        if line.startswith("v "):
            x, y, z = (float(v) for v in line.split()[1:4])
            vertices += [round(x * scale[0], 5), round(y * scale[1], 5), round(z * scale[2], 5)]
        elif line.startswith("f "):
            corners = [int(c.split("/")[0]) for c in line.split()[1:]]
            count = len(vertices) // 3
            corners = [c - 1 if c > 0 else count + c for c in corners]
            for i in range(1, len(corners) - 1):  # a fan of triangles
                faces += [corners[0], corners[i], corners[i + 1]]
    return {"vertices": vertices, "faces": faces} if faces else None

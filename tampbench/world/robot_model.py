"""The robot's URDF, generated from pybullet_data's Franka Panda: a holonomic base with two arms.

The base is driven by three joints (x, y, yaw) from a fixed world link, so one multibody holds the whole
robot and one `resetJointStatesMultiDof` call sets its configuration. Each arm is a copy of
`franka_panda/panda.urdf` with its link and joint names prefixed (`left_`, `right_`).
"""

from __future__ import annotations

import copy
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import pybullet_data

ARMS = ("left", "right")


@dataclass(frozen=True)
class BaseGeometry:
    """Sizes of the base footprint and the torso that carries the arms (metres)."""

    length: float = 0.50
    width: float = 0.56
    height: float = 0.30
    torso_depth: float = 0.30
    torso_height: float = 0.72  # top of the torso = height of the arm mounts
    arm_lateral_offset: float = 0.20
    arm_forward_offset: float = -0.05


def _box_link(
    name: str, size: tuple[float, float, float], xyz: tuple[float, float, float], rgba: str
) -> ET.Element:
    link = ET.Element("link", name=name)
    inertial = ET.SubElement(link, "inertial")
    ET.SubElement(inertial, "mass", value="10.0")
    ET.SubElement(inertial, "inertia", ixx="1", ixy="0", ixz="0", iyy="1", iyz="0", izz="1")
    for tag in ("visual", "collision"):
        element = ET.SubElement(link, tag)
        ET.SubElement(element, "origin", xyz=" ".join(map(str, xyz)), rpy="0 0 0")
        geometry = ET.SubElement(element, "geometry")
        ET.SubElement(geometry, "box", size=" ".join(map(str, size)))
        if tag == "visual":
            material = ET.SubElement(element, "material", name=f"{name}_color")
            ET.SubElement(material, "color", rgba=rgba)
    return link


def _empty_link(name: str) -> ET.Element:
    link = ET.Element("link", name=name)
    inertial = ET.SubElement(link, "inertial")
    ET.SubElement(inertial, "mass", value="0.1")
    ET.SubElement(inertial, "inertia", ixx="0.01", ixy="0", ixz="0", iyy="0.01", iyz="0", izz="0.01")
    return link


def _joint(
    name: str,
    kind: str,
    parent: str,
    child: str,
    *,
    xyz: str = "0 0 0",
    axis: str | None = None,
    limits: tuple[float, float] | None = None,
) -> ET.Element:
    joint = ET.Element("joint", name=name, type=kind)
    ET.SubElement(joint, "parent", link=parent)
    ET.SubElement(joint, "child", link=child)
    ET.SubElement(joint, "origin", xyz=xyz, rpy="0 0 0")
    if axis:
        ET.SubElement(joint, "axis", xyz=axis)
    if limits:
        ET.SubElement(joint, "limit", lower=str(limits[0]), upper=str(limits[1]), effort="1000", velocity="1")
    return joint


def _prefixed_panda(prefix: str, panda_dir: str) -> list[ET.Element]:
    tree = ET.parse(os.path.join(panda_dir, "panda.urdf"))
    elements: list[ET.Element] = []
    for element in tree.getroot():
        if element.tag not in ("link", "joint"):
            continue
        element = copy.deepcopy(element)
        element.set("name", prefix + element.get("name", ""))
        for tag in ("parent", "child"):
            for ref in element.iter(tag):
                ref.set("link", prefix + ref.get("link", ""))
        for mesh in element.iter("mesh"):
            filename = mesh.get("filename", "").replace("package://", "")
            mesh.set("filename", os.path.join(panda_dir, filename))
        elements.append(element)
    return elements


def robot_urdf(geometry: BaseGeometry | None = None) -> str:
    """The URDF text of the two-armed mobile robot."""
    geometry = geometry or BaseGeometry()
    panda_dir = os.path.join(pybullet_data.getDataPath(), "franka_panda")
    robot = ET.Element("robot", name="tampbench_mobile_bimanual")
    robot.append(_empty_link("world"))
    robot.append(_empty_link("base_x"))
    robot.append(_empty_link("base_y"))
    g = geometry
    base = _box_link("base", (g.length, g.width, g.height), (0.0, 0.0, g.height / 2), "0.3 0.3 0.35 1")
    torso_z = g.height + (g.torso_height - g.height) / 2
    torso_x = -g.length / 2 + g.torso_depth / 2
    torso = _box_link(
        "torso",
        (g.torso_depth, g.width, g.torso_height - g.height),
        (0.0, 0.0, 0.0),
        "0.5 0.5 0.55 1",
    )
    robot.append(base)
    robot.append(torso)
    robot.append(_joint("base_x_joint", "prismatic", "world", "base_x", axis="1 0 0", limits=(-50.0, 50.0)))
    robot.append(_joint("base_y_joint", "prismatic", "base_x", "base_y", axis="0 1 0", limits=(-50.0, 50.0)))
    robot.append(_joint("base_yaw_joint", "continuous", "base_y", "base", axis="0 0 1"))
    robot.append(_joint("torso_joint", "fixed", "base", "torso", xyz=f"{torso_x} 0 {torso_z}"))
    for arm, side in zip(ARMS, (1.0, -1.0), strict=False):
        prefix = f"{arm}_"
        for element in _prefixed_panda(prefix, panda_dir):
            robot.append(element)
        mount = f"{g.arm_forward_offset} {side * g.arm_lateral_offset} {g.torso_height}"
        robot.append(_joint(f"{arm}_mount_joint", "fixed", "base", f"{prefix}panda_link0", xyz=mount))
    ET.indent(robot)
    return ET.tostring(robot, encoding="unicode")

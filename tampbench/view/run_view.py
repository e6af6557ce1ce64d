"""What `tampbench view` shows of one run folder, as one JSON-ready document.

The scene is rebuilt from `request.json` (domain and instance) and the validated trajectory
(`trajectory.json`) is replayed in it, as `tampbench render` does; every replayed state gives the
poses of the links that move. The trace (`trace.json`) and the result (`result.json`) are read as
they are; a failure the run recorded with its `geometry` gets the robot's links and the objects'
poses at that moment. A folder without a trajectory (an unsolved run, or one from before the
trajectory was kept) shows its start state; without a trace, no iterations. docs/run-folder.md."""

from __future__ import annotations

import base64
import math
from pathlib import Path
from typing import Any

import numpy as np

from tampbench.errors import TampbenchError
from tampbench.view.run_folder import read_json, read_request, read_segments
from tampbench.view.scene_geometry import SceneGeometry, node_poses, scene_geometry

FORMAT = 1
STEP = 0.05  # rad or m between replayed states, as `tampbench render` replays them
# at most this many frames are kept (more make the page heavier, not clearer): every k-th state and
# the last state of every segment
MAX_FRAMES = 900
RESULT_KEYS = (
    "run_id",
    "problem",
    "domain",
    "instance_seed",
    "planner_seed",
    "task_planner",
    "motion_planner",
    "approach",
    "n_objects",
    "outcome",
    "solved",
    "reason",
    "wall_time_s",
    "state_updates",
    "resets",
    "plan_length",
)


def view_data(run_folder: Path) -> dict[str, Any]:
    """Everything the viewer page needs of `run_folder`."""
    domain, instance = read_request(run_folder)
    segments = read_segments(run_folder)
    result = read_json(run_folder / "result.json", {}) or {}
    trace = read_json(run_folder / "trace.json", {}) or {}
    scene = domain.build_scene(instance)
    try:
        client = scene.world.client
        names = {info.body_id: name for name, info in scene.world.bodies.items()}
        geometry = scene_geometry(client, names)
        states, frame_segments = _replayed(domain, scene, instance, segments, geometry, run_folder)
        failures = _failures(scene, trace, geometry)
        camera = _camera(scene)
        robot_name = names.get(scene.robot.body, "robot")
        movable = sorted(name for name, info in scene.world.bodies.items() if info.movable)
    finally:
        scene.close()
    poses = np.asarray(states, dtype=np.float32)  # frames x nodes x 7
    moving = [i for i in range(poses.shape[1]) if np.ptp(poses[:, i, :], axis=0).max() > 1e-6]
    plan = _plan(run_folder, trace)
    return {
        "format": FORMAT,
        "run": {key: result[key] for key in RESULT_KEYS if key in result}
        or {"run_id": run_folder.name, "outcome": "no result"},
        "nodes": geometry.nodes,
        "meshes": geometry.meshes,
        "robot": robot_name,
        "movable": movable,
        "start": [[round(float(v), 5) for v in pose] for pose in poses[0]],
        "moving": moving,
        "frames": _b64(poses[:, moving, :]) if moving else "",
        "frame_count": int(poses.shape[0]),
        "frame_segment": frame_segments,
        "segments": [
            {"action_index": s.action_index, "action": s.action, "label": s.label} for s in segments
        ],
        "plan": plan,
        "iterations": trace.get("iterations", []),
        "learned_facts": trace.get("learned_facts", []),
        "failures": failures,
        "camera": camera,
    }


def _replayed(
    domain: Any, scene: Any, instance: Any, segments: list[Any], geometry: SceneGeometry, run_folder: Path
) -> tuple[list[list[list[float]]], list[int]]:
    """The poses of every node along the trajectory (the start alone without one), and the segment
    each kept frame belongs to (-1: the start)."""
    from tampbench.manipulation.replay import ReplayError, replay
    from tampbench.world.robot import RobotConf

    if not segments:
        scene.robot.set_conf(RobotConf.tucked(tuple(instance.robot_start)))
        return [node_poses(scene.world.client, geometry.ids)], [-1]
    states: list[list[list[float]]] = []
    owners: list[int] = []
    try:
        for state in replay(scene, instance, segments, STEP, **domain.replay_hooks(scene)):
            scene.checker.colliding(state.conf)  # places the robot and the held objects
            states.append(node_poses(scene.world.client, geometry.ids))
            owners.append(state.segment)
    except ReplayError as error:
        raise TampbenchError(f"{run_folder}: cannot replay the trajectory: {error}") from None
    every = max(1, math.ceil(len(states) / MAX_FRAMES))
    keep = [
        i
        for i in range(len(states))
        if i % every == 0 or i == len(states) - 1 or owners[i] != owners[min(i + 1, len(states) - 1)]
    ]
    return [states[i] for i in keep], [owners[i] for i in keep]


def _failures(scene: Any, trace: dict[str, Any], geometry: SceneGeometry) -> list[dict[str, Any]]:
    """Each recorded failure's scene: the robot at the pose that failed, the objects where they stood."""
    from tampbench.world.collision import Attachment
    from tampbench.world.robot import RobotConf

    found: list[dict[str, Any]] = []
    for i, iteration in enumerate(trace.get("iterations", [])):
        for j, update in enumerate(iteration.get("updates", [])):
            where = update.get("geometry")
            if not isinstance(where, dict) or "robot" not in where:
                continue
            values = [float(v) for v in where["robot"]]
            conf = RobotConf.from_list(values)
            poses = {name: (tuple(v[:3]), tuple(v[3:7])) for name, v in where.get("objects", {}).items()}
            held = [
                Attachment(h["arm"], h["object"], (tuple(h["in_tool"][:3]), tuple(h["in_tool"][3:7])))
                for h in where.get("held", [])
            ]
            scene.checker.set_attachments(held)
            scene.checker.set_scene(poses)
            scene.checker.colliding(conf)
            found.append(
                {
                    "iteration": i,
                    "update": j,
                    "pose": where.get("pose", ""),
                    "poses": [
                        [round(v, 5) for v in pose] for pose in node_poses(scene.world.client, geometry.ids)
                    ],
                }
            )
    scene.checker.set_attachments([])
    return found


def _plan(run_folder: Path, trace: dict[str, Any]) -> list[str]:
    """The plan the trajectory refines (plan.txt), else the last plan the run tried."""
    plan_file = run_folder / "plan.txt"
    if plan_file.is_file():
        return [line.strip() for line in plan_file.read_text(encoding="utf-8").splitlines() if line.strip()]
    iterations = trace.get("iterations", [])
    return list(iterations[-1].get("plan", [])) if iterations else []


def _camera(scene: Any) -> dict[str, list[float]]:
    """Where the viewer's camera starts: as `tampbench render` looks (the scene's yaw, 45 degrees down)."""
    import pybullet as p

    target, distance = scene.camera(None)
    view = p.computeViewMatrixFromYawPitchRoll(
        target, distance, scene.camera_yaw, -45.0, 0.0, 2, physicsClientId=scene.world.client
    )
    matrix = np.asarray(view, dtype=float).reshape(4, 4).T  # pybullet's matrices are column-major
    rotation, translation = matrix[:3, :3], matrix[:3, 3]
    eye = -rotation.T @ translation
    return {"target": [float(v) for v in target], "eye": [round(float(v), 4) for v in eye]}


def _b64(values: np.ndarray) -> str:
    return base64.b64encode(np.ascontiguousarray(values, dtype="<f4").tobytes()).decode("ascii")

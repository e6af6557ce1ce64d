"""Pictures with pybullet's headless renderer: an instance, a solution's key frames, a GIF."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pybullet as p

from tampbench.errors import TampbenchError


def snapshot(
    scene: Any,
    width: int = 640,
    height: int = 480,
    yaw: float | None = None,
    pitch: float = -45.0,
    distance: float | None = None,
) -> np.ndarray:
    """An RGB image (H, W, 3) of the scene as it is now, looking at the table (from the scene's
    `camera_yaw` unless `yaw` is given)."""
    target, distance = scene.camera(distance)
    yaw = scene.camera_yaw if yaw is None else yaw
    view = p.computeViewMatrixFromYawPitchRoll(
        target, distance, yaw, pitch, 0.0, 2, physicsClientId=scene.world.client
    )
    projection = p.computeProjectionMatrixFOV(
        50.0, width / height, 0.05, 20.0, physicsClientId=scene.world.client
    )
    _, _, rgba, _, _ = p.getCameraImage(
        width, height, view, projection, renderer=p.ER_TINY_RENDERER, physicsClientId=scene.world.client
    )
    return np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))[:, :, :3]


def save_png(image: np.ndarray, path: Path) -> Path:
    from PIL import Image

    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(path)
    return path


def render_instance(domain: Any, instance: Any, path: Path, **view: Any) -> Path:
    scene = domain.build_scene(instance)
    try:
        scene.robot.set_conf(_start_conf(instance))
        return save_png(snapshot(scene, **view), path)
    finally:
        scene.close()


def render_run(
    run_folder: Path, out: Path, gif: bool = True, frame_step: float = 0.05, max_frames: int = 90
) -> list[Path]:
    """Key frames (the start, then the end of every action) of a run, and a GIF of the whole of it."""
    from tampbench.manipulation.replay import ReplayError, replay
    from tampbench.view.run_folder import read_request, read_segments

    domain, instance = read_request(run_folder)
    if not (run_folder / "trajectory.json").is_file():
        raise TampbenchError(f"{run_folder}: the run has no trajectory (it was not refined)")
    segments = read_segments(run_folder)
    scene = domain.build_scene(instance)
    written: list[Path] = []
    frames: list[Any] = []
    try:
        total = _state_count(segments, frame_step)
        every = max(1, math.ceil(total / max_frames))
        last_action, last_state = -1, None
        hooks = domain.replay_hooks(scene)
        for number, state in enumerate(replay(scene, instance, segments, frame_step, **hooks)):
            action = segments[state.segment].action_index if state.segment >= 0 else -1
            if action != last_action and last_state is not None:
                written.append(save_png(snapshot(scene, 480, 360), out / f"frame-{len(written):02d}.png"))
            last_action, last_state = action, state
            scene.checker.colliding(state.conf)  # places the robot and the held objects
            if gif and number % every == 0:
                frames.append(snapshot(scene, 320, 240))
        written.append(save_png(snapshot(scene, 480, 360), out / f"frame-{len(written):02d}.png"))
    except ReplayError as error:
        raise TampbenchError(f"{run_folder}: cannot replay the trajectory: {error}") from None
    finally:
        scene.close()
    if gif and frames:
        from PIL import Image

        images = [Image.fromarray(f) for f in frames]
        path = out / "solution.gif"
        images[0].save(path, save_all=True, append_images=images[1:], duration=100, loop=0)
        written.append(path)
    return written


def _state_count(segments: Any, step: float) -> int:
    """How many states `replay` yields at `step` (without replaying: a replay moves the scene)."""
    from tampbench.interface.trajectory import BASE
    from tampbench.motion.query import SpaceKind, interpolate

    count = 1
    for segment in segments:
        kind = SpaceKind.SE2 if segment.part == BASE else SpaceKind.JOINTS
        edges = zip(segment.path, segment.path[1:], strict=False)
        count += sum(len(interpolate(kind, a, b, step)) - 1 for a, b in edges)
    return count


def _start_conf(instance: Any) -> Any:
    from tampbench.world.robot import RobotConf

    return RobotConf.tucked(tuple(instance.robot_start))

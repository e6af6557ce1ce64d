"""Geometry: the pybullet world, the two-armed mobile robot, collision checking, IK and grasps."""

"""tabletop-v0: a problem file that is a scene (surfaces, regions, obstacles, boxes and cylinders),
as `tampbench import pybullet-planning` writes the field's published problems."""

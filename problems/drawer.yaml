# The object in a drawer of Srivastava et al. (2014), section V.A: get the object out of a closed
# drawer; another object on the counter may stand where the drawer opens. Distances in metres.
domain: drawer-v0
name: drawer
counter: {center: [1.05, 0.0], size: [0.8, 1.3], height: 0.55}
cabinet:
  front_x: 1.05            # the cabinet stands on the counter's far half, open towards the robot
  width: 0.5
  depth: 0.42
  height: 0.22
  travel: 0.36             # how far the drawer can be pulled
inner:                     # the object in the drawer
  radius: 0.022
  height: 0.12
  depth: [0.05, 0.24]      # from the drawer front inner face to the object axis
  lateral: [-0.08, 0.08]
outer:                     # the object that may stand in the way
  radius: 0.03
  height: 0.15
  distance: [0.08, 0.36]   # from the cabinet's front to the object's axis
  lateral: [-0.5, 0.5]     # the drawer spans +-0.25: sometimes in its way, sometimes not
robot_start: [0.1, -0.6, 0.0]
arms: [right]              # one arm: the outer object must be put down, not just held
goal: held                 # or {region: {center: [x, y], size: [w, h]}}: put it down there
seeds: [0, 1, 2, 3, 4]

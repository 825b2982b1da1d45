# Pick-and-place for an ABB IRB 120 from its URDF (examples/robots/irb120.urdf; positions in m, rpy in rad, tool
# pointing down). Its wrist is spherical (detected from the axes), so every pose is solved analytically.
name: irb120_pick_and_place
robot: robots/irb120.urdf
waypoints:
  start: [-0.6, 0.3, 0.2, 0, 1.0, -0.6]
  cartesian:
    - {xyz: [0.32, -0.22, 0.4], rpy: [pi, 0, 0]}   # above the pick
    - {xyz: [0.32, -0.22, 0.31], rpy: [pi, 0, 0]}   # pick
    - {xyz: [0.25, 0.31, 0.42],  rpy: [pi, 0, 0]}   # above the place
    - {xyz: [0.25, 0.31, 0.33],  rpy: [pi, 0, 0]}   # place
limits:
  from_robot: true       # ranges and velocities of the URDF
  acceleration: [6, 6, 6, 8, 8, 10]   # rad/s²
  jerk: 60               # rad/s³
method: smooth
seed: 1

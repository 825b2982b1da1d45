# Pick-and-place for a Universal Robots UR5e from its URDF (examples/robots/ur5e.urdf; positions in m, rpy in
# rad, tool pointing down). The UR5e has no spherical wrist, so each pose is solved by the multi-start numeric IK
# and the in-range solution closest to the previous waypoint's (the first: closest to `start`) is used.
# Velocities come from the URDF; URDF gives no acceleration, so the task does.
name: ur5e_pick_and_place
robot: robots/ur5e.urdf
waypoints:
  start: [0, -1.9, 1.9, -1.57, -1.57, 0]
  cartesian:
    - {xyz: [-0.3, -0.35, 0.45], rpy: [pi, 0, pi/2]}   # above the pick
    - {xyz: [-0.3, -0.35, 0.33], rpy: [pi, 0, pi/2]}   # pick
    - {xyz: [0.25, -0.45, 0.45],  rpy: [pi, 0, pi/2]}   # above the place
    - {xyz: [0.25, -0.45, 0.33],  rpy: [pi, 0, pi/2]}   # place
limits:
  from_robot: true       # ranges and velocities of the URDF
  acceleration: 2.5      # rad/s², every joint
  jerk: 25               # rad/s³
method: smooth
seed: 1

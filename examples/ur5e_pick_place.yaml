# A UR5e pick-and-place as a robot programmer writes it (docs/file-formats.md, "Motion programs"): straight down to
# the casting and straight up again with the gripper vertical (LIN moves), an exact stop and a 0.3-s dwell while the
# gripper closes and opens, and 20-mm fly-by zones at the via points above the conveyor and the bins, which need not be
# passed exactly. Positions in m, rpy in rad (tool pointing down); TCP limits in m/s, m/s², m/s³.
name: ur5e_pick_place
robot: robots/ur5e.urdf
waypoints:
  start: [0, -1.9, 1.9, -1.57, -1.57, 0]
  cartesian:
    - {xyz: [-0.3, -0.35, 0.45], rpy: [pi, 0, pi/2]}                          # 0 above the pick
    - {xyz: [-0.3, -0.35, 0.33], rpy: [pi, 0, pi/2], move: lin, dwell: 0.3}   # 1 pick: down, grip
    - {xyz: [-0.3, -0.35, 0.45], rpy: [pi, 0, pi/2], move: lin}               # 2 up, at rest
    - {xyz: [-0.1, -0.42, 0.52], rpy: [pi, 0, pi/2], zone: 0.02}              # 3 via above the conveyor
    - {xyz: [0.1, -0.47, 0.52],  rpy: [pi, 0, pi/2], zone: 0.02}              # 4 via above the bins
    - {xyz: [0.25, -0.45, 0.45], rpy: [pi, 0, pi/2]}                          # 5 above the place, at rest
    - {xyz: [0.25, -0.45, 0.33], rpy: [pi, 0, pi/2], move: lin, dwell: 0.3}   # 6 place: down, release
    - {xyz: [0.25, -0.45, 0.45], rpy: [pi, 0, pi/2], move: lin}               # 7 up
tcp_limits: {velocity: 0.25, acceleration: 1.2, jerk: 12}
limits:
  from_robot: true       # ranges and velocities of the URDF
  acceleration: 2.5      # rad/s², every joint
  jerk: 25               # rad/s³
method: smooth
seed: 1

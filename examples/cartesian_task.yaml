# A task given in Cartesian space: the end-effector poses of the paper's waypoints A–D (from FK,
# rounded). Each pose is solved by analytic IK; the in-range solution closest to the previous
# waypoint's (the first: closest to `start`) is used, and reported in summary.json.
name: cartesian_task
robot: paper_robot.yaml
waypoints:
  start: [-1.57, -0.79, 0.17, 0.35, 0.52, 0.70]
  cartesian:
    - {xyz: [0.003492, -0.105637, 0.276461], rpy: [-1.4215, -0.5805, -3.0505]}
    - {xyz: [-0.030276, 0.030556, 0.328264], rpy: [0.1248, -0.3287, 1.9809]}
    - {xyz: [0.04131, 0.026003, 0.354773],   rpy: [0.0393, -0.7775, -2.7559]}
    - {xyz: [0.025496, 0.162855, 0.341324], rpy: [-1.0253, -0.7962, -0.4425]}
limits:
  velocity: 1.5
  acceleration: 2.0
optimizers: [gkso]
seed: 3
mode: synchronized

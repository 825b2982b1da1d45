# The UR5e pick-and-place of ur5e_task.yaml in the foundry cell (examples/cells/foundry.yaml), without a start
# configuration: each pose takes the inverse-kinematics solution that keeps 10 mm clear of the cell and of the arm
# itself (the elbow-down branches put the elbow into the floor), then the one nearest the previous waypoint's.
# Every result's clearance is certified over the whole motion (summary.json: results[].clearance).
name: ur5e_cell_pick_and_place
robot: robots/ur5e.urdf
cell: cells/foundry.yaml
clearance: 0.01          # m, between every checked pair
waypoints:
  cartesian:
    - {xyz: [-0.3, -0.35, 0.45], rpy: [pi, 0, pi/2]}   # above the pick
    - {xyz: [-0.3, -0.35, 0.33], rpy: [pi, 0, pi/2]}   # pick
    - {xyz: [0.25, -0.45, 0.45],  rpy: [pi, 0, pi/2]}   # above the place
    - {xyz: [0.25, -0.45, 0.33],  rpy: [pi, 0, pi/2]}   # place
limits:
  from_robot: true
  acceleration: 2.5      # rad/s², every joint
  jerk: 25               # rad/s³
method: smooth
seed: 1

# A foundry sorting cell around the arm, in the robot's base frame (metres, radians; docs/file-formats.md "Cells").
# The arm stands on a 100-mm plinth: the floor is 100 mm below its base frame. Castings arrive on the conveyor
# (pick area around x = -0.3 m, y = -0.35 m) and are sorted into three bins; four fence pillars bound the cell.
objects:
  - {name: floor,    shape: half_space, pose: {xyz: [0, 0, -0.1]}}           # the solid below z = -0.1 m
  - {name: conveyor, shape: box, size: [0.3, 1.0, 0.1], pose: {xyz: [-0.3, -0.6, 0.1]}}     # belt top at z = 0.15 m
  - {name: bin_a,    shape: box, size: [0.3, 0.3, 0.2], pose: {xyz: [0.25, -0.45, 0.02]}}   # rim at z = 0.12 m
  - {name: bin_b,    shape: box, size: [0.3, 0.3, 0.2], pose: {xyz: [0.55, -0.05, 0.02]}}
  - {name: bin_c,    shape: box, size: [0.3, 0.3, 0.2], pose: {xyz: [0.45, 0.4, 0.02]}}
  - {name: pillar_1, shape: cylinder, radius: 0.04, length: 2.0, pose: {xyz: [0.95, 0.95, 0.92]}}
  - {name: pillar_2, shape: cylinder, radius: 0.04, length: 2.0, pose: {xyz: [-0.95, 0.95, 0.92]}}
  - {name: pillar_3, shape: cylinder, radius: 0.04, length: 2.0, pose: {xyz: [-0.95, -0.95, 0.92]}}
  - {name: pillar_4, shape: cylinder, radius: 0.04, length: 2.0, pose: {xyz: [0.95, -0.95, 0.92]}}
# The gripper on the flange (the end-effector frame; its z axis points out of the flange).
tool:
  - {name: gripper, shape: box, size: [0.04, 0.04, 0.05], pose: {xyz: [0, 0, 0.045]}}  # 20 mm past the flange
# The casting, in the gripper from the pick (waypoint 1) to the place (waypoint 3).
part: {name: casting, shape: box, size: [0.05, 0.05, 0.04], pose: {xyz: [0, 0, 0.09]}, from_waypoint: 1, to_waypoint: 3}

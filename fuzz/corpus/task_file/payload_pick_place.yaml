name: payload_pick_place
robot: paper
waypoints:
  joint:
    - [0, 0, 0, 0, 0, 0]
    - [0.5, 0.3, -0.2, 0.1, 0.4, 0.2]
    - [0.9, 0.1, -0.4, 0.3, 0.2, 0.5]
    - [0.2, -0.2, 0.1, 0.0, 0.3, 0.1]
limits:
  velocity: 1.5
  acceleration: 2
  torque: [12, 12, 6, 2, 2, 1]
payload: {mass: 1.5, com: [0, 0, 0.05], inertia: {ixx: 0.001, iyy: 0.001, izz: 0.0008}, from_waypoint: 1, to_waypoint: 2}
method: topp

name: inline
robot:
  name: two
  convention: modified
  joints:
    - {name: a, type: revolute, alpha: 0, a: 0, d: 0, range: [-pi, pi], max_velocity: 1, max_acceleration: 2, max_jerk: 10}
    - {name: b, type: prismatic, alpha: pi/2, a: 10, d: 0, range: [0, 100], max_velocity: 5, max_acceleration: 5}
waypoints:
  joint: [[0, 0], [1, 50], [0.5, 20]]
limits: {from_robot: true, jerk: [10, 100]}
mode: synchronized
method: smooth
settings: {population: 4, iterations: 2, max_evaluations: 100, init: chaotic}
search: {min_duration: 0.1, max_duration: 5}
certify_tolerance: 0.001
max_samples: 5000

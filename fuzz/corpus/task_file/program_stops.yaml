robot: paper
method: smooth
limits: {velocity: 1.5, acceleration: 2, smooth_jerk: 20}
tcp_limits: {velocity: 0.2, acceleration: 1, jerk: 10, angular_velocity: 1}
waypoints:
  joint:
    - [-1.57, -0.79, 0.17, 0.35, 0.52, 0.70]
    - {q: [-0.79, -1.05, -0.34, 0.00, 0.17, -0.35], dwell: 0.3}
    - {q: [0.61, -0.52, -0.61, -0.35, 0.35, 0.17], stop: true, move: ptp}
    - [1.40, 0.17, -1.05, 0.26, 0.52, 0.52]

name: &n anchors
robot: paper
waypoints:
  joint:
    - &w [0, 0, 0, 0, 0, 0]
    - [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    - *w
limits: {velocity: [1, 1, 1, 1, 1, 1], acceleration: 2}
baseline_durations: [1, 1]

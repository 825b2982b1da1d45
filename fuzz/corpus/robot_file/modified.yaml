name: "q'uoted, [name]"
convention: modified
joints:
  - {alpha: 0, a: 0, d: 100, range: [-3, 3], max_velocity: 1, max_acceleration: 1}
  - {name: "#2", type: prismatic, alpha: -pi/2, a: 5, d: 0, offset: 0.1, range: [0, 10], max_velocity: 1, max_acceleration: 1, max_jerk: 5}

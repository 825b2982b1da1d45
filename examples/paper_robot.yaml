# The paper's 6-axis casting-sorting arm.
# DH rows from Table 1, read as STANDARD DH (frame i = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i)):
# read as modified DH the arm is degenerate (rank-5 Jacobian everywhere; docs/decisions.md, D1).
# Ranges, maximum speeds and accelerations from Table 2 (its "rad²/s" means rad/s²).
# Units: lengths in mm as Table 1 gives them (length_unit: mm; the default is metres), angles rad, velocities
# rad/s, accelerations rad/s², jerks rad/s³.
# Angles accept numbers or the forms pi, -pi/2, 2*pi.
name: paper_casting_sorter
convention: standard          # standard | modified
length_unit: mm               # m (default) | mm: a, d (and a prismatic joint's values) in millimetres
# Link capsules for clearance checks (the paper gives no geometry; assumed radii in mm, base first, one per link).
link_radius: [40, 30, 30, 25, 20, 20, 15]
joints:
  - {name: joint1, type: revolute, alpha: -pi/2, a: 32,  d: 80,  offset: 0,     range: [-1.92, 2.79], max_velocity: 1.48, max_acceleration: 0.87}
  - {name: joint2, type: revolute, alpha: 0,     a: 108, d: 0,   offset: -pi/2, range: [-1.75, 1.75], max_velocity: 1.05, max_acceleration: 0.78}
  - {name: joint3, type: revolute, alpha: -pi/2, a: 20,  d: 0,   offset: 0,     range: [-2.09, 1.05], max_velocity: 1.13, max_acceleration: 0.78}
  - {name: joint4, type: revolute, alpha: pi/2,  a: 0,   d: 175, offset: 0,     range: [-3.14, 3.14], max_velocity: 3.49, max_acceleration: 1.31}
  - {name: joint5, type: revolute, alpha: -pi/2, a: 0,   d: 0,   offset: 0,     range: [-3.49, 2.09], max_velocity: 3.49, max_acceleration: 1.31}
  - {name: joint6, type: revolute, alpha: 0,     a: 0,   d: 20,  offset: 0,     range: [-6.28, 6.28], max_velocity: 7.85, max_acceleration: 1.40}

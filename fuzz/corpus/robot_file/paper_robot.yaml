# The paper's 6-axis casting-sorting arm.
# DH rows from Table 1, read as STANDARD DH (frame i = Rz(θ_i)·Tz(d_i)·Tx(a_i)·Rx(α_i)):
# read as modified DH the arm is degenerate (rank-5 Jacobian everywhere; docs/decisions.md, D1).
# Ranges, maximum speeds and accelerations from Table 2 (its "rad²/s" means rad/s²).
# Units: lengths in mm as Table 1 gives them (length_unit: mm; the default is metres), angles rad, velocities
# rad/s, accelerations rad/s², jerks rad/s³.
# Angles accept numbers or the forms pi, -pi/2, 2*pi.
# Mass properties and motor torque limits [N m] are assumed (the paper gives none; docs/method.md §16): each link a
# solid cylinder along its DH offset, centred halfway; `inertial` is in the link's DH frame: com in mm (length_unit),
# inertia about the centre of mass in kg m^2.
name: paper_casting_sorter
convention: standard          # standard | modified
length_unit: mm               # m (default) | mm: a, d (and a prismatic joint's values) in millimetres
# Link capsules for clearance checks (the paper gives no geometry; assumed radii in mm, base first, one per link).
link_radius: [40, 30, 30, 25, 20, 20, 15]
joints:
  - {name: joint1, type: revolute, alpha: -pi/2, a: 32,  d: 80,  offset: 0,     range: [-1.92, 2.79], max_velocity: 1.48, max_acceleration: 0.87,
     max_torque: 12, inertial: {mass: 1.2, com: [-16, 40, 0],
       inertia: {ixx: 0.00094724137931, ixy: 0.000162896551724, ixz: 0, iyy: 0.00060515862069, iyz: 0, izz: 0.0010124}}}
  - {name: joint2, type: revolute, alpha: 0,     a: 108, d: 0,   offset: -pi/2, range: [-1.75, 1.75], max_velocity: 1.05, max_acceleration: 0.78,
     max_torque: 12, inertial: {mass: 1.0, com: [-54, 0, 0],
       inertia: {ixx: 0.00045, ixy: 0, ixz: 0, iyy: 0.001197, iyz: 0, izz: 0.001197}}}
  - {name: joint3, type: revolute, alpha: -pi/2, a: 20,  d: 0,   offset: 0,     range: [-2.09, 1.05], max_velocity: 1.13, max_acceleration: 0.78,
     max_torque: 6, inertial: {mass: 0.6, com: [-10, 0, 0],
       inertia: {ixx: 0.0001875, ixy: 0, ixz: 0, iyy: 0.00021875, iyz: 0, izz: 0.00021875}}}
  - {name: joint4, type: revolute, alpha: pi/2,  a: 0,   d: 175, offset: 0,     range: [-3.14, 3.14], max_velocity: 3.49, max_acceleration: 1.31,
     max_torque: 2, inertial: {mass: 0.5, com: [0, -87.5, 0],
       inertia: {ixx: 0.00132604166667, ixy: 0, ixz: 0, iyy: 0.0001, iyz: 0, izz: 0.00132604166667}}}
  - {name: joint5, type: revolute, alpha: -pi/2, a: 0,   d: 0,   offset: 0,     range: [-3.49, 2.09], max_velocity: 3.49, max_acceleration: 1.31,
     max_torque: 2, inertial: {mass: 0.3, com: [0, 0, 0],
       inertia: {ixx: 7e-05, ixy: 0, ixz: 0, iyy: 6e-05, iyz: 0, izz: 7e-05}}}
  - {name: joint6, type: revolute, alpha: 0,     a: 0,   d: 20,  offset: 0,     range: [-6.28, 6.28], max_velocity: 7.85, max_acceleration: 1.40,
     max_torque: 1, inertial: {mass: 0.1, com: [0, 0, -10],
       inertia: {ixx: 1.3125e-05, ixy: 0, ixz: 0, iyy: 1.3125e-05, iyz: 0, izz: 1.125e-05}}}

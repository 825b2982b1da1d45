# The paper's task (paper_task.yaml) as a motion program: fly by B and C within 0.1 rad (Euclidean distance over the
# six joints) instead of passing through them, the deviation MoveIt's time-optimal parameterization (TOTG) is given
# on the same path (its cycle there: 3.403 s). A and D are reached exactly, at rest. Units: rad, rad/s, rad/s², rad/s³.
name: paper_task_zones
robot: paper
waypoints:
  joint:
    - [-1.57, -0.79,  0.17,  0.35, 0.52,  0.70]                  # A: conveyor belt
    - {q: [-0.79, -1.05, -0.34,  0.00, 0.17, -0.35], zone: 0.1}  # B: fly by within 0.1 rad
    - {q: [ 0.61, -0.52, -0.61, -0.35, 0.35,  0.17], zone: 0.1}  # C: fly by within 0.1 rad
    - [ 1.40,  0.17, -1.05,  0.26, 0.52,  0.52]                  # D: target
limits:
  velocity: 1.5              # |q̇| [rad/s]
  acceleration: 2.0          # |q̈| [rad/s²]
  smooth_jerk: 20            # |jerk| [rad/s³]
method: smooth
seed: 1

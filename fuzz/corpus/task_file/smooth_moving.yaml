# The paper's casting-sorting task (Section 5), the same as the built-in task of `armtraj plan`.
# Schema: docs/file-formats.md. Units: rad, rad/s, rad/s², rad/s³, s.
name: paper_task
robot: paper                 # "paper" (built-in), a robot file path (relative to this file), or an inline mapping
waypoints:
  joint:                     # Table 3, one row per waypoint (A, B, C, D), one column per joint
    - [-1.57, -0.79,  0.17,  0.35, 0.52,  0.70]   # A: conveyor belt
    - [-0.79, -1.05, -0.34,  0.00, 0.17, -0.35]   # B
    - [ 0.61, -0.52, -0.61, -0.35, 0.35,  0.17]   # C (joint 5: 0.35 rad, the table's "0.35°" is a typo)
    - [ 1.40,  0.17, -1.05,  0.26, 0.52,  0.52]   # D: target
limits:                      # the experiment's uniform limits ("the average values were used")
  velocity: 1.5              # |q̇| [rad/s], a number for all joints or a list per joint
  acceleration: 2.0          # |q̈| [rad/s²]
  smooth_jerk: 20            # |jerk| [rad/s³] used by the smooth method only (add `jerk:` to limit every method)
  # position limits are the robot's joint ranges (Table 2)
optimizers: [gkso, pso, ipso]
settings:
  population: 50
  iterations: 50
  init: uniform              # uniform | chaotic (logistic map)
seed: 1
mode: synchronized           # synchronized (all joints pass each waypoint together) | per-joint (the paper's)
method: smooth
wind_up: allow
start:
  velocity: [0.1, 0, 0, 0, 0, -0.2]
  acceleration: [0, 0.5, 0, 0, 0, 0]
end:
  velocity: [0, 0, 0, 0, 0, 0]
control_period: 0.001        # [s] sampling of the written trajectories
baseline_durations: [3, 8, 3]  # the unoptimized 3-5-3 of the paper
search:                      # duration box of the optimizers; lower ends also follow from the limits
  min_duration: 0.05
  max_duration: 10

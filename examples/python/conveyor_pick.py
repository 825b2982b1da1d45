#!/usr/bin/env python3
"""A simulated conveyor pick: the arm re-plans online as a camera updates the moving part's position.

The paper arm waits at home; a casting rides a belt along y at 0.04 m/s. Every 100 ms a "camera" reports where
the part is (with 0.5 mm of seeded noise); the controller predicts where the part will be when the arm arrives
(now + the current plan's remaining time) and, when that moved by more than 1 mm and the pick is more than 0.25 s
away, solves the IK there and hands armtraj.Online the pick as the new target,
with the joint velocity that moves the tool with the belt (J⁺·v_belt) as the end state. The generator re-plans from
the moving arm within the 1-ms cycle. When the plan ends the tool rides along with the part (the end state at zero
jerk), grips for 0.2 s and lifts to the place pose. Prints the tool's distance to the part at the grip, draws the
commanded joint positions and velocities across the re-plans.

    PYTHONPATH=build/release/python python3 examples/python/conveyor_pick.py [--out conveyor.png] [--seed 1]
"""
import argparse
import os
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import armtraj  # noqa: E402

PERIOD = 0.001  # control period [s]
CAMERA = 0.1  # camera period [s]
BELT = np.array([0.0, 0.04, 0.0])  # belt velocity [m/s] in the base frame
V = np.array([2.0, 1.5, 2.5, 3.0, 3.0, 4.0])  # joint limits [rad/s], [rad/s²], [rad/s³]
A, J = 2 * V, 20 * V
HOME = np.array([0.0, -0.5, 0.8, 0.0, 0.6, 0.0])  # [rad]
NOISE = 0.0005  # the camera's position noise (standard deviation) [m]
MOVED = 0.001  # re-target when the predicted pick moved more than this [m]
COMMIT = 0.25  # no re-targeting in the last 0.25 s before the pick [s]


def pick_joints(robot, pose, position, near):
    """Joint positions placing the tool at `position` [m] with the home orientation (the solution nearest `near`)."""
    target = pose.copy()
    target[:3, 3] = position
    solutions = robot.ik(target, near=near)
    if not solutions:
        raise RuntimeError(f"the pick at {position} is out of reach")
    return solutions[0]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="conveyor_pick.png", help="PNG to write (must not exist yet)")
    ap.add_argument("--seed", type=int, default=1, help="seed of the camera noise")
    a = ap.parse_args()
    if os.path.exists(a.out):
        print(f"{a.out}: exists; give another --out", file=sys.stderr)
        return 2
    rng = np.random.default_rng(a.seed)
    robot = armtraj.Robot.paper()
    home_pose = robot.fk(HOME)
    part0 = home_pose[:3, 3] + np.array([0.02, -0.09, -0.03])  # where the part is at t = 0 [m]

    def part(t):
        return part0 + BELT * t

    gen = armtraj.Online(V, A, J, period=PERIOD)
    q, v, acc = HOME.copy(), np.zeros(6), np.zeros(6)
    log_t, log_q, log_v, replans = [], [], [], []
    t, arrive, phase, grip_at, grip_error, target = 0.0, 1.0, "track", None, None, None
    place = HOME + np.array([0.6, 0.2, -0.2, 0.0, 0.0, 0.0])
    while t < 6.0:
        frame = phase == "track" and round(t / PERIOD) % round(CAMERA / PERIOD) == 0
        if frame and (target is None or arrive > COMMIT):  # a camera frame, before the arm commits to its pick
            seen = part(t) + rng.normal(0.0, NOISE, 3)
            meet = seen + BELT * arrive  # where the part will be when the arm gets there
            if target is None or np.linalg.norm(meet - target) > MOVED:
                q_pick = pick_joints(robot, home_pose, meet, q)
                qd_pick = np.linalg.pinv(robot.jacobian(q_pick)) @ np.concatenate([BELT, np.zeros(3)])
                gen.set_target([q_pick], end_velocity=qd_pick)
                target = meet
                replans.append(t)
        status, q, v, acc = gen.update(q, v, acc)
        if status == "error":
            print("the generator refused the state", file=sys.stderr)
            return 1
        t += PERIOD
        if phase == "place" and status == "finished":
            break
        if phase == "track":
            arrive = max(gen.duration - gen.time, 0.0)
            if status == "finished":
                grip_error = float(np.linalg.norm(robot.fk(q)[:3, 3] - part(t)))
                phase, grip_at = "grip", t
        elif phase == "grip" and t >= grip_at + 0.2:
            gen.set_target([place])
            replans.append(t)
            phase = "place"
        log_t.append(t)
        log_q.append(q)
        log_v.append(v)
    if grip_error is None:
        print("the arm did not reach the part", file=sys.stderr)
        return 1
    print(f"conveyor pick: {len(replans)} re-plans (a camera frame every {CAMERA * 1000:.0f} ms), gripped at "
          f"{grip_at:.3f} s with the tool {grip_error * 1000:.2f} mm from the part; placed at {log_t[-1]:.3f} s")

    log_t, log_q, log_v = np.array(log_t), np.array(log_q), np.array(log_v)
    fig, (ax_q, ax_v) = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for j in range(6):
        ax_q.plot(log_t, log_q[:, j], label=f"joint {j + 1}")
        ax_v.plot(log_t, log_v[:, j])
    for r in replans:
        for ax in (ax_q, ax_v):
            ax.axvline(r, color="0.85", lw=0.6, zorder=0)
    ax_q.axvline(grip_at, color="k", ls="--", lw=0.8)
    ax_v.axvline(grip_at, color="k", ls="--", lw=0.8)
    ax_q.set_ylabel("commanded q [rad]")
    ax_v.set_ylabel("commanded q̇ [rad/s]")
    ax_v.set_xlabel("t [s] (grey: re-plans on camera frames; dashed: grip)")
    ax_q.legend(ncol=6, fontsize=7, loc="upper left")
    ax_q.set_title("Conveyor pick: armtraj.Online re-plans from the moving arm every 100 ms")
    fig.tight_layout()
    fig.savefig(a.out, dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(main())

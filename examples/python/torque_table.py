#!/usr/bin/env python3
"""The README's payload table: the paper task and examples/ur5e_task.yaml with a 0, 2.5 and 5 kg payload (5 cm out
along the tool axis, a solid sphere of 4-cm radius), per method the cycle [s] and the worst certified torque as a share
of its limit. Run from the checkout: PYTHONPATH=build/release/python python3 examples/python/torque_table.py"""
from pathlib import Path

import numpy as np

import armtraj

ROOT = Path(__file__).resolve().parents[2]


def task(which, method):
    t = armtraj.Task.paper() if which == "paper" else armtraj.Task.from_file(ROOT / "examples" / "ur5e_task.yaml")
    if method == "topp" and which == "ur5e":
        # topp has no jerk limit and refuses a task with one: the same task without the jerk limit.
        L = t.limits
        t = armtraj.Task(t.robot, t.waypoints, L["velocity"], L["acceleration"], method="topp")
    t.method = method
    if method in ("smooth", "topp"):
        t.optimizers = []
    return t


for which in ("paper", "ur5e"):
    for mass in (0.0, 2.5, 5.0):
        row = []
        for method in ("spline353", "smooth", "topp"):
            t = task(which, method)
            inertia = (np.eye(3) * 0.4 * mass * 0.04**2).tolist()  # solid sphere, r = 0.04 m [kg m^2]
            try:
                t.payload = {"mass": mass, "com": [0, 0, 0.05], "inertia": inertia}
                best = armtraj.plan(t).best
            except armtraj.InputError as e:
                row.append(f"{method}: refused ({e})")
                continue
            ratios = [x["certified_bound"] / x["limit"] for x in best.torque["joints"]]
            j = int(np.argmax(ratios))
            state = "within" if best.torque["within"] else "EXCEEDS"
            slow = f", slowed down {best.torque['slowdown']:.4f}x" if best.torque["slowdown"] > 1 else ""
            row.append(f"{method}: {best.total_time:.4f} s, joint{j + 1} {100 * ratios[j]:.0f} % {state}{slow}")
        print(f"{which} {mass} kg: " + " | ".join(row))

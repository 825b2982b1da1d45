#!/usr/bin/env python3
"""Plans the paper's task from Python, prints the table and draws the joint velocities with their limits.

    PYTHONPATH=build/release/python python3 examples/python/plan_paper_task.py [--out velocities.png] [--method M]
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

import armtraj  # noqa: E402


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="paper_task_velocities.png", help="PNG to write (must not exist yet)")
    ap.add_argument("--method", default="spline353", help="spline353 | smooth | bspline")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    if os.path.exists(a.out):
        print(f"{a.out}: exists; give another --out", file=sys.stderr)
        return 2

    task = armtraj.Task.paper()
    plan = armtraj.plan(task, method=a.method, seed=a.seed)
    print(f"armtraj {armtraj.__version__}: task '{task.name}', method {a.method}, seed {a.seed}")
    print(f"{'optimizer':<10}{'cycle [s]':>11}{'optimum [s]':>13}{'gap [s]':>10}{'evals':>8}  limits")
    for r in plan.results:
        opt = "—" if r.optimum is None else f"{r.optimum:.4f}"
        gap = "—" if r.gap is None else f"{r.gap:.1e}"
        print(f"{r.optimizer:<10}{r.total_time:>11.4f}{opt:>13}{gap:>10}{r.evaluations:>8}  "
              f"{'ok' if r.within_limits else 'VIOLATED'}")
    print(f"physical lower bound of the cycle: {plan.physical_lower_bound:.4f} s")

    t, q, qd, qdd = plan.sample(period=0.005)
    fig, ax = plt.subplots(figsize=(9, 4.5), dpi=110)
    for j, name in enumerate(task.robot.joint_names):
        ax.plot(t, qd[:, j], lw=1.8, label=name)
    vmax = 1.5  # the task's velocity limit, every joint
    for s in (-1, 1):
        ax.axhline(s * vmax, color="black", ls="--", lw=1, label="limit" if s > 0 else None)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("joint velocity [rad/s]")
    ax.set_title(f"paper task, {a.method} / {plan.best.optimizer}: cycle {plan.total_time:.4f} s")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", ncol=4, fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out)
    print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

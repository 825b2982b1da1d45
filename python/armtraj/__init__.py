"""armtraj: time-optimal, smooth joint trajectories for industrial robot arms.

Units: rad, rad/s, rad/s², rad/s³, s; lengths in m (SI, as ROS REP 103).

    import armtraj
    task = armtraj.Task.paper()                       # or armtraj.Task.from_file("task.yaml")
    plan = armtraj.plan(task, optimizer="gkso", seed=1)
    print(plan.total_time, plan.optimum, plan.gap)    # cycle [s], certified optimum [s], gap [s]
    t, q, qd, qdd = plan.sample(period=0.001)         # numpy arrays
"""
from __future__ import annotations

import os as _os

from ._armtraj import (  # noqa: F401  (the public names)
    InputError,
    Online,
    OutputError,
    PlanOutput,
    Result,
    Robot,
    Task,
    __version__,
)
from ._armtraj import _plan, _plan_times_ms  # noqa: F401
from . import optim  # noqa: F401

__all__ = ["InputError", "Online", "OutputError", "Plan", "Result", "Robot", "Task", "plan", "optim", "__version__"]


class Plan:
    """What `plan()` returns: every result (one per optimizer, or the scheme's own), the baseline, the physical
    bound. Attribute access falls through to `best`, the fastest result: `plan.total_time`, `plan.gap`, …"""

    def __init__(self, output: PlanOutput):
        self._out = output
        times = [r.total_time for r in output.results]
        self._best = times.index(min(times))

    @property
    def results(self) -> list[Result]:
        return list(self._out.results)

    @property
    def best(self) -> Result:
        return self._out.results[self._best]

    @property
    def baseline(self) -> Result | None:
        return self._out.baseline

    @property
    def task(self) -> Task:
        return self._out.task

    @property
    def physical_lower_bound(self) -> float:
        """Bang-bang lower bound of the cycle [s] (ignores jerk)."""
        return self._out.lower_bound

    @property
    def jerk_lower_bound(self) -> float:
        """Jerk-aware lower bound of the cycle under the effective limits [s] (docs/method.md §11)."""
        return self._out.jerk_lower_bound

    def __getattr__(self, name):
        return getattr(self.best, name)

    def _index(self, result: str | None) -> int:
        if result is None:
            return self._best
        names = [r.optimizer for r in self._out.results]
        if result not in names:
            raise ValueError(f"result: '{result}' is not one of {names}")
        return names.index(result)

    def evaluate(self, t, order: int = 0, result: str | None = None):
        """The `order`-th time derivative (0 position [rad or m], 1 velocity, 2 acceleration, 3 jerk) of every joint
        of a result (default: the best) at the times `t` [s], exactly from its polynomial pieces (no sampling):
        shape (dof,) for a number, (K, dof) for K times — like TOPP-RA's ``traj(ts, order)``. Before 0 the start
        state, after the end the held final position."""
        return self._out.evaluate(self._index(result), t, order)

    def at(self, t: float, result: str | None = None):
        """(q, qd, qdd, jerk) of every joint at time t [s], each of shape (dof,) — like Ruckig's ``at_time(t)``."""
        i = self._index(result)
        return tuple(self._out.evaluate(i, t, k) for k in range(4))

    def sample(self, period: float | None = None, result: str | None = None):
        """(t, q, qd, qdd) of a result (default: the best) at `period` [s] (default: the task's control period):
        t has shape (K,), the others (K, dof)."""
        return self._out.sample(self._index(result), period)

    def to_ros_yaml(self, result: str | None = None) -> str:
        """trajectory_msgs/JointTrajectory (ROS 2) YAML text of a result: its knots and a point every
        task.ros_period seconds (default 8 ms), SI units, frame_id the robot's base frame."""
        return self._out.ros_yaml(self._index(result))

    def to_csv(self, path: str | _os.PathLike, result: str | None = None, overwrite: bool = False) -> None:
        """Writes the trajectory CSV of a result (t, q, qd, qdd per joint) to `path`; an existing file is an
        error unless overwrite=True."""
        with open(path, "w" if overwrite else "x", encoding="utf-8") as f:
            f.write(self._out.csv(self._index(result)))

    def summary_json(self) -> str:
        """The text of summary.json (without the file list)."""
        return self._out.summary_json()

    def save(self, folder: str | _os.PathLike, outputs: list[str] | None = None) -> list[str]:
        """Writes the files of `armtraj plan` into `folder` under the same rules (a new or empty folder, or one
        armtraj wrote before); returns the files written."""
        return self._out.save(_os.fspath(folder), outputs or [])

    def __repr__(self) -> str:
        rs = ", ".join(f"{r.optimizer} {r.total_time:.4f} s" for r in self._out.results)
        return f"<armtraj.Plan of '{self._out.task.name}': {rs}>"


def plan(task: Task, optimizer: str | None = None, mode: str | None = None, method: str | None = None,
         seed: int | None = None, wind_up: str | None = None, wind_up_starts: int | None = None,
         jobs: int | None = None) -> Plan:
    """Plans `task` (on a worker thread, the GIL released; Ctrl-C stops it at its next batch of evaluations and
    raises KeyboardInterrupt). optimizer: one registered name, "all" or None (the
    task's list); mode: "synchronized" | "per-joint"; method: "spline353" | "smooth" | "bspline" | "stop" | "topp";
    seed overrides the task's; wind_up: "forbid" | "allow" (smooth) overrides the task's; wind_up_starts (0 … 64):
    the wind-up search's scattered starts (0 is the fastest; default the task's, 4); jobs: threads for those
    searches (0 or None: one per core; the same plan with any number). Raises InputError (a ValueError) with the
    same message as `armtraj plan`; ValueError / OverflowError for an out-of-range seed, wind_up_starts or jobs."""
    return Plan(_plan(task, optimizer, mode, method, seed, wind_up, wind_up_starts, jobs))

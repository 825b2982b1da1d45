import os
from typing import Any, Sequence

import numpy as np
import numpy.typing as npt

from . import optim as optim

__version__: str

class InputError(ValueError): ...
class OutputError(OSError): ...

class Online:
    def __init__(
        self,
        max_velocity: npt.ArrayLike,
        max_acceleration: npt.ArrayLike,
        max_jerk: npt.ArrayLike,
        period: float = 0.001,
        max_waypoints: int = 8,
        max_evaluations: int = 20,
        wind_up: bool = False,
        warm_start: bool = True,
    ) -> None: ...
    @property
    def joints(self) -> int: ...
    def set_target(
        self,
        waypoints: npt.ArrayLike,
        end_velocity: npt.ArrayLike | None = None,
        end_acceleration: npt.ArrayLike | None = None,
    ) -> None: ...
    def request_replan(self) -> None: ...
    def update(
        self, q: npt.ArrayLike, v: npt.ArrayLike, a: npt.ArrayLike
    ) -> tuple[str, npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def at(
        self, t: float
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    @property
    def time(self) -> float: ...
    @property
    def duration(self) -> float: ...
    @property
    def report(self) -> dict[str, Any]: ...

class Robot:
    @staticmethod
    def paper() -> Robot: ...
    @staticmethod
    def from_file(path: str | os.PathLike[str], *, base: str = "", tip: str = "") -> Robot: ...
    name: str
    dof: int
    base_frame: str
    joint_names: list[str]
    joint_types: list[str]  # revolute | continuous | prismatic
    joint_ranges: npt.NDArray[np.float64]  # (dof, 2) [rad or m]
    def fk(self, q: npt.ArrayLike) -> npt.NDArray[np.float64]: ...  # (4, 4) or (K, 4, 4) for q (K, dof); m
    def jacobian(self, q: npt.ArrayLike) -> npt.NDArray[np.float64]: ...  # (6, dof) or (K, 6, dof)
    def ik(self, pose: npt.ArrayLike, *, near: npt.ArrayLike | None = None) -> list[npt.NDArray[np.float64]]: ...
    has_dynamics: bool  # the links have mass properties
    torque_limits: list[float]  # [N m] per joint (URDF effort); inf: none
    link_inertials: list[dict[str, Any]]  # mass [kg], com [m], inertia (3, 3) [kg m^2] in each joint's frame
    # (dof,) or (K, dof) [N m]; payload {mass, com, inertia} at the tool, gravity [m/s^2] in the base frame
    def inverse_dynamics(
        self,
        q: npt.ArrayLike,
        qd: npt.ArrayLike,
        qdd: npt.ArrayLike,
        *,
        payload: dict[str, Any] | None = None,
        gravity: Sequence[float] | None = None,
    ) -> npt.NDArray[np.float64]: ...
    # (dof, dof) or (K, dof, dof) [kg m^2]
    def mass_matrix(self, q: npt.ArrayLike, *, payload: dict[str, Any] | None = None) -> npt.NDArray[np.float64]: ...
    def gravity(
        self, q: npt.ArrayLike, *, payload: dict[str, Any] | None = None, gravity: Sequence[float] | None = None
    ) -> npt.NDArray[np.float64]: ...  # (dof,) or (K, dof) [N m]

class Task:
    def __init__(
        self,
        robot: Robot,
        waypoints: npt.ArrayLike,
        velocity: float | Sequence[float],
        acceleration: float | Sequence[float],
        *,
        jerk: float | Sequence[float] | None = None,
        smooth_jerk: float | None = None,
        optimizers: list[str] | None = None,
        method: str = "spline353",
        mode: str = "synchronized",
        seed: int = 1,
        population: int = 50,
        iterations: int = 50,
        control_period: float = 0.001,
        ros_period: float = 0.008,
        baseline_durations: Sequence[float] | None = None,
        name: str = "task",
        wind_up: str = "forbid",
        start: npt.ArrayLike | None = None,
        end: npt.ArrayLike | None = None,
        min_velocity: float | Sequence[float] | None = None,
        min_acceleration: float | Sequence[float] | None = None,
        cell: str | os.PathLike[str] | None = None,
        clearance: float = 0.0,
        avoid: bool = False,
        payload: dict[str, Any] | None = None,
        torque: float | Sequence[float] | None = None,
        gravity: Sequence[float] | None = None,
    ) -> None: ...
    @staticmethod
    def paper() -> Task: ...
    @staticmethod
    def from_file(path: str | os.PathLike[str]) -> Task: ...
    name: str
    method: str
    mode: str
    seed: int
    optimizers: list[str]
    control_period: float
    ros_period: float  # [s]; 0: the knots only
    certify: bool
    smooth_jerk: float | None
    allow_wind_up: bool  # smooth: pass reversal waypoints at speed
    wind_up: str  # "forbid" | "allow"
    wind_up_starts: int  # smooth with wind-up allowed: searches from scattered states, 0 … 64
    start_state: list[list[float]]  # smooth: per joint [velocity, acceleration] at the first waypoint; [] = rest
    end_state: list[list[float]]  # the same at the last waypoint
    waypoints: npt.NDArray[np.float64]  # (N, dof) [rad or m]; a Cartesian task's solved by IK
    limits: dict[str, npt.NDArray[np.float64]]  # lower, upper, velocity, acceleration, jerk per joint
    joints: int
    robot: Robot
    def validate(self) -> None: ...
    clearance: float  # [m]
    avoid: bool
    has_cell: bool
    def set_cell(self, path: str | os.PathLike[str] | None) -> None: ...
    def distance(self, q: npt.ArrayLike) -> dict[str, Any]: ...  # distance_m, between
    # one dict per waypoint: move ('ptp' | 'lin'), stop, dwell [s], zone [rad or m]; [] = exact PTP everywhere
    program: list[dict[str, Any]]
    tcp_limits: dict[str, float]  # velocity [m/s], acceleration, jerk, angular_velocity [rad/s], …
    payload: dict[str, Any]  # mass [kg], com (3,) [m], inertia (3, 3) [kg m^2] in the end-effector frame
    torque_limits: list[float]  # [N m] per joint in force; inf: none
    gravity: tuple[float, float, float]  # [m/s^2] in the base frame
    torque_policy: str  # "slow_down" (default) | "report"

class Result:
    optimizer: str
    method: str
    mode: str
    total_time: float
    segment_times: npt.NDArray[np.float64]  # (dof, N-1) [s]
    optimum: float | None
    gap: float | None
    optimum_interval: tuple[float | None, float | None]
    lower_bound: float
    reference: float | None  # smooth: the stop baseline's cycle [s]
    within_limits: bool
    clearance: dict[str, Any] | None  # status, collision_free, required_m, certified_m, min_distance_m, between, time_s
    program: dict[str, Any] | None  # waypoints, lin, exact_cycle_s, within, violation
    torque: dict[str, Any] | None  # joints [{limit, peak, peak_time_s, certified_bound}], within, violation [N m]
    torques: npt.NDArray[np.float64]  # (K, dof) [N m] at the control samples
    evaluations: int
    runtime_ms: float
    path_length_m: float
    convergence: list[npt.NDArray[np.float64]]
    peaks: list[dict[str, float]]

class PlanOutput: ...

class Plan:
    results: list[Result]
    best: Result
    baseline: Result | None
    task: Task
    physical_lower_bound: float
    jerk_lower_bound: float
    total_time: float
    segment_times: npt.NDArray[np.float64]
    optimum: float | None
    gap: float | None
    lower_bound: float
    within_limits: bool
    evaluations: int
    convergence: list[npt.NDArray[np.float64]]
    torques: npt.NDArray[np.float64]  # the best result's (K, dof) [N m]
    def evaluate(self, t: float | npt.ArrayLike, order: int = 0, result: str | None = None) -> npt.NDArray[np.float64]: ...
    def at(
        self, t: float, result: str | None = None
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def sample(
        self, period: float | None = None, result: str | None = None
    ) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def to_ros_yaml(self, result: str | None = None) -> str: ...
    def to_csv(self, path: str | os.PathLike[str], result: str | None = None, overwrite: bool = False) -> None: ...
    def summary_json(self) -> str: ...
    def save(self, folder: str | os.PathLike[str], outputs: list[str] | None = None) -> list[str]: ...

def plan(
    task: Task,
    optimizer: str | None = None,
    mode: str | None = None,
    method: str | None = None,
    seed: int | None = None,
    wind_up: str | None = None,
    wind_up_starts: int | None = None,
    jobs: int | None = None,
) -> Plan: ...

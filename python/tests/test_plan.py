"""plan() from Python against the CLI: the same summary (every number), the same trajectory bytes, the same files."""
import json
import threading
import time

import numpy as np
import pytest

import armtraj
from conftest import load_json, without


@pytest.mark.parametrize("method", ["spline353", "smooth", "bspline"])
def test_summary_equals_the_cli_for_the_same_task_and_seed(cli, tmp_path, method):
    code, _, err = cli("plan", "--quiet", "--outputs", "json,csv,ros", "--method", method, "--seed", "3", "--out", "o")
    assert code == 0, err
    want = without(load_json(tmp_path / "o" / "summary.json"))
    p = armtraj.plan(armtraj.Task.paper(), method=method, seed=3)
    got = without(json.loads(p.summary_json()))
    assert got == want
    # the convenience fields are the summary's numbers
    best = min(want["results"], key=lambda r: r["total_time"])
    assert p.total_time == best["total_time"]
    assert p.within_limits is best["within_limits"]
    assert (p.optimum is None) == (best["optimum"] is None)
    if p.optimum is not None:
        assert p.optimum == best["optimum"] and p.gap == best["gap"]
    assert p.lower_bound == want["physical_lower_bound"]["cycle"]
    assert p.jerk_lower_bound == want["jerk_lower_bound"]["cycle"]
    assert p.physical_lower_bound <= p.jerk_lower_bound <= p.total_time
    # and the trajectory files, byte for byte
    assert p.to_ros_yaml() == (tmp_path / "o" / f"ros_joint_trajectory_{p.optimizer}.yaml").read_text()
    p.to_csv(tmp_path / "mine.csv")
    assert (tmp_path / "mine.csv").read_bytes() == (tmp_path / "o" / f"trajectory_{p.optimizer}.csv").read_bytes()
    with pytest.raises(FileExistsError):
        p.to_csv(tmp_path / "mine.csv")


def test_sample_arrays_pass_the_waypoints_at_rest_ends():
    task = armtraj.Task.paper()
    p = armtraj.plan(task, optimizer="gkso")
    t, q, qd, qdd = p.sample(period=0.01)
    assert t.shape == (q.shape[0],) and q.shape == qd.shape == qdd.shape and q.shape[1] == 6
    assert t[0] == 0 and t[-1] == pytest.approx(p.total_time, abs=1e-12)
    np.testing.assert_allclose(q[0], task.waypoints[0], atol=1e-12)
    np.testing.assert_allclose(q[-1], task.waypoints[-1], atol=1e-9)
    np.testing.assert_allclose(qd[[0, -1]], 0, atol=1e-9)
    assert np.all(np.abs(qd) <= 1.5 * (1 + 1e-9)) and np.all(np.abs(qdd) <= 2 * (1 + 1e-9))
    assert p.segment_times.shape == (6, 3) and np.allclose(p.segment_times.sum(axis=1), p.total_time)
    assert len(p.convergence) == 1 and p.convergence[0].shape == (50,)
    assert np.all(np.diff(p.convergence[0]) <= 0)


def test_same_seed_same_bytes_other_seed_other_result():
    a = armtraj.plan(armtraj.Task.paper(), optimizer="pso", seed=5)
    b = armtraj.plan(armtraj.Task.paper(), optimizer="pso", seed=5)
    c = armtraj.plan(armtraj.Task.paper(), optimizer="pso", seed=6)
    assert without(json.loads(a.summary_json())) == without(json.loads(b.summary_json()))
    assert a.total_time != c.total_time


def test_save_writes_the_cli_files_and_never_a_foreign_folder(cli, tmp_path):
    p = armtraj.plan(armtraj.Task.paper(), optimizer="gkso")
    files = p.save(tmp_path / "saved", outputs=["csv", "ros", "json"])
    assert "summary.json" in files and "trajectory_gkso.csv" in files
    code, _, err = cli("plan", "--quiet", "--optimizer", "gkso", "--outputs", "csv,ros,json", "--out", "cli")
    assert code == 0, err
    for f in ("trajectory_gkso.csv", "ros_joint_trajectory_gkso.yaml", "ee_path_gkso.csv"):
        assert (tmp_path / "saved" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("keep")
    with pytest.raises(armtraj.InputError, match="not an armtraj results folder|not empty"):
        p.save(foreign)
    assert (foreign / "notes.txt").read_text() == "keep" and len(list(foreign.iterdir())) == 1


def test_a_task_built_in_python_plans_like_the_same_task_file(cli, tmp_path):
    robot = armtraj.Robot.paper()
    w = armtraj.Task.paper().waypoints
    task = armtraj.Task(robot, w, 1.5, [2.0] * 6, smooth_jerk=20, baseline_durations=[3, 8, 3], name="paper_task")
    assert task.waypoints.shape == (4, 6)
    a = armtraj.plan(task, optimizer="ipso")
    b = armtraj.plan(armtraj.Task.paper(), optimizer="ipso")
    assert without(json.loads(a.summary_json()), ("runtime_ms", "files", "name")) == without(
        json.loads(b.summary_json()), ("runtime_ms", "files", "name"))


def twelve_waypoint_task():
    """The paper arm through 12 seeded random waypoints (80 % of each range), the paper task's limits."""
    r = armtraj.Robot.paper().joint_ranges
    w = np.random.default_rng(4).uniform(0.8 * r[:, 0], 0.8 * r[:, 1], size=(12, 6))
    return armtraj.Task(armtraj.Robot.paper(), w, 1.5, [2.0] * 6, smooth_jerk=20, name="twelve")


def test_the_gil_is_released_while_planning():
    # While C++ plans (12 waypoints, wind-up allowed: ~0.2 s), the main thread keeps running: with the GIL held it
    # would stall for the whole call, so the longest pause between two of its steps bounds how much held the GIL.
    done = threading.Event()
    span = {}
    task = twelve_waypoint_task()
    task.allow_wind_up = True

    def work():
        span["start"] = time.perf_counter()
        armtraj.plan(task, method="smooth")
        span["end"] = time.perf_counter()
        done.set()

    th = threading.Thread(target=work)
    th.start()
    last, longest, ticks = time.perf_counter(), 0.0, 0
    while not done.is_set():
        now = time.perf_counter()
        longest, last, ticks = max(longest, now - last), now, ticks + 1
    th.join()
    assert ticks > 1000
    assert longest < 0.25 * (span["end"] - span["start"]), "the main thread stalled while C++ planned"


def test_smooth_wind_up_and_moving_end_states():
    task = armtraj.Task.paper()
    forbid = armtraj.plan(task, method="smooth")
    task.allow_wind_up = True
    allow = armtraj.plan(task, method="smooth")
    assert allow.within_limits and forbid.within_limits
    assert allow.total_time < forbid.total_time < 0.8 * armtraj.plan(armtraj.Task.paper(), method="stop").total_time
    task.allow_wind_up = False
    task.start_state = [[0.3 * (1 if b > a else -1), 0.0] for a, b in zip(task.waypoints[0], task.waypoints[1])]
    moving = armtraj.plan(task, method="smooth")
    t, q, qd, qdd = moving.sample(period=0.01)
    np.testing.assert_allclose(qd[0], [s[0] for s in task.start_state], atol=1e-12)
    np.testing.assert_allclose(qd[-1], 0, atol=1e-9)
    assert moving.total_time < forbid.total_time, "a start already moving towards B arrives sooner"
    with pytest.raises(armtraj.InputError, match="start"):
        armtraj.plan(task, method="spline353")

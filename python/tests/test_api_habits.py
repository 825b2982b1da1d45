"""The Python API as numpy / SciPy / Ruckig / TOPP-RA users expect it: SI units, keyword options, paths, range-checked
integers, batch fk, strict IK input, pickling, readable limits, real types in help() and the stubs, evaluation at any
time, SciPy's result names."""
import ast
import inspect
import json
import pathlib
import pickle
import pydoc
import re

import numpy as np
import pytest

import armtraj
from conftest import SOURCE, without

STUBS = pathlib.Path(armtraj.__file__).parent


def paper_smooth(**kw):
    t = armtraj.Task.paper()
    return armtraj.Task(armtraj.Robot.paper(), t.waypoints, 1.5, 2.0, method="smooth", smooth_jerk=20, **kw)


def test_wind_up_start_and_end_are_keywords_of_task_and_plan():
    allow = armtraj.plan(paper_smooth(wind_up="allow"))
    by_plan = armtraj.plan(paper_smooth(), wind_up="allow")
    forbid = armtraj.plan(paper_smooth())
    assert allow.total_time == by_plan.total_time < forbid.total_time
    t = paper_smooth()
    t.allow_wind_up = True
    assert t.wind_up == "allow" and armtraj.plan(t).total_time == allow.total_time
    with pytest.raises(ValueError, match="wind_up"):
        paper_smooth(wind_up="sometimes")
    # the wind-up search without scattered starts: as fast a plan as the default's on the paper task, never below
    # the motion without wind-up's speed; out-of-range counts named
    quick = armtraj.plan(paper_smooth(wind_up="allow"), wind_up_starts=0)
    assert quick.total_time < forbid.total_time and quick.total_time <= 3.230513
    t.wind_up_starts = 0
    assert t.wind_up_starts == 0 and armtraj.plan(t).total_time == quick.total_time
    with pytest.raises((ValueError, OverflowError), match="wind_up_starts"):
        t.wind_up_starts = 65
    with pytest.raises((ValueError, OverflowError), match="wind_up_starts"):
        armtraj.plan(t, wind_up_starts=-1)
    # the searches' threads: one or one per core, the same plan to the last digit
    one, every = armtraj.plan(t, wind_up_starts=4, jobs=1), armtraj.plan(t, wind_up_starts=4, jobs=0)
    assert one.total_time == every.total_time == allow.total_time
    assert np.array_equal(one.evaluate(np.linspace(0, one.total_time, 97), 0),
                          every.evaluate(np.linspace(0, every.total_time, 97), 0))
    with pytest.raises((ValueError, OverflowError), match="jobs"):
        armtraj.plan(t, jobs=-1)
    start = np.zeros((6, 2))
    start[0] = [0.5, 0.0]  # joint 1 moving at 0.5 rad/s at the first waypoint
    moving = armtraj.plan(paper_smooth(start=start))
    assert moving.evaluate(0.0, 1)[0] == pytest.approx(0.5, abs=1e-12)
    with pytest.raises(ValueError, match="start"):
        paper_smooth(start=np.zeros((5, 2)))


def test_paths_may_be_pathlike():
    r = armtraj.Robot.from_file(SOURCE / "examples" / "robots" / "ur5e.urdf")
    assert r.dof == 6 and r.base_frame == "base_link"
    t = armtraj.Task.from_file(SOURCE / "examples" / "paper_task.yaml")
    assert t.joints == 6


@pytest.mark.parametrize("name, value, error", [
    ("seed", -1, ValueError), ("seed", 2**63, OverflowError), ("population", 6148914691236517206, OverflowError),
    ("population", 1, ValueError), ("iterations", 0, ValueError), ("iterations", 10**7, OverflowError)])
def test_integer_arguments_are_range_checked_naming_them(name, value, error):
    t = armtraj.Task.paper()
    with pytest.raises(error, match=name):
        armtraj.Task(armtraj.Robot.paper(), t.waypoints, 1.5, 2.0, **{name: value})
    if name == "seed":
        with pytest.raises(error, match="seed"):
            armtraj.plan(t, seed=value)
        with pytest.raises(error, match="seed"):
            t.seed = value
    with pytest.raises(error, match=name):
        armtraj.optim.minimize(lambda x: float(x @ x), [[-1, 1]], **{name: value})


def test_numpy_integers_are_integers_and_floats_are_not():
    t = armtraj.Task.paper()
    assert armtraj.Task(armtraj.Robot.paper(), t.waypoints, 1.5, 2.0, seed=np.int64(7), population=np.uint16(20)).seed == 7
    with pytest.raises(TypeError):
        armtraj.Task(armtraj.Robot.paper(), t.waypoints, 1.5, 2.0, seed=1.5)


def test_fk_takes_a_batch_and_refuses_nan():
    r = armtraj.Robot.paper()
    rng = np.random.default_rng(5)
    q = rng.uniform(-1, 1, size=(7, 6))
    batch = r.fk(q)
    assert batch.shape == (7, 4, 4)
    for k in range(7):
        np.testing.assert_array_equal(batch[k], r.fk(q[k]))
    assert r.jacobian(q).shape == (7, 6, 6)
    np.testing.assert_array_equal(r.fk(q.astype(np.float32)), r.fk(q.astype(np.float32).astype(np.float64)))
    for bad in ([np.nan] * 6, [0, 0, 0, np.inf, 0, 0]):
        with pytest.raises(ValueError, match="q"):
            r.fk(bad)
        with pytest.raises(ValueError, match="q"):
            r.jacobian(bad)
    with pytest.raises(ValueError, match="shape"):
        r.fk(np.zeros((2, 3, 6)))


def test_ik_refuses_a_pose_that_is_not_rigid_and_a_nan_start():
    r = armtraj.Robot.paper()
    pose = r.fk([0.1, -0.2, 0.3, 0.4, -0.5, 0.6])
    scaled = pose.copy()
    scaled[:3, :3] *= 3
    with pytest.raises(ValueError, match="rotation"):
        r.ik(scaled)
    with pytest.raises(ValueError, match="near"):
        r.ik(pose, near=[np.nan] * 6)
    with pytest.raises(ValueError, match="pose"):
        r.ik(np.full((4, 4), np.nan))
    assert all(np.allclose(r.fk(s), pose, atol=1e-9) for s in r.ik(pose))


def test_tasks_and_robots_pickle_and_plan_the_same():
    for task in (armtraj.Task.paper(), armtraj.Task.from_file(SOURCE / "examples" / "cartesian_task.yaml"),
                 paper_smooth(wind_up="allow")):
        copy = pickle.loads(pickle.dumps(task))
        assert repr(copy) == repr(task)
        a, b = armtraj.plan(task, optimizer="gkso"), armtraj.plan(copy, optimizer="gkso")
        assert without(json.loads(a.summary_json())) == without(json.loads(b.summary_json()))
        assert [r.total_time for r in a.results] == [r.total_time for r in b.results]
        assert a.to_ros_yaml() == b.to_ros_yaml()
    r = armtraj.Robot.from_file(SOURCE / "examples" / "robots" / "ur5e_on_rail.urdf", base="world", tip="tool0")
    c = pickle.loads(pickle.dumps(r))
    q = np.linspace(0.1, 0.7, r.dof)
    np.testing.assert_array_equal(c.fk(q), r.fk(q))
    assert c.joint_types == r.joint_types and c.joint_types[0] == "prismatic" and c.base_frame == "world"


def test_limits_can_be_read_back():
    t = armtraj.Task(armtraj.Robot.paper(), armtraj.Task.paper().waypoints, [1, 1.1, 1.2, 1.3, 1.4, 1.5], 2.0, jerk=30)
    lim = t.limits
    np.testing.assert_array_equal(lim["velocity"], [1, 1.1, 1.2, 1.3, 1.4, 1.5])
    np.testing.assert_array_equal(lim["acceleration"], [2.0] * 6)
    np.testing.assert_array_equal(lim["jerk"], [30.0] * 6)
    np.testing.assert_array_equal(np.stack([lim["lower"], lim["upper"]], axis=1), t.robot.joint_ranges)


def test_a_cartesian_task_shows_its_solved_waypoints_before_planning():
    t = armtraj.Task.from_file(SOURCE / "examples" / "cartesian_task.yaml")
    before = t.waypoints
    assert before.shape == (4, 6)
    np.testing.assert_array_equal(before, armtraj.plan(t, optimizer="gkso").task.waypoints)


def test_plan_evaluates_at_any_time_exactly():
    p = armtraj.plan(paper_smooth())
    t, q, qd, qdd = p.sample(period=0.01)
    np.testing.assert_allclose(p.evaluate(t, 0), q, atol=1e-12)
    np.testing.assert_allclose(p.evaluate(t, 1), qd, atol=1e-12)
    np.testing.assert_allclose(p.evaluate(t, 2), qdd, atol=1e-12)
    # jerk against a central difference of the acceleration, away from the pieces' ends
    rng = np.random.default_rng(9)
    ts = rng.uniform(0, p.total_time, 200)
    h = 1e-7
    fd = (p.evaluate(ts + h, 2) - p.evaluate(ts - h, 2)) / (2 * h)
    close = np.abs(fd - p.evaluate(ts, 3)) < 1e-4
    assert close.mean() > 0.9  # the rest straddle a jerk switch
    assert np.all(np.abs(p.evaluate(ts, 3)) <= 20 + 1e-9)
    q0, qd0, qdd0, j0 = p.at(0.5)
    assert q0.shape == qd0.shape == qdd0.shape == j0.shape == (6,)
    np.testing.assert_array_equal(p.evaluate(p.total_time + 5, 0), q[-1])  # held after the end
    with pytest.raises(ValueError, match="order"):
        p.evaluate(0.1, 4)
    with pytest.raises(ValueError, match="t"):
        p.evaluate([0.1, np.nan])


def test_minimize_returns_scipys_field_names():
    r = armtraj.optim.minimize(lambda x: float((x - 0.25) @ (x - 0.25)), [[-1, 1], [-1, 1]], seed=3)
    assert r.success and r.status == 0 and isinstance(r.message, str)
    assert r.nfev == r.evaluations > 0 and r.nit == r.iterations == 50
    np.testing.assert_allclose(r.x, [0.25, 0.25], atol=1e-2)
    none = armtraj.optim.minimize(lambda x: float("inf"), [[-1, 1]], iterations=2)
    assert not none.success and none.status == 1


def test_the_ros_file_uses_the_ros_period_and_the_base_frame():
    t = armtraj.Task.paper()
    p8 = armtraj.plan(t, optimizer="gkso")
    t.ros_period = 0.0
    knots = armtraj.plan(t, optimizer="gkso")
    n8, nk = p8.to_ros_yaml().count("time_from_start"), knots.to_ros_yaml().count("time_from_start")
    assert nk < n8 <= p8.total_time / 0.008 + nk + 1
    assert 'frame_id: "base_link"' in p8.to_ros_yaml()


def signature_names(doc_first_line):
    inside = doc_first_line[doc_first_line.index("(") + 1:doc_first_line.rindex(") ->")]
    names, depth, cur = [], 0, ""
    for ch in inside:
        depth += ch in "[(" and 1 or (ch in "])" and -1 or 0)
        if ch == "," and depth == 0:
            names.append(cur)
            cur = ""
        else:
            cur += ch
    names.append(cur)
    return [n.split(":")[0].strip() for n in names if n.strip() and n.strip() != "*"]


def test_help_shows_real_types_and_the_stubs_match_the_signatures():
    text = "".join(pydoc.render_doc(x, renderer=pydoc.plaintext)
                   for x in (armtraj.Task, armtraj.Robot, armtraj.Result, armtraj.PlanOutput, armtraj.optim))
    assert not re.findall(r"(?::|->) (?:object|handle)\b", text), "a signature shows a pybind11 handle/object type"
    stubs = ast.parse((STUBS / "__init__.pyi").read_text(encoding="utf-8"))
    checked = 0
    for cls in (n for n in stubs.body if isinstance(n, ast.ClassDef) and n.name in ("Robot", "Task", "Plan")):
        for fn in (n for n in cls.body if isinstance(n, ast.FunctionDef)):
            stub = [a.arg for a in fn.args.args + fn.args.kwonlyargs if a.arg != "self"]
            obj = getattr(getattr(armtraj, cls.name), fn.name)
            if cls.name == "Plan":
                runtime = [p for p in inspect.signature(obj).parameters if p != "self"]
            else:
                runtime = [n for n in signature_names(obj.__doc__.splitlines()[0]) if n != "self"]
            assert stub == runtime, f"{cls.name}.{fn.name}: stub {stub}, runtime {runtime}"
            checked += 1
    plan_stub = next(n for n in stubs.body if isinstance(n, ast.FunctionDef) and n.name == "plan")
    assert [a.arg for a in plan_stub.args.args] == list(inspect.signature(armtraj.plan).parameters)
    optim_stub = ast.parse((STUBS / "optim.pyi").read_text(encoding="utf-8"))
    minimize = next(n for n in optim_stub.body if isinstance(n, ast.FunctionDef) and n.name == "minimize")
    assert [a.arg for a in minimize.args.args + minimize.args.kwonlyargs] == signature_names(
        armtraj.optim.minimize.__doc__.splitlines()[0])
    assert checked >= 12


def test_asymmetric_limits_hold_on_both_sides_in_python_and_in_task_files(cli, tmp_path, paper_task_text):
    t = armtraj.Task.paper()
    asym = armtraj.Task(armtraj.Robot.paper(), t.waypoints, 1.5, 2.0, min_velocity=-1.0, min_acceleration=[-1.5] * 6,
                        method="smooth", smooth_jerk=20)
    np.testing.assert_array_equal(asym.limits["min_velocity"], [-1.0] * 6)
    np.testing.assert_array_equal(asym.limits["velocity"], [1.0] * 6)  # the symmetric box planned in
    p = armtraj.plan(asym)
    _, _, qd, qdd = p.sample(period=0.001)
    assert qd.min() >= -1.0 - 1e-12 and qd.max() <= 1.5 and qdd.min() >= -1.5 - 1e-12 and qdd.max() <= 2.0
    inner = armtraj.plan(armtraj.Task(armtraj.Robot.paper(), t.waypoints, 1.0, 1.5, method="smooth", smooth_jerk=20))
    assert p.total_time == inner.total_time  # documented: the wider side is not exploited
    assert pickle.loads(pickle.dumps(asym)).limits["min_acceleration"].tolist() == [-1.5] * 6
    with pytest.raises(ValueError, match="min_velocity"):
        armtraj.Task(armtraj.Robot.paper(), t.waypoints, 1.5, 2.0, min_velocity=0.5)
    text = paper_task_text.replace("  velocity: 1.5 ", "  velocity: 1.5\n  min_velocity: -1.0 ", 1)
    (tmp_path / "asym.yaml").write_text(text, encoding="utf-8")
    code, _, err = cli("plan", "--task", "asym.yaml", "--quiet", "--optimizer", "gkso", "--outputs", "json", "--out", "a")
    assert code == 0, err
    summary = json.loads((tmp_path / "a" / "summary.json").read_text(encoding="utf-8"))
    assert summary["limits"][0]["velocity_range"] == [-1.0, 1.5] and summary["limits"][0]["velocity"] == 1.0
    (tmp_path / "bad.yaml").write_text(text.replace("min_velocity: -1.0", "min_velocity: 0.5"), encoding="utf-8")
    code, _, err = cli("plan", "--task", "bad.yaml", "--quiet", "--out", "b")
    assert code == 2 and "limits.min_velocity" in err and "must be < 0" in err and err.count("\n") == 1

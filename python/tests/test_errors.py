"""Bad input raises armtraj.InputError (a ValueError) with the message the CLI prints, for every bad-task-file
case of the CLI suite."""
import pytest

import armtraj

CASES = [  # (name, (old, new) in the paper task file, a phrase of the message)
    ("malformed", None, "malformed.yaml:"),
    ("unknown_key", ("control_period:", "control_perod:"), "did you mean 'control_period'"),
    ("missing_key", ("  acceleration: 2.0", ""), "limits.acceleration: missing required key"),
    ("nan_limit", ("velocity: 1.5", "velocity: .nan"), "limits.velocity"),
    ("negative_limit", ("velocity: 1.5", "velocity: -1.5"), "must be > 0"),
    ("zero_limit", ("acceleration: 2.0", "acceleration: 0"), "limits.acceleration: value 0 must be > 0"),
    ("outside_range", ("[-1.57, -0.79,", "[-2.57, -0.79,"), "outside its range"),
    ("infeasible", ("max_duration: 10", "max_duration: 0.3"), "no segment durations"),
    ("unknown_optimizer", ("[gkso, pso, ipso]", "[gkso, sa]"), "unknown optimizer 'sa'"),
    ("unknown_method", ("method: spline353", "method: spline"), "is not a method"),
    ("bad_mode", ("mode: synchronized", "mode: sideways"), "is not a mode"),
    ("yes_boolean", ("seed: 1", "seed: 1\ncertify: yes"), "certify"),
    ("duplicate_key", ("seed: 1", "seed: 1\nseed: 2"), "seed"),
]


@pytest.mark.parametrize("name,change,phrase", CASES, ids=[c[0] for c in CASES])
def test_input_error_carries_the_cli_message(cli, tmp_path, paper_task_text, name, change, phrase):
    text = "name: x\nrobot: paper\nwaypoints: [\n" if change is None else paper_task_text.replace(*change, 1)
    assert change is None or text != paper_task_text
    path = tmp_path / f"{name}.yaml"
    path.write_text(text, encoding="utf-8")
    code, _, err = cli("plan", "--task", str(path), "--quiet", "--out", "o")
    assert code == 2 and err.count("\n") == 1, err
    with pytest.raises(armtraj.InputError) as e:
        armtraj.plan(armtraj.Task.from_file(str(path)))
    assert isinstance(e.value, ValueError)
    message = str(e.value)
    assert phrase in message
    assert message in err, (message, err)
    assert not (tmp_path / "o").exists()


def test_python_built_tasks_name_the_field():
    robot = armtraj.Robot.paper()
    w = armtraj.Task.paper().waypoints
    with pytest.raises(armtraj.InputError, match="limits of joint 1: .*velocity"):
        armtraj.Task(robot, w, 0.0, 2.0)
    with pytest.raises(armtraj.InputError, match="limits.velocity: 2 values, expected 6"):
        armtraj.Task(robot, w, [1, 2], 2.0)
    with pytest.raises(armtraj.InputError, match="method: value 'nope' is not a method"):
        armtraj.Task(robot, w, 1.5, 2.0, method="nope")
    with pytest.raises(armtraj.InputError, match="mode: value 'x' is not a mode"):
        armtraj.plan(armtraj.Task.paper(), mode="x")


def test_unreachable_cartesian_waypoint_missing_file_and_bad_robot(cli, tmp_path):
    from conftest import SOURCE

    text = (SOURCE / "examples" / "cartesian_task.yaml").read_text(encoding="utf-8")
    text = text.replace("robot: paper_robot.yaml", "robot: paper").replace("[0.04131, 0.026003, 0.354773]",
                                                                           "[4.1, 0.026003, 0.354773]")
    path = tmp_path / "unreachable.yaml"
    path.write_text(text, encoding="utf-8")
    code, _, err = cli("plan", "--task", str(path), "--quiet", "--out", "o")
    assert code == 2
    with pytest.raises(armtraj.InputError) as e:
        armtraj.plan(armtraj.Task.from_file(str(path)))
    assert "waypoints.cartesian[2]" in str(e.value) and str(e.value) in err
    code, _, err = cli("plan", "--task", "/nonexistent/task.yaml", "--quiet", "--out", "o")
    with pytest.raises(armtraj.InputError, match="/nonexistent/task.yaml: cannot open file") as e:
        armtraj.Task.from_file("/nonexistent/task.yaml")
    assert code == 2 and str(e.value) in err
    robot = tmp_path / "robot.yaml"
    robot.write_text("convention: standard\njoints:\n  - {alpha: 0, a: 1, d: 0, range: [2, 1], max_velocity: 1, "
                     "max_acceleration: 1}\n", encoding="utf-8")
    code, _, err = cli("fk", "--q=0", "--robot", str(robot))
    with pytest.raises(armtraj.InputError, match="lower 2 > upper 1") as e:
        armtraj.Robot.from_file(str(robot))
    assert code == 2 and str(e.value) in err and "robot.yaml:3:" in str(e.value)

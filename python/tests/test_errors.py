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

"""Dynamics from Python: shapes and batches, the identities between the three functions, payloads and torque limits
on tasks, Plan.torques against Robot.inverse_dynamics at the samples, and bad mass properties from the CLI."""
import pickle

import numpy as np
import pytest

import armtraj
from conftest import SOURCE


def ur5e():
    return armtraj.Robot.from_file(SOURCE / "examples" / "robots" / "ur5e.urdf")


def test_batches_match_single_states_and_the_mass_matrix_identity():
    r = ur5e()
    assert r.has_dynamics and r.torque_limits == [150.0, 150.0, 150.0, 28.0, 28.0, 28.0]
    rng = np.random.default_rng(4)
    q, qd, qdd = rng.uniform(-2, 2, (3, 20, 6))
    payload = {"mass": 2.5, "com": [0, 0, 0.05], "inertia": np.diag([0.004, 0.004, 0.002]).tolist()}
    tau = r.inverse_dynamics(q, qd, qdd, payload=payload)
    M = r.mass_matrix(q, payload=payload)
    g = r.gravity(q, payload=payload)
    assert tau.shape == (20, 6) and M.shape == (20, 6, 6) and g.shape == (20, 6)
    for k in range(20):
        np.testing.assert_allclose(tau[k], r.inverse_dynamics(q[k], qd[k], qdd[k], payload=payload), rtol=0, atol=0)
        np.testing.assert_allclose(M[k], M[k].T, atol=1e-12)
        assert np.all(np.linalg.eigvalsh(M[k]) > 0)
        # τ(q, 0, q̈) − g(q) = M(q) q̈
        np.testing.assert_allclose(r.inverse_dynamics(q[k], 0 * qd[k], qdd[k], payload=payload) - g[k], M[k] @ qdd[k],
                                   atol=1e-9)
    # A heavier payload needs more holding torque at the shoulder in a stretched pose.
    stretched = np.array([0, -np.pi / 2 + 0.3, 0.2, 0, 0, 0])
    assert abs(r.gravity(stretched, payload=payload)[1]) > abs(r.gravity(stretched)[1])
    assert np.allclose(r.gravity(stretched, gravity=[0, 0, 0]), 0)


def test_bad_input_names_the_field():
    r = ur5e()
    with pytest.raises(ValueError, match="qd, qdd"):
        r.inverse_dynamics(np.zeros(6), np.zeros(5), np.zeros(6))
    with pytest.raises(armtraj.InputError, match="mass"):
        r.gravity(np.zeros(6), payload={"mass": -1.0})
    with pytest.raises(armtraj.InputError, match="triangle"):
        r.gravity(np.zeros(6), payload={"mass": 1.0, "inertia": np.diag([1.0, 1.0, 3.0]).tolist()})
    irb = armtraj.Robot.from_file(SOURCE / "examples" / "robots" / "irb120.urdf")
    assert not irb.has_dynamics
    with pytest.raises(armtraj.InputError, match="no mass properties"):
        irb.gravity(np.zeros(6))


def test_task_payload_torques_and_pickling():
    task = armtraj.Task.paper()
    task.optimizers = ["gkso"]
    task.payload = {"mass": 0.5, "com": [0, 0, 0.02], "inertia": np.diag([1e-4, 1e-4, 1e-4]).tolist()}
    assert task.torque_limits == [12.0, 12.0, 6.0, 2.0, 2.0, 1.0]
    p = armtraj.plan(task)
    t, q, qd, qdd = p.sample()
    assert p.torques.shape == q.shape
    expected = task.robot.inverse_dynamics(q, qd, qdd, payload=task.payload)
    np.testing.assert_allclose(p.torques, expected, atol=1e-12)
    rep = p.best.torque
    assert rep["within"]
    for j, x in enumerate(rep["joints"]):
        assert x["certified_bound"] >= np.abs(p.torques[:, j]).max() * (1 - 1e-9)
    back = pickle.loads(pickle.dumps(task))
    assert back.payload == task.payload and back.gravity == task.gravity
    with pytest.raises(armtraj.InputError, match="hold the arm"):
        task.torque_limits = [12.0, 0.01, 6.0, 2.0, 2.0, 1.0]


def test_cli_refuses_bad_inertials_naming_file_link_and_field(cli, tmp_path):
    text = (SOURCE / "examples" / "robots" / "ur5e.urdf").read_text(encoding="utf-8")
    bad = text.replace('<mass value="8.058" />', '<mass value="-8.058" />', 1)
    assert bad != text
    (tmp_path / "bad.urdf").write_text(bad, encoding="utf-8")
    code, out, err = cli("fk", "--robot", "bad.urdf", "--q", "0,0,0,0,0,0")
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1
    assert "bad.urdf" in err and "link2" in err and "mass" in err, err
    tri = text.replace('izz="0.0105778125"', 'izz="0.5"', 1)
    assert tri != text
    (tmp_path / "tri.urdf").write_text(tri, encoding="utf-8")
    code, _, err = cli("fk", "--robot", "tri.urdf", "--q", "0,0,0,0,0,0")
    assert code == 2 and "link1" in err and "triangle" in err, err


def test_payload_picked_and_placed_round_trips_and_bad_spans_exit_2(cli, tmp_path):
    task = armtraj.Task.paper()
    task.method = "topp"
    task.payload = {"mass": 2.0, "com": [0, 0, 0.05], "inertia": np.diag([0.002, 0.002, 0.001]).tolist(),
                    "from_waypoint": 1, "to_waypoint": 2}
    assert task.payload["from_waypoint"] == 1 and task.payload["to_waypoint"] == 2
    back = pickle.loads(pickle.dumps(task))
    assert back.payload == task.payload
    p = armtraj.plan(task)
    assert p.best.within_limits
    # Before the pick the sampled torques are the bare arm's.
    t, q, qd, qdd = p.sample()
    pick = p.best.segment_times[0, 0]
    before = t < pick - 1e-9
    np.testing.assert_allclose(p.torques[before], task.robot.inverse_dynamics(q[before], qd[before], qdd[before]),
                               atol=1e-9)
    text = (SOURCE / "examples" / "paper_task.yaml").read_text(encoding="utf-8")
    bad = text + "\npayload: {mass: 1.0, from_waypoint: 2, to_waypoint: 1}\n"
    (tmp_path / "task.yaml").write_text(bad, encoding="utf-8")
    code, out, err = cli("plan", "--task", "task.yaml", "--out", "o")
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "payload.to_waypoint" in err, err
    assert not (tmp_path / "o").exists()

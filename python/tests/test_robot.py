"""fk, jacobian and ik from Python against the CLI (`armtraj fk --json`, a separate code path through the program)
and against central differences."""
import json

import numpy as np
import pytest

import armtraj
from conftest import SOURCE


def rand_q(rng, robot):
    r = robot.joint_ranges
    return rng.uniform(0.8 * r[:, 0], 0.8 * r[:, 1])


def test_fk_agrees_with_the_cli(cli):
    robot = armtraj.Robot.paper()
    rng = np.random.default_rng(1)
    for _ in range(10):
        q = rand_q(rng, robot)
        code, out, err = cli("fk", "--q", ",".join(repr(float(x)) for x in q), "--json")
        assert code == 0, err
        j = json.loads(out)
        T = robot.fk(q)
        assert T.shape == (4, 4)
        np.testing.assert_allclose(T, j["matrix"], atol=1e-9)
        np.testing.assert_allclose(T[:3, 3], j["position"], atol=1e-9)
        np.testing.assert_allclose(T[3], [0, 0, 0, 1])


def test_jacobian_matches_central_differences():
    robot = armtraj.Robot.paper()
    rng = np.random.default_rng(2)
    for _ in range(20):
        q = rand_q(rng, robot)
        J = robot.jacobian(q)
        assert J.shape == (6, 6)
        h = 1e-6
        for i in range(6):
            dq = np.zeros(6)
            dq[i] = h
            dp = (robot.fk(q + dq)[:3, 3] - robot.fk(q - dq)[:3, 3]) / (2 * h)
            np.testing.assert_allclose(J[:3, i], dp, atol=1e-5 * (1 + np.abs(dp).max()))


def test_ik_solutions_reproduce_the_pose_and_include_the_generating_configuration():
    robot = armtraj.Robot.paper()
    rng = np.random.default_rng(3)
    found = 0
    for _ in range(50):
        q = rand_q(rng, robot)
        T = robot.fk(q)
        sols = robot.ik(T, near=q)
        assert sols, "a pose made by FK is reachable"
        for s in sols:
            np.testing.assert_allclose(robot.fk(s), T, atol=1e-8)
        # revolute angles are compared modulo 2π: the solver reports each solution once, shifted into the range
        # (joint 6 spans ±2π, so q6 and q6 ± 2π are the same solution)
        wrapped = [np.abs(np.angle(np.exp(1j * (s - q)))).max() for s in sols]
        found += min(wrapped) < 1e-8
    assert found >= 49, "the generating configuration is among the solutions"


def test_bad_joint_vectors_are_value_errors():
    robot = armtraj.Robot.paper()
    with pytest.raises(ValueError, match="expected 6"):
        robot.fk([0, 0])
    with pytest.raises(ValueError, match="4×4"):
        robot.ik(np.eye(3))


def test_urdf_robots_load_with_their_chain_ends_and_match_the_cli(cli):
    path = str(SOURCE / "examples/robots/ur5e.urdf")
    robot = armtraj.Robot.from_file(path)
    assert (robot.name, robot.dof) == ("ur5e", 6)
    np.testing.assert_allclose(robot.fk(np.zeros(6))[:3, 3], [-0.8172, -0.2329, 0.0628], atol=1e-12)  # metres
    code, out, err = cli("fk", "--robot", path, "--q", "0.1,-1,1.2,0,0.5,0", "--json")
    assert code == 0, err
    np.testing.assert_allclose(robot.fk([0.1, -1, 1.2, 0, 0.5, 0]), json.loads(out)["matrix"], atol=1e-9)
    short = armtraj.Robot.from_file(path, tip="link3")
    assert short.dof == 3
    with pytest.raises(armtraj.InputError, match="tip link 'hand' is not in the file"):
        armtraj.Robot.from_file(path, tip="hand")


def test_numeric_ik_returns_every_solution_of_a_ur5e_pose():
    robot = armtraj.Robot.from_file(str(SOURCE / "examples/robots/ur5e.urdf"))
    q = np.array([0.3, -1.2, 1.4, -1.6, -1.5, 0.4])
    sols = robot.ik(robot.fk(q), near=q)
    assert len(sols) >= 2
    np.testing.assert_allclose(sols[0], q, atol=1e-8)  # the nearest first
    for s in sols:
        np.testing.assert_allclose(robot.fk(s), robot.fk(q), atol=1e-8)

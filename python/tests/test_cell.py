"""Cells from Python: Task(..., cell=...), the certificate on every result, distance queries."""
import pickle

import numpy as np
import pytest

import armtraj
from conftest import SOURCE


def test_task_with_a_cell_certifies_every_result():
    t = armtraj.Task(armtraj.Robot.paper(), armtraj.Task.paper().waypoints, 1.5, 2.0, method="smooth",
                     smooth_jerk=20, cell=SOURCE / "examples" / "cells" / "foundry.yaml", clearance=0.005)
    assert t.has_cell and t.clearance == 0.005
    p = armtraj.plan(t)
    c = p.clearance
    assert c["status"] == "free" and c["collision_free"]
    assert 0.005 <= c["certified_m"] <= c["min_distance_m"]
    assert len(c["between"]) == 2
    # The closest pair's distance at the reported instant is what the query gives there.
    q = p.evaluate(c["time_s"])
    assert t.distance(q)["distance_m"] <= c["min_distance_m"] + 1e-9
    # Without a cell: no certificate.
    assert armtraj.plan(armtraj.Task.paper(), optimizer="gkso").clearance is None


def test_distance_and_bad_input(tmp_path):
    t = armtraj.Task.paper()
    with pytest.raises(armtraj.InputError, match="cell"):
        t.distance(np.zeros(6))
    bad = tmp_path / "bad.yaml"
    bad.write_text("objects:\n  - {name: a, shape: cone}\n", encoding="utf-8")
    with pytest.raises(armtraj.InputError, match="bad.yaml:2:.*'cone' is not a shape"):
        t.set_cell(bad)
    t.set_cell(SOURCE / "examples" / "cells" / "foundry.yaml")
    d = t.distance(np.asarray(t.waypoints[0]))
    assert d["distance_m"] > 0 and len(d["between"]) == 2
    with pytest.raises(ValueError, match="q"):
        t.distance(np.zeros(5))
    with pytest.raises(ValueError, match="finite"):
        t.distance(np.full(6, np.nan))
    with pytest.raises(armtraj.InputError, match="pickled"):
        pickle.dumps(t)
    t.set_cell(None)
    assert not t.has_cell
    assert pickle.loads(pickle.dumps(t)).name == t.name


def test_robot_pickles_keep_the_collision_geometry():
    for robot in (armtraj.Robot.paper(), armtraj.Robot.from_file(SOURCE / "examples" / "robots" / "ur5e.urdf")):
        copy = pickle.loads(pickle.dumps(robot))
        cell = SOURCE / "examples" / "cells" / "foundry.yaml"
        q = np.zeros(6)
        a = armtraj.Task(robot, np.array([q, q + 0.1, q + 0.2, q + 0.3]), 1.0, 1.0, cell=cell).distance(q + 0.1)
        b = armtraj.Task(copy, np.array([q, q + 0.1, q + 0.2, q + 0.3]), 1.0, 1.0, cell=cell).distance(q + 0.1)
        assert a == b


def test_avoid_from_python():
    t = armtraj.Task.from_file(SOURCE / "examples" / "ur5e_cell_task.yaml")
    t.avoid = True
    p = armtraj.plan(t)
    assert all(r.clearance["status"] == "free" for r in p.results)

"""Motion programs from Python: Task.program (stops, dwells, zones, LIN moves), Task.tcp_limits, Result.program."""
import pickle

import numpy as np
import pytest

import armtraj
from conftest import SOURCE


def test_zones_on_the_paper_task_beat_the_exact_pass():
    t = armtraj.Task.paper()
    t.method = "smooth"
    exact = armtraj.plan(t).total_time
    t.program = [{}, {"zone": 0.1}, {"zone": 0.1}, {}]
    assert [w["zone"] for w in t.program] == [0, 0.1, 0.1, 0]
    p = armtraj.plan(t)
    prog = p.program
    assert prog["within"] and prog["violation"] == ""
    assert p.total_time < exact == pytest.approx(prog["exact_cycle_s"])
    assert p.total_time < 3.2376
    for k in (1, 2):
        w = prog["waypoints"][k]
        q = p.evaluate(w["time_s"])
        assert np.linalg.norm(q - t.waypoints[k]) == pytest.approx(w["deviation"], abs=1e-12)
        assert w["deviation"] <= 0.1 + 1e-9  # the certificate's pass tolerance [rad]


def test_dwell_is_a_rest_and_pickle_keeps_the_program():
    t = armtraj.Task.paper()
    t.method = "smooth"
    t.program = [{}, {"dwell": 0.25}, {"stop": True}, {}]
    t2 = pickle.loads(pickle.dumps(t))
    assert t2.program == t.program
    p = armtraj.plan(t2)
    w = p.program["waypoints"][1]
    for dt in (0.0, 0.1, 0.25):
        for order in (1, 2):
            assert np.abs(p.evaluate(w["time_s"] + dt, order)).max() <= 1e-12


def test_lin_moves_from_a_task_file_and_bad_programs():
    t = armtraj.Task.from_file(SOURCE / "examples" / "ur5e_pick_place.yaml")
    assert t.tcp_limits["velocity"] == 0.25
    assert [w["move"] for w in t.program].count("lin") == 4
    p = armtraj.plan(t)
    assert p.within_limits
    for line in p.program["lin"]:
        assert line["deviation_m"] <= 1e-6 and line["peak_tcp_speed_m_s"] <= 0.25
    bad = armtraj.Task.paper()
    with pytest.raises(armtraj.InputError, match=r"waypoints.joint\[1\]: stop.*method that plans motion programs"):
        bad.program = [{}, {"stop": True}, {}, {}]
    bad.method = "smooth"
    with pytest.raises(armtraj.InputError, match=r"waypoints.joint\[2\].move: lin needs a pose"):
        bad.program = [{}, {}, {"move": "lin"}, {}]
    with pytest.raises(ValueError, match="unknown key 'radius'"):
        bad.program = [{}, {"radius": 0.1}, {}, {}]
    with pytest.raises(armtraj.InputError, match="tcp_limits.velocity"):
        bad.tcp_limits = {"velocity": -1.0}

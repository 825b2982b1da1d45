"""The online generator from Python: a moving start, a target change mid-motion, the brake, errors."""
import math

import numpy as np
import pytest

import armtraj


def make(period=0.001):
    return armtraj.Online([1.5, 1.0, 2.0], [3.0, 2.0, 4.0], [30.0, 20.0, 40.0], period=period)


def run(gen, q, v, a, cycles):
    states = []
    status = "working"
    for _ in range(cycles):
        status, q, v, a = gen.update(q, v, a)
        states.append((q, v, a))
        if status != "working":
            break
    return status, states


def test_reaches_the_target_and_replans_mid_motion_continuously():
    gen = make()
    q, v, a = np.zeros(3), np.zeros(3), np.zeros(3)
    gen.set_target([[0.5, 0.3, -0.2], [1.0, 0.6, -0.4]])
    status, states = run(gen, q, v, a, 300)
    assert status == "working"
    q, v, a = states[-1]
    assert np.any(np.abs(v) > 0.1)  # moving when the target changes
    gen.set_target([[-0.5, 0.2, 0.1]])
    status, after = run(gen, q, v, a, 20000)
    assert status == "finished"
    np.testing.assert_allclose(after[-1][0], [-0.5, 0.2, 0.1], atol=1e-9)
    # continuity across the re-plan: the first new setpoint is one period of jerk-limited motion away
    q1, v1, a1 = after[0]
    dt, J = 0.001, np.array([30.0, 20.0, 40.0])
    assert np.all(np.abs(a1 - a) <= J * dt * (1 + 1e-9) + 1e-9)
    assert np.all(np.abs(v1 - v - a * dt) <= J * dt**2 / 2 + 1e-9)
    assert np.all(np.abs(q1 - q - v * dt - a * dt**2 / 2) <= J * dt**3 / 6 + 1e-9)


def test_a_start_over_the_velocity_limit_is_braked():
    gen = make()
    gen.set_target([[3.0, 0.0, 0.0]])
    status, states = run(gen, np.zeros(3), np.array([3.0, 0.0, 0.0]), np.zeros(3), 20000)
    assert status == "finished"
    assert gen.report["braked"] == 1
    assert gen.report["brake"] == pytest.approx(0.1 + (3.0 - 1.5 - 3.0**2 / 60) / 3.0, rel=1e-12)
    speeds = [abs(s[1][0]) for s in states]
    late = speeds[int(gen.report["brake"] / 0.001) + 1 :]
    assert max(late) <= 1.5 * (1 + 1e-9)


def test_bad_input_is_named():
    with pytest.raises(armtraj.InputError, match="max_acceleration"):
        armtraj.Online([1.0, 1.0], [1.0], [1.0, 1.0])
    gen = make()
    with pytest.raises(armtraj.InputError, match=r"end_velocity\[0\]: 9"):
        gen.set_target([[1.0, 1.0, 1.0]], end_velocity=[9.0, 0.0, 0.0])
    with pytest.raises(armtraj.InputError, match="waypoints"):
        gen.set_target([[1.0, 1.0]])
    assert gen.update([0.0] * 3, [0.0] * 3, [0.0] * 3)[0] == "error"  # no target yet
    gen.set_target([[1.0, 1.0, 1.0]])
    assert gen.update([0.0, math.nan, 0.0], [0.0] * 3, [0.0] * 3)[0] == "error"
    with pytest.raises(armtraj.InputError, match="q: shape"):
        gen.update([0.0] * 2, [0.0] * 3, [0.0] * 3)


def test_replans_towards_one_target_warm_start_and_never_get_slower():
    rows = [[0.5, -0.4, 0.3], [-0.2, 0.6, 0.9], [0.8, 0.1, -0.5], [0.0, 0.0, 0.0]]
    durations = {}
    for warm in (False, True):
        gen = armtraj.Online([1.5, 1.0, 2.0], [3.0, 2.0, 4.0], [30.0, 20.0, 40.0], max_evaluations=3, warm_start=warm)
        gen.set_target(rows)
        seen = []
        for _ in range(8):
            assert gen.update(np.zeros(3), np.zeros(3), np.zeros(3))[0] == "working"
            seen.append(gen.duration)
            assert gen.report["warm_started"] in (False, True)
            gen.request_replan()
        durations[warm] = seen
        assert all(b <= a * (1 + 1e-12) for a, b in zip(seen, seen[1:]))
    assert len(set(durations[False])) == 1  # a cold re-plan repeats the first
    assert durations[True][0] == durations[False][0]
    assert durations[True][-1] <= durations[True][0]

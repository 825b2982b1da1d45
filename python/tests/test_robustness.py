"""Robustness round two (docs/reliability.md): property tests of the Python API with Hypothesis, and the Python
regressions of its defect classes (3, 7, 9, 11, 14).

Hypothesis drives every entry point with random shapes, dtypes, NaN/inf, huge integers and paths. The only
acceptable failures are ValueError (armtraj.InputError is one), TypeError and OverflowError whose message names the
argument; the interpreter never dies. The budget per property is ARMTRAJ_HYPOTHESIS_EXAMPLES (default 60 in
`make test`; `make soak` runs 10,000 examples in all). Seeded: the same derandomized examples on every run.
"""
import atexit
import math
import os
import shutil
import signal
import tempfile
import threading
import time

# Hypothesis keeps its caches in a folder: a temporary one of this run, never the checkout.
_STORAGE = tempfile.mkdtemp(prefix="armtraj-hypothesis-")
atexit.register(shutil.rmtree, _STORAGE, ignore_errors=True)
os.environ["HYPOTHESIS_STORAGE_DIRECTORY"] = _STORAGE

import numpy as np  # noqa: E402
import pytest  # noqa: E402
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from hypothesis.extra import numpy as hnp  # noqa: E402

import armtraj  # noqa: E402
from armtraj import optim  # noqa: E402

EXAMPLES = int(os.environ.get("ARMTRAJ_HYPOTHESIS_EXAMPLES", "60"))
PROPERTY = settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
                    suppress_health_check=list(HealthCheck))
ACCEPTED = (ValueError, TypeError, OverflowError)
ROBOT = armtraj.Robot.paper()
SMALL = dict(population=6, iterations=4)

# ---- strategies ----
floats = st.one_of(st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([0.0, -0.0, 5e-324, 1e308, -1e308]))
huge_ints = st.one_of(st.integers(min_value=-(2**70), max_value=2**70), st.sampled_from([0, 1, 2, -1, 2**62, 2**63,
                                                                                         2**64, -(2**63)]))
dtypes = st.sampled_from([np.float64, np.float32, np.float16, np.int64, np.int8, np.uint64, np.bool_, np.complex128])


@st.composite
def arrays(draw, max_dims=3):
    dtype = draw(dtypes)
    shape = draw(hnp.array_shapes(min_dims=0, max_dims=max_dims, min_side=0, max_side=7))
    if np.issubdtype(dtype, np.floating):
        elements = st.floats(allow_nan=True, allow_infinity=True, width=np.finfo(dtype).bits)
    elif np.issubdtype(dtype, np.complexfloating):
        elements = st.complex_numbers(allow_nan=True, allow_infinity=True)
    else:
        elements = None
    return draw(hnp.arrays(dtype, shape, elements=elements))


values = st.one_of(arrays(), floats, huge_ints, st.none(), st.text(max_size=5), st.lists(floats, max_size=7),
                   st.lists(st.lists(floats, max_size=7), max_size=4))
paths = st.one_of(st.text(max_size=40), st.binary(max_size=40).map(lambda b: b.decode("latin-1")),
                  st.sampled_from(["", ".", "/", "/dev/null", "/proc/self/mem", "x" * 5000, "a\0b", "/nonexistent/x"]))


def names_argument(err, names):
    text = str(err).lower()
    return any(n.lower() in text for n in names)


def call(fn, names):
    """fn() either returns or raises an accepted error naming one of `names`."""
    try:
        return fn()
    except ACCEPTED as e:
        assert names_argument(e, names), f"{type(e).__name__} names none of {names}: {e}"
        return None


# ---- properties ----
@PROPERTY
@given(values)
def test_fk_and_jacobian_take_any_input(q):
    for f in (ROBOT.fk, ROBOT.jacobian):
        out = call(lambda: f(q), ["q", "joint", "configuration"])
        if out is not None:
            assert np.all(np.isfinite(out))


@PROPERTY
@given(values, values)
def test_ik_takes_any_pose_and_near(pose, near):
    out = call(lambda: ROBOT.ik(pose, near=near), ["pose", "near"])
    if out is not None:
        for q in out:
            assert np.all(np.isfinite(q))
            assert np.allclose(ROBOT.fk(q), np.asarray(pose, dtype=float), atol=1e-6)


@PROPERTY
@given(values, values, values, huge_ints, huge_ints, huge_ints, st.sampled_from(["spline353", "smooth", "x", ""]))
def test_task_takes_any_arguments(waypoints, velocity, acceleration, seed, population, iterations, method):
    call(lambda: armtraj.Task(ROBOT, waypoints, velocity, acceleration, seed=seed, population=population,
                              iterations=iterations, method=method),
         ["waypoints", "velocity", "acceleration", "seed", "population", "iterations", "method", "limits", "joint"])


@PROPERTY
@given(st.lists(st.lists(st.floats(-1.5, 1.5), min_size=6, max_size=6), min_size=2, max_size=4),
       st.floats(0.05, 3), st.floats(0.05, 6), st.sampled_from(["spline353", "smooth", "stop", "bspline"]))
def test_reachable_tasks_plan_and_every_number_is_finite(waypoints, v, a, method):
    try:
        task = armtraj.Task(ROBOT, waypoints, v, a, method=method, **SMALL)
        p = armtraj.plan(task)
    except armtraj.InputError as e:  # identical waypoints or unreachable: a named input error
        assert names_argument(e, ["waypoints", "limits", "range", "joint"]), str(e)
        return
    for part in p.sample():
        assert np.all(np.isfinite(part))
    assert math.isfinite(p.total_time) and p.total_time > 0


@pytest.fixture(scope="module")
def paper_plan():
    return armtraj.plan(armtraj.Task.paper(), optimizer="pso")


@PROPERTY
@given(t=values, order=huge_ints, period=st.one_of(floats, st.none()))
def test_plan_queries_take_any_input(paper_plan, t, order, period):
    call(lambda: paper_plan.evaluate(t, order=order), ["t", "order"])
    out = call(lambda: paper_plan.sample(period), ["period"])
    if out is not None:
        for part in out:
            assert np.all(np.isfinite(part))


@PROPERTY
@given(values, huge_ints, huge_ints, huge_ints, st.one_of(huge_ints, st.none()))
def test_minimize_takes_any_bounds_and_budget(bounds, population, iterations, seed, max_evaluations):
    r = call(lambda: optim.minimize(lambda x: float(np.sum(np.asarray(x) ** 2)), bounds, population=population,
                                    iterations=min(iterations, 20) if isinstance(iterations, int) else iterations,
                                    seed=seed, max_evaluations=max_evaluations),
             ["bounds", "population", "iterations", "seed", "max_evaluations", "bound"])
    if r is not None:
        b = np.asarray(bounds, dtype=float)
        assert np.all(np.isfinite(r.x)) and np.all(r.x >= b[:, 0]) and np.all(r.x <= b[:, 1])


@PROPERTY
@given(paths)
def test_files_take_any_path(tmp_path_factory, path):
    cwd = os.getcwd()
    os.chdir(tmp_path_factory.mktemp("paths"))
    try:
        for f in (armtraj.Robot.from_file, armtraj.Task.from_file):
            call(lambda: f(path), ["path", path[:20] if path else "empty", "file", "folder", "nul"])
    finally:
        os.chdir(cwd)


# ---- regressions of the defect classes ----
def test_robustness03_population_beyond_the_cap_is_an_overflow_error_not_a_crash():
    with pytest.raises(OverflowError, match="population"):
        optim.minimize(lambda x: 0.0, [(-1, 1)] * 2, population=2**62)
    with pytest.raises(OverflowError, match="population"):
        armtraj.Task(ROBOT, [[0] * 6, [0.5] * 6], 1.0, 2.0, population=6148914691236517206)


def test_robustness07_ik_refuses_nan_near_and_non_rigid_poses():
    pose = ROBOT.fk([0.1, -0.3, 0.4, 0.2, 0.5, -0.1])
    with pytest.raises(ValueError, match="near"):
        ROBOT.ik(pose, near=[math.nan] * 6)
    scaled = pose.copy()
    scaled[:3, :3] *= 3
    with pytest.raises(ValueError, match="pose"):
        ROBOT.ik(scaled)


def test_robustness09_sampling_beyond_memory_is_a_value_error_naming_period(paper_plan):
    with pytest.raises(ValueError, match="period.*GB"):
        paper_plan.sample(1e-12)


def test_robustness09_ctrl_c_interrupts_a_long_plan():
    w = np.zeros((5, 6))
    w[1], w[2], w[3], w[4] = 0.5, 0.2, 0.6, 0.1
    task = armtraj.Task(ROBOT, w, 1.0, 2.0, population=2000, iterations=100000, optimizers=["pso"])
    timer = threading.Timer(1.0, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    start = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        armtraj.plan(task)  # ≈ 10^8 evaluations: minutes without the interrupt
    assert time.monotonic() - start < 60
    timer.join()
    assert armtraj.plan(armtraj.Task(ROBOT, w, 1.0, 2.0, **SMALL)).total_time > 0  # the next plan is not interrupted


def test_robustness11_unbounded_boxes_are_refused():
    with pytest.raises(ValueError, match="width overflows"):
        optim.minimize(lambda x: float(x @ x), [(-1e308, 1e308)] * 2)


def test_robustness14_seed_caps_float32_limits_and_cast_errors():
    w = [[0] * 6, [0.5] * 6]
    with pytest.raises(OverflowError, match="seed"):
        armtraj.Task(ROBOT, w, 1.0, 2.0, seed=2**63)
    t = armtraj.Task(ROBOT, w, np.float32(1.0), np.float32(2.0))  # numpy scalars are numbers
    assert t.limits["velocity"][0] == pytest.approx(1.0)
    with pytest.raises(TypeError, match="velocity"):
        armtraj.Task(ROBOT, w, "fast", 2.0)
    with pytest.raises((TypeError, ValueError), match="waypoints"):
        armtraj.Task(ROBOT, [["a"] * 6, [0.5] * 6], 1.0, 2.0)

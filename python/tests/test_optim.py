"""armtraj.optim.minimize on classic problems: the minimum of a shifted sphere and of Rosenbrock in 2–10 D,
deterministic per seed, batch and point-wise calls alike, NaN as infeasible, and exceptions raised in f propagate."""
import numpy as np
import pytest

import armtraj
from armtraj import optim


@pytest.mark.parametrize("dim", [2, 5, 10])
@pytest.mark.parametrize("algorithm", ["gkso", "ipso"])
def test_shifted_sphere(dim, algorithm):
    shift = np.linspace(-0.7, 0.9, dim)
    r = optim.minimize(lambda x: float(np.sum((x - shift) ** 2)), [[-2, 2]] * dim, algorithm=algorithm,
                       population=40, iterations=200, seed=1)
    assert r.fun < 1e-6 and np.allclose(r.x, shift, atol=1e-3)
    assert r.convergence.shape == (r.iterations,) and np.all(np.diff(r.convergence) <= 0)


@pytest.mark.parametrize("dim", [2, 5])
def test_rosenbrock_batch(dim):
    def rosen(X):
        return np.sum(100 * (X[:, 1:] - X[:, :-1] ** 2) ** 2 + (1 - X[:, :-1]) ** 2, axis=1)

    r = optim.minimize(rosen, [[-2, 2]] * dim, algorithm="gkso", population=60, iterations=600, seed=2, batch=True)
    assert r.fun < 1e-3 and np.allclose(r.x, 1, atol=0.05)


def test_deterministic_per_seed_and_batch_equals_pointwise():
    f = lambda x: float(np.sum(np.abs(x - 0.25)))  # noqa: E731
    fb = lambda X: np.sum(np.abs(X - 0.25), axis=1)  # noqa: E731
    a = optim.minimize(f, [[-1, 1]] * 4, algorithm="pso", seed=7)
    b = optim.minimize(f, [[-1, 1]] * 4, algorithm="pso", seed=7)
    c = optim.minimize(fb, [[-1, 1]] * 4, algorithm="pso", seed=7, batch=True)
    d = optim.minimize(f, [[-1, 1]] * 4, algorithm="pso", seed=8)
    assert a.fun == b.fun and np.array_equal(a.x, b.x) and np.array_equal(a.convergence, b.convergence)
    assert a.fun == c.fun and np.array_equal(a.x, c.x)
    assert not np.array_equal(a.x, d.x)


def test_nan_is_infeasible():
    r = optim.minimize(lambda x: float("nan") if x[0] < 0.5 else float(x[0]), [[0, 1]], seed=1)
    assert 0.5 <= r.fun < 0.51


def test_an_exception_in_f_propagates_as_itself():
    class Boom(RuntimeError):
        pass

    calls = []

    def f(x):
        calls.append(1)
        if len(calls) == 17:
            raise Boom("from the objective")
        return float(np.sum(x ** 2))

    with pytest.raises(Boom, match="from the objective"):
        optim.minimize(f, [[-1, 1]] * 3, seed=1)
    assert len(calls) == 17, "no evaluation after the exception"


def test_bad_arguments_are_value_errors():
    with pytest.raises(ValueError, match="algorithm"):
        optim.minimize(lambda x: 0.0, [[0, 1]], algorithm="anneal")
    with pytest.raises(ValueError, match="population"):
        optim.minimize(lambda x: 0.0, [[0, 1]], population=1)
    with pytest.raises(ValueError, match="bound"):
        optim.minimize(lambda x: 0.0, [[1, 0]])
    assert optim.algorithms() == ["gkso", "pso", "ipso"]
    assert armtraj.__version__.count(".") == 2

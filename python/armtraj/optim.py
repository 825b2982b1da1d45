"""The metaheuristics of armtraj (GKSO, PSO, I-PSO) on your own box-bounded problems."""
from ._armtraj import optim as _optim

OptimizeResult = _optim.OptimizeResult
minimize = _optim.minimize
algorithms = _optim.algorithms

__all__ = ["OptimizeResult", "minimize", "algorithms"]

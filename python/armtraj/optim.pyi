from typing import Callable

import numpy as np
import numpy.typing as npt

class OptimizeResult:
    algorithm: str
    x: npt.NDArray[np.float64]
    fun: float
    nfev: int
    nit: int
    success: bool
    status: int
    message: str
    evaluations: int  # the same as nfev
    iterations: int  # the same as nit
    convergence: npt.NDArray[np.float64]

def minimize(
    f: Callable[[npt.NDArray[np.float64]], float | npt.ArrayLike],
    bounds: npt.ArrayLike,
    *,
    algorithm: str = "gkso",
    population: int = 50,
    iterations: int = 50,
    seed: int = 1,
    batch: bool = False,
    max_evaluations: int | None = None,
) -> OptimizeResult: ...
def algorithms() -> list[str]: ...

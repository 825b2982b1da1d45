#!/usr/bin/env python3
"""Overhead of the Python module: armtraj.plan() of the paper task from Python against the same run_plan called in
a C++ loop (armtraj._plan_times_ms), medians over repeats, interleaved so machine load affects both alike.

    PYTHONPATH=build/release/python python3 bench/python_overhead.py [repeats]
"""
import statistics
import sys
import time

import armtraj


def main() -> int:
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 30
    task = armtraj.Task.paper()
    py_ms, cpp_ms = [], []
    for _ in range(repeats):
        t0 = time.perf_counter()
        armtraj.plan(task)
        py_ms.append(1000 * (time.perf_counter() - t0))
        cpp_ms += armtraj._plan_times_ms(task, 1)
    a, b = statistics.median(py_ms), statistics.median(cpp_ms)
    print(f"paper task, 3 optimizers, {repeats} repeats: Python median {a:.2f} ms, C++ median {b:.2f} ms, "
          f"ratio {a / b:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/python3
"""The Python module's cost per call of Simulation.step(1): a run stepped one step per call
against the same run stepped in one call of N steps, measured in the same process, five times
(median and range). Run by make bench; PYTHONPATH=build/python /usr/bin/python3 bench/python_step.py"""
import statistics
import sys
import time

import fracdem

N = 100_000


def scenario(n):
    """n grains in free flight (no contact, no wall): a step costs the engine its least."""
    return {"name": "flight", "dimension": 3, "time": {"end": 1.0, "step": 1e-6},
            "contact": {"law": "spring-dashpot", "stiffness": 1e3, "damping": 0.0},
            "particles": [{"radius": 1e-3, "mass": 1e-5, "position": [0.01 * k, 0.0, 0.0], "velocity": [0.1, 0, 0]}
                          for k in range(n)]}


def per_step(sim, calls, n):
    t0 = time.perf_counter()
    for _ in range(calls):
        sim.step(n)
    return (time.perf_counter() - t0) / (calls * n)


def main():
    for n, hold in [(1, False), (1, True), (100, False)]:
        over, chunk = [], []
        for _ in range(5):
            sim = fracdem.Simulation(scenario(n), keep_events=False)
            view = sim.positions if hold else None
            a = per_step(sim, 1, N)
            b = per_step(sim, N, 1)
            over.append((b - a) * 1e6)
            chunk.append(a * 1e6)
            del view
        print(f"{n:4d} particles{', a view held' if hold else '':14s}: step(1) costs "
              f"{statistics.median(over):.3f} us more than a step inside step({N}) "
              f"(range {min(over):.3f} to {max(over):.3f}; a step itself {statistics.median(chunk):.3f} us)")
    return 0


if __name__ == "__main__":
    sys.exit(main())

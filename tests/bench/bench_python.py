#!/usr/bin/env python3
"""Python's costs, each against a baseline measured in the same run (figures, never checks):

- catsim.Host.step(1) from Python against the same host's ticks run by C++ (step(N)): the
  overhead of one call, on the paper's scenario;
- the paper's run with the tutorial's law in Python (plugin python) against the velocity_control
  plugin: wall time of catsim-host, best of the repeats;
- catsim.gym.RingRoadEnv: env steps a second on one core (22 cars; the kinematic car, its
  default, and Bullet), and a VectorEnv of 2 against one env.

    PYTHONPATH=build/python /usr/bin/python3 tests/bench/bench_python.py [--quick]
"""
import argparse
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

import catsim
from catsim.gym import RingRoadEnv, VectorEnv

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("CATSIM_BUILD_DIR", ROOT / "build"))
PAPER = ROOT / "configs" / "paper_velocity_control.yaml"


def step_overhead(rounds, n, out):
    """(µs per Python step(1) call, µs per tick in C++, extra µs per call)"""
    with catsim.Host(str(PAPER), args={"out": out}, broker=False, quiet=True) as h:
        h.step(100)
        py, cpp = [], []
        for _ in range(rounds):
            t = time.perf_counter()
            for _ in range(n):
                h.step(1)
            py.append((time.perf_counter() - t) / n)
            t = time.perf_counter()
            h.step(n)
            cpp.append((time.perf_counter() - t) / n)
    p, c = min(py) * 1e6, min(cpp) * 1e6
    return p, c, p - c


def paper_run(controller, out):
    t = time.perf_counter()
    r = subprocess.run([str(BUILD / "bin" / "catsim-host"), str(PAPER), f"controller:={controller}", f"out:={out}"],
                       capture_output=True, text=True, env=dict(os.environ, PYTHONPATH=str(BUILD / "python")))
    if r.returncode != 0:
        sys.exit(f"bench_python: catsim-host failed: {r.stderr.strip()}")
    return time.perf_counter() - t


def env_rate(steps, n_envs, **ring):
    kw = dict(warmup=20.0, horizon=10**9, **ring)
    if n_envs == 1:
        with RingRoadEnv(**kw) as env:
            env.reset(seed=1)
            t = time.perf_counter()
            for k in range(steps):
                env.step([0.1 * np.sin(k * 0.1)])
            return steps / (time.perf_counter() - t)
    venv = VectorEnv(lambda: RingRoadEnv(**kw), n_envs)
    venv.reset(seed=1)
    t = time.perf_counter()
    for k in range(steps):
        venv.step(np.full((n_envs, 1), 0.1 * np.sin(k * 0.1)))
    rate = steps * n_envs / (time.perf_counter() - t)
    venv.close()
    return rate


def kernel_ceiling(steps):
    """two rings stepped at once by C++ threads, no Python between: what 2 cores give the kernel"""
    import catsim._catsim as c
    envs = [RingRoadEnv(warmup=20.0, horizon=10**9) for _ in range(2)]
    for e in envs:
        e.reset(seed=1)
    hosts = [e._host for e in envs]
    t = time.perf_counter()
    for _ in range(steps):
        c._vector_step(hosts[:1], [10], [None], [[]])
    one = time.perf_counter() - t
    t = time.perf_counter()
    for _ in range(steps):
        c._vector_step(hosts, [10, 10], [None, None], [[], []])
    two = time.perf_counter() - t
    for e in envs:
        e.close()
    return 2 * one / two


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quick", action="store_true", help="a short run (the suite's: it only checks that it runs)")
    a = p.parse_args()
    rounds, n, repeats, steps = (2, 200, 1, 50) if a.quick else (5, 2000, 3, 1000)
    with tempfile.TemporaryDirectory() as d:
        py, cpp, extra = step_overhead(rounds, n, os.path.join(d, "steps"))
        print(f"Host.step(1) from Python: {py:.1f} us a call; the same ticks from C++: {cpp:.1f} us a tick; "
              f"overhead {extra:.1f} us a step (target <= 20 us)")
        walls = {c: [] for c in ("velocity_control", "python")}
        for i in range(repeats):
            for c in walls:
                walls[c].append(paper_run(c, os.path.join(d, f"{c}{i}")))
        wc, wp = min(walls["velocity_control"]), min(walls["python"])
        print(f"paper run: C++ plugin {wc:.2f} s, Python controller {wp:.2f} s: Python at {wc / wp:.2f}x the C++ "
              f"plugin's speed (target >= 0.5x)")
    bullet = dict(vehicle_model="bullet", step=0.01)
    for name, ring in (("the kinematic car, one 0.1 s tick a step", {}), ("Bullet, ten 10 ms ticks a step", bullet)):
        one = env_rate(steps, 1, **ring)
        two = env_rate(steps, 2, **ring)
        print(f"RingRoadEnv (22 cars, {name}): {one:.0f} env steps/s on one core (target with the fast model: "
              f">= 2000); VectorEnv of 2: {two:.0f}, {two / one:.2f}x one env on {os.cpu_count()} cores "
              f"(target >= 1.7x)")
    print(f"the kernel alone, two kinematic rings stepped 1 s at a time on two C++ threads: {kernel_ceiling(steps):.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())

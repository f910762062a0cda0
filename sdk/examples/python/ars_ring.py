#!/usr/bin/env python3
"""Trains car0 of the ring road to damp the stop-and-go wave: a linear policy (with a constant
term) found by Augmented Random Search (Mania et al. 2018, V2: observations normalised by their
running mean and standard deviation), in numpy alone, on catsim.gym's RingRoadEnv; the policy goes to
OUT/policy.npz (evaluate.py runs it in configs/ring_road.yaml), the learning curve to
OUT/training.json.

    PYTHONPATH=build/python /usr/bin/python3 sdk/examples/python/ars_ring.py --out runs/ars

Each iteration runs 2 x directions episodes at once in one VectorEnv (its rings spread over
the cores), all on the iteration's seed (they differ by the policy alone).
"""
import argparse
import json
import os
import sys
import time

import numpy as np

import catsim
from catsim.gym import RingRoadEnv, VectorEnv

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from ring_policy import act  # noqa: E402  (the controller's own formula: one place)


class RunningStat:
    """mean and standard deviation of the observations seen (Welford)"""

    def __init__(self, n):
        self.count, self.mean, self.m2 = 0, np.zeros(n), np.zeros(n)

    def add(self, xs):
        for x in xs:
            self.count += 1
            d = x - self.mean
            self.mean += d / self.count
            self.m2 += d * (x - self.mean)

    @property
    def std(self):
        if self.count < 2:
            return np.ones_like(self.mean)
        return np.maximum(np.sqrt(self.m2 / (self.count - 1)), 1e-3)


def rollouts(venv, policies, mean, std, seeds):
    """the return of each env under its policy (one episode each), and the observations seen"""
    obs, _ = venv.reset(seed=seeds)
    n = venv.num_envs
    total = np.zeros(n)
    done = np.zeros(n, dtype=bool)
    seen = []
    while not done.all():
        seen.append(obs[~done])
        actions = np.array([act(M, mean, std, o) for M, o in zip(policies, obs)])
        obs, r, term, trunc, _ = venv.step(actions)
        total += np.where(done, 0.0, r)
        done |= term | trunc
    return total, np.concatenate(seen)


def evaluate(venv, M, mean, std, seeds):
    """the mean return of policy M over one episode on each seed (one env each)"""
    returns, _ = rollouts(venv, [M] * venv.num_envs, mean, std, seeds)
    return float(returns.mean())


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default="runs/ars", help="folder of policy.npz and training.json")
    p.add_argument("--iterations", type=int, default=12)
    p.add_argument("--directions", type=int, default=8, help="directions sampled per iteration")
    p.add_argument("--top", type=int, default=4, help="best directions kept")
    p.add_argument("--step-size", type=float, default=0.1)
    p.add_argument("--noise", type=float, default=0.1, help="exploration noise in parameter space")
    p.add_argument("--warmup", type=float, default=200.0, help="s before the agent acts")
    p.add_argument("--horizon", type=int, default=1500, help="agent steps (0.1 s) per episode")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--eval-episodes", type=int, default=4, help="new rings the result is evaluated on")
    p.add_argument("--ring", nargs="*", default=[], metavar="NAME:=VALUE", help="ring scenario args")
    a = p.parse_args(argv)
    if not (1 <= a.top <= a.directions):
        p.error("--top must be from 1 to --directions")
    ring = {}
    for kv in a.ring:
        if ":=" not in kv:
            p.error(f"--ring: expected NAME:=VALUE, got {kv!r}")
        k, v = kv.split(":=", 1)
        ring[k] = v
    env_kwargs = dict(warmup=a.warmup, horizon=a.horizon, **ring)
    rng = np.random.default_rng(a.seed)
    probe = RingRoadEnv(**env_kwargs)
    dim = probe.observation_space.shape[0]
    M = np.zeros((1, dim + 1))  # the last column: a constant term
    stat = RunningStat(dim)
    venv = VectorEnv(lambda: RingRoadEnv(**env_kwargs), 2 * a.directions, autoreset=False)
    log = []
    t0 = time.time()
    for it in range(a.iterations):
        deltas = rng.standard_normal((a.directions, 1, dim + 1))
        mean, std = stat.mean.copy(), stat.std.copy()
        policies = [M + a.noise * d for d in deltas] + [M - a.noise * d for d in deltas]
        # one ring (seed) for every direction of an iteration: they differ by the policy alone
        seeds = [a.seed * 100003 + it] * (2 * a.directions)
        returns, seen = rollouts(venv, policies, mean, std, seeds)
        stat.add(seen)
        r_pos, r_neg = returns[:a.directions], returns[a.directions:]
        best = np.argsort(-np.maximum(r_pos, r_neg))[:a.top]
        sigma = np.std(np.concatenate([r_pos[best], r_neg[best]])) or 1.0
        M = M + a.step_size / (a.top * sigma) * np.sum((r_pos[best] - r_neg[best])[:, None, None] * deltas[best], axis=0)
        log.append({"iteration": it + 1, "mean_return": float(returns.mean()), "best_return": float(returns.max()),
                    "wall_s": time.time() - t0, "M": M.tolist()})
        print(f"iteration {it + 1}/{a.iterations}: mean return {returns.mean():.1f}, best {returns.max():.1f}, "
              f"M {np.round(M, 3).tolist()} ({time.time() - t0:.0f} s)", flush=True)
    venv.close()
    # the policy against no policy at all (a = 0), on rings training never saw
    eval_seeds = [a.seed * 100003 + 99991 + k for k in range(a.eval_episodes)]
    evenv = VectorEnv(lambda: RingRoadEnv(**env_kwargs), a.eval_episodes, autoreset=False)
    before = evaluate(evenv, np.zeros_like(M), stat.mean, stat.std, eval_seeds)
    after = evaluate(evenv, M, stat.mean, stat.std, eval_seeds)
    evenv.close()
    print(f"mean return on {a.eval_episodes} new rings: {before:.1f} with a = 0, {after:.1f} with the policy")
    os.makedirs(a.out, exist_ok=True)
    cfg = probe.config
    path = os.path.join(a.out, "policy.npz")
    tmp = path + ".part.npz"
    np.savez(tmp, M=M, mean=stat.mean, std=stat.std, max_speed=cfg["max_speed"], max_accel=cfg["max_accel"],
             max_decel=cfg["max_decel"], safe_speed=float(cfg["safe_speed"]), safe_decel=cfg["safe_decel"])
    os.replace(tmp, path)
    with open(os.path.join(a.out, "training.json.part"), "w") as f:
        json.dump({"args": vars(a), "training_s": time.time() - t0, "iterations": log,
                   "evaluation": {"seeds": eval_seeds, "return_zero_policy": before, "return_policy": after}}, f,
                  indent=1)
    os.replace(os.path.join(a.out, "training.json.part"), os.path.join(a.out, "training.json"))
    probe.close()
    print(f"policy: {path} ({time.time() - t0:.0f} s of training)")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except catsim.Error as e:
        print(f"ars_ring: {e}", file=sys.stderr)
        sys.exit(1)

#!/usr/bin/env python3
"""Runs a policy ars_ring.py saved in configs/ring_road.yaml (car0 a `python` controller:
ring_policy.py's LinearPolicy) and prints its traffic summary next to the humans alone (IDM)
and FollowerStopper, the three rings on the same seed, in one process, side by side.

    PYTHONPATH=build/python /usr/bin/python3 sdk/examples/python/evaluate.py runs/ars/policy.npz

Exit 0 when the policy cuts the speed spread (standard deviation of every car's speed after
the warm-up) by at least --cut against the humans alone, with no collision; 1 otherwise.
"""
import argparse
import json
import os
import sys
from concurrent.futures import ThreadPoolExecutor

import catsim

HERE = os.path.dirname(os.path.abspath(__file__))
RING = os.path.join(HERE, "..", "..", "..", "configs", "ring_road.yaml")
COLUMNS = [("speed_std_mps", "speed sd m/s"), ("speed_mean_mps", "mean m/s"), ("min_gap_m", "min gap m"),
           ("hard_braking_events", "hard brakes"), ("collisions", "collisions"),
           ("fuel_proxy_kj_per_km", "fuel kJ/km")]


def run(name, args, out):
    args = dict(args, out=os.path.join(out, name))
    with catsim.Host(os.path.abspath(RING), args=args, broker=False, quiet=True) as h:
        h.run()
    with open(os.path.join(out, name, "summary.json")) as f:
        return name, json.load(f)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("policy", help="the policy.npz ars_ring.py saved")
    p.add_argument("--out", default=None, help="where the three runs go (default: beside the policy)")
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--cut", type=float, default=0.5, help="the speed spread's cut the policy must reach")
    p.add_argument("--ring", nargs="*", default=[], metavar="NAME:=VALUE", help="ring scenario args")
    a = p.parse_args(argv)
    out = a.out or os.path.join(os.path.dirname(os.path.abspath(a.policy)), "evaluation")
    base = {"seed": a.seed}
    for kv in a.ring:
        k, _, v = kv.partition(":=")
        base[k] = v
    runs = {"humans (IDM)": {"av_controller": "none"},
            "FollowerStopper": {"av_controller": "follower_stopper"},
            "learned policy": {"av_controller": "python", "policy": os.path.abspath(a.policy)}}
    with ThreadPoolExecutor(max_workers=len(runs)) as pool:
        jobs = [pool.submit(run, n.split(" ")[0].lower(), dict(base, **r), out) for n, r in runs.items()]
        results = dict(zip(runs, (j.result()[1] for j in jobs)))
    first = next(iter(results.values()))
    print(f"ring road: {first['cars']} cars, {first['circumference_m']:.0f} m, after a {first['warmup_s']:.0f} s "
          f"warm-up, {first['measured_s']:.0f} s measured (seed {a.seed})")
    print(f"{'':18}" + "".join(f"{t:>14}" for _, t in COLUMNS))
    for name, s in results.items():
        print(f"{name:18}" + "".join(f"{s[k]:>14.2f}" if isinstance(s[k], float) else f"{s[k]:>14}"
                                     for k, _ in COLUMNS))
    humans, learned = results["humans (IDM)"], results["learned policy"]
    cut = 1 - learned["speed_std_mps"] / humans["speed_std_mps"]
    ok = cut >= a.cut and learned["collisions"] == 0
    print(f"the policy cuts the speed spread by {cut:.0%} against the humans alone "
          f"({'at least' if cut >= a.cut else 'less than'} {a.cut:.0%}), {learned['collisions']} collisions")
    return 0 if ok else 1


if __name__ == "__main__":
    try:
        sys.exit(main())
    except catsim.Error as e:
        print(f"evaluate: {e}", file=sys.stderr)
        sys.exit(1)

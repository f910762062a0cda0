#!/usr/bin/env python3
"""Makes data/leader_speed.csv: a leader car's speed in stop-and-go urban traffic.

    /usr/bin/python3 tools/leader_profile.py [--seed 7] [--length 300] [--out data/leader_speed.csv]

The same seed gives the same file, byte for byte (Python's own random module; no
third-party package). Columns: Time (s, every 0.1 s from 0) and speed (m/s).

How it is made: the leader goes through a random sequence of episodes, the kind a
car in congested city traffic sees:
  - stop: brake to a standstill and wait 4-20 s (a light, a queue);
  - crawl: creep at 0.8-2.5 m/s for 6-20 s (the tail of a queue);
  - cruise: drive at 3.0-5.5 m/s for 10-35 s, with a slow random wander of
    +-0.25 m/s (an Ornstein-Uhlenbeck process, time constant 4 s);
  - slowdown: drop to 1-2.5 m/s for 3-8 s and go on (a wave passing through).
Speed changes are smooth, as a driver makes them: acceleration at most 1.5 m/s^2,
braking at most 2.5 m/s^2, jerk at most 1.2 m/s^3. It begins and ends at rest.

Speeds stay below about 6 m/s: the tutorial's law with r = 2.5 follows a leader
up to 2 r / (1 - 0.5) ... = 5 m/s at its 30 m headway (see plugins/velocity_control).
"""
import argparse
import math
import random

DT = 0.1
A_MAX, B_MAX, JERK = 1.5, 2.5, 1.2


def episodes(rng, length):
    """(kind, target speed m/s, seconds) until `length` seconds are filled"""
    t = 0.0
    out = [("wait", 0.0, 5.0)]
    t += 5.0
    kinds = ["cruise", "stop", "cruise", "slowdown", "crawl", "cruise", "stop"]
    while t < length - 25:
        k = rng.choice(kinds)
        if k == "stop":
            out.append(("stop", 0.0, rng.uniform(4, 20)))
        elif k == "crawl":
            out.append(("crawl", rng.uniform(0.8, 2.5), rng.uniform(6, 20)))
        elif k == "cruise":
            out.append(("cruise", rng.uniform(3.0, 5.5), rng.uniform(10, 35)))
        else:
            out.append(("slowdown", rng.uniform(1.0, 2.5), rng.uniform(3, 8)))
        t += out[-1][2]
    out.append(("stop", 0.0, max(length - t, 10.0)))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seed", type=int, default=7)
    ap.add_argument("--length", type=float, default=300.0, help="seconds (at least 60)")
    ap.add_argument("--out", default="data/leader_speed.csv")
    a = ap.parse_args()
    if a.length < 60:
        ap.error("--length: at least 60 s")
    rng = random.Random(a.seed)
    v = acc = wander = 0.0
    rows = []
    t = 0.0
    for kind, target, seconds in episodes(rng, a.length):
        end = t + seconds
        while t < end - 1e-9 and t < a.length - 1e-9:
            # braking for a stop aims a little below zero, so the car comes to rest and stays
            goal = -0.5 if target == 0.0 else target
            if kind == "cruise":
                # Ornstein-Uhlenbeck wander around the cruise speed
                wander += -wander / 4.0 * DT + 0.25 * math.sqrt(2 * DT / 4.0) * rng.gauss(0, 1)
                goal = target + wander
            # a driver's acceleration toward the goal: proportional, within comfort and jerk limits
            want = max(-B_MAX, min(A_MAX, 0.6 * (goal - v)))
            acc += max(-JERK * DT, min(JERK * DT, want - acc))
            v = max(0.0, v + acc * DT)
            if v == 0.0 and acc < 0:
                acc = 0.0  # at rest, the brakes hold
            rows.append((t, v))
            t = round(t + DT, 10)
    # the end: come to rest
    while rows[-1][1] > 0.0:
        acc += max(-JERK * DT, min(JERK * DT, -B_MAX - acc))
        v = max(0.0, v + acc * DT)
        rows.append((t, v))
        t = round(t + DT, 10)
    rows.append((t, 0.0))
    with open(a.out, "w", newline="\n") as f:
        f.write("Time,speed\n")
        for t, v in rows:
            f.write(f"{t:.1f},{v:.3f}\n")
    peak = max(v for _, v in rows)
    stops = sum(1 for i in range(1, len(rows)) if rows[i][1] == 0.0 and rows[i - 1][1] > 0.0)
    print(f"{a.out}: {len(rows)} rows, {rows[-1][0]:.1f} s, peak {peak:.2f} m/s, {stops} stops (seed {a.seed})")


if __name__ == "__main__":
    main()

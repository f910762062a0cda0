#!/usr/bin/python3
"""A leader's stop-and-go speed profile for the paper's experiment (velinjector's CSV: Time,speed):
one sine hump up to 4 m/s over SECONDS, at rest at both ends, a row every 0.1 s.

    stop_and_go.py OUT.csv [SECONDS]      (default 40)
"""
import math
import sys

T = float(sys.argv[2]) if len(sys.argv) > 2 else 40.0
with open(sys.argv[1], "w") as f:
    f.write("Time,speed\n")
    for i in range(int(round(T * 10)) + 1):
        t = i * 0.1
        v = max(0.0, 4.0 * math.sin(math.pi * t / (T / 2))) if t < T else 0.0
        f.write(f"{t:.1f},{v:.3f}\n")

#!/usr/bin/env python3
"""The fast car at traffic scale against SUMO, the traffic peer, side by side in one run:
the ring road (22, 220, 1000 IDM cars at the default ring's density) with catsim's kinematic
car at SUMO's 0.1 s step, and catsim's Bullet car at 10 ms for scale; whole command against
whole command (start-up included), best of the repeats. SUMO (Debian's `sumo`) is the peer
for this benchmark only: skipped when absent.

    /usr/bin/python3 tests/bench/bench_traffic.py [--quick]
"""
import argparse
import math
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD = pathlib.Path(os.environ.get("CATSIM_BUILD_DIR", ROOT / "build"))
RING = ROOT / "configs" / "ring_road.yaml"
SPACING = 260 / 22  # m a car, the default ring's


def timed(argv, cwd=None):
    t = time.perf_counter()
    r = subprocess.run(argv, capture_output=True, text=True, cwd=cwd)
    if r.returncode != 0:
        sys.exit(f"bench_traffic: {argv[0]} failed: {(r.stderr or r.stdout).strip()[-400:]}")
    return time.perf_counter() - t


def sumo_ring(d, n, duration):
    """a ring of four quarter arcs, one looped route, n IDM cars evenly spaced (the reference's set-up)"""
    c = n * SPACING
    r = c / (2 * math.pi)
    nodes = "".join(f'<node id="n{i}" x="{r * math.cos(i * math.pi / 2):.3f}" y="{r * math.sin(i * math.pi / 2):.3f}"/>'
                    for i in range(4))
    edges = []
    for i in range(4):
        shape = " ".join(f"{r * math.cos(a):.3f},{r * math.sin(a):.3f}"
                         for a in (i * math.pi / 2 + k * math.pi / 2 / 16 for k in range(17)))
        edges.append(f'<edge id="e{i}" from="n{i}" to="n{(i + 1) % 4}" numLanes="1" speed="30" shape="{shape}"/>')
    (d / "ring.nod.xml").write_text(f"<nodes>{nodes}</nodes>")
    (d / "ring.edg.xml").write_text(f"<edges>{''.join(edges)}</edges>")
    subprocess.run(["netconvert", "-n", "ring.nod.xml", "-e", "ring.edg.xml", "-o", "ring.net.xml",
                    "--no-internal-links", "--no-turnarounds"], cwd=d, check=True, capture_output=True)
    quarter = c / 4
    # one looped route per quarter a car may start on, repeated as often as 30 m/s could use
    laps = math.ceil(30 * duration / c) + 2
    routes = "".join(f'<route id="r{k}" edges="{" ".join(f"e{(k + j) % 4}" for j in range(4))}" repeat="{laps}"/>'
                     for k in range(4))
    cars = "".join(f'<vehicle id="car{i}" type="idm" route="r{int((i * SPACING) // quarter) % 4}" depart="0" '
                   f'departPos="{(i * SPACING) % quarter:.3f}" departLane="0" departSpeed="0"/>' for i in range(n))
    (d / "ring.rou.xml").write_text(
        '<routes><vType id="idm" carFollowModel="IDM" accel="1" decel="1.5" tau="1" minGap="2" delta="4" '
        'stepping="0.25" length="4.43" maxSpeed="30" speedDev="0"/>' + routes + cars + "</routes>")
    return ["sumo", "-n", "ring.net.xml", "-r", "ring.rou.xml", "--step-length", "0.1", "--end", str(duration),
            "--no-step-log", "--no-warnings", "--time-to-teleport", "-1", "--duration-log.disable"]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--quick", action="store_true", help="22 cars for 60 s, once (the suite's: it only runs)")
    a = p.parse_args()
    sizes = [(22, 60)] if a.quick else [(22, 600), (220, 200), (1000, 60)]
    repeats = 1 if a.quick else 3
    host = str(BUILD / "bin" / "catsim-host")
    have_sumo = shutil.which("sumo") and shutil.which("netconvert")
    if not have_sumo:
        print("bench_traffic: sumo is not installed (apt-get install sumo): the peer's column is skipped")
    with tempfile.TemporaryDirectory() as tmp:
        d = pathlib.Path(tmp)
        for n, duration in sizes:
            ring = [f"n_vehicles:={n}", f"circumference:={n * SPACING:.3f}", "outputs:=false", f"duration:={duration}",
                    f"warmup:={min(200, duration / 2)}", "noise:=0.2"]
            fast = min(timed([host, str(RING), "vehicle_model:=kinematic", "step:=0.1", *ring, "--quiet"])
                       for _ in range(repeats))
            # a sweep's runs start no broker (no tool can attach): the broker's start and end
            # (its 66 MB management segment, a 100 ms discovery sleep) are a fixed cost of ~0.25 s
            alone = min(timed([host, str(RING), "vehicle_model:=kinematic", "step:=0.1", *ring, "--quiet", "--no-broker"])
                        for _ in range(repeats))
            line = (f"{n:5d} cars, {duration:4d} s: catsim kinematic at 0.1 s {fast:6.2f} s ({duration / fast:7.0f}x real time), "
                    f"--no-broker {alone:6.2f} s")
            if n <= 220 or not a.quick:
                bullet = timed([host, str(RING), "vehicle_model:=bullet", "step:=0.01", *ring, "--quiet"])
                line += f"; Bullet at 10 ms {bullet:6.2f} s ({bullet / fast:5.1f}x the kinematic car's time)"
            if have_sumo:
                sd = d / f"sumo{n}"
                sd.mkdir()
                argv = sumo_ring(sd, n, duration)
                sumo = min(timed(argv, cwd=sd) for _ in range(repeats))
                line += (f"; SUMO at 0.1 s {sumo:6.2f} s: catsim at {sumo / fast:4.2f}x SUMO's speed, "
                         f"{sumo / alone:4.2f}x with --no-broker (target >= 2x)")
            print(line, flush=True)
            if n >= 1000:
                # the run itself (the target's "real time"), start-up and exit left out, as --stats
                # times it: spread over the cores as the host chooses, and on one thread
                loops = []
                for threads in ([] if a.quick else [[], ["--threads", "1"]]):
                    best = 0.0
                    for _ in range(repeats):
                        r = subprocess.run([host, str(RING), "vehicle_model:=kinematic", "step:=0.1", *ring, "--quiet",
                                            "--stats", *threads], capture_output=True, text=True)
                        m = re.search(r"real-time factor ([0-9.]+)x", r.stdout)
                        if r.returncode != 0 or not m:
                            sys.exit(f"bench_traffic: catsim-host --stats failed: {(r.stderr or r.stdout)[-400:]}")
                        best = max(best, float(m.group(1)))
                    loops.append(best)
                if loops:
                    print(f"{n:5d} cars, {duration:4d} s, every vehicle topic on: the run loop at {loops[0]:5.0f}x real time "
                          f"({loops[1]:5.0f}x on one thread; target >= 200x)", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

"""sdk/examples/python/ars_ring.py and evaluate.py, short: the learning example through the
real env, its saved policy driving car0 as a `python` controller in ring_road.yaml."""
import json
import os
import subprocess
import sys

import numpy as np

from conftest import BUILD, EXAMPLES


def run(script, *args):
    env = dict(os.environ, PYTHONPATH=str(BUILD / "python"))
    return subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)], capture_output=True, text=True,
                          env=env, timeout=600)


def test_a_short_ars_run_improves_its_return_and_its_policy_drives_the_ring(tmp):
    # a ring of 12 cars at the default ring's density, its wave formed after 150 s; 80 s episodes
    ring = ["--ring", "n_vehicles:=12", "circumference:=140"]
    r = run("ars_ring.py", "--out", tmp / "ars", "--iterations", "5", "--directions", "3", "--top", "2",
            "--warmup", "150", "--horizon", "800", "--step-size", "0.2", "--noise", "0.2", *ring)
    assert r.returncode == 0, r.stderr
    with open(tmp / "ars" / "training.json") as f:
        t = json.load(f)
    assert len(t["iterations"]) == 5
    ev = t["evaluation"]
    assert len(ev["seeds"]) == 4
    assert ev["return_policy"] > ev["return_zero_policy"], ev  # on rings training never saw
    with np.load(tmp / "ars" / "policy.npz") as p:
        assert p["M"].shape == (1, 4) and np.any(p["M"] != 0)  # 3 observations and a constant
    # the saved policy as car0's controller in ring_road.yaml, beside the humans and FollowerStopper
    r = run("evaluate.py", tmp / "ars" / "policy.npz", "--cut", "0", "--ring", "n_vehicles:=12", "circumference:=140",
            "warmup:=150", "duration:=200")
    assert "learned policy" in r.stdout and "FollowerStopper" in r.stdout, r.stdout + r.stderr
    for name in ("humans", "followerstopper", "learned"):
        with open(tmp / "ars" / "evaluation" / name / "summary.json") as f:
            assert json.load(f)["cars"] == 12
    assert r.returncode in (0, 1), r.stderr


def test_bad_arguments_are_one_line():
    r = run("ars_ring.py", "--top", "5", "--directions", "2")
    assert r.returncode == 2 and "--top must be from 1 to --directions" in r.stderr

"""catsim.Host: the run catsim-host makes, stepped from Python; its channels both ways."""
import filecmp
import json

import numpy as np
import pytest

import catsim
from catsim.msg.geometry_msgs import Twist
from conftest import CONFIGS, host, no_shared_memory_left

RING = CONFIGS / "ring_road.yaml"


def test_a_host_run_from_python_writes_catsim_hosts_bag_for_the_same_scenario_and_seed(tmp):
    args = {"n_vehicles": 6, "circumference": 80, "warmup": 5, "duration": 20, "seed": 7}
    code, _, err = host(RING, *[f"{k}:={v}" for k, v in args.items()], f"out:={tmp / 'cli'}")
    assert code == 0, err
    with catsim.Host(str(RING), args=dict(args, out=str(tmp / "py")), quiet=True) as h:
        assert h.run() == "duration"
        assert h.time == pytest.approx(20.0)
    assert filecmp.cmp(tmp / "cli" / "ring_road.bag", tmp / "py" / "ring_road.bag", shallow=False)
    wall = {"wall_time_s", "real_time_factor"}  # the only numbers of the machine, not of the run
    cli, py = (json.loads((tmp / d / "summary.json").read_text()) for d in ("cli", "py"))
    assert {k: v for k, v in cli.items() if k not in wall} == {k: v for k, v in py.items() if k not in wall}
    assert no_shared_memory_left()


def test_step_time_subscribe_latest_and_iteration():
    with catsim.Host(str(RING), args={"n_vehicles": 4, "circumference": 60, "warmup": 0, "outputs": False,
                                      "duration": 10}, broker=False, quiet=True) as h:
        assert h.time == 0.0 and h.ticks == 0 and h.step_length == pytest.approx(0.01)
        vel = h.subscribe("/car1/vel")
        clock = h.subscribe("/clock")
        assert vel.latest() is None and vel.topic == "/car1/vel" and vel.type == "geometry_msgs/Twist"
        h.step()
        assert h.ticks == 1 and h.time == pytest.approx(0.01)
        h.step(99)
        assert h.time == pytest.approx(1.0)
        first = list(vel)                      # what arrived since the last look, oldest first
        assert len(first) == 21 and all(isinstance(m, Twist) for m in first)  # 20 Hz, from t = 0
        assert list(vel) == []                 # looked at: nothing new
        assert vel.latest() is first[-1] or vel.latest() == first[-1]  # the newest, kept
        assert vel.latest_time == pytest.approx(1.0)
        ticks = [m.clock.to_sec() for m in clock]
        assert ticks[-1] == pytest.approx(1.0) and len(ticks) == 64  # its queue keeps the newest 64
        assert h.run() == "duration" and h.ended and h.time == pytest.approx(10.0)
        assert "n_vehicles" in h.args and h.args["n_vehicles"] == "4"


def test_advertise_publishes_into_the_run_car0_obeys_a_command_from_python():
    with catsim.Host(str(RING), args={"n_vehicles": 4, "circumference": 60, "warmup": 2, "outputs": False,
                                      "av_controller": "external", "duration": 30}, broker=False, quiet=True) as h:
        cmd = h.advertise("/car0/cmd_vel", Twist)
        vel = h.subscribe("/car0/vel")
        h.step(200)
        assert vel.latest().linear.x > 0.5   # its human drove it through the warm-up
        stop = Twist()
        for _ in range(800):                 # 8 s of "stop" from Python
            cmd.publish(stop)
            h.step()
        assert abs(vel.latest().linear.x) < 0.05


def test_channels_and_hosts_refuse_what_does_not_fit():
    with catsim.Host(str(RING), args={"n_vehicles": 3, "circumference": 50, "warmup": 0, "outputs": False,
                                      "duration": 1}, broker=False, quiet=True) as h:
        with pytest.raises(catsim.Error, match=r"subscribe\(/nowhere\): no plugin of this run publishes it"):
            h.subscribe("/nowhere")
        with pytest.raises(catsim.Error, match=r"advertise\(/nowhere\): no plugin of this run subscribes to it"):
            h.advertise("/nowhere")
        pub = h.advertise("/car0/cmd_vel")
        assert pub.type == "geometry_msgs/Twist"
        with pytest.raises(TypeError, match=r"publish\(/car0/cmd_vel\): expected a geometry_msgs/Twist, got std_msgs/Float64"):
            pub.publish(catsim.msg.std_msgs.Float64())
        sub = h.subscribe("/car0/vel")
    with pytest.raises(catsim.Error, match="host has shut down"):
        sub.latest()
    with pytest.raises(catsim.Error, match="the host has shut down"):
        h.step()
    with pytest.raises(catsim.Error, match=r"ring_road.yaml:\d+:\d+: args.n_vehicles: value 1 is out of range"):
        catsim.Host(str(RING), args={"n_vehicles": 1}, broker=False, quiet=True)
    with pytest.raises(catsim.Error, match="no_such.yaml"):
        catsim.Host("no_such.yaml", broker=False)
    assert no_shared_memory_left()


def test_two_hosts_without_a_broker_run_side_by_side_in_one_process():
    a = catsim.Host(str(RING), args={"n_vehicles": 3, "circumference": 50, "warmup": 0, "outputs": False,
                                     "duration": 5}, seed=1, broker=False, quiet=True)
    b = catsim.Host(str(RING), args={"n_vehicles": 3, "circumference": 50, "warmup": 0, "outputs": False,
                                     "duration": 5}, seed=1, broker=False, quiet=True)
    va, vb = a.subscribe("/car2/vel"), b.subscribe("/car2/vel")
    for _ in range(5):
        a.step(50)
        b.step(50)
        assert va.latest() == vb.latest()   # the same seed: the same run
    a.close()
    b.close()


def test_outputs_false_writes_nothing_and_ctrl_c_stops_a_long_run_at_once(tmp):
    import os
    import signal
    import subprocess
    import sys
    import time
    with catsim.Host(str(RING), args={"n_vehicles": 3, "circumference": 50, "warmup": 0, "outputs": False,
                                      "duration": 2, "out": str(tmp / "none")}, broker=False, quiet=True) as h:
        h.run()
    assert not (tmp / "none").exists()
    code = ("import catsim, sys\n"
            "h = catsim.Host(sys.argv[1], args={'n_vehicles': 22, 'outputs': False, 'duration': 1e6}, quiet=True)\n"
            "print('running', flush=True)\n"
            "try:\n    h.run()\nexcept KeyboardInterrupt:\n    h.close()\n    print('stopped at once')\n    sys.exit(3)\n")
    p = subprocess.Popen([sys.executable, "-c", code, str(RING)], stdout=subprocess.PIPE, text=True,
                         env=dict(os.environ))
    assert p.stdout.readline().strip() == "running"
    time.sleep(1.0)
    t = time.monotonic()
    p.send_signal(signal.SIGINT)
    out, _ = p.communicate(timeout=20)
    assert p.returncode == 3 and "stopped at once" in out
    assert time.monotonic() - t < 2.0
    assert no_shared_memory_left()

"""plugin python: a controller written in Python, run by catsim-host (Python started by the
plugin) and by a catsim.Host (the plugin joins the running interpreter)."""
import filecmp
import os

import pytest

import catsim
from conftest import CONFIGS, EXAMPLES, host, no_shared_memory_left

PAPER = CONFIGS / "paper_velocity_control.yaml"


def test_the_tutorial_law_in_python_gives_the_velocity_control_plugins_bag_byte_for_byte(tmp):
    code, _, err = host(PAPER, f"out:={tmp / 'cpp'}")
    assert code == 0, err
    code, _, err = host(PAPER, "controller:=python", f"out:={tmp / 'py'}")
    assert code == 0, err
    assert "ego.python" not in err or "error" not in err
    assert os.path.getsize(tmp / "cpp" / "paper.bag") > 1_000_000
    assert filecmp.cmp(tmp / "cpp" / "paper.bag", tmp / "py" / "paper.bag", shallow=False)
    for f in sorted(os.listdir(tmp / "cpp" / "csv")):
        assert filecmp.cmp(tmp / "cpp" / "csv" / f, tmp / "py" / "csv" / f, shallow=False), f
    # and from a Python process: the plugin uses the interpreter that drives the host
    with catsim.Host(str(PAPER), args={"controller": "python", "out": str(tmp / "in_python")}, quiet=True) as h:
        assert h.run() == "requested"
    assert filecmp.cmp(tmp / "cpp" / "paper.bag", tmp / "in_python" / "paper.bag", shallow=False)


def test_params_rates_and_per_vehicle_instances_come_from_the_manifest_keys(tmp):
    law = tmp / "probe.py"
    law.write_text(
        "from catsim.msg.std_msgs import Float64\n"
        "class Probe:\n"
        "    def configure(self, ctx):\n"
        "        self.gain = ctx.param('gain', 1.0)\n"
        "        self.flag = ctx.param('flag', False)\n"
        "        self.label = ctx.param('label', 'none')\n"
        "        self.rate = ctx.param('rate')\n"
        "        self.pub = ctx.advertise('~/probe', Float64)\n"
        "        self.ticks = []\n"
        "    def step(self, ctx):\n"
        "        self.ticks.append(ctx.iteration)\n"
        "        self.pub.publish(Float64(data=self.gain * ctx.time))\n"
        "    def shutdown(self, ctx):\n"
        "        open(ctx.param('log', ''), 'w').write(f'{ctx.robot} {self.rate} {self.flag} {self.label} {self.ticks[:3]}\\n')\n")
    scenario = tmp / "s.yaml"
    scenario.write_text(
        "step: 0.01\nduration: 1\n"
        "vehicles:\n"
        "  - {robot: a, X: 0, Y: 0, yaw: 0, python_controller: true}\n"
        "  - {robot: b, X: 10, Y: 0, yaw: 0, python_controller: true}\n"
        "  - {robot: c, X: 20, Y: 0, yaw: 0}\n"
        "plugins:\n"
        "  - {plugin: physics_bullet, params: {world: empty}}\n"
        f"  - plugin: python\n    params: {{module: {law}, class: Probe, rate: 25, gain: 2.5, flag: true, label: hi,\n"
        f"             log: {tmp}/$(arg who).log}}\n"
        "args:\n  who: {default: x}\n")
    # a template: one instance per vehicle whose python_controller is true, each its robot's
    with catsim.Host(str(scenario), args={"who": "run"}, quiet=True, broker=False) as h:
        topics = {t["name"]: t for t in h.topics()}
        assert "/a/probe" in topics and "/b/probe" in topics and "/c/probe" not in topics
        assert topics["/a/probe"]["publishers"] == ["a.python"]
        a = h.subscribe("/a/probe")
        h.step(20)
        seen = list(a)
        # 25 Hz at a 10 ms step: the first tick, then the first tick at or after each 0.04 s
        assert [round(m.data / 2.5, 6) for m in seen] == [0.01, 0.04, 0.08, 0.12, 0.16, 0.2]
    assert (tmp / "run.log").read_text().split(" ", 1)[1] == "25.0 True hi [1, 4, 8]\n"


BAD = '''from catsim.msg.geometry_msgs import Twist
from catsim.msg.std_msgs import Float64


class Raises:
    def step(self, ctx):
        return 1 / 0


class WrongType:
    def configure(self, ctx):
        self.pub = ctx.advertise("~/cmd_vel", Twist)

    def step(self, ctx):
        self.pub.publish(Float64(data=1.0))


class UnknownTopic:
    def configure(self, ctx):
        self.sub = ctx.subscribe("~/no_such_topic", Twist)

    def step(self, ctx):
        pass


class NoStep:
    pass
'''


@pytest.mark.parametrize("module,cls,words", [
    ("syntax.py", "Law", ["syntax.py:2: python: SyntaxError"]),
    ("imports.py", "Law", ["imports.py:1: python: ModuleNotFoundError: No module named 'no_such_module'"]),
    ("missing.py", "Law", ["python: module", "missing.py: no such file"]),
    ("bad.py", "Absent", ["bad.py: python: module", "has no class 'Absent' (its classes: NoStep, Raises"]),
    ("bad.py", "NoStep", ["bad.py:26: python: class NoStep has no step(self, ctx) method"]),
    ("bad.py", "Raises", ["failed in preStep at t=0.010 s: ", "bad.py:7: Raises.step: ZeroDivisionError: division by zero"]),
    ("bad.py", "WrongType", ["bad.py:15: WrongType.step: TypeError: publish(/ego/cmd_vel): expected a "
                             "geometry_msgs/Twist, got std_msgs/Float64"]),
    ("bad.py", "UnknownTopic", ["bad.py:20: UnknownTopic.configure: catsim.Error: subscribe(~/no_such_topic): "
                                "no plugin of this run publishes /ego/no_such_topic"]),
])
def test_bad_python_is_one_line_naming_the_code_exit_1_and_no_shared_memory_left(tmp, module, cls, words):
    (tmp / "bad.py").write_text(BAD)
    (tmp / "syntax.py").write_text("class Law:\n    def step(self, ctx:\n        pass\n")
    (tmp / "imports.py").write_text("import no_such_module\n")
    code, _, err = host(PAPER, "controller:=python", f"python_module:={tmp / module}", f"python_class:={cls}",
                        f"out:={tmp / 'out'}", "--duration", "1")
    lines = [l for l in err.splitlines() if not l.startswith("[info]")]
    assert code == 1, err
    assert len(lines) == 1, err
    assert lines[0].startswith("catsim-host: error: ")
    for w in words:
        assert w in lines[0], lines[0]
    assert no_shared_memory_left()
    assert not (tmp / "out" / "paper.bag").exists()  # nothing half-written


def test_an_exception_in_a_python_controller_of_a_python_host_is_a_catsim_error(tmp):
    (tmp / "bad.py").write_text(BAD)
    with catsim.Host(str(PAPER), args={"controller": "python", "python_module": str(tmp / "bad.py"),
                                       "python_class": "Raises", "out": str(tmp / "o")}, quiet=True) as h:
        with pytest.raises(catsim.Error, match=r"bad.py:7: Raises.step: ZeroDivisionError"):
            h.step(10)
        assert h.end_reason == "plugin_error"

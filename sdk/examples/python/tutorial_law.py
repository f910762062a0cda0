"""The CAT Vehicle tutorial's car-following law as a Python controller: the same law, step for
step, as the velocity_control plugin (plugins/velocity_control), so the same run gives the same
bag, byte for byte.

    build/bin/catsim-host configs/paper_velocity_control.yaml controller:=python
    build/bin/catsim-host configs/paper_velocity_control.yaml controller:=python python_module:=my_law.py

v_lead = v + rel_vel; v_cmd = r + gain v_lead above the headway threshold, r - gain v_lead
below it, r at it; 0 m/s until a first headway arrives.
"""
from catsim.msg.geometry_msgs import Twist
from catsim.msg.std_msgs import Float64


class TutorialLaw:
    def configure(self, ctx):
        self.r = ctx.param("r", 20.0)
        self.gain = ctx.param("gain", 0.5)
        self.h0 = ctx.param("headway", 30.0)
        self.lo = ctx.param("min_cmd", -40.0)
        self.hi = ctx.param("max_cmd", 40.0)
        if self.hi < self.lo:
            raise ValueError("max_cmd is below min_cmd")
        self.vel = ctx.subscribe("~/vel", Twist)
        self.rel = ctx.subscribe("~/rel_vel", Twist)
        self.dist = ctx.subscribe("~/lead_dist", Float64)
        self.pub = ctx.advertise("~/cmd_vel", Twist)
        self.cmd = Twist()

    def step(self, ctx):
        vel, rel, dist = self.vel.latest(), self.rel.latest(), self.dist.latest()
        self.cmd.linear.x = 0.0
        if dist is not None:
            v = vel.linear.x if vel is not None else 0.0
            v_lead = v + (rel.linear.z if rel is not None else 0.0)
            h = dist.data
            u = self.r + self.gain * v_lead if h > self.h0 else self.r - self.gain * v_lead if h < self.h0 else self.r
            self.cmd.linear.x = min(max(u, self.lo), self.hi)
        self.pub.publish(self.cmd)

"""A linear policy as car0's controller on the ring road (configs/ring_road.yaml
av_controller:=python): the policy sdk/examples/python/ars_ring.py trains on catsim.gym's
RingRoadEnv, driving the car as the env does (the same observation and command).

    build/bin/catsim-host configs/ring_road.yaml av_controller:=python policy:=runs/ars/policy.npz

Parameters (the scenario entry's): policy (the .npz ars_ring.py saves), active_from (s: its
human drives until then, as the warm-up of the env).
"""
import numpy as np

from catsim.gym import ring_command, ring_observation, safe_speed
from catsim.msg.geometry_msgs import Twist
from catsim.msg.std_msgs import Float64


def load_policy(path):
    """(M, mean, std, settings) of a saved policy"""
    with np.load(path) as f:
        keys = ("max_speed", "max_accel", "max_decel", "safe_speed", "safe_decel")
        return f["M"], f["mean"], f["std"], {k: float(f[k]) for k in keys}


def act(M, mean, std, obs):
    """the policy's acceleration for an observation: M times the observation normalised (ARS V2)
    and a constant 1 (the constant term)"""
    z = (np.asarray(obs, dtype=np.float64) - mean) / std
    return float(M[0, :-1] @ z + M[0, -1])


class LinearPolicy:
    def configure(self, ctx):
        path = ctx.param("policy", "")
        if not path:
            raise ValueError("policy: give the file ars_ring.py saved (policy:=runs/ars/policy.npz)")
        self.M, self.mean, self.std, s = load_policy(path)
        self.max_speed, self.low, self.high = s["max_speed"], -s["max_decel"], s["max_accel"]
        self.safe, self.safe_decel = bool(s["safe_speed"]), s["safe_decel"]
        self.active_from = ctx.param("active_from", 0.0)
        self.circumference = None
        self.vel = ctx.subscribe("~/vel", Twist)
        self.rel = ctx.subscribe("~/rel_vel", Twist)
        self.gap = ctx.subscribe("~/lead_dist", Float64)
        self.pub = ctx.advertise("~/cmd_vel", Twist)
        self.circumference = ctx.param("circumference", 260.0)
        self.cmd = Twist()

    def step(self, ctx):
        if ctx.time <= self.active_from:
            return
        vel, rel, gap = self.vel.latest(), self.rel.latest(), self.gap.latest()
        if vel is None:
            return
        v = vel.linear.x
        v_lead = v + (rel.linear.z if rel is not None else 0.0)
        g = gap.data if gap is not None else None
        obs = ring_observation(v, v_lead, g, self.max_speed, self.circumference)
        v_safe = safe_speed(v_lead, g, self.safe_decel) if self.safe else np.inf
        self.cmd.linear.x = ring_command(v, act(self.M, self.mean, self.std, obs), self.low, self.high, v_safe=v_safe)
        self.pub.publish(self.cmd)

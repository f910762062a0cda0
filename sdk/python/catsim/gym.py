"""Gymnasium-style environments on catsim (no gymnasium package needed).

    from catsim.gym import RingRoadEnv
    env = RingRoadEnv(n_vehicles=22, circumference=260)
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step([0.5])

The ring road of configs/ring_road.yaml (Flow's ring benchmark) on the kinematic car at a 0.1 s
step (vehicle_model="bullet", step=0.01 for the rigid-body ring): car0 is the agent. Until the
warm-up ends its human drives it; then each step applies an acceleration (m/s^2, bounded) as
the humans' drives take it (the command v + a tau of the IDM plugin), for `sim_step` seconds.
Observation: car0's speed, the gap to its leader and the leader's speed, normalised (speeds by
`max_speed`, the gap by the circumference). With safe_speed (the default, as Flow's learning
cars obey SUMO's safe speed) the command never exceeds the speed from which braking at
`safe_decel` stops behind the leader. Reward (Flow's "desired velocity"):
max(0, |v_des| - |v - v_des|) / |v_des| over all cars' speeds, minus `headway_penalty` for
each car whose time headway is below `t_min`; 0 and the episode ends on a collision.

Each env is a catsim.Host without a broker, so several run in one process; VectorEnv steps n
of them on threads (the kernel runs without the GIL), one core each.
"""
import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from . import _catsim
from .msg import geometry_msgs

_HERE = os.path.dirname(os.path.abspath(__file__))


def _ring_scenario():
    """configs/ring_road.yaml of this build tree, or of the installed share folder"""
    env = os.environ.get("CATSIM_RING_SCENARIO")
    candidates = [env] if env else []
    candidates += [os.path.join(_HERE, "..", "..", "..", "configs", "ring_road.yaml"),
                   os.path.join(_HERE, "..", "..", "..", "..", "share", "catsim", "configs", "ring_road.yaml"),
                   os.path.join(_HERE, "..", "..", "..", "..", "..", "share", "catsim", "configs", "ring_road.yaml")]
    for c in candidates:
        if c and os.path.isfile(c):
            return os.path.abspath(c)
    raise _catsim.Error("catsim.gym: configs/ring_road.yaml not found (set CATSIM_RING_SCENARIO)")


def ring_observation(v, v_lead, gap, max_speed, circumference):
    """the agent's observation: its speed, the leader's speed (by max_speed) and the gap (by
    the circumference); a missing gap counts as the whole ring"""
    gap = gap if gap is not None and np.isfinite(gap) else circumference
    return np.array([v / max_speed, v_lead / max_speed, gap / circumference], dtype=np.float32)


def safe_speed(v_lead, gap, decel=2.0, s0=2.0):
    """the highest speed from which braking at `decel` stops `s0` behind a leader that brakes
    as hard (SUMO's safe speed, which Flow's learning cars obey): sqrt(v_lead^2 + 2 b (gap - s0))"""
    if gap is None or not np.isfinite(gap):
        return np.inf
    return float(np.sqrt(max(0.0, v_lead * v_lead + 2.0 * decel * (gap - s0))))


def ring_command(v, accel, low, high, drive_tau=0.5, v_safe=np.inf):
    """the speed command that accelerates a car at `accel` (bounded), as the IDM plugin makes
    its own: v + a tau, tau the drive's time constant; never below 0 nor above v_safe"""
    a = float(np.clip(accel, low, high))
    return max(0.0, min(v + a * drive_tau, v_safe))


class Box:
    """A box in R^n (gymnasium.spaces.Box's shape, low, high, sample(), contains())."""

    def __init__(self, low, high, shape=None, dtype=np.float32, seed=None):
        if shape is None:
            shape = np.shape(low)
        self.shape = tuple(shape)
        self.dtype = np.dtype(dtype)
        self.low = np.broadcast_to(np.asarray(low, self.dtype), self.shape).copy()
        self.high = np.broadcast_to(np.asarray(high, self.dtype), self.shape).copy()
        self._rng = np.random.default_rng(seed)

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)
        return [seed]

    def sample(self):
        lo = np.where(np.isfinite(self.low), self.low, -1.0)
        hi = np.where(np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(lo, hi).astype(self.dtype)

    def contains(self, x):
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


class RingRoadEnv:
    """Flow's ring benchmark on catsim's ring road: car0 learns, the other cars are humans.

    Environment keywords: warmup (s before the agent acts, its human drives until then),
    horizon (agent steps in an episode), sim_step (s per agent step), max_accel, max_decel
    (m/s^2), max_speed (m/s, normalises speeds), v_des (the reward's desired speed, m/s), t_min
    and headway_penalty (the headway term), safe_speed and safe_decel (the safety bound on the
    command), scenario (another ring file), threads (the host's);
    every other keyword is an arg of the ring scenario (n_vehicles, circumference, noise,
    human_model, step, ...).
    """

    metadata = {"render_modes": []}
    render_mode = None
    _ENV_KEYS = {"warmup": 100.0, "horizon": 1000, "sim_step": 0.1, "max_accel": 1.0, "max_decel": 1.0,
                 "max_speed": 10.0, "v_des": 5.0, "t_min": 1.0, "headway_penalty": 0.1, "safe_speed": True,
                 "safe_decel": 2.0, "scenario": None, "threads": 1}

    def __init__(self, **ring_args):
        cfg = dict(self._ENV_KEYS)
        for k in list(ring_args):
            if k in cfg:
                cfg[k] = ring_args.pop(k)
        self.config = cfg
        self.scenario = cfg["scenario"] or _ring_scenario()
        if "seed" in ring_args:
            raise TypeError("RingRoadEnv: give the seed to reset(seed=...)")
        self.ring_args = {k: v for k, v in ring_args.items()}
        self.warmup = float(cfg["warmup"])
        self.horizon = int(cfg["horizon"])
        self.sim_step = float(cfg["sim_step"])
        self.max_speed = float(cfg["max_speed"])
        self.observation_space = Box(low=np.zeros(3), high=np.array([np.inf, 1.0, np.inf]), dtype=np.float32)
        self.action_space = Box(low=np.array([-cfg["max_decel"]]), high=np.array([cfg["max_accel"]]),
                                dtype=np.float32)
        self._host = None
        self._rng = np.random.default_rng()
        self._seed = None

    # -- the run --
    def _open(self, seed):
        if self._host is not None:
            self._host.close()
        duration = self.warmup + (self.horizon + 1) * self.sim_step + 1.0
        # the fast car at Flow's 0.1 s step unless the caller asks for another (vehicle_model:
        # bullet, step: 0.01 for the rigid-body ring)
        args = {"av_controller": "external", "warmup": self.warmup, "duration": duration, "outputs": False,
                "vehicle_model": "kinematic", "step": 0.1}
        args.update(self.ring_args)
        self._host = _catsim.Host(self.scenario, args=args, seed=seed, threads=self.config["threads"],
                                  broker=False, quiet=True)
        h = self._host
        self.n = int(h.args["n_vehicles"])
        self.circumference = float(h.args["circumference"])
        self.drive_tau = 0.5
        self._ticks = max(1, round(self.sim_step / h.step_length))
        cars = range(self.n)
        # every car's newest speed and gap, and its collisions, in one call each (no messages made)
        self._vel = h.field_reader([f"/car{i}/vel" for i in cars], "linear.x", missing=0.0)
        self._gap = h.field_reader([f"/car{i}/lead_dist" for i in cars], "data", missing=np.inf)
        self._rel = h.field_reader(["/car0/rel_vel"], "linear.z", missing=0.0)
        self._hits = h.field_reader([f"/car{i}/collisions" for i in cars], count=True)
        self._cmd = h.field_writer("/car0/cmd_vel", geometry_msgs.Twist(), "linear.x")
        self._readers = [self._vel, self._gap, self._rel, self._hits]

    def reset(self, seed=None, options=None):
        """a new episode: a fresh ring (seeded), run through the warm-up; (obs, info)"""
        if seed is not None:
            self._rng = np.random.default_rng(seed)
            self._seed = int(seed)
        else:
            self._seed = int(self._rng.integers(0, 2**31))
        self._open(self._seed)
        self._host.step(max(0, round(self.warmup / self._host.step_length)))
        self._steps = 0
        self._collided = False
        self._read()
        return self._obs(), {"time": self._host.time, "seed": self._seed}

    def _read(self, drained=False):
        """the readers' values: read now, or as a _vector_step drained them"""
        get = (lambda r: r.values()) if drained else (lambda r: r.read())
        self._v = get(self._vel)
        self._g = get(self._gap)
        self._dv = float(get(self._rel)[0])
        if get(self._hits).any():
            self._collided = True

    def _obs(self):
        return ring_observation(self._v[0], self._v[0] + self._dv, self._g[0], self.max_speed, self.circumference)

    def _reward(self):
        if self._collided:
            return 0.0
        v_des = self.config["v_des"]
        target = v_des * np.sqrt(self.n)
        r = max(0.0, target - np.linalg.norm(self._v - v_des)) / target
        moving = self._v > 0.1
        headway = self._g[moving] / self._v[moving]
        t_min = self.config["t_min"]
        cost = np.minimum((headway - t_min) / t_min, 0.0).clip(-1.0).sum()
        return float(r + self.config["headway_penalty"] * cost / self.n)

    def step(self, action):
        """applies the acceleration for sim_step; (obs, reward, terminated, truncated, info)"""
        self._act(action)
        self._cmd.write(self._command)
        self._host.step(self._ticks)
        return self._observe()

    def _act(self, action):
        if self._host is None:
            raise _catsim.Error("RingRoadEnv: reset() before step()")
        a = np.asarray(action, dtype=np.float64).reshape(-1)[0]
        v_safe = safe_speed(self._v[0] + self._dv, self._g[0], self.config["safe_decel"]) \
            if self.config["safe_speed"] else np.inf
        self._command = ring_command(self._v[0], a, self.action_space.low[0], self.action_space.high[0],
                                     self.drive_tau, v_safe)
        self._cmd.set(self._command)

    def _observe(self, drained=False):
        self._steps += 1
        self._read(drained)
        reward = self._reward()
        terminated = self._collided
        truncated = not terminated and self._steps >= self.horizon
        return self._obs(), reward, terminated, truncated, {"time": self._host.time, "speeds": self._v}

    def close(self):
        if self._host is not None:
            self._host.close()
            self._host = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class VectorEnv:
    """n independent envs stepped together, spread over the cores (one thread each; the kernel
    runs without the GIL). An env whose episode ends is reset at once (its last observation in
    infos[i]["final_observation"]); with autoreset=False it waits, done, until reset()."""

    def __init__(self, make_env, n, autoreset=True):
        if n < 1:
            raise ValueError("VectorEnv: n must be at least 1")
        self.autoreset = autoreset
        self.envs = [make_env() for _ in range(n)]
        self._ended = [None] * n  # without autoreset: an ended env's last step, repeated
        self.num_envs = n
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        self.observation_space = Box(np.stack([self.single_observation_space.low] * n),
                                     np.stack([self.single_observation_space.high] * n), dtype=np.float32)
        self.action_space = Box(np.stack([self.single_action_space.low] * n),
                                np.stack([self.single_action_space.high] * n), dtype=np.float32)
        self._pool = ThreadPoolExecutor(max_workers=n)

    def reset(self, seed=None, options=None):
        """resets every env: env i with seed + i (a list: one seed each)"""
        if seed is None:
            seeds = [None] * self.num_envs
        elif np.ndim(seed) == 0:
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = [int(s) for s in seed]
        self._ended = [None] * self.num_envs
        out = list(self._pool.map(lambda ei: ei[0].reset(seed=ei[1], options=options), zip(self.envs, seeds)))
        return np.stack([o for o, _ in out]), {"infos": [i for _, i in out]}

    def _finish(self, i):
        if self._ended[i] is not None:  # without autoreset, an ended env waits for reset()
            obs, _, term, trunc, info = self._ended[i]
            return obs, 0.0, term, trunc, info
        env = self.envs[i]
        obs, r, term, trunc, info = env._observe(drained=True)
        if term or trunc:
            info = dict(info, final_observation=obs)
            if not self.autoreset:
                self._ended[i] = (obs, r, term, trunc, info)
        return obs, r, term, trunc, info

    def step(self, actions):
        """one step of every env (actions: one row each); (obs, rewards, terminated, truncated,
        {"infos": [...]}), each stacked"""
        # as given (a float32 row would round an action the env alone takes as float64)
        actions = np.asarray(actions, dtype=np.float64).reshape(self.num_envs, -1)
        live = [i for i in range(self.num_envs) if self._ended[i] is None]
        for i in live:
            self.envs[i]._act(actions[i])
        # every ring at once, one thread each, without the GIL: its command out, its ticks, its
        # readers drained
        envs = [self.envs[i] for i in live]
        _catsim._vector_step([e._host for e in envs], [e._ticks for e in envs], [e._cmd for e in envs],
                             [e._readers for e in envs])
        out = [self._finish(i) for i in range(self.num_envs)]
        if self.autoreset:
            # the envs that ended start again (their warm-ups side by side)
            ended = [i for i, o in enumerate(out) if o[2] or o[3]]
            for i, (o, _) in zip(ended, self._pool.map(lambda i: self.envs[i].reset(), ended)):
                out[i] = (o,) + out[i][1:]
        obs = np.stack([o[0] for o in out])
        return (obs, np.array([o[1] for o in out]), np.array([o[2] for o in out]),
                np.array([o[3] for o in out]), {"infos": [o[4] for o in out]})

    def close(self):
        for e in self.envs:
            e.close()
        self._pool.shutdown()


def _register():
    try:
        import gymnasium
    except ImportError:
        return
    try:
        gymnasium.register(id="catsim/RingRoad-v0", entry_point="catsim.gym:RingRoadEnv")
    except Exception:  # already registered
        pass


_register()

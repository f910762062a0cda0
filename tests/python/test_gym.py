"""catsim.gym: Gymnasium's signature without gymnasium, determinism, VectorEnv."""
import numpy as np
import pytest

import catsim
from catsim.gym import Box, RingRoadEnv, VectorEnv

SMALL = dict(n_vehicles=6, circumference=70, warmup=10.0, horizon=30)


def test_the_env_has_gymnasiums_signature_and_spaces():
    with RingRoadEnv(**SMALL) as env:
        assert env.observation_space.shape == (3,) and env.action_space.shape == (1,)
        assert env.action_space.low[0] == -1.0 and env.action_space.high[0] == 1.0
        a = env.action_space.sample()
        assert a.shape == (1,) and env.action_space.contains(a)
        obs, info = env.reset(seed=3)
        assert isinstance(obs, np.ndarray) and obs.shape == (3,) and obs.dtype == np.float32
        assert info["time"] == pytest.approx(10.0)
        assert env.observation_space.contains(obs)
        total, steps = 0.0, 0
        while True:
            obs, reward, terminated, truncated, info = env.step(np.array([0.3]))
            assert isinstance(reward, float) and 0.0 <= reward <= 1.0 + 1e-9 or reward < 0
            assert terminated is False or terminated is True
            total += reward
            steps += 1
            if terminated or truncated:
                break
        assert steps == 30 and truncated and not terminated
        assert info["time"] == pytest.approx(13.0)
        assert info["speeds"].shape == (6,)


def test_the_same_seed_gives_the_same_observations_and_another_seed_others():
    def episode(seed):
        with RingRoadEnv(**SMALL) as env:
            out = [env.reset(seed=seed)[0]]
            for k in range(30):
                out.append(env.step([np.sin(k)])[0])
            return np.array(out)
    a, b, c = episode(5), episode(5), episode(6)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_the_agents_action_moves_it_speeding_up_differs_from_braking():
    with RingRoadEnv(**SMALL) as env:
        env.reset(seed=1)
        for _ in range(30):
            fast = env.step([1.0])[0]
        env.reset(seed=1)
        for _ in range(30):
            slow = env.step([-1.0])[0]
    assert fast[0] > slow[0] + 0.1


def test_a_vector_env_steps_n_rings_each_as_the_env_alone_would():
    venv = VectorEnv(lambda: RingRoadEnv(**SMALL), 2)
    obs, _ = venv.reset(seed=11)
    assert obs.shape == (2, 3)
    steps = [venv.step(np.array([[0.2], [-0.2]])) for _ in range(10)]
    assert steps[-1][0].shape == (2, 3) and steps[-1][1].shape == (2,)
    venv.close()
    for i, a in enumerate([0.2, -0.2]):
        with RingRoadEnv(**SMALL) as env:
            env.reset(seed=11 + i)
            for k in range(10):
                o = env.step([a])[0]
                np.testing.assert_array_equal(o, steps[k][0][i])


def test_box_samples_within_its_bounds():
    b = Box(low=np.array([-1.0, 0.0]), high=np.array([1.0, 5.0]), seed=0)
    assert all(b.contains(b.sample()) for _ in range(100))
    assert not b.contains(np.array([2.0, 0.0]))


def test_env_errors_are_clear():
    with pytest.raises(TypeError, match="seed to reset"):
        RingRoadEnv(seed=3)
    env = RingRoadEnv(**SMALL)
    with pytest.raises(catsim.Error, match="reset"):
        env.step([0.0])
    with pytest.raises(catsim.Error, match="n_vehicles"):
        RingRoadEnv(n_vehicles=1).reset(seed=0)


def test_a_vector_env_resets_an_ended_ring_at_once_or_waits_without_autoreset():
    short = dict(SMALL, horizon=3)
    venv = VectorEnv(lambda: RingRoadEnv(**short), 2)
    venv.reset(seed=1)
    for _ in range(2):
        obs, r, term, trunc, info = venv.step(np.zeros((2, 1)))
    assert not trunc.any()
    obs, r, term, trunc, info = venv.step(np.zeros((2, 1)))
    assert trunc.all() and all("final_observation" in i for i in info["infos"])
    assert not np.array_equal(obs[0], info["infos"][0]["final_observation"])  # a new episode's first
    venv.close()
    venv = VectorEnv(lambda: RingRoadEnv(**short), 2, autoreset=False)
    venv.reset(seed=[4, 9])
    for _ in range(3):
        last = venv.step(np.zeros((2, 1)))
    after = venv.step(np.zeros((2, 1)))  # ended: not stepped again, no reward
    np.testing.assert_array_equal(after[0], last[0])
    assert (after[1] == 0).all() and after[3].all()
    venv.close()


def test_a_vector_env_on_lasers_each_ring_sees_its_own_cars():
    # every car's gap from its own laser: the rings of one process must not see each other's
    # cars (the sensors' ray-cast scene is their host's)
    # (rings of gentle curves: the estimator looks ahead in a narrow window, as the CAT Vehicle's)
    rings = [dict(n_vehicles=22, circumference=260), dict(n_vehicles=18, circumference=220)]
    laser = dict(sensing="laser", step=0.01, warmup=5.0, horizon=30)
    made = iter(rings)
    venv = VectorEnv(lambda: RingRoadEnv(**next(made), **laser), 2)
    obs, _ = venv.reset(seed=3)
    out = [venv.step(np.array([[0.3], [-0.3]])) for _ in range(20)]
    steps = [obs] + [o[0] for o in out]
    speeds = [[o[4]["infos"][i]["speeds"] for o in out] for i in range(2)]
    venv.close()
    for i, a in enumerate([0.3, -0.3]):
        with RingRoadEnv(**rings[i], **laser) as env:
            alone = [env.reset(seed=3 + i)[0]]
            for k in range(20):
                o, _, _, _, info = env.step([a])
                alone.append(o)
                # every car's speed, to the bit (0.3 is not a float32: the vector passes it as given)
                np.testing.assert_array_equal(info["speeds"], speeds[i][k], err_msg=f"ring {i}, step {k + 1}")
        for k in range(len(alone)):
            np.testing.assert_array_equal(alone[k], steps[k][i], err_msg=f"ring {i}, step {k}")
        gaps = [o[2] * rings[i]["circumference"] for o in alone]
        assert max(gaps) < 30, gaps  # its laser saw its leader all along

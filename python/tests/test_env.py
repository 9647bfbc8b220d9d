"""starling.env.ParallelSwarmEnv follows PettingZoo's ParallelEnv protocol."""

import numpy as np
import pytest

from starling.env import ParallelSwarmEnv
from conftest import scenario_path

SHORT = {"swarm.count": 6, "duration": 0.5}


def make(**kw):
    return ParallelSwarmEnv(scenario_path("dynamic_threat"), overrides=dict(SHORT, **kw.pop("overrides", {})), **kw)


def random_episode(env, seed, policy_seed=0):
    rng = np.random.default_rng(policy_seed)
    obs, _ = env.reset(seed=seed)
    trace = [np.stack([obs[a] for a in env.possible_agents])]
    while env.agents:
        actions = {a: rng.uniform(-5, 5, 3) for a in env.agents}
        obs, rewards, terminations, truncations, infos = env.step(actions)
        trace.append(np.stack([obs[a] for a in sorted(obs)]))
    return trace


def test_reset_and_step_return_the_protocol_types_and_keys():
    env = make()
    assert env.possible_agents == [f"uav_{i}" for i in range(6)]
    obs, infos = env.reset(seed=2)
    assert env.agents == env.possible_agents and env.num_agents == 6 and env.max_num_agents == 6
    assert set(obs) == set(infos) == set(env.agents)
    space = env.observation_space("uav_0")
    for a, o in obs.items():
        assert isinstance(o, np.ndarray) and o.dtype == np.float64 and o.shape == space.shape == (9 + 28 + 14,)
    assert env.action_space("uav_0").shape == (3,)
    assert env.action_space("uav_0").high[0] == 50.0  # n_max g
    out = env.step({a: np.zeros(3) for a in env.agents})
    assert len(out) == 5
    obs, rewards, terminations, truncations, infos = out
    for d in out:
        assert set(d) == set(env.possible_agents)
    assert all(isinstance(r, float) for r in rewards.values())
    assert not any(terminations.values()) and not any(truncations.values())
    assert env.state().shape == (36,)


def test_the_run_end_truncates_every_agent():
    env = make()
    env.reset(seed=1)
    steps, last = 0, None
    while env.agents:
        last = env.step({a: np.zeros(3) for a in env.agents})
        steps += 1
    assert steps == 20  # 0.5 s of dt = 0.025
    _, _, terminations, truncations, _ = last
    assert all(truncations.values()) and not any(terminations.values())


def test_a_stopped_uav_terminates_and_leaves_the_agents():
    env = make(overrides={"faults": [{"uav": 2, "at": 0.1, "kind": "stop"}]})
    env.reset(seed=1)
    for _ in range(3):
        _, _, terminations, _, _ = env.step({})
        assert not any(terminations.values())
    _, _, terminations, truncations, infos = env.step({})  # t = 0.1: the fault acts
    assert terminations["uav_2"] and not infos["uav_2"]["flying"] and not truncations["uav_2"]
    assert "uav_2" not in env.agents and len(env.agents) == 5
    obs, *_ = env.step({})
    assert "uav_2" not in obs


def test_a_crash_into_an_obstacle_terminates():
    # Every UAV flies +x at 10 m/s (u = 0 holds it) into a wide cylinder whose surface is at x = 20 m.
    wall = {"shape": "cylinder", "center": [120, 5], "radius": 100, "z": [-50, 400]}
    env = make(overrides={"obstacles": [wall], "swarm.init.heading": [0, 0], "swarm.init.speed": [10, 10],
                          "duration": 3})
    env.reset(seed=1)
    crashed = {}
    while env.agents:
        _, rewards, terminations, truncations, infos = env.step({})
        for a, done in terminations.items():
            if done:
                crashed[a] = (infos[a], rewards[a])
        assert not any(truncations.values())
    assert sorted(crashed) == sorted(env.possible_agents)
    for info, reward in crashed.values():
        assert info["in_obstacle_zone"] and info["flying"] and 1.0 < info["t"] < 2.1
        assert reward < -8  # the safety term, 10 per UAV in contact


def test_same_seed_same_episode_and_another_seed_another():
    a = random_episode(make(), seed=4)
    b = random_episode(make(), seed=4)
    c = random_episode(make(), seed=5)
    assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b))
    assert not np.array_equal(a[0], c[0])


def test_the_reward_can_be_replaced():
    env = make(reward=lambda sim, ids: np.full(len(ids), 7.0))
    env.reset(seed=1)
    _, rewards, *_ = env.step({})
    assert set(rewards.values()) == {7.0}


def test_a_loaded_scenario_takes_more_overrides():
    import starling
    env = ParallelSwarmEnv(starling.load_scenario(scenario_path("dynamic_threat"), {"swarm.count": 3}),
                           overrides={"duration": 0.25}, steps_per_action=5)
    env.reset()
    steps = 0
    while env.agents:
        env.step({})
        steps += 1
    assert env.max_num_agents == 3 and steps == 2  # 10 steps of dt, 5 per action
    assert env.scenario.overrides == ["swarm.count=3", "duration=0.25"]


def test_step_before_reset_is_refused():
    with pytest.raises(RuntimeError, match="reset"):
        make().step({})

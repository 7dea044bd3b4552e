import sys
import threading

import numpy as np
import pytest

import mvpm


def test_vecenv_matches_single_environments_and_resets_itself():
    n_envs, n_agents = 3, 2
    vec = mvpm.VecEnv(n_envs, "map3", n_agents=n_agents, seed=5, horizon=12)
    singles = [mvpm.Env("map3", n_agents=n_agents, seed=5 + k, horizon=12) for k in range(n_envs)]
    obs = vec.reset()
    assert obs.shape == (n_envs, n_agents, vec.obs_len)
    assert vec.seeds() == [5, 6, 7]
    for k, env in enumerate(singles):
        np.testing.assert_array_equal(obs[k], env.reset())
    planners = [mvpm.Planner("random", env) for env in singles]
    for t in range(1, 13):
        actions = np.stack([p.act() for p in planners])
        obs, rewards, team, dones, info = vec.step(actions)
        for k, env in enumerate(singles):
            o, r, tr, done, _ = env.step(actions[k])
            np.testing.assert_array_equal(rewards[k], r)
            assert team[k] == np.float32(tr)
            if done:
                np.testing.assert_array_equal(info["final_obs"][k], o)
                np.testing.assert_array_equal(info["final_action_masks"][k], env.action_masks())
                assert info["final_metrics"][k] == env.metrics()
            else:
                np.testing.assert_array_equal(obs[k], o)
                np.testing.assert_array_equal(vec.state()[k], env.state())
                np.testing.assert_array_equal(vec.action_masks()[k], env.action_masks())
                np.testing.assert_array_equal(vec.lambda_map()[k], env.lambda_map())
                np.testing.assert_array_equal(vec.coverage_map()[k], env.coverage_map())
        assert dones.dtype == np.bool_ and dones.all() == (t == 12)
    # The next episodes began with seeds 8, 9, 10.
    assert vec.seeds() == [8, 9, 10] and vec.t == 0
    np.testing.assert_array_equal(obs[1], mvpm.Env("map3", n_agents=n_agents, seed=9, horizon=12).reset())


def test_vecenv_rejects_bad_actions():
    vec = mvpm.VecEnv(2, "map2", n_agents=6)
    with pytest.raises(ValueError, match="expected 12"):
        vec.step(np.zeros((2, 5), dtype=np.int64))
    with pytest.raises(ValueError):
        mvpm.VecEnv(0, "map2")


def test_vecenv_step_releases_the_gil():
    # With a switch interval far longer than the test, a thread waiting for
    # the GIL gets it only if the stepping thread lets go of it, which
    # VecEnv.step does while Rust steps the environments.
    vec = mvpm.VecEnv(64, "map2", n_agents=6)
    actions = np.zeros((64, 6), dtype=np.int64)
    go, finished = threading.Event(), threading.Event()

    def waiter():
        go.wait()
        finished.set()

    old = sys.getswitchinterval()
    thread = threading.Thread(target=waiter)
    thread.start()
    try:
        sys.setswitchinterval(100.0)
        go.set()
        ran_during_steps = False
        for _ in range(200):
            vec.step(actions)
            if finished.is_set():
                ran_during_steps = True
                break
    finally:
        sys.setswitchinterval(old)
        thread.join()
    assert ran_during_steps

import numpy as np
import pytest

pytest.importorskip("pettingzoo")

from pettingzoo.test import parallel_api_test, parallel_seed_test  # noqa: E402

from mvpm.pettingzoo import parallel_env  # noqa: E402


@pytest.mark.parametrize("action_mask_in_obs", [False, True])
def test_pettingzoo_parallel_api(action_mask_in_obs):
    parallel_api_test(parallel_env(map="map3", n_agents=3, horizon=120, action_mask_in_obs=action_mask_in_obs),
                      num_cycles=200)


def test_pettingzoo_seed():
    parallel_seed_test(lambda: parallel_env(map="map2", n_agents=6, horizon=150), num_cycles=200)


def test_pettingzoo_truncates_at_the_horizon_and_reports_masks():
    env = parallel_env(map="map2", n_agents=6, horizon=5, render_mode="rgb_array")
    obs, infos = env.reset(seed=3)
    assert set(obs) == set(env.possible_agents)
    assert all(info["action_mask"].dtype == np.int8 for info in infos.values())
    for t in range(5):
        actions = {a: int(np.flatnonzero(infos[a]["action_mask"])[-1]) for a in env.agents}
        obs, rewards, terms, truncs, infos = env.step(actions)
        assert not any(terms.values())
        assert all(truncs.values()) == (t == 4)
    assert env.agents == []
    assert env.state().shape == env.state_space.shape
    assert env.render().shape[2] == 3


def test_pettingzoo_invalid_actions_stay_or_raise():
    env = parallel_env(map="#####\n#S..#\n#...#\n#####\n", n_agents=1, horizon=5)
    obs, infos = env.reset(seed=0)
    blocked = int(np.flatnonzero(infos["agent_0"]["action_mask"] == 0)[0])
    obs, rewards, terms, truncs, infos = env.step({"agent_0": blocked})
    assert infos["agent_0"].get("invalid_action") is True
    strict = parallel_env(map="#####\n#S..#\n#...#\n#####\n", n_agents=1, horizon=5, invalid_action="raise")
    strict.reset(seed=0)
    with pytest.raises(ValueError, match="not available"):
        strict.step({"agent_0": blocked})


def test_pettingzoo_rewards_add_up_to_the_team_reward():
    env = parallel_env(map="map2", n_agents=6)
    shared = parallel_env(map="map2", n_agents=6, shared_reward=True)
    env.reset(seed=1)
    shared.reset(seed=1)
    actions = {a: 0 for a in env.agents}
    _, rewards, *_ = env.step(actions)
    _, team, *_ = shared.step(actions)
    total = sum(rewards.values())
    assert all(abs(v - total) < 1e-3 * max(1.0, abs(total)) for v in team.values())


def test_without_the_extra_the_import_error_names_the_install_line(monkeypatch):
    # `None` in sys.modules makes `import gymnasium` raise ImportError, as
    # it does after a plain `pip install ./python`.
    import importlib
    import sys

    monkeypatch.setitem(sys.modules, "gymnasium", None)
    monkeypatch.delitem(sys.modules, "mvpm.pettingzoo", raising=False)
    with pytest.raises(ImportError, match=r'pip install "\./python\[pettingzoo\]"'):
        importlib.import_module("mvpm.pettingzoo")
    monkeypatch.delitem(sys.modules, "mvpm.pettingzoo", raising=False)


def test_a_pretrained_universal_team_plays_the_pettingzoo_env_on_a_new_map(mvpm_bin, repo, tmp_path):
    import json
    import subprocess

    import mvpm

    held_out = tmp_path / "held-out.txt"
    subprocess.run(
        [mvpm_bin, "maps", "generate", "--family", "warehouse", "--size", "26x20", "--seed", "8", "--out", str(held_out)],
        check=True, capture_output=True,
    )
    checkpoint = repo / "models" / "universal" / "qmix"
    policy = mvpm.Policy.load(checkpoint, map=held_out, n_agents=5)
    env = parallel_env(map=policy.map, n_agents=5, **policy.settings)
    observations, infos = env.reset(seed=7)
    assert len(env.agents) == 5
    assert all(o.shape == env.observation_space(a).shape for a, o in observations.items())
    traced = subprocess.run(
        [mvpm_bin, "rollout", "--map", str(held_out), "--agents", "5", "--seed", "7", "--steps", "40",
         "--checkpoint", str(checkpoint)],
        check=True, capture_output=True, text=True,
    )
    records = [json.loads(line) for line in traced.stdout.splitlines()][1:-1]
    assert len(records) == 40
    for record in records:
        actions = policy.act(env.env)
        assert actions.tolist() == record["actions"]
        assert all(infos[a]["action_mask"][actions[i]] for i, a in enumerate(env.agents))
        observations, rewards, terminations, truncations, infos = env.step(
            {a: int(actions[i]) for i, a in enumerate(env.agents)}
        )
        assert abs(sum(rewards.values()) - record["team_reward"]) < 1e-6

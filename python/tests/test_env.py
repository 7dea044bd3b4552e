import json
import subprocess

import numpy as np
import pytest

import mvpm


def trace(mvpm_bin, repo, *args):
    out = subprocess.run([mvpm_bin, "rollout", *args], cwd=repo, check=True, capture_output=True, text=True)
    return [json.loads(line) for line in out.stdout.splitlines()]


@pytest.mark.parametrize(
    "policy,extra,settings",
    [
        ("greedy", [], {}),
        ("random", ["--intruders", "evasive"], {"intruders": "evasive"}),
        ("gbnn", ["--config", "configs/paper-fit.toml"], {"config": "configs/paper-fit.toml"}),
    ],
)
def test_same_seed_same_trace_as_mvpm_rollout(mvpm_bin, repo, policy, extra, settings, monkeypatch):
    monkeypatch.chdir(repo)
    lines = trace(mvpm_bin, repo, "--map", "maps/map2.txt", "--agents", "6", "--seed", "7",
                  "--policy", policy, "--steps", "60", *extra)
    env = mvpm.Env("maps/map2.txt", n_agents=6, seed=7, **settings)
    env.reset(7)
    reset = lines[0]
    assert reset["event"] == "reset"
    assert env.positions().tolist() == reset["positions"]
    assert (env.height, env.width, env.horizon) == (reset["height"], reset["width"], reset["horizon"])
    planner = mvpm.Planner(policy, env)
    for record in lines[1:-1]:
        actions = planner.act()
        assert actions.tolist() == record["actions"], f"t={record['t']}"
        obs, rewards, team_reward, done, info = env.step(actions)
        assert info["t"] == record["t"] == env.t
        assert env.positions().tolist() == record["positions"]
        assert team_reward == record["team_reward"]
        np.testing.assert_array_equal(rewards, np.asarray(record["agent_rewards"], dtype=np.float32))
        assert env.lambda_mean() == record["lambda_mean"]
        assert env.entropy_total() == record["entropy_total"]
        assert env.metrics()["coverage_rate"] == record["coverage"]
        assert [list(s) for s in info["spawned"]] == record["spawned"]
        assert info["caught"] == record["caught"]
        assert [list(i) for i in env.intruders()] == record["intruders"]
    summary = lines[-1]
    metrics = env.metrics()
    for key in ("coverage_rate", "spawned", "caught"):
        assert metrics[key] == summary[key]


def test_arrays_have_the_documented_shapes_and_types():
    env = mvpm.Env("map3", n_agents=3, seed=1)
    obs = env.reset()
    assert obs.shape == (3, env.obs_len) and obs.dtype == np.float32
    assert env.state().shape == (env.state_len,) and env.state().dtype == np.float32
    masks = env.action_masks()
    assert masks.shape == (3, 9) and masks.dtype == np.bool_ and masks[:, 0].all()
    assert env.lambda_map().shape == (env.height, env.width) and env.lambda_map().dtype == np.float64
    assert env.coverage_map().shape == (env.height, env.width) and env.coverage_map().dtype == np.float32
    assert env.obstacles().shape == (env.height, env.width) and env.obstacles().dtype == np.bool_
    assert env.horizon == 400  # configs/maps.toml's map3 default
    obs2, rewards, team_reward, done, info = env.step(np.zeros(3, dtype=np.int32))
    assert rewards.shape == (3,) and abs(rewards.sum() - team_reward) < 1e-3
    # Returned arrays are copies: stepping again does not change them.
    kept = obs2.copy()
    env.step([0, 0, 0])
    np.testing.assert_array_equal(obs2, kept)
    coverage = env.coverage_map()
    assert set(np.unique(coverage)) <= {0.0, 0.5, 1.0}
    assert (coverage == 0.5).sum() / env.n_free == env.metrics()["coverage_rate"]
    assert not ((coverage == 0.5) & env.obstacles()).any()
    img = env.render()
    assert img.ndim == 3 and img.shape[2] == 3 and img.dtype == np.uint8 and img.std() > 0


def test_reset_seeds_follow_the_documented_sequence():
    a = mvpm.Env("map2", n_agents=6, seed=11)
    b = mvpm.Env("map2", n_agents=6, seed=0)
    np.testing.assert_array_equal(a.reset(), b.reset(seed=11))
    assert a.seed == b.seed == 11
    np.testing.assert_array_equal(a.reset(), b.reset())
    assert a.seed == b.seed == 12


def test_masks_are_respected_by_every_planner():
    for name in ("random", "gbnn", "darp", "greedy"):
        env = mvpm.Env("map1", n_agents=3, seed=2)
        planner = mvpm.Planner(name, env)
        for _ in range(50):
            masks = env.action_masks()
            actions = planner.act()
            assert masks[np.arange(3), actions].all(), name
            env.step(actions)


def test_an_unavailable_action_raises_and_changes_nothing():
    env = mvpm.Env("#####\n#S..#\n#...#\n#####\n", n_agents=1, seed=0, horizon=10)
    masks = env.action_masks()
    blocked = int(np.flatnonzero(~masks[0])[0])
    before = env.positions().copy()
    with pytest.raises(ValueError, match="cannot take action"):
        env.step([blocked])
    np.testing.assert_array_equal(env.positions(), before)
    assert env.t == 0


@pytest.mark.parametrize(
    "kwargs,needle",
    [
        ({"map": "no/such/map.txt"}, "no/such/map.txt"),
        ({"map": "....\n.x..\n"}, "<map text>:2:2"),
        ({"map": "map2", "bogus": 1}, "unknown field `bogus`"),
        ({"map": "map2", "horizon": 0}, "horizon"),
        ({"map": "map2", "reward": "speed"}, "speed"),
        ({"map": "map2", "intruders": "ghost"}, "ghost"),
        ({"map": "map2", "n_agents": 0}, "n_agents 0"),
        ({"map": np.zeros((2, 2, 2))}, "2-D"),
    ],
)
def test_bad_input_raises_value_error_with_the_message(kwargs, needle):
    with pytest.raises(ValueError) as err:
        mvpm.Env(**kwargs)
    assert needle in str(err.value)


def test_bad_actions_raise():
    env = mvpm.Env("map2", n_agents=6)
    with pytest.raises(ValueError, match="expected 6"):
        env.step([0, 0])
    with pytest.raises(ValueError, match="not an action index"):
        env.step([9, 0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="not an action index"):
        env.step(np.full(6, -1))
    with pytest.raises(ValueError, match="integers"):
        env.step(["up"] * 6)
    with pytest.raises(ValueError, match="learner"):
        mvpm.Planner("qmix", env)


def test_settings_reach_the_environment():
    env = mvpm.Env("map2", n_agents=6, reward="coverage", sensor_radius=2, lambda_horizon=5000,
                   intruders={"model": "iid", "spawn_prob": 0.5}, observation={"window_radius": 3})
    config = env.config()
    assert config["reward"] == "coverage" and config["sensor_radius"] == 2
    assert config["lambda_horizon"] == 5000 and config["intruders"]["model"] == "iid"
    assert config["intruders"]["spawn_prob"] == 0.5 and config["observation"]["window_radius"] == 3
    assert env.obs_len == mvpm.Env("map2", n_agents=6).obs_len - 2 * (121 - 49)


def test_an_obstacle_array_is_a_map():
    grid = np.zeros((8, 10), dtype=np.int8)
    grid[3, 2:7] = 1
    env = mvpm.Env(grid, n_agents=2, horizon=30)
    assert (env.height, env.width, env.n_free) == (8, 10, 75)
    np.testing.assert_array_equal(env.obstacles(), grid.astype(bool))


def test_a_trained_run_acts_from_python(mvpm_bin, repo, tmp_path):
    out = tmp_path / "run"
    subprocess.run(
        [mvpm_bin, "train", "--algo", "qmix", "--map", str(repo / "maps" / "map3.txt"), "--agents", "3",
         "--seed", "1", "--out", str(out),
         "--set", "env.horizon=20", "--set", "train.env_steps=200", "--set", "train.n_envs=2",
         "--set", "train.buffer_transitions=200", "--set", "train.learning_starts=64",
         "--set", "train.batch_size=16", "--set", "train.eval_interval=200", "--set", "train.eval_episodes=1",
         "--set", "train.checkpoint_interval=200", "--set", "train.epsilon_anneal_steps=100"],
        check=True, capture_output=True,
    )
    policy = mvpm.Policy.load(out)
    assert policy.name == "qmix" and policy.n_agents == 3
    env = policy.make_env(seed=4)
    assert env.horizon == 20
    evaluated = subprocess.run(
        [mvpm_bin, "rollout", "--map", str(repo / "maps" / "map3.txt"), "--agents", "3", "--seed", "4",
         "--policy", "qmix", "--checkpoint", str(out)],
        check=True, capture_output=True, text=True,
    )
    records = [json.loads(line) for line in evaluated.stdout.splitlines()][1:-1]
    env.reset(4)
    for record in records:
        actions = policy.act(env)
        assert actions.tolist() == record["actions"]
        env.step(actions)
    assert env.done


def test_a_pretrained_universal_team_acts_on_another_map_with_another_team(mvpm_bin, repo, tmp_path):
    held_out = tmp_path / "held-out.txt"
    subprocess.run(
        [mvpm_bin, "maps", "generate", "--family", "rooms", "--size", "30x22", "--seed", "6", "--out", str(held_out)],
        check=True, capture_output=True,
    )
    policy = mvpm.Policy.load(repo / "models" / "universal" / "kan-mix", map=held_out, n_agents=3)
    assert policy.name == "kan-mix" and policy.n_agents == 3
    env = policy.make_env(seed=5)
    env.reset(5)
    traced = subprocess.run(
        [mvpm_bin, "rollout", "--map", str(held_out), "--agents", "3", "--seed", "5", "--steps", "50",
         "--checkpoint", str(repo / "models" / "universal" / "kan-mix")],
        check=True, capture_output=True, text=True,
    )
    records = [json.loads(line) for line in traced.stdout.splitlines()][1:-1]
    assert len(records) == 50
    split = mvpm.Policy.load(repo / "models" / "universal" / "kan-mix", map=held_out, n_agents=3, split_decisions=True)
    for record in records:
        actions = policy.act(env)
        assert actions.tolist() == record["actions"]
        # Deciding as training acts: the same choices here (ties within rounding aside).
        assert split.act(env).tolist() == record["actions"]
        env.step(actions)

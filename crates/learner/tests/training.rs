//! The learners end to end on a tiny map: target copies,
//! resuming from a checkpoint, and that QMIX and KAN-Mix actually learn.

use std::sync::Arc;

use baselines_classic::RandomPolicy;
use env_grid::{Action, Env, EnvConfig, Grid, World};
use learner::{CheckpointTensors, LearnedPolicy, LearnerAlgorithm, LearnerConfig, TrainConfig, Trainer};
use mvpm_policy::Policy;

/// 10×10 with a wall, two agents, T = 50.
const TINY: &str = "\
..........
..........
..........
...####...
..........
..........
......#...
......#...
..........
..........
";

fn world() -> Arc<World> {
    let grid = Grid::parse(TINY, "tiny").unwrap();
    Arc::new(World::new(grid, EnvConfig::new(50)).unwrap())
}

fn tiny_config(algo: LearnerAlgorithm, env_steps: u64) -> LearnerConfig {
    let mut config = LearnerConfig::new(algo);
    let t = &mut config.train;
    t.env_steps = env_steps;
    t.n_envs = 4;
    t.buffer_transitions = 5_000;
    t.learning_starts = 200;
    t.update_interval = 4;
    t.epsilon_anneal_steps = env_steps / 2;
    t.eval_interval = 0;
    t.eval_episodes = 1;
    config
}

fn score(policy: &mut dyn Policy, seeds: &[u64]) -> f64 {
    let mut env = Env::new(world(), 2).unwrap();
    let mut actions = vec![Action::Stay; 2];
    let mut total = 0.0;
    for &seed in seeds {
        env.reset(seed);
        policy.reset(&env, seed);
        while !env.is_done() {
            policy.act(&env, &mut actions).unwrap();
            env.step(&actions).unwrap();
        }
        total += env.metrics().total_reward;
    }
    total / seeds.len() as f64
}

#[test]
fn targets_are_copied_every_interval() {
    let mut config = tiny_config(LearnerAlgorithm::Qmix, 200);
    config.train.target_update_interval = 3;
    config.train.learning_starts = usize::MAX;
    let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
    trainer.train_batch().unwrap();
    // The online and target agents hold the same weights (names past the
    // `online.` / `target.` prefix).
    let same = |t: &Trainer| {
        let (online, target) = (agent_tensors(t, "online"), agent_tensors(t, "target"));
        assert!(!online.is_empty());
        online == target
    };
    assert!(same(&trainer), "targets start as copies");
    trainer.update().unwrap();
    assert!(!same(&trainer), "an update moves the online network only");
    trainer.update().unwrap();
    assert!(!same(&trainer));
    trainer.update().unwrap();
    assert!(same(&trainer), "the third update copies the online network into the target");
}

/// Trains `config` to its budget in one go and again with a checkpoint
/// restored halfway; asserts the rows and every tensor are the same bits.
fn assert_resume_reproduces(config: &LearnerConfig, what: &str) {
    let mut whole = Trainer::new(config.clone(), world(), 2, 9).unwrap();
    let mut rows = Vec::new();
    while !whole.is_done() {
        rows.extend(whole.train_batch().unwrap());
    }

    let mut first = Trainer::new(config.clone(), world(), 2, 9).unwrap();
    let mut resumed_rows = Vec::new();
    while first.env_steps() < config.train.env_steps / 2 {
        resumed_rows.extend(first.train_batch().unwrap());
    }
    let tensors = first.checkpoint_tensors().unwrap();
    let state = first.state();
    let mut replay = Vec::new();
    first.write_replay(&mut replay).unwrap();
    drop(first);

    let mut second = Trainer::new(config.clone(), world(), 2, 9).unwrap();
    second.restore(&state, &tensors, &mut replay.as_slice()).unwrap();
    // The counters are one struct, the trainer's and its checkpoint's alike,
    // and `state.json` holds them among its own keys, as it always did.
    assert_eq!(second.counters(), state.counters, "{what}");
    let json = serde_json::to_value(&state).unwrap();
    assert!(
        json.get("counters").is_none() && json["env_steps"] == state.counters.env_steps,
        "{what}: {json}"
    );
    while !second.is_done() {
        resumed_rows.extend(second.train_batch().unwrap());
    }
    assert_eq!(rows, resumed_rows, "{what}");
    let (a, b) = (whole.checkpoint_tensors().unwrap(), second.checkpoint_tensors().unwrap());
    for (name, t) in a.as_map() {
        let u = &b.as_map()[name];
        let diff = (t - u).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
        assert_eq!(diff, 0.0, "{what}: tensor {name}");
    }
}

#[test]
fn resuming_from_a_checkpoint_reproduces_the_uninterrupted_run() {
    // On both paths: the fast one (the default) and candle's autograd.
    for (algo, fast) in [
        (LearnerAlgorithm::Qmix, true),
        (LearnerAlgorithm::KanMix, true),
        (LearnerAlgorithm::Qmix, false),
        (LearnerAlgorithm::KanMix, false),
    ] {
        let mut config = tiny_config(algo, 1_200);
        config.train.fast = fast;
        assert_resume_reproduces(&config, &format!("{} (fast {fast})", algo.name()));
    }
}

#[test]
fn prioritised_replay_changes_what_both_paths_learn_and_resumes_exactly() {
    for (algo, fast) in [(LearnerAlgorithm::KanMix, true), (LearnerAlgorithm::Vdn, false)] {
        let trained = |alpha: f64| {
            let mut config = tiny_config(algo, 800);
            config.train.fast = fast;
            config.train.priority_alpha = alpha;
            let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
            while !trainer.is_done() {
                trainer.train_batch().unwrap();
            }
            assert!(trainer.replays()[0].is_prioritised() == (alpha > 0.0));
            agent_tensors(&trainer, "online")
        };
        let (uniform, prioritised) = (trained(0.0), trained(0.6));
        assert!(prioritised.iter().all(|(_, w)| w.iter().all(|v| v.is_finite())), "fast {fast}");
        assert_ne!(uniform, prioritised, "{} fast {fast}: prioritised draws are other batches", algo.name());
        let mut config = tiny_config(algo, 800);
        config.train.fast = fast;
        config.train.priority_alpha = 0.6;
        assert_resume_reproduces(&config, &format!("{} prioritised (fast {fast})", algo.name()));
    }
}

/// The tensors of a checkpoint under `prefix`, by the rest of their names.
fn network(tensors: &CheckpointTensors, prefix: &str) -> Vec<(String, Vec<f32>)> {
    let mut out: Vec<(String, Vec<f32>)> = tensors
        .as_map()
        .iter()
        .filter_map(|(name, t)| {
            let rest = name.strip_prefix(prefix)?;
            Some((rest.to_string(), t.flatten_all().unwrap().to_vec1::<f32>().unwrap()))
        })
        .collect();
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

#[test]
fn keep_best_acts_with_the_networks_of_the_best_greedy_evaluation_and_resumes_exactly() {
    for fast in [true, false] {
        let mut config = tiny_config(LearnerAlgorithm::Qmix, 1_200);
        config.train.fast = fast;
        config.train.keep_best = true;
        config.train.eval_interval = 200;
        config.train.eval_episodes = 2;
        let mut trainer = Trainer::new(config.clone(), world(), 2, 9).unwrap();
        // The online networks after every evaluation, and its return.
        let mut evaluated = Vec::new();
        while !trainer.is_done() {
            let rows = trainer.train_batch().unwrap();
            if let Some(eval) = rows.last().and_then(|r| r.eval) {
                let online = network(&trainer.checkpoint_tensors().unwrap(), "online.");
                evaluated.push((trainer.env_steps(), eval.total_reward, online));
            }
        }
        assert!(evaluated.len() >= 5, "{} evaluations", evaluated.len());
        // The first of the best returns is the one kept.
        let best = evaluated.iter().fold(&evaluated[0], |b, e| if e.1 > b.1 { e } else { b });
        let kept = trainer.best_eval().unwrap();
        assert_eq!((kept.env_steps, kept.eval_return), (best.0, best.1), "fast {fast}");
        let checkpoint = trainer.checkpoint_tensors().unwrap();
        let best_networks = network(&checkpoint, "best.");
        assert_eq!(best_networks, best.2, "fast {fast}: the best evaluation's online networks");
        let last = evaluated.last().unwrap();
        // On this seed the best evaluation is not the last, so the kept networks are not the final ones.
        assert!(
            best.0 < last.0 && best_networks != last.2,
            "fast {fast}: best at {}, last at {}",
            best.0,
            last.0
        );
        // The policy acts with them: as a policy of the last networks would, had they been the best.
        let mut swapped = checkpoint.as_map().clone();
        for (name, tensor) in checkpoint.as_map() {
            if let Some(rest) = name.strip_prefix("best.") {
                swapped.insert(format!("online.{rest}"), tensor.clone());
            }
        }
        let swapped = CheckpointTensors::from_map(swapped);
        let plain = LearnerConfig {
            train: TrainConfig { keep_best: false, ..config.train.clone() },
            ..config.clone()
        };
        let seeds = [3, 4];
        let mut kept_policy =
            LearnedPolicy::from_checkpoint(&config, trainer.replays()[0].shape().obs_len, &checkpoint)
                .unwrap();
        let mut reference =
            LearnedPolicy::from_checkpoint(&plain, trainer.replays()[0].shape().obs_len, &swapped).unwrap();
        assert_eq!(score(&mut kept_policy, &seeds), score(&mut reference, &seeds), "fast {fast}");
        // Acting takes the path training took: one decision, `takes_fast_path`.
        assert_eq!(kept_policy.is_fast(), trainer.is_fast(), "fast {fast}");
        assert_eq!(kept_policy.is_fast(), learner::takes_fast_path(&config), "fast {fast}");
        assert_resume_reproduces(&config, &format!("keep_best (fast {fast})"));
    }
    let mut config = tiny_config(LearnerAlgorithm::Vdn, 400);
    config.train.keep_best = true;
    config.train.eval_episodes = 0;
    assert!(config.validate().unwrap_err().to_string().contains("train.keep_best"));
}

#[test]
fn greedy_evaluations_leave_training_unchanged() {
    // keep_best's premise: how often the greedy team is evaluated (and
    // whether its networks are kept) changes nothing the training computes.
    for fast in [true, false] {
        let trained = |eval_interval: u64, keep_best: bool| {
            let mut config = tiny_config(LearnerAlgorithm::KanMix, 800);
            config.train.fast = fast;
            config.train.eval_interval = eval_interval;
            config.train.eval_episodes = 2;
            config.train.keep_best = keep_best;
            let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
            let mut rows = Vec::new();
            while !trainer.is_done() {
                rows.extend(
                    trainer
                        .train_batch()
                        .unwrap()
                        .into_iter()
                        .map(|r| learner::EpisodeRow { eval: None, ..r }),
                );
            }
            (rows, network(&trainer.checkpoint_tensors().unwrap(), "online."))
        };
        let rare = trained(0, false);
        assert_eq!(rare, trained(200, false), "fast {fast}");
        assert_eq!(rare, trained(200, true), "fast {fast}");
    }
}

#[test]
fn the_same_seed_gives_the_same_run_on_each_path_and_the_paths_agree_closely() {
    let run = |algo, fast| {
        let mut config = tiny_config(algo, 800);
        config.train.fast = fast;
        let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
        let mut rows = Vec::new();
        while !trainer.is_done() {
            rows.extend(trainer.train_batch().unwrap());
        }
        rows
    };
    for algo in [LearnerAlgorithm::Vdn, LearnerAlgorithm::KanMix] {
        let (fast, fast_again, reference) = (run(algo, true), run(algo, true), run(algo, false));
        assert_eq!(fast, fast_again, "{}: same seed, same rows", algo.name());
        assert_eq!(reference, run(algo, false), "{}: same seed, same rows (reference)", algo.name());
        // Different rounding, the same learning: the first updates' losses agree closely.
        let first_loss = |rows: &[learner::EpisodeRow]| rows.iter().find_map(|r| r.loss).unwrap();
        let (a, b) = (first_loss(&fast), first_loss(&reference));
        assert!((a - b).abs() <= 1e-3 * b.abs(), "{}: first losses {a} vs {b}", algo.name());
    }
}

#[test]
fn qmix_and_kan_mix_beat_random_and_their_untrained_selves() {
    let seeds: Vec<u64> = (100..106).collect();
    let random = score(&mut RandomPolicy::default(), &seeds);
    for algo in [LearnerAlgorithm::Qmix, LearnerAlgorithm::KanMix] {
        let mut trainer = Trainer::new(tiny_config(algo, 6_000), world(), 2, 1).unwrap();
        let untrained = score(&mut trainer.policy().unwrap(), &seeds);
        while !trainer.is_done() {
            trainer.train_batch().unwrap();
        }
        let trained = score(&mut trainer.policy().unwrap(), &seeds);
        eprintln!("{}: trained {trained:.1}, untrained {untrained:.1}, random {random:.1}", algo.name());
        assert!(trained > 1.2 * random, "{}: trained {trained} vs random {random}", algo.name());
        assert!(
            trained > untrained + 0.1 * random,
            "{}: trained {trained} vs untrained {untrained}",
            algo.name()
        );
    }
}

/// The `agent.` tensors of one network of a checkpoint, by name past the prefix.
fn agent_tensors(t: &Trainer, network: &str) -> Vec<(String, Vec<f32>)> {
    let tensors = t.checkpoint_tensors().unwrap();
    let mut named: Vec<(String, Vec<f32>)> = tensors
        .as_map()
        .iter()
        .filter_map(|(name, tensor)| {
            let rest = name.strip_prefix(network)?.strip_prefix(".agent.")?;
            Some((rest.to_string(), tensor.flatten_all().unwrap().to_vec1::<f32>().unwrap()))
        })
        .collect();
    named.sort_by(|a, b| a.0.cmp(&b.0));
    named
}

#[test]
fn soft_targets_move_a_share_of_the_way_after_every_update_on_both_paths() {
    for fast in [true, false] {
        let mut config = tiny_config(LearnerAlgorithm::Qmix, 400);
        config.train.fast = fast;
        config.train.learning_starts = usize::MAX;
        config.train.target_tau = 0.25;
        let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
        trainer.train_batch().unwrap();
        let before = agent_tensors(&trainer, "target");
        trainer.update().unwrap();
        let (online, target) = (agent_tensors(&trainer, "online"), agent_tensors(&trainer, "target"));
        assert_ne!(online, target, "fast {fast}: a soft update is not a copy");
        for ((name, o), ((_, t), (_, b))) in online.iter().zip(target.iter().zip(&before)) {
            for ((&o, &t), &b) in o.iter().zip(t).zip(b) {
                assert_eq!(t, o * 0.25 + b * 0.75, "fast {fast}: {name}");
            }
        }
    }
    let mut config = tiny_config(LearnerAlgorithm::Qmix, 400);
    config.train.target_tau = 0.0;
    assert!(config.validate().unwrap_err().to_string().contains("train.target_tau"));
}

#[test]
fn the_reward_scale_reaches_the_td_targets_only() {
    let trained = |scale: f64| {
        let mut config = tiny_config(LearnerAlgorithm::Vdn, 400);
        config.train.learning_starts = usize::MAX;
        config.train.reward_scale = scale;
        let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
        let rows = trainer.train_batch().unwrap();
        let mut sample = learner::Sample::default();
        trainer.replays()[0].sample(
            64,
            learner::Returns::one_step(0.99),
            1.0,
            &mut <rand_chacha::ChaCha8Rng as rand::SeedableRng>::seed_from_u64(1),
            &mut sample,
        );
        (rows, sample.rewards)
    };
    let ((rows, plain), (scaled_rows, scaled)) = (trained(1.0), trained(4.0));
    assert_eq!(rows, scaled_rows, "returns and metrics stay unscaled");
    assert!(plain.iter().any(|&r| r != 0.0));
    assert_eq!(scaled, plain.iter().map(|r| r * 4.0).collect::<Vec<_>>());
}

#[test]
fn a_scheduled_learning_rate_reaches_adam_on_both_paths() {
    for fast in [true, false] {
        let after_one_update = |lr: f64, lr_finish: Option<f64>| {
            let mut config = tiny_config(LearnerAlgorithm::Qmix, 400);
            config.train.fast = fast;
            config.train.learning_starts = usize::MAX;
            (config.train.lr, config.train.lr_finish) = (lr, lr_finish);
            let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
            // 200 of the 400 steps: a linear decay is half way.
            trainer.train_batch().unwrap();
            assert_eq!(trainer.env_steps(), 200);
            trainer.update().unwrap();
            agent_tensors(&trainer, "online")
        };
        let scheduled = after_one_update(1e-3, Some(1e-4));
        assert_eq!(scheduled, after_one_update(5.5e-4, None), "fast {fast}");
        assert_ne!(scheduled, after_one_update(1e-3, None), "fast {fast}");
    }
}

#[test]
fn n_step_returns_change_what_both_paths_learn() {
    for fast in [true, false] {
        let trained = |n_step: usize| {
            let mut config = tiny_config(LearnerAlgorithm::KanMix, 400);
            config.train.fast = fast;
            config.train.n_step = n_step;
            let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
            while !trainer.is_done() {
                trainer.train_batch().unwrap();
            }
            assert!(trainer.updates() > 0);
            agent_tensors(&trainer, "online")
        };
        let (one, three) = (trained(1), trained(3));
        assert!(three.iter().all(|(_, w)| w.iter().all(|v| v.is_finite())), "fast {fast}");
        assert_ne!(one, three, "fast {fast}: the 3-step targets are not the 1-step ones");
    }
}

#[test]
fn iql_agents_can_learn_from_their_own_rewards_on_both_paths() {
    for fast in [true, false] {
        let trained = |own: bool| {
            let mut config = tiny_config(LearnerAlgorithm::Iql, 400);
            config.train.fast = fast;
            config.train.agent_rewards = own;
            let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
            let mut rows = Vec::new();
            while !trainer.is_done() {
                rows.extend(trainer.train_batch().unwrap());
            }
            (rows.iter().map(|r| r.episode_return).collect::<Vec<_>>(), agent_tensors(&trainer, "online"))
        };
        let ((team_returns, team), (own_returns, own)) = (trained(false), trained(true));
        // The first batch ran before any update: the same episodes, the same team returns.
        assert_eq!(team_returns[..4], own_returns[..4], "fast {fast}");
        assert_ne!(team, own, "fast {fast}: own rewards are other TD targets");
    }
    let mut config = tiny_config(LearnerAlgorithm::Qmix, 400);
    config.train.agent_rewards = true;
    assert!(config.validate().unwrap_err().to_string().contains("IQL only"));
}

#[test]
fn the_fast_kan_follows_the_reference_through_updates_and_target_copies() {
    // Several updates with a target copy every other one: the fast path's
    // cached fused weights (online and target) must follow every change.
    let trained = |fast: bool| {
        let mut config = tiny_config(LearnerAlgorithm::KanMix, 400);
        config.train.fast = fast;
        config.train.learning_starts = usize::MAX;
        config.train.target_update_interval = 2;
        let mut trainer = Trainer::new(config, world(), 2, 4).unwrap();
        trainer.train_batch().unwrap();
        let losses: Vec<f64> = (0..7).map(|_| trainer.update().unwrap().loss).collect();
        (losses, agent_tensors(&trainer, "target"))
    };
    let ((fast_losses, fast), (reference_losses, reference)) = (trained(true), trained(false));
    for (a, b) in fast_losses.iter().zip(&reference_losses) {
        assert!((a - b).abs() <= 1e-3 * b.abs().max(1e-6), "losses {fast_losses:?} vs {reference_losses:?}");
    }
    for ((name, a), (_, b)) in fast.iter().zip(&reference) {
        let scale = b.iter().fold(1e-6f32, |m, v| m.max(v.abs()));
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= 1e-3 * scale, "target {name}: {x} vs {y}");
        }
    }
}

/// A world of `text` under the universal observation layout.
fn universal_world(text: &str, horizon: u32) -> Arc<World> {
    let mut config = EnvConfig::new(horizon);
    config.observation.layout = env_grid::ObsKind::Universal;
    Arc::new(World::new(Grid::parse(text, "universal").unwrap(), config).unwrap())
}

#[test]
fn under_the_universal_layout_the_paths_agree_and_a_team_acts_on_any_map_with_any_n() {
    let world = universal_world(TINY, 50);
    for algo in [LearnerAlgorithm::Qmix, LearnerAlgorithm::KanMix] {
        let run = |fast| {
            let mut config = tiny_config(algo, 800);
            config.train.fast = fast;
            let mut trainer = Trainer::new(config, world.clone(), 2, 4).unwrap();
            let mut rows = Vec::new();
            while !trainer.is_done() {
                rows.extend(trainer.train_batch().unwrap());
            }
            (rows, trainer)
        };
        let ((fast, trainer), (reference, _)) = (run(true), run(false));
        let first_loss = |rows: &[learner::EpisodeRow]| rows.iter().find_map(|r| r.loss).unwrap();
        let (a, b) = (first_loss(&fast), first_loss(&reference));
        assert!((a - b).abs() <= 1e-3 * b.abs(), "{}: first losses {a} vs {b}", algo.name());

        // Trained with 2 agents on 10 × 10; acts with 5 on a 7 × 23 map it never saw.
        let other = universal_world(&format!("{}\n", vec![".".repeat(23); 7].join("\n")), 30);
        let mut env = Env::new(other, 5).unwrap();
        assert_eq!(env.obs_len(), Env::new(world.clone(), 2).unwrap().obs_len());
        let mut policy = trainer.policy().unwrap();
        let mut actions = vec![Action::Stay; 5];
        env.reset(3);
        policy.reset(&env, 3);
        while !env.is_done() {
            policy.act(&env, &mut actions).unwrap();
            env.step(&actions).unwrap();
        }
        assert!(env.metrics().total_reward > 0.0, "{}", algo.name());
    }
}

/// Three universal maps of different sizes sharing T = 50.
fn universal_pool() -> Vec<Arc<World>> {
    let open = |h: usize, w: usize| format!("{}\n", vec![".".repeat(w); h].join("\n"));
    vec![universal_world(TINY, 50), universal_world(&open(7, 23), 50), universal_world(&open(16, 12), 50)]
}

/// Trains `config` on `pool` (evaluations on its first map, 2 agents,
/// seed 9) until done or past `stop_at` steps; the rows and the trainer.
fn train_on(
    config: &LearnerConfig,
    pool: Vec<Arc<World>>,
    stop_at: Option<u64>,
) -> (Vec<learner::EpisodeRow>, Trainer) {
    let first = Arc::clone(&pool[0]);
    let mut trainer = Trainer::on_maps(config.clone(), pool, first, 2, 9).unwrap();
    let mut rows = Vec::new();
    while !trainer.is_done() && stop_at.is_none_or(|s| trainer.env_steps() < s) {
        rows.extend(trainer.train_batch().unwrap());
    }
    (rows, trainer)
}

/// The uninterrupted run's `rows` and networks (`whole`) are what a run on
/// the universal pool checkpointed at `halfway` steps and restored into a
/// fresh trainer gives, to the bit.
fn assert_pool_resume_reproduces(
    config: &LearnerConfig,
    rows: &[learner::EpisodeRow],
    whole: &Trainer,
    halfway: u64,
    what: &str,
) {
    let (mut resumed, first) = train_on(config, universal_pool(), Some(halfway));
    let (state, tensors) = (first.state(), first.checkpoint_tensors().unwrap());
    let mut replay = Vec::new();
    first.write_replay(&mut replay).unwrap();
    let pool = universal_pool();
    let mut second = Trainer::on_maps(config.clone(), pool.clone(), Arc::clone(&pool[0]), 2, 9).unwrap();
    second.restore(&state, &tensors, &mut replay.as_slice()).unwrap();
    while !second.is_done() {
        resumed.extend(second.train_batch().unwrap());
    }
    assert_eq!(rows, resumed, "{what}");
    let (a, b) = (whole.checkpoint_tensors().unwrap(), second.checkpoint_tensors().unwrap());
    for (name, t) in a.as_map() {
        let diff =
            (t - &b.as_map()[name]).unwrap().abs().unwrap().max_all().unwrap().to_scalar::<f32>().unwrap();
        assert_eq!(diff, 0.0, "{what}: tensor {name}");
    }
}

#[test]
fn training_on_a_pool_of_maps_draws_them_by_episode_and_resumes_to_the_same_bits() {
    let config = tiny_config(LearnerAlgorithm::Qmix, 800);
    let (rows, whole) = train_on(&config, universal_pool(), None);
    assert_eq!(rows, train_on(&config, universal_pool(), None).0, "same seed, same maps, same rows");
    let (alone, _) = train_on(&config, vec![universal_pool().remove(0)], None);
    assert_ne!(rows, alone, "the pool's episodes play other maps than the first alone");
    // Halfway, checkpointed, restored into a fresh trainer on the same pool.
    assert_pool_resume_reproduces(&config, &rows, &whole, 400, "a pool of maps");

    // Maps of other sizes under the paper's layout cannot share a batch.
    let paper =
        |text: &str| Arc::new(World::new(Grid::parse(text, "p").unwrap(), EnvConfig::new(50)).unwrap());
    let error = Trainer::on_maps(config.clone(), vec![paper(TINY), paper("....\n....\n")], paper(TINY), 2, 9)
        .unwrap_err();
    assert!(error.to_string().contains("universal"), "{error}");
}

#[test]
fn a_set_of_team_sizes_trains_one_team_that_resumes_to_the_same_bits() {
    for algo in [LearnerAlgorithm::Qmix, LearnerAlgorithm::KanMix, LearnerAlgorithm::Iql] {
        let mut config = tiny_config(algo, 1200);
        config.train.team_sizes = vec![1, 3];
        config.mixer.form = qmix_mixer::MixerForm::Agents;
        // Evaluations play 2 agents, a size training never draws.
        let (rows, whole) = train_on(&config, universal_pool(), None);
        let name = algo.name();
        let shapes: Vec<_> =
            whole.replays().iter().map(|share| (share.shape().n_agents, share.len())).collect();
        assert_eq!(shapes.iter().map(|s| s.0).collect::<Vec<_>>(), [1, 3], "{name}: a share per size");
        assert!(shapes.iter().all(|s| s.1 > 0), "{name}: both sizes drawn: {shapes:?}");
        assert!(rows.iter().any(|r| r.loss.is_some()), "{name}: it updated");
        assert_pool_resume_reproduces(&config, &rows, &whole, 600, name);
    }

    // QMIX's slots are built for one team; the paper's layout changes length with N.
    let mut slots = tiny_config(LearnerAlgorithm::Qmix, 400);
    slots.train.team_sizes = vec![2, 3];
    let error = Trainer::on_maps(slots, universal_pool(), universal_pool().remove(0), 2, 9).unwrap_err();
    assert!(error.to_string().contains("mixer.form"), "{error}");
    let mut vdn = tiny_config(LearnerAlgorithm::Vdn, 400);
    vdn.train.team_sizes = vec![2, 3];
    let error = Trainer::new(vdn, world(), 2, 9).unwrap_err();
    assert!(error.to_string().contains("universal"), "{error}");
}

/// Every action of `policy` over two episodes of `n` agents on `world`.
fn actions_of(policy: &mut LearnedPolicy, world: &Arc<World>, n: usize) -> Vec<Action> {
    let mut env = Env::new(world.clone(), n).unwrap();
    let (mut actions, mut all) = (vec![Action::Stay; n], Vec::new());
    for seed in [3, 4] {
        env.reset(seed);
        policy.reset(&env, seed);
        while !env.is_done() {
            policy.act(&env, &mut actions).unwrap();
            all.extend_from_slice(&actions);
            env.step(&actions).unwrap();
        }
    }
    all
}

#[test]
fn split_decisions_choose_what_exact_ones_choose_on_either_layout_and_any_team() {
    // Trained a little, so the values are not the initial draw's.
    let mut trainer =
        Trainer::new(tiny_config(LearnerAlgorithm::KanMix, 400), universal_world(TINY, 50), 2, 8).unwrap();
    while !trainer.is_done() {
        trainer.train_batch().unwrap();
    }
    let open = format!("{}\n", vec![".".repeat(6); 4].join("\n"));
    for (world, n) in [(universal_world(TINY, 50), 2), (universal_world(&open, 30), 12)] {
        let exact = actions_of(&mut trainer.policy().unwrap(), &world, n);
        let mut split = trainer.policy().unwrap();
        split.set_split_decisions(true);
        // Twelve agents on 4 × 6: windows hold two teammates on one cell,
        // rows the table cannot code.
        assert_eq!(actions_of(&mut split, &world, n), exact, "{n} agents");
        split.set_split_decisions(false);
        assert_eq!(actions_of(&mut split, &world, n), exact, "{n} agents, whole again");
    }
    let mut trainer = Trainer::new(tiny_config(LearnerAlgorithm::KanMix, 400), world(), 2, 8).unwrap();
    while !trainer.is_done() {
        trainer.train_batch().unwrap();
    }
    let exact = actions_of(&mut trainer.policy().unwrap(), &world(), 2);
    let mut split = trainer.policy().unwrap();
    split.set_split_decisions(true);
    assert_eq!(actions_of(&mut split, &world(), 2), exact, "the paper's layout");
}

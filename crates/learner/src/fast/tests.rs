//! The fast path against candle's autograd: action values, loss and the
//! gradient of every trained variable, for every agent network × mixer,
//! with one-step and n-step returns, uniform and prioritised draws.

use std::sync::Arc;

use env_grid::{EnvConfig, Grid, World};
use mvpm_policy::LearnerAlgorithm;
use proptest::prelude::*;

use crate::{LearnerConfig, Trainer};

/// 8×8 with walls, so masks and the state vary.
const SMALL: &str = "\
........
..##....
........
.....#..
.....#..
........
.#......
........
";

/// The paper's observation layout, or the universal one (whose own
/// columns the agents form of QMIX's mixer reads).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Form {
    Paper,
    UniversalAgents,
}

fn world(form: Form) -> Arc<World> {
    let grid = Grid::parse(SMALL, "small").unwrap();
    let mut config = EnvConfig::new(30);
    if form == Form::UniversalAgents {
        config.observation.layout = env_grid::ObsKind::Universal;
    }
    Arc::new(World::new(grid, config).unwrap())
}

/// A reference-path trainer whose buffer holds one batch of episodes and
/// which never updated (so weights are the seed's draw).
fn filled(
    algo: LearnerAlgorithm,
    form: Form,
    n_agents: usize,
    seed: u64,
    n_step: usize,
    prioritised: bool,
) -> Trainer {
    let mut config = LearnerConfig::new(algo);
    if form == Form::UniversalAgents {
        config.mixer.form = qmix_mixer::MixerForm::Agents;
    }
    config.train.n_step = n_step;
    config.train.priority_alpha = if prioritised { 0.6 } else { 0.0 };
    // IQL's agents learn from their own rewards on odd seeds.
    config.train.agent_rewards = algo == LearnerAlgorithm::Iql && seed % 2 == 1;
    config.train.fast = false;
    config.train.n_envs = 2;
    config.train.batch_size = 16;
    config.train.learning_starts = usize::MAX;
    config.train.buffer_transitions = 1_000;
    // ε = 1: the episodes are random walks; the values below are all the networks'.
    config.train.epsilon_anneal_steps = u64::MAX;
    let mut trainer = Trainer::new(config, world(form), n_agents, seed).unwrap();
    trainer.train_batch().unwrap();
    trainer
}

/// |a − b| ≤ 1e-5 · max |b| (and a floor for all-zero tensors), element by element.
fn assert_close(what: &str, fast: &[f32], reference: &[f32]) {
    assert_within(what, fast, reference, 1e-5);
}

/// A gradient is a sum over the batch's rows, which each path adds in its
/// own order; where the rows' terms cancel, f32 rounding of that sum is a
/// multiple of u · Σ|term| rather than of the sum. KAN-Mix's `hyper_w1` in
/// the agents' form reached 1.3e-5 · max |b| in 160 cases (seed 50 in the
/// regressions file failed CI at 1.04e-5); everything else stayed below
/// 4.1e-6. A wrong term moves an element by its own size, far above this.
fn assert_gradient_close(what: &str, fast: &[f32], reference: &[f32]) {
    assert_within(what, fast, reference, 1e-4);
}

fn assert_within(what: &str, fast: &[f32], reference: &[f32], tolerance: f32) {
    assert_eq!(fast.len(), reference.len(), "{what}: lengths");
    let scale = reference.iter().fold(1e-6f32, |m, v| m.max(v.abs()));
    for (i, (a, b)) in fast.iter().zip(reference).enumerate() {
        assert!(
            (a - b).abs() <= tolerance * scale,
            "{what}[{i}]: fast {a} vs reference {b} (scale {scale}, tolerance {tolerance})"
        );
    }
}

/// Both paths on one sample of a freshly filled buffer; `prioritised` draws
/// it by unequal priorities, so its transitions carry unequal weights.
fn compare(
    algo: LearnerAlgorithm,
    form: Form,
    n_agents: usize,
    seed: u64,
    sample_seed: u64,
    n_step: usize,
    prioritised: bool,
) {
    let mut trainer = filled(algo, form, n_agents, seed, n_step, prioritised);
    if prioritised {
        // Unequal priorities, so the draws carry unequal importance weights.
        let indices: Vec<u32> = (0..1_000).collect();
        let td: Vec<f32> =
            indices.iter().map(|&i| ((i as u64 * 7 + sample_seed) % 13) as f32 / 4.0).collect();
        trainer.replay_mut().update_priorities(&indices, &td);
    }
    let both = trainer.both_paths(sample_seed).unwrap();
    let (ref_stats, ref_grads, ref_q, ref_td) = both.reference;
    let (fast_stats, fast_grads, fast_q, fast_td) = both.fast;
    assert_close("action values", &fast_q, &ref_q);
    assert_close("|TD error| per transition", &fast_td, &ref_td);
    let rel = |a: f64, b: f64| (a - b).abs() <= 1e-5 * b.abs().max(1e-6);
    assert!(rel(fast_stats.loss, ref_stats.loss), "loss {} vs {}", fast_stats.loss, ref_stats.loss);
    assert!(rel(fast_stats.td_error_abs, ref_stats.td_error_abs), "|td| {:?} vs {:?}", fast_stats, ref_stats);
    // A mean of values of both signs can lie near 0: its error is the values' (each within 1e-5).
    let q_scale = f64::from(ref_q.iter().fold(0f32, |m, v| m.max(v.abs())));
    assert!(
        (fast_stats.q_taken_mean - ref_stats.q_taken_mean).abs() <= 1e-5 * q_scale.max(1e-6),
        "q taken {:?} vs {:?}",
        fast_stats,
        ref_stats
    );
    assert!(
        rel(fast_stats.grad_norm, ref_stats.grad_norm),
        "grad norm {} vs {}",
        fast_stats.grad_norm,
        ref_stats.grad_norm
    );
    let mut fast_grads = fast_grads;
    fast_grads.sort_by(|a, b| a.0.cmp(&b.0));
    let names = |g: &[(String, Vec<f32>)]| g.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(names(&fast_grads), names(&ref_grads), "{algo}: the same trained variables");
    let per_agent = names(&ref_grads).iter().any(|n| n.ends_with("hyper_w1.agents.weight"));
    assert_eq!(per_agent, form == Form::UniversalAgents, "{algo}: the mixer's form");
    for ((name, fast), (_, reference)) in fast_grads.iter().zip(&ref_grads) {
        assert_gradient_close(&format!("{algo} d/d {name}"), fast, reference);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 6, ..ProptestConfig::default() })]

    #[test]
    fn iql_gradients_equal_the_reference(seed in 0u64..1000, sample in any::<u64>(), n_agents in 1usize..4, n_step in 1usize..5, prioritised in any::<bool>()) {
        compare(LearnerAlgorithm::Iql, Form::Paper, n_agents, seed, sample, n_step, prioritised);
    }

    #[test]
    fn vdn_gradients_equal_the_reference(seed in 0u64..1000, sample in any::<u64>(), n_agents in 1usize..4, n_step in 1usize..5, prioritised in any::<bool>()) {
        compare(LearnerAlgorithm::Vdn, Form::Paper, n_agents, seed, sample, n_step, prioritised);
    }

    #[test]
    fn qmix_gradients_equal_the_reference(seed in 0u64..1000, sample in any::<u64>(), n_agents in 1usize..4, n_step in 1usize..5, prioritised in any::<bool>()) {
        compare(LearnerAlgorithm::Qmix, Form::Paper, n_agents, seed, sample, n_step, prioritised);
    }

    #[test]
    fn kan_mix_gradients_equal_the_reference(seed in 0u64..1000, sample in any::<u64>(), n_agents in 1usize..4, n_step in 1usize..5, prioritised in any::<bool>()) {
        compare(LearnerAlgorithm::KanMix, Form::Paper, n_agents, seed, sample, n_step, prioritised);
    }

    #[test]
    fn the_agents_forms_gradients_equal_the_reference(seed in 0u64..1000, sample in any::<u64>(), n_agents in 1usize..4, kan in any::<bool>(), n_step in 1usize..3) {
        let algo = if kan { LearnerAlgorithm::KanMix } else { LearnerAlgorithm::Qmix };
        compare(algo, Form::UniversalAgents, n_agents, seed, sample, n_step, false);
    }
}

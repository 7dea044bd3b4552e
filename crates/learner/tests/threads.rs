//! One run on several threads is the run on one, bit for bit: the two
//! forward sides of an update side by side, products split by rows, the
//! replay's gather and the environments' steps split over threads, for
//! every learner, under the paper's layout and the universal one. And the
//! profile a run can keep says where its time went.

use std::sync::Arc;

use env_grid::{EnvConfig, Grid, ObsKind, World};
use learner::{EpisodeRow, LearnerAlgorithm, LearnerConfig, Phase, Trainer};

/// 20 × 20 with walls: batches of 128 transitions × 3 agents (384 rows)
/// are past every threshold from which work is split.
fn world(universal: bool) -> Arc<World> {
    let mut text = String::new();
    for r in 0..20 {
        let row: String =
            (0..20).map(|c| if (r == 6 && c < 14) || (c == 12 && r > 10) { '#' } else { '.' }).collect();
        text.push_str(&row);
        text.push('\n');
    }
    let mut config = EnvConfig::new(50);
    if universal {
        config.observation.layout = ObsKind::Universal;
    }
    Arc::new(World::new(Grid::parse(&text, "walls").unwrap(), config).unwrap())
}

fn config(algo: LearnerAlgorithm) -> LearnerConfig {
    let mut config = LearnerConfig::new(algo);
    let t = &mut config.train;
    t.env_steps = 600;
    t.n_envs = 4;
    t.batch_size = 128;
    t.buffer_transitions = 5_000;
    t.learning_starts = 200;
    t.update_interval = 4;
    t.target_update_interval = 20;
    t.epsilon_anneal_steps = 300;
    t.eval_interval = 400;
    t.eval_episodes = 1;
    config
}

/// The rows of a whole run on `threads` threads and its tensors' bits.
fn run(
    algo: LearnerAlgorithm,
    universal: bool,
    threads: usize,
) -> (Vec<EpisodeRow>, Vec<(String, Vec<u32>)>) {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    pool.install(|| {
        let mut trainer = Trainer::new(config(algo), world(universal), 3, 11).unwrap();
        assert!(trainer.is_fast());
        let mut rows = Vec::new();
        while !trainer.is_done() {
            rows.extend(trainer.train_batch().unwrap());
        }
        let tensors = trainer.checkpoint_tensors().unwrap();
        let mut bits: Vec<(String, Vec<u32>)> = tensors
            .as_map()
            .iter()
            .map(|(name, t)| {
                let values = t.flatten_all().unwrap().to_dtype(candle_core::DType::F32).unwrap();
                (name.clone(), values.to_vec1::<f32>().unwrap().iter().map(|v| v.to_bits()).collect())
            })
            .collect();
        bits.sort_by(|a, b| a.0.cmp(&b.0));
        (rows, bits)
    })
}

#[test]
fn a_run_on_three_threads_has_the_bits_of_the_run_on_one() {
    for algo in
        [LearnerAlgorithm::Iql, LearnerAlgorithm::Vdn, LearnerAlgorithm::Qmix, LearnerAlgorithm::KanMix]
    {
        for universal in [false, true] {
            let (rows, tensors) = run(algo, universal, 1);
            assert!(rows.iter().any(|r| r.loss.is_some_and(|l| l > 0.0)), "{algo}: it learned");
            let (rows3, tensors3) = run(algo, universal, 3);
            assert_eq!(rows, rows3, "{algo} (universal: {universal}): the rows");
            assert_eq!(tensors.len(), tensors3.len());
            for ((name, a), (_, b)) in tensors.iter().zip(&tensors3) {
                assert!(a == b, "{algo} (universal: {universal}): tensor {name} differs");
            }
        }
    }
}

#[test]
fn a_profiled_run_times_every_phase_it_went_through() {
    for threads in [1, 2] {
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
        pool.install(|| {
            let mut trainer = Trainer::new(config(LearnerAlgorithm::KanMix), world(false), 3, 5).unwrap();
            assert!(trainer.profile().is_none(), "no profile unless asked");
            trainer.train_batch().unwrap();
            trainer.set_profiling(true);
            let started = std::time::Instant::now();
            while !trainer.is_done() {
                trainer.train_batch().unwrap();
            }
            let wall = started.elapsed().as_secs_f64();
            let profile = trainer.profile().unwrap();
            let timed: f64 = profile.phases().map(|(_, t)| t.seconds).sum();
            assert!(timed > 0.0 && timed <= wall, "{timed} s timed of {wall} s");
            let updates = profile.get(Phase::Loss).calls;
            assert!(updates > 0, "updates were timed");
            let sides = match threads {
                1 => {
                    [Phase::NextPass, Phase::TargetMixer, Phase::Forward, Phase::Mixer, Phase::AgentBackward]
                        .to_vec()
                }
                _ => vec![Phase::ForwardPasses, Phase::BackwardPasses],
            };
            for phase in sides.into_iter().chain([Phase::ReplaySample, Phase::Loss, Phase::Adam]) {
                assert!(profile.get(phase).calls >= updates, "{threads} threads: {}", phase.name());
            }
            for phase in [Phase::Act, Phase::EnvStep, Phase::ReplayWrite, Phase::Evaluation] {
                assert!(profile.get(phase).calls > 0, "{}", phase.name());
            }
            assert_eq!(profile.get(Phase::ReferenceUpdate).calls, 0, "the fast path times its phases");
            let backward = if threads == 1 { Phase::AgentBackward } else { Phase::BackwardPasses };
            assert!(profile.get(backward).flops > 0, "the agent's products are counted");
        });
    }
}

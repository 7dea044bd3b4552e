//! `mvpm bench update --profile`: where `mvpm train`'s time goes, phase by
//! phase, for each learner at `standard`'s settings, with the rate of each
//! phase's products against the core's measured fused multiply-add peak.
//!
//! Training runs as `mvpm train` runs it (the same trainer, its batch of
//! environments, its replay, its evaluations), on the fast path, after one
//! untimed batch that fills the replay and warms the caches. A checkpoint
//! is written once into a temporary directory and charged at `standard`'s
//! cadence.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use learner::{LearnerAlgorithm, Profile, Trainer};
use serde::Serialize;

use super::BenchUpdateArgs;
use crate::train::{MetricsPrefix, TrainArgs, resolve, save_checkpoint};

/// The most batches `--profile` times per learner.
const MAX_BATCHES: u64 = 100;

/// The most threads `--threads` may ask for.
const MAX_THREADS: usize = 1024;

#[derive(Serialize)]
struct PhaseRecord {
    phase: &'static str,
    ms_per_update: f64,
    share: f64,
    gflop_per_update: f64,
    gflops: f64,
    roofline: f64,
}

#[derive(Serialize)]
struct ProfileRecord {
    algo: String,
    isa: String,
    cpu: String,
    threads: usize,
    fma_peak_gflops: f64,
    updates: u64,
    env_steps: u64,
    env_steps_per_s: f64,
    ms_per_update: f64,
    phases: Vec<PhaseRecord>,
    /// Each timed batch's wall seconds, in the order they ran.
    batch_s: Vec<f64>,
    /// Each timed batch's seconds in the update's phases.
    update_s: Vec<f64>,
}

pub(super) fn run(args: &BenchUpdateArgs) -> Result<()> {
    if !(1..=MAX_BATCHES).contains(&args.batches) {
        bail!("--batches must lie in 1..={MAX_BATCHES}, got {}", args.batches);
    }
    let counts = match args.threads.is_empty() {
        true => vec![crate::threads()],
        false => args.threads.clone(),
    };
    if let Some(&bad) = counts.iter().find(|&&n| !(1..=MAX_THREADS).contains(&n)) {
        bail!("--threads: each count must lie in 1..={MAX_THREADS}, got {bad}");
    }
    let (isa, cpu) = (fast_kernels::isa(), crate::layout::cpu_name());
    let peak = fast_kernels::fma_peak_gflops(isa, 0.5);
    if !args.json {
        println!("{cpu}, {isa}");
        println!(
            "measured FMA peak of one thread: {peak:.1} GFLOP/s (the roofline column's 100 % per thread)"
        );
    }
    let pools = counts
        .iter()
        .map(|&threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .with_context(|| format!("cannot start {threads} threads"))
        })
        .collect::<Result<Vec<_>>>()?;
    // One trainer per learner and thread count, their timed batches
    // interleaved (ABBA: each batch in order, the next in reverse), so that
    // a machine that slows down for a while slows every learner and count
    // alike, and the guards' ratios compare batches that ran side by side;
    // the trainers of one learner follow the same bits.
    let mut runs = Vec::new();
    for &algo in &args.algos {
        for (&threads, pool) in counts.iter().zip(&pools) {
            runs.push((pool, pool.install(|| Profiled::start(args, algo, threads))?));
        }
    }
    for batch in 0..args.batches {
        let order: Vec<usize> = match batch % 2 {
            0 => (0..runs.len()).collect(),
            _ => (0..runs.len()).rev().collect(),
        };
        for i in order {
            let (pool, run) = &mut runs[i];
            pool.install(|| run.batch())?;
        }
    }
    let mut records = Vec::new();
    for (pool, run) in runs {
        let record = pool.install(|| run.finish(peak))?;
        if args.json {
            println!("{}", serde_json::to_string(&record)?);
        } else {
            print_table(&record);
        }
        records.push(record);
    }
    check(args, &records, &counts)
}

/// The guards `.ci/run` asks for, on ratios measured in this one run.
fn check(args: &BenchUpdateArgs, records: &[ProfileRecord], counts: &[usize]) -> Result<()> {
    let find = |algo: &str, threads: usize| records.iter().find(|r| r.algo == algo && r.threads == threads);
    let (fewest, most) =
        (counts.iter().min().copied().unwrap_or(1), counts.iter().max().copied().unwrap_or(1));
    if let Some(required) = args.require_thread_speedup {
        if fewest == most {
            bail!("--require-thread-speedup needs two thread counts in --threads");
        }
        for algo in &args.algos {
            let name = algo.to_string();
            if let (Some(one), Some(many)) = (find(&name, fewest), find(&name, most)) {
                let overall = many.env_steps_per_s / one.env_steps_per_s;
                // Batch b of each count ran next to the other's, on the
                // same steps: their ratio, taken at its median, is the one
                // a passing load spike moves least.
                let speedup = median_ratio(&one.batch_s, &many.batch_s);
                println!(
                    "{name}: {most} threads give {speedup:.2}x the env steps/s of {fewest} \
                     (median of {} side-by-side batches; {overall:.2}x over all)",
                    one.batch_s.len()
                );
                if speedup < required {
                    bail!(
                        "{name}: {most} threads give {speedup:.2}x the env steps/s of {fewest}, below {required}x"
                    );
                }
            }
        }
    }
    if let Some(allowed) = args.require_kan_ratio {
        let (Some(kan), Some(qmix)) = (find("kan-mix", fewest), find("qmix", fewest)) else {
            bail!("--require-kan-ratio needs both kan-mix and qmix in --algos");
        };
        // Batch b of each learner ran next to the other's (the same
        // environment steps and updates): the median of their update times'
        // ratios, which a clock that drifts between the learners moves
        // least (a run of each after the other read 1.22x to 1.85x on one
        // Zen 3 host within an hour).
        let ratio = median_ratio(&kan.update_s, &qmix.update_s);
        let overall = kan.ms_per_update / qmix.ms_per_update;
        println!(
            "kan-mix's update takes {ratio:.2}x qmix's ({fewest} thread{}; median of {} side-by-side \
             batches; {overall:.2}x over all)",
            if fewest == 1 { "" } else { "s" },
            kan.update_s.len()
        );
        if ratio > allowed {
            bail!("kan-mix's update takes {ratio:.2}x qmix's, above {allowed}x");
        }
    }
    Ok(())
}

/// The median of `slow[b] / fast[b]` over the batches both timed.
fn median_ratio(slow: &[f64], fast: &[f64]) -> f64 {
    let mut ratios: Vec<f64> = slow.iter().zip(fast).map(|(s, f)| s / f.max(f64::MIN_POSITIVE)).collect();
    ratios.sort_by(f64::total_cmp);
    match ratios.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => ratios[n / 2],
        n => 0.5 * (ratios[n / 2 - 1] + ratios[n / 2]),
    }
}

/// One learner at one thread count, mid-profile: built and warmed by
/// `start`, timed a batch at a time by `batch` (inside its thread pool).
struct Profiled {
    algo: LearnerAlgorithm,
    threads: usize,
    trainer: Trainer,
    checkpoint_interval: u64,
    steps0: u64,
    updates0: u64,
    batch_s: Vec<f64>,
    /// Each timed batch's seconds in the update's phases.
    update_s: Vec<f64>,
}

/// The seconds a profile has charged to the update's phases so far.
fn update_seconds(profile: &Profile) -> f64 {
    profile.phases().filter(|(p, _)| p.in_update()).map(|(_, t)| t.seconds).sum()
}

/// [`update_seconds`] of a trainer's profile (none yet: 0).
fn trainer_update_seconds(trainer: &Trainer) -> f64 {
    trainer.profile().map_or(0.0, update_seconds)
}

impl Profiled {
    fn start(args: &BenchUpdateArgs, algo: LearnerAlgorithm, threads: usize) -> Result<Self> {
        let world = args.env.build_env()?.world().clone();
        let horizon = world.config().horizon;
        let mut sets = crate::experiment::standard_sets(algo, horizon);
        // The budget never ends inside the profile (an end would add an evaluation).
        sets.retain(|s| crate::train::set_key(s) != "train.env_steps");
        sets.push("train.env_steps=1000000000".into());
        let train_args = TrainArgs {
            env: args.env.clone(),
            algo,
            set: sets,
            seed: 0,
            out: PathBuf::new(),
            resume: false,
            maps: None,
            team_sizes: None,
            drop_final_replay: false,
        };
        let resolved = resolve(&train_args)?;
        let config = resolved.learner.clone();
        let checkpoint_interval = config.train.checkpoint_interval;
        let mut trainer = Trainer::new(config, Arc::clone(&world), args.env.agents, 0)
            .with_context(|| format!("--agents {}", args.env.agents))?;
        if !trainer.is_fast() {
            bail!("{algo}: the fast path is not taken on this CPU, so there is nothing to profile");
        }
        trainer.train_batch().with_context(|| format!("{algo}: the untimed batch"))?;
        trainer.set_profiling(true);
        let (steps0, updates0) = (trainer.env_steps(), trainer.updates());
        let (batch_s, update_s) = (Vec::new(), Vec::new());
        Ok(Self { algo, threads, trainer, checkpoint_interval, steps0, updates0, batch_s, update_s })
    }

    fn batch(&mut self) -> Result<()> {
        let (start, update0) = (Instant::now(), trainer_update_seconds(&self.trainer));
        self.trainer.train_batch().with_context(|| format!("{}: a profiled batch", self.algo))?;
        self.batch_s.push(start.elapsed().as_secs_f64());
        self.update_s.push(trainer_update_seconds(&self.trainer) - update0);
        Ok(())
    }

    fn finish(self, peak: f64) -> Result<ProfileRecord> {
        let Self { algo, threads, trainer, checkpoint_interval, steps0, updates0, batch_s, update_s } = self;
        let (env_steps, updates) = (trainer.env_steps() - steps0, trainer.updates() - updates0);
        let profile = trainer.profile().cloned().unwrap_or_default();
        // One checkpoint (replay included, as a run writes it), charged at
        // `standard`'s cadence: a share env_steps / checkpoint_interval of it.
        let dir = tempfile_dir()?;
        let started = Instant::now();
        let saved = save_checkpoint(&trainer, &dir, MetricsPrefix::of(b""), 0.0);
        let checkpoint_s = started.elapsed().as_secs_f64();
        let _ = std::fs::remove_dir_all(&dir);
        saved?;
        let charged = checkpoint_s * env_steps as f64 / checkpoint_interval.max(1) as f64;
        Ok(record(algo, &profile, peak, threads, (batch_s, update_s), env_steps, updates, charged))
    }
}

fn tempfile_dir() -> Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!("mvpm-profile-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    Ok(dir)
}

#[allow(clippy::too_many_arguments)]
fn record(
    algo: LearnerAlgorithm,
    profile: &Profile,
    peak: f64,
    threads: usize,
    (batch_s, update_s): (Vec<f64>, Vec<f64>),
    env_steps: u64,
    updates: u64,
    checkpoint_s: f64,
) -> ProfileRecord {
    let wall: f64 = batch_s.iter().sum();
    let per = updates.max(1) as f64;
    let total = wall + checkpoint_s;
    let mut phases: Vec<PhaseRecord> = profile
        .phases()
        .filter(|(_, t)| t.calls > 0)
        .map(|(phase, t)| phase_record(phase.name(), t.seconds, t.flops, per, total, peak * threads as f64))
        .collect();
    let timed: f64 = profile.phases().map(|(_, t)| t.seconds).sum();
    phases.push(phase_record("checkpoint (at standard's interval)", checkpoint_s, 0, per, total, peak));
    phases.push(phase_record(
        "other (loop, counters, stop polls)",
        (wall - timed).max(0.0),
        0,
        per,
        total,
        peak,
    ));
    let update = update_seconds(profile);
    ProfileRecord {
        algo: algo.to_string(),
        isa: fast_kernels::isa().to_string(),
        cpu: crate::layout::cpu_name(),
        threads,
        fma_peak_gflops: peak,
        updates,
        env_steps,
        env_steps_per_s: env_steps as f64 / total,
        ms_per_update: update * 1e3 / per,
        phases,
        batch_s,
        update_s,
    }
}

/// One phase's row; `roof` is the threads' summed FMA peak.
fn phase_record(
    name: &'static str,
    seconds: f64,
    flops: u64,
    per: f64,
    total: f64,
    roof: f64,
) -> PhaseRecord {
    let gflops = if seconds > 0.0 { flops as f64 / seconds / 1e9 } else { 0.0 };
    PhaseRecord {
        phase: name,
        ms_per_update: seconds * 1e3 / per,
        share: seconds / total.max(f64::MIN_POSITIVE),
        gflop_per_update: flops as f64 / per / 1e9,
        gflops,
        roofline: gflops / roof,
    }
}

fn print_table(r: &ProfileRecord) {
    println!();
    println!(
        "{}, {} thread{}: {} updates, {} env steps, {:.0} env steps/s, update {:.2} ms",
        r.algo,
        r.threads,
        if r.threads == 1 { "" } else { "s" },
        r.updates,
        r.env_steps,
        r.env_steps_per_s,
        r.ms_per_update
    );
    println!(
        "{:<46} {:>8} {:>7} {:>9} {:>8} {:>9}",
        "phase", "ms/upd", "share", "GFLOP/upd", "GFLOP/s", "roofline"
    );
    for p in &r.phases {
        // Element-wise phases have no counted products: no rate.
        let (gflop, rate, roof) = match p.gflop_per_update > 0.0 {
            true => (
                format!("{:.4}", p.gflop_per_update),
                format!("{:.1}", p.gflops),
                format!("{:.0}%", 100.0 * p.roofline),
            ),
            false => ("-".into(), "-".into(), "-".into()),
        };
        println!(
            "{:<46} {:>8.3} {:>6.1}% {:>9} {:>8} {:>9}",
            p.phase,
            p.ms_per_update,
            100.0 * p.share,
            gflop,
            rate,
            roof
        );
    }
}

#[cfg(test)]
mod tests {
    use super::median_ratio;

    #[test]
    fn the_thread_guard_reads_the_median_batch_not_a_spiked_one() {
        // The second pair's two-thread batch hit a load spike.
        let one = [6.0, 6.0, 6.0];
        let two = [4.0, 9.0, 3.75];
        assert_eq!(median_ratio(&one, &two), 1.5);
        assert_eq!(median_ratio(&[6.0, 6.0], &[4.0, 3.0]), 1.75);
        assert!(median_ratio(&[], &[]).is_nan());
    }
}

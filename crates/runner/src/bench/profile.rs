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
}

pub(super) fn run(args: &BenchUpdateArgs) -> Result<()> {
    if !(1..=MAX_BATCHES).contains(&args.batches) {
        bail!("--batches must lie in 1..={MAX_BATCHES}, got {}", args.batches);
    }
    let (isa, cpu, threads) = (fast_kernels::isa(), crate::layout::cpu_name(), crate::threads());
    let peak = fast_kernels::fma_peak_gflops(isa, 0.5);
    if !args.json {
        println!("{cpu}, {isa}, {threads} thread{}", if threads == 1 { "" } else { "s" });
        println!("measured FMA peak of one thread: {peak:.1} GFLOP/s (the roofline column's 100 %)");
    }
    for &algo in &args.algos {
        let record = profile(args, algo, peak)?;
        if args.json {
            println!("{}", serde_json::to_string(&record)?);
        } else {
            print_table(&record);
        }
    }
    Ok(())
}

fn profile(args: &BenchUpdateArgs, algo: LearnerAlgorithm, peak: f64) -> Result<ProfileRecord> {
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
    let start = Instant::now();
    for _ in 0..args.batches {
        trainer.train_batch().with_context(|| format!("{algo}: a profiled batch"))?;
    }
    let wall = start.elapsed().as_secs_f64();
    let (env_steps, updates) = (trainer.env_steps() - steps0, trainer.updates() - updates0);
    let mut profile = trainer.profile().cloned().unwrap_or_default();
    // One checkpoint (replay included, as a run writes it), charged at
    // `standard`'s cadence: a share env_steps / checkpoint_interval of it.
    let dir = tempfile_dir()?;
    let started = Instant::now();
    save_checkpoint(&trainer, &dir, MetricsPrefix::of(b""), 0.0)?;
    let checkpoint_s = started.elapsed().as_secs_f64();
    let _ = std::fs::remove_dir_all(&dir);
    let charged = checkpoint_s * env_steps as f64 / checkpoint_interval.max(1) as f64;
    Ok(record(algo, &mut profile, peak, wall, env_steps, updates, charged))
}

fn tempfile_dir() -> Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!("mvpm-profile-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
    Ok(dir)
}

fn record(
    algo: LearnerAlgorithm,
    profile: &mut Profile,
    peak: f64,
    wall: f64,
    env_steps: u64,
    updates: u64,
    checkpoint_s: f64,
) -> ProfileRecord {
    let per = updates.max(1) as f64;
    let total = wall + checkpoint_s;
    let mut phases: Vec<PhaseRecord> = profile
        .phases()
        .filter(|(_, t)| t.calls > 0)
        .map(|(phase, t)| phase_record(phase.name(), t.seconds, t.flops, per, total, peak))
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
    let update: f64 = profile.phases().filter(|(p, _)| p.in_update()).map(|(_, t)| t.seconds).sum();
    ProfileRecord {
        algo: algo.to_string(),
        isa: fast_kernels::isa().to_string(),
        cpu: crate::layout::cpu_name(),
        threads: crate::threads(),
        fma_peak_gflops: peak,
        updates,
        env_steps,
        env_steps_per_s: env_steps as f64 / total,
        ms_per_update: update * 1e3 / per,
        phases,
    }
}

fn phase_record(
    name: &'static str,
    seconds: f64,
    flops: u64,
    per: f64,
    total: f64,
    peak: f64,
) -> PhaseRecord {
    let gflops = if seconds > 0.0 { flops as f64 / seconds / 1e9 } else { 0.0 };
    PhaseRecord {
        phase: name,
        ms_per_update: seconds * 1e3 / per,
        share: seconds / total.max(f64::MIN_POSITIVE),
        gflop_per_update: flops as f64 / per / 1e9,
        gflops,
        roofline: gflops / (peak * crate::threads() as f64),
    }
}

fn print_table(r: &ProfileRecord) {
    println!();
    println!(
        "{}: {} updates, {} env steps, {:.0} env steps/s, update {:.2} ms",
        r.algo, r.updates, r.env_steps, r.env_steps_per_s, r.ms_per_update
    );
    println!(
        "{:<38} {:>9} {:>7} {:>9} {:>8} {:>9}",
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
            "{:<38} {:>9.3} {:>6.1}% {:>9} {:>8} {:>9}",
            p.phase,
            p.ms_per_update,
            100.0 * p.share,
            gflop,
            rate,
            roof
        );
    }
}

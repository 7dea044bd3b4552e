//! The `mvpm` runner as a library: the command line ([`Cli`], [`run`]) for
//! the `mvpm` binary, and for the Python extension (`python/`) what it
//! needs to load maps, configs and checkpoints and draw pictures exactly
//! as the command line does: [`EnvSource`] (one way to build an
//! environment), [`ResolvedRun`] (a training run's `config.toml`),
//! [`build_policy`] (any algorithm, a learner from its checkpoint), and the
//! episode pictures. [`layout`] holds every on-disk format the runner
//! writes. The rest is private to the binary.
//!
//! Only this crate (and `xtask`) touches the filesystem and the terminal; the
//! library crates below it receive text and structs. Errors are `anyhow`
//! errors whose chain names the file, line or flag at fault.

#![deny(missing_docs)]
#![deny(unsafe_code)]

/// A line on stderr that can never end the run: progress and notes go to a
/// terminal or a log that may be gone (`mvpm train 2>&1 | head -1`).
#[macro_export]
macro_rules! note {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr(), $($arg)*);
    }};
}

mod args;
mod bench;
mod cli;
mod config;
mod env_source;
mod episode;
mod eval;
mod experiment;
mod files;
pub mod layout;
mod maps;
mod memory;
mod plots;
mod policies;
mod render;
mod rollout;
mod run_kind;
mod signals;
mod train;
mod universal;

pub use args::EnvArgs;
pub use cli::{BenchCommand, Cli, Command};
pub use env_source::{EnvLayer, EnvSource, MapSource, PAPER_MAPS};
pub use episode::{agent_colour, heat_table};
pub use layout::MAP_FILE;
pub use plots::{map_picture_size, trajectories_rgb};
pub use policies::{Built, ModelCost, build as build_policy, build_with as build_policy_with};
pub use rollout::{live_intruders, spawned};
pub use signals::Interrupted;
pub use train::{ResolvedRun, RunInfo};

/// Runs one subcommand of the command line (what `mvpm` does after
/// parsing its flags). A stop by a signal is an [`Interrupted`] error.
pub fn run(command: Command) -> anyhow::Result<()> {
    match command {
        Command::Rollout(args) => rollout::run(&args),
        Command::Eval(args) => eval::run(&args),
        Command::Train(args) => train::run(&args),
        Command::Render(args) => render::run(&args),
        Command::Experiment(args) => experiment::run(&args),
        Command::Universal(args) => universal::run(&args),
        Command::Report(args) => experiment::report(&args),
        Command::Bench(BenchCommand::Env(args)) => bench::run_env(&args),
        Command::Bench(BenchCommand::Update(args)) => bench::run_update(&args),
        Command::Bench(BenchCommand::Decision(args)) => bench::run_decision(&args),
        Command::Maps(command) => maps::run(&command),
    }
}

use std::sync::OnceLock;

/// `RAYON_NUM_THREADS` as the user set it (before `main` pins it), or `None`.
static USER_THREADS: OnceLock<Option<usize>> = OnceLock::new();

/// The threads this process runs on: `RAYON_NUM_THREADS` as `main` pinned
/// it before any thread existed (1 where it is not set, as in a library).
pub fn threads() -> usize {
    std::env::var("RAYON_NUM_THREADS").ok().and_then(|v| v.trim().parse().ok()).unwrap_or(1)
}

/// The threads the user gave this process through `RAYON_NUM_THREADS`, if any.
pub fn user_threads() -> Option<usize> {
    USER_THREADS.get().copied().flatten()
}

/// Records the `RAYON_NUM_THREADS` the user gave (before a front end pins it).
pub fn set_user_threads(threads: Option<usize>) {
    let _ = USER_THREADS.set(threads);
}

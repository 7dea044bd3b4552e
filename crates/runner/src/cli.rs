//! The command line (SPEC §12): the subcommands and their flags. Each
//! subcommand's flags live beside its code; `main` dispatches.

use clap::{Parser, Subcommand};

use crate::bench::{BenchDecisionArgs, BenchEnvArgs, BenchUpdateArgs};
use crate::eval::EvalArgs;
use crate::experiment::{ExperimentArgs, ReportArgs};
use crate::maps::MapsCommand;
use crate::render::RenderArgs;
use crate::rollout::RolloutArgs;
use crate::train::TrainArgs;
use crate::universal::UniversalArgs;

// clap turns doc comments into `--help` text, so the command line's types
// are documented by their attributes and their variants' help.
#[allow(missing_docs)]
#[derive(Debug, Parser)]
#[command(name = "mvpm", version, about = "Multi-agent visibility-based persistent monitoring")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[allow(missing_docs)]
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run one episode and print it as JSON Lines.
    Rollout(RolloutArgs),
    /// Evaluate an algorithm over several episodes (SPEC §8 metrics, mean and 95% CI).
    Eval(EvalArgs),
    /// Train a learner (iql, vdn, qmix, kan-mix) into a run directory.
    Train(TrainArgs),
    /// Draw one episode: trajectories and the final entropy map as PNGs.
    Render(RenderArgs),
    /// Train and evaluate every algorithm on one map (SPEC §11), resumably.
    Experiment(ExperimentArgs),
    /// Train universal teams on generated maps and a set of team sizes, and
    /// evaluate them zero-shot on the paper cells and held-out maps beside
    /// the planners (issue 41's benchmark), resumably.
    Universal(UniversalArgs),
    /// Rebuild an experiment's summary tables and plots from its finished runs.
    Report(ReportArgs),
    /// Measure throughput.
    #[command(subcommand)]
    Bench(BenchCommand),
    /// Make maps: draw one from a family (rooms, caves, maze, random, warehouse, open).
    #[command(subcommand)]
    Maps(MapsCommand),
}

#[allow(missing_docs)]
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Environment steps per second: one environment, one thread, random
    /// actions, every agent's observation and the pooled state built every step.
    Env(BenchEnvArgs),
    /// Learner updates on the fast path against the candle reference path,
    /// interleaved in one process: time per update and their ratio.
    Update(BenchUpdateArgs),
    /// Team decision time of trained checkpoints and fresh per-map learners
    /// on one map and team, in alternating rounds: time per decision and the
    /// ratio to the per-map learner of the same algorithm.
    Decision(BenchDecisionArgs),
}

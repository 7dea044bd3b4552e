//! `cargo xtask`: the workspace's task runner.
//!
//! Deliberately thin: it builds the release `mvpm` binary and spawns it, so
//! that work always runs optimised and this crate never links the numeric
//! crates. Tasks:
//!
//! - `cargo xtask mvpm ARGS...` — build `mvpm` in release and run it with ARGS
//!   (for example `cargo xtask mvpm rollout --map maps/map2.txt --agents 6 --seed 3`).
//! - `cargo xtask bench-env` — `mvpm bench env` on map2 with 3, 6 and 9 agents.
//! - `cargo xtask experiment MAP --agents N [--preset smoke|quick|standard|long|paper]
//!   [--algos a,b,..] [--seeds K] [--ablation] [--out DIR] [--shard i/n]` —
//!   `mvpm experiment`: every algorithm trained and evaluated, resumably.
//! - `cargo xtask report DIR` — `mvpm report`: the summary tables and plots
//!   rebuilt from an experiment's finished runs (after sharded runs, say).
//! - `cargo xtask universal --out DIR [--preset ..] [--seeds K] [--shard i/n]` —
//!   `mvpm universal`: the universal teams trained on generated maps and
//!   evaluated zero-shot on the paper cells and held-out maps, resumably.

#![forbid(unsafe_code)]

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use anyhow::{Context, Result, bail};

const USAGE: &str = "usage: cargo xtask <task> [args...]
tasks:
  mvpm ARGS...   build the release mvpm binary and run it with ARGS
  bench-env      mvpm bench env on maps/map2.txt with 3, 6 and 9 agents
  experiment MAP --agents N [--preset smoke|quick|standard|long|paper] [--algos a,b,..] [--seeds K]
                 [--ablation] [--out DIR] [--shard i/n] [--jobs J]
                 train and evaluate every algorithm on MAP (a name in maps/ or a file)
  report DIR     rebuild an experiment's summary tables and plots
  universal --out DIR [--preset smoke|quick|standard] [--seeds K] [--profiles spec,paper-fit]
                 [--shard i/n] [--jobs J] [--report-only] [--doc FILE]
                 universal teams trained once, evaluated zero-shot on the paper cells and
                 held-out generated maps beside the planners (docs/GENERALISATION.md)";

fn main() -> ExitCode {
    match run() {
        Ok(code) => code,
        Err(err) => {
            eprintln!("xtask: {}", format!("{err:#}").replace('\n', " "));
            ExitCode::FAILURE
        }
    }
}

fn run() -> Result<ExitCode> {
    let mut args = std::env::args().skip(1);
    let Some(task) = args.next() else {
        eprintln!("{USAGE}");
        return Ok(ExitCode::from(2));
    };
    let rest: Vec<String> = args.collect();
    match task.as_str() {
        "mvpm" => spawn_mvpm(&rest),
        // The orchestration lives in mvpm, so a cluster job can run the
        // binary without cargo; xtask only builds it and forwards the flags.
        "experiment" | "report" | "universal" => {
            let mut forwarded = vec![task.clone()];
            forwarded.extend(rest);
            spawn_mvpm(&forwarded)
        }
        "bench-env" => {
            if let Some(extra) = rest.first() {
                bail!("bench-env takes no arguments, got `{extra}`");
            }
            for n_agents in ["3", "6", "9"] {
                let code = spawn_mvpm(
                    &["bench", "env", "--map", "maps/map2.txt", "--agents", n_agents].map(String::from),
                )?;
                if code != ExitCode::SUCCESS {
                    return Ok(code);
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        "-h" | "--help" | "help" => {
            println!("{USAGE}");
            Ok(ExitCode::SUCCESS)
        }
        other => bail!("unknown task `{other}`; run `cargo xtask help` for the list"),
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().map_or_else(|| PathBuf::from("."), Path::to_path_buf)
}

/// Builds `mvpm` in release and runs it from the workspace root with `args`.
fn spawn_mvpm(args: &[String]) -> Result<ExitCode> {
    let root = workspace_root();
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(&cargo)
        .args(["build", "--release", "--quiet", "--package", "runner", "--bin", "mvpm"])
        .current_dir(&root)
        .status()
        .context("running cargo build")?;
    if !status.success() {
        bail!("cargo build of mvpm failed");
    }
    let target_dir = std::env::var_os("CARGO_TARGET_DIR").map_or_else(|| root.join("target"), PathBuf::from);
    let binary = target_dir.join("release").join(format!("mvpm{}", std::env::consts::EXE_SUFFIX));
    let status = Command::new(&binary)
        .args(args)
        .current_dir(&root)
        .status()
        .with_context(|| format!("running {}", binary.display()))?;
    Ok(match status.code() {
        Some(0) => ExitCode::SUCCESS,
        Some(code) => ExitCode::from(u8::try_from(code).unwrap_or(1)),
        None => ExitCode::FAILURE,
    })
}

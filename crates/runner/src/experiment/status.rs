//! Which runs of an experiment are done. A run is done only when its
//! evaluation file parses and, for a learner, its training directory
//! verifies (`DONE`, and a newest checkpoint that passes its manifest and
//! holds the whole budget); anything less is redone, with a line saying why.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};

use super::Spec;
use super::grid::Run;
use crate::args::EnvArgs;
use crate::layout::{DONE_FILE, ENV_FILE, EvalContext, EvalRecord};
use crate::train;

/// Whether a learner run's training is finished and intact.
pub fn trained(dir: &Path, spec: &Spec, run: &Run) -> bool {
    training_problem(dir, spec, run).is_none()
}

/// Why a learner run's training is not finished and intact, if it is not.
fn training_problem(dir: &Path, spec: &Spec, run: &Run) -> Option<String> {
    let out = run.train_dir(dir);
    if !out.exists() {
        return Some(format!("{} is missing", out.display()));
    }
    if !out.join(DONE_FILE).exists() {
        return Some(format!("{} is not finished", out.display()));
    }
    train::finished(&out, spec.budget.env_steps).err().map(|e| format!("{}: {e:#}", out.display()))
}

/// What a run's evaluation file must have been made with: the
/// experiment's map, team, evaluation seed and episodes, and the
/// environment the run acts in (a learner's is its training run's, a
/// planner's the experiment's `env.toml` on the map).
pub fn expected_context(dir: &Path, spec: &Spec, run: &Run) -> Result<EvalContext> {
    let env = match run.kind.learner() {
        Some(_) => crate::train::ResolvedRun::load(&run.train_dir(dir))?.env,
        None => {
            let mut args = EnvArgs::for_map(PathBuf::from(&spec.map_path), spec.n_agents);
            args.config = Some(dir.join(ENV_FILE));
            args.source()?.resolve()?
        }
    };
    Ok(EvalContext {
        map_crc32: spec.map_crc32()?,
        n_agents: spec.n_agents,
        env,
        episodes: Some((spec.eval_seed, spec.eval_episodes)),
    })
}

/// Why the evaluation file of a run cannot be used, if it cannot: missing,
/// unreadable, or made on another map, team, environment or episodes.
pub fn evaluation_problem(dir: &Path, spec: &Spec, run: &Run) -> Option<String> {
    usable_evaluation(dir, spec, run).err()
}

/// A run's evaluation file, read once, where it can be used; else why not.
pub fn usable_evaluation(dir: &Path, spec: &Spec, run: &Run) -> Result<EvalRecord, String> {
    let path = run.eval_path(dir);
    let text = crate::files::read_text(&path, crate::files::MAX_EVAL_BYTES, "")
        .map_err(|_| format!("{} is missing", path.display()))?;
    let record = serde_json::from_str::<EvalRecord>(&text)
        .map_err(|e| format!("{} is unreadable ({e})", path.display()))?;
    let expected = expected_context(dir, spec, run)
        .map_err(|e| format!("{}: cannot tell what it should hold ({e:#})", path.display()))?;
    match record.mismatch(&expected) {
        Some(why) => Err(format!("{}: {why}", path.display())),
        None => Ok(record),
    }
}

/// `None` when the run is done; else `Some` of what is broken and will be
/// redone, for one line of the experiment's output (empty for a run that
/// was simply not finished yet).
pub fn todo(dir: &Path, spec: &Spec, run: &Run) -> Option<String> {
    let evaluated = run.eval_path(dir).exists();
    let evaluation = evaluation_problem(dir, spec, run);
    let training = run.kind.learner().and_then(|_| training_problem(dir, spec, run));
    let finished_once = evaluated || run.train_dir(dir).join(DONE_FILE).exists();
    match (training, evaluation) {
        (None, None) => None,
        (None, Some(why)) => Some(if evaluated { format!("{why}: evaluating again") } else { String::new() }),
        (Some(why), _) if finished_once => Some(format!("{why}: training again")),
        (Some(_), _) => Some(String::new()),
    }
}

/// Before training a run again: a training directory none of whose
/// checkpoints can be resumed from (none verifies, or none has its replay
/// buffer and the metrics rows it accounts for) is cleared to start over.
pub fn clear_unrecoverable(dir: &Path, run: &Run) -> Result<()> {
    let out = run.train_dir(dir);
    let found = train::checkpoint_dirs(&out)?;
    if found.is_empty() {
        return Ok(());
    }
    let mut why = String::new();
    for checkpoint in &found {
        match train::resumable(&out, checkpoint) {
            Ok(()) => return Ok(()),
            Err(err) if why.is_empty() => why = format!("{err:#}"),
            Err(_) => {}
        }
    }
    crate::note!(
        "{}: no checkpoint can be resumed from ({why}); training it again from scratch",
        out.display()
    );
    fs::remove_dir_all(&out).with_context(|| format!("cannot remove {}", out.display()))
}

//! `mvpm report`: the summary tables of an experiment (one row per
//! algorithm, mean ± 95 % CI over runs × episodes, the paper's numbers
//! beside), rebuilt from its evaluation files, and its figures.

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;

use super::Spec;
use super::figures;
use super::grid::{Run, RunKind};
use super::paper::paper_row;
use crate::files::write_atomic;
use crate::layout::{
    ENV_FILE, EXPERIMENT_FILE, EpisodeSummary, Estimate, EvalRecord, METRICS_FILE, MetricsRow, Provenance,
    RewardWindows, SUMMARY_CSV, SUMMARY_JSON, SUMMARY_MD, SummaryRow,
};

#[derive(Debug, Args)]
pub struct ReportArgs {
    /// An experiment's run directory: rebuild its summary and plots.
    #[arg(required_unless_present_any = ["tables", "pool"], conflicts_with_all = ["tables", "pool"])]
    pub dir: Option<PathBuf>,
    /// Evaluation files (`mvpm eval --json`) of one algorithm on one map and
    /// team, e.g. an ablation's seeds: their episodes pooled into one
    /// summary row (mean ± 95 % CI), printed as Markdown or, with --json,
    /// as the row's JSON. Writes nothing.
    #[arg(long, value_name = "EVAL_JSON", num_args = 1.., conflicts_with = "tables")]
    pub pool: Vec<PathBuf>,
    /// Experiment directories (or their committed summaries): one document of
    /// the paper's Tables 2-5, ours beside the paper's, and the claims checked.
    #[arg(long, value_name = "DIR", num_args = 1..)]
    pub tables: Vec<PathBuf>,
    /// With --tables: write tables.md and the plots into this directory.
    #[arg(long, value_name = "DIR", requires = "tables")]
    pub out: Option<PathBuf>,
    /// With --tables: experiment directories of an earlier training of some
    /// of the same cells (the quick grid beside `standard`'s): two last
    /// sections list, per claim, the cells whose mark changed and those
    /// where it stayed, and every algorithm's total reward before → now.
    #[arg(long, value_name = "DIR", num_args = 1.., requires = "tables")]
    pub before: Vec<PathBuf>,
    /// With DIR or --pool: print JSON on stdout instead of Markdown (DIR:
    /// the rows, the runs left out and the training seconds summed over the
    /// runs' metrics, after writing the files as usual; --pool: the row).
    #[arg(long, conflicts_with = "tables")]
    pub json: bool,
    /// With DIR: evaluate every finished run again on this many episodes
    /// (from the experiment's evaluation seed; a learner from its latest
    /// checkpoint) and print the pooled rows, writing nothing.
    #[arg(long, value_name = "E", conflicts_with = "tables")]
    pub episodes: Option<u32>,
    /// With DIR: also the paper's protocol, "the top P % of the models by
    /// total reward are tested": per learner, its runs ranked by their mean
    /// total reward and the best P % of them (at least one) pooled, in a
    /// second table of summary.md beside the all-seeds one, never instead.
    #[arg(long, value_name = "P", conflicts_with = "tables")]
    pub top: Option<f64>,
    /// With DIR and --episodes: the re-evaluation also splits each episode's
    /// team reward into windows of K steps (`mvpm eval --reward-window`),
    /// pooled per algorithm (`reward_windows` in each printed row).
    #[arg(long, value_name = "K", allow_negative_numbers = true, requires = "episodes", requires = "dir")]
    pub reward_window: Option<i64>,
    /// With DIR: also write the runs' evaluations as InstaDeep marl-eval's
    /// JSON (per seed: the evaluations during training and the final
    /// evaluation's episodes), for its IQM and probability-of-improvement plots.
    #[arg(long, value_name = "FILE", conflicts_with_all = ["episodes", "tables", "pool"])]
    pub marl_eval: Option<PathBuf>,
}

/// Rebuilds summary tables and plots from the finished runs of `dir`.
pub fn report(args: &ReportArgs) -> Result<()> {
    if !args.pool.is_empty() {
        return pool(&args.pool, args.json);
    }
    let reward_window = args.reward_window.map(crate::eval::window_steps).transpose()?;
    let Some(dir) = &args.dir else {
        let mut command = String::from("mvpm report --tables");
        for dir in &args.tables {
            command.push(' ');
            command.push_str(&dir.display().to_string());
        }
        if !args.before.is_empty() {
            command.push_str(" --before");
            for dir in &args.before {
                command.push(' ');
                command.push_str(&dir.display().to_string());
            }
        }
        if let Some(out) = &args.out {
            command.push_str(&format!(" --out {}", out.display()));
        }
        let md = super::tables::tables(&args.tables, &args.before, args.out.as_deref(), &command)?;
        std::io::Write::write_all(&mut std::io::stdout(), md.as_bytes())
            .context("writing the tables to stdout")?;
        return Ok(());
    };
    let spec = Spec::load(&dir.join(EXPERIMENT_FILE))?;
    let runs = spec.grid();
    let mut by_algorithm: BTreeMap<RunKind, Vec<(Run, EvalRecord)>> = BTreeMap::new();
    let mut missing: BTreeMap<RunKind, Vec<String>> = BTreeMap::new();
    for run in &runs {
        // Only a finished run whose evaluation was made on this
        // experiment's map, team, environment and episodes is counted.
        let usable = match run.kind.learner() {
            Some(_) if !run.train_dir(dir).exists() => {
                Err(format!("{} is missing", run.train_dir(dir).display()))
            }
            Some(_) if !super::status::trained(dir, &spec, run) => {
                Err(format!("{} is not finished", run.train_dir(dir).display()))
            }
            _ => super::status::usable_evaluation(dir, &spec, run),
        };
        let mut file = match usable {
            Ok(file) => file,
            Err(why) => {
                if run.eval_path(dir).exists() {
                    crate::note!("report: {}: {why}; left out", run.id());
                }
                missing.entry(run.kind).or_default().push(run.id());
                continue;
            }
        };
        if let Some(episodes) = args.episodes {
            file = reevaluate(dir, &spec, run, episodes, reward_window)?;
        }
        by_algorithm.entry(run.kind).or_default().push((*run, file));
    }
    let all_missing: Vec<String> = missing.values().flatten().cloned().collect();
    if !all_missing.is_empty() {
        crate::note!(
            "report: {} run(s) not finished yet, left out: {}",
            all_missing.len(),
            all_missing.join(", ")
        );
    }
    let rows = summary_rows(&spec, &by_algorithm, missing);
    if args.episodes.is_some() {
        // A re-evaluation is printed, not written.
        return print_json(&serde_json::json!({ "rows": rows, "missing": all_missing }));
    }
    let top = match args.top {
        Some(percent) => {
            if !(percent > 0.0 && percent <= 100.0) {
                anyhow::bail!("--top must be a percentage in (0, 100], got {percent}");
            }
            Some((percent, summary_rows(&spec, &top_runs(&by_algorithm, percent), BTreeMap::new())))
        }
        None => None,
    };
    let plateaus = figures::training(dir, &by_algorithm)?;
    let top = top.as_ref().map(|(p, rows)| (*p, rows.as_slice()));
    write_summaries(dir, &spec, &rows, runs.len(), top, &plateaus)?;
    figures::model_cost(dir, &by_algorithm)?;
    figures::episodes(dir, &spec, &by_algorithm)?;
    crate::note!("report: wrote {}/summary.md, summary.csv, summary.json and the plots", dir.display());
    if let Some(path) = &args.marl_eval {
        let document = super::export::marl_eval(dir, &spec, &by_algorithm)?;
        write_atomic(path, serde_json::to_string_pretty(&document)?.as_bytes())?;
        crate::note!("report: wrote {} (marl-eval's JSON)", path.display());
    }
    if args.json {
        let train_seconds: f64 = runs
            .iter()
            .filter(|run| run.kind.learner().is_some())
            .filter_map(|run| {
                MetricsRow::read(&run.train_dir(dir).join(METRICS_FILE)).ok()?.last().map(|r| r.wall_s)
            })
            .sum();
        let pictures: Vec<&str> =
            figures::SUMMARY_PICTURES.iter().copied().filter(|name| dir.join(name).is_file()).collect();
        let mut printed = serde_json::json!({
            "rows": rows,
            "missing": all_missing,
            "train_seconds": train_seconds,
            "summary_pictures": pictures,
            "provenance": provenance_json(dir, &runs)?,
        });
        if let Some((percent, top)) = &top {
            printed["top_percent"] = serde_json::json!(percent);
            printed["top_rows"] = serde_json::json!(top);
        }
        return print_json(&printed);
    }
    let mut summary = fs::read_to_string(dir.join(SUMMARY_MD))?;
    summary.push_str(&provenance_text(dir, &runs)?);
    std::io::Write::write_all(&mut std::io::stdout(), summary.as_bytes())
        .context("writing the summary to stdout")?;
    Ok(())
}

/// The experiment's sittings and each training run's, as JSON.
fn provenance_json(dir: &Path, runs: &[Run]) -> Result<serde_json::Value> {
    let mut by_run = serde_json::Map::new();
    for run in runs.iter().filter(|run| run.kind.learner().is_some()) {
        let sittings = Provenance::read(&run.train_dir(dir))?.sittings;
        by_run.insert(run.id(), serde_json::to_value(sittings)?);
    }
    Ok(serde_json::json!({ "experiment": Provenance::read(dir)?.sittings, "runs": by_run }))
}

/// Where the experiment and its training runs came from, for the printed
/// summary: one line per sitting (the summary file itself holds results only).
fn provenance_text(dir: &Path, runs: &[Run]) -> Result<String> {
    let mut text = String::from("\n## Provenance\n\n");
    for sitting in Provenance::read(dir)?.sittings {
        text.push_str(&format!("- experiment: {}\n", sitting.line()));
    }
    for run in runs.iter().filter(|run| run.kind.learner().is_some()) {
        for sitting in Provenance::read(&run.train_dir(dir))?.sittings {
            text.push_str(&format!("- {}: {}\n", run.id(), sitting.line()));
        }
    }
    Ok(text)
}

fn print_json(value: &serde_json::Value) -> Result<()> {
    let text = format!("{}\n", serde_json::to_string_pretty(value)?);
    std::io::Write::write_all(&mut std::io::stdout(), text.as_bytes())
        .context("writing the summary to stdout")
}

/// Per algorithm, its best `percent` % of runs by mean total reward (at
/// least one; ties keep the grid's order).
fn top_runs(
    by_algorithm: &BTreeMap<RunKind, Vec<(Run, EvalRecord)>>,
    percent: f64,
) -> BTreeMap<RunKind, Vec<(Run, EvalRecord)>> {
    by_algorithm
        .iter()
        .map(|(&kind, files)| {
            let keep = ((files.len() as f64 * percent / 100.0).ceil() as usize).clamp(1, files.len().max(1));
            let mut ranked: Vec<&(Run, EvalRecord)> = files.iter().collect();
            let reward = |f: &EvalRecord| f.total_reward.map_or(f64::NEG_INFINITY, |e| e.mean);
            ranked.sort_by(|a, b| reward(&b.1).total_cmp(&reward(&a.1)));
            (kind, ranked.into_iter().take(keep).cloned().collect())
        })
        .collect()
}

/// `run` of the experiment in `dir` evaluated again on `episodes` episodes
/// from the experiment's evaluation seed, as the experiment evaluates it
/// (a learner on its run's environment, a planner on `env.toml`).
fn reevaluate(
    dir: &Path,
    spec: &Spec,
    run: &Run,
    episodes: u32,
    reward_window: Option<u32>,
) -> Result<EvalRecord> {
    crate::args::check_count("--episodes", u64::from(episodes), 1, crate::args::MAX_EPISODES)?;
    let mut env_args = crate::args::EnvArgs::for_map(PathBuf::from(&spec.map_path), spec.n_agents);
    let checkpoint = run.kind.learner().map(|_| run.train_dir(dir));
    if checkpoint.is_none() {
        env_args.config = Some(dir.join(ENV_FILE));
    }
    crate::eval::record(
        &env_args,
        run.kind.algorithm(),
        checkpoint.as_deref(),
        episodes,
        spec.eval_seed,
        crate::eval::Extras { entropy_map: false, reward_window, split_decisions: false },
    )
    .with_context(|| format!("evaluating {} again", run.id()))
}

/// One row per algorithm: mean ± 95 % CI over its runs' episodes pooled,
/// the paper's numbers beside, and the runs left out.
fn summary_rows(
    spec: &Spec,
    by_algorithm: &BTreeMap<RunKind, Vec<(Run, EvalRecord)>>,
    mut missing: BTreeMap<RunKind, Vec<String>>,
) -> Vec<SummaryRow> {
    let mut rows = Vec::new();
    // The derived order of RunKind is the tables' order.
    let kinds: std::collections::BTreeSet<RunKind> =
        by_algorithm.keys().chain(missing.keys()).copied().collect();
    let no_files = Vec::new();
    for kind in kinds {
        let files = by_algorithm.get(&kind).unwrap_or(&no_files);
        let files: Vec<&EvalRecord> = files.iter().map(|(_, f)| f).collect();
        rows.push(pooled_row(
            kind,
            spec.paper_map(),
            spec.n_agents,
            &files,
            missing.remove(&kind).unwrap_or_default(),
        ));
    }
    rows
}

/// The evaluation files `paths` (one algorithm, map and team) pooled into
/// one row, printed.
fn pool(paths: &[PathBuf], json: bool) -> Result<()> {
    let files = paths.iter().map(|p| EvalRecord::read(p)).collect::<Result<Vec<_>>>()?;
    // One file twice halves the CI without a sample more: refused by path
    // (however spelled) and by contents (a copy).
    let mut seen: Vec<(PathBuf, u32)> = Vec::new();
    for path in paths {
        let canonical = fs::canonicalize(path).with_context(|| format!("cannot read {}", path.display()))?;
        let (_, crc) = crate::files::checksum(path)?;
        if let Some((other, _)) = seen.iter().find(|(p, c)| *p == canonical || *c == crc) {
            anyhow::bail!(
                "--pool: {} and {} are the same evaluation; give each once",
                other.display(),
                path.display()
            );
        }
        seen.push((canonical, crc));
    }
    let first = &files[0];
    for (path, file) in paths.iter().zip(&files) {
        if file.algorithm != first.algorithm {
            anyhow::bail!(
                "--pool: {} evaluates {}, {} evaluates {}",
                path.display(),
                file.algorithm,
                paths[0].display(),
                first.algorithm
            );
        }
        // Map, team and environment (horizon, reward, intruders, profile)
        // must agree; episodes may come from different seeds.
        let why = match first.context() {
            Some(mut expected) => {
                expected.episodes = None;
                file.mismatch(&expected)
            }
            None if file.context().is_none() && file.n_agents == first.n_agents && file.map == first.map => {
                None
            }
            None => Some("the first records no map or environment (written by an older mvpm)".into()),
        };
        if let Some(why) = why {
            anyhow::bail!("--pool: {} does not pool with {}: {why}", path.display(), paths[0].display());
        }
    }
    let kind = RunKind::from_label(&first.algorithm)
        .with_context(|| format!("{}: no algorithm `{}`", paths[0].display(), first.algorithm))?;
    // The paper's row is printed only for a paper map, known by its contents
    // (a file from before contents were recorded goes by its name).
    let name = crate::env_source::MapSource::File(PathBuf::from(&first.map)).name();
    let map = crate::env_source::paper_map_recorded(first.map_crc32, &name);
    let windowed: Vec<Option<(u32, u32)>> =
        files.iter().map(|f| f.reward_windows.as_ref().map(|w| (w.steps, w.horizon))).collect();
    if let Some(i) = windowed.iter().position(|w| *w != windowed[0]) {
        let says = |w: Option<(u32, u32)>| {
            w.map_or("no reward windows".to_string(), |(k, t)| format!("reward windows of {k} of {t} steps"))
        };
        anyhow::bail!(
            "--pool: {} has {}, {} has {}",
            paths[i].display(),
            says(windowed[i]),
            paths[0].display(),
            says(windowed[0])
        );
    }
    let row = pooled_row(kind, map, first.n_agents, &files.iter().collect::<Vec<_>>(), Vec::new());
    if json {
        return print_json(&serde_json::to_value(&row)?);
    }
    let mut markdown = markdown_table(std::slice::from_ref(&row));
    if let Some(windows) = &row.reward_windows {
        markdown
            .push_str(&format!("\nTeam reward per window of {} steps (mean ± 95 % CI):\n\n", windows.steps));
        markdown.push_str(&RewardWindows::markdown(&[(row.algorithm.label().as_str(), windows)]));
    }
    std::io::Write::write_all(&mut std::io::stdout(), markdown.as_bytes())
        .context("writing the row to stdout")
}

/// One summary row: the episodes of `files` pooled, mean ± 95 % CI per
/// metric, the paper's numbers for `kind` on `map` × `n_agents` beside.
fn pooled_row(
    kind: RunKind,
    paper_map: Option<&str>,
    n_agents: usize,
    files: &[&EvalRecord],
    missing: Vec<String>,
) -> SummaryRow {
    let episodes: Vec<&EpisodeSummary> = files.iter().flat_map(|f| f.per_episode.iter()).collect();
    let est = |f: &dyn Fn(&EpisodeSummary) -> Option<f64>| {
        Estimate::of(&episodes.iter().filter_map(|e| f(e)).collect::<Vec<_>>())
    };
    let (tr, cov, cr, cs, idle) = (
        est(&|e| Some(e.total_reward)),
        est(&|e| Some(e.coverage_rate)),
        est(&|e| e.catch_rate),
        est(&|e| e.catch_step),
        est(&|e| Some(e.mean_idleness)),
    );
    let paper = paper_map.map_or([None; 4], |map| paper_row(map, n_agents, kind));
    SummaryRow {
        algorithm: kind,
        runs: files.len(),
        episodes: episodes.len(),
        total_reward_mean: tr.map(|e| e.mean),
        total_reward_ci95: tr.and_then(|e| e.ci95),
        coverage_rate_mean: cov.map(|e| e.mean),
        coverage_rate_ci95: cov.and_then(|e| e.ci95),
        catch_rate_mean: cr.map(|e| e.mean),
        catch_rate_ci95: cr.and_then(|e| e.ci95),
        catch_step_mean: cs.map(|e| e.mean),
        catch_step_ci95: cs.and_then(|e| e.ci95),
        mean_idleness_mean: idle.map(|e| e.mean),
        mean_idleness_ci95: idle.and_then(|e| e.ci95),
        decision_us: files.iter().map(|f| f.decision_us).sum::<f64>() / files.len().max(1) as f64,
        agent_params: files.first().and_then(|f| f.model.as_ref().map(|m| m.agent_params)),
        paper_total_reward: paper[0],
        paper_coverage_rate: paper[1],
        paper_catch_rate: paper[2],
        paper_catch_step: paper[3],
        missing,
        reward_windows: pooled_windows(files),
    }
}

/// The reward windows of `files`' episodes pooled, when every file has
/// windows of the same length and every episode its windows.
fn pooled_windows(files: &[&EvalRecord]) -> Option<RewardWindows> {
    let first = files.first()?.reward_windows.as_ref()?;
    let same = |f: &&EvalRecord| {
        f.reward_windows.as_ref().is_some_and(|w| (w.steps, w.horizon) == (first.steps, first.horizon))
    };
    if !files.iter().all(same) {
        return None;
    }
    RewardWindows::of_episodes(first.steps, first.horizon, files.iter().flat_map(|f| &f.per_episode))
}

fn fmt_opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(String::new, |x| format!("{x:.digits$}"))
}

/// Writes summary.csv, .json and .md. A partial report (some runs not
/// finished) says so in each: rows list their missing runs (`missing` in
/// the JSON, a `missing_runs` column in the CSV, a line in the Markdown),
/// and an algorithm none of whose runs finished has a row with 0 runs.
/// The summary's Markdown table of `rows`.
fn markdown_table(rows: &[SummaryRow]) -> String {
    use crate::layout::pm;
    let mut table = String::new();
    table.push_str("| algorithm | episodes | total reward | coverage rate | catch rate | catch step | mean idleness | paper reward | paper coverage | paper catch rate | paper catch step |\n");
    table.push_str("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
    for r in rows {
        table.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            r.algorithm,
            r.episodes,
            pm(r.total_reward_mean, r.total_reward_ci95, 1),
            pm(r.coverage_rate_mean, r.coverage_rate_ci95, 3),
            pm(r.catch_rate_mean, r.catch_rate_ci95, 3),
            pm(r.catch_step_mean, r.catch_step_ci95, 1),
            pm(r.mean_idleness_mean, r.mean_idleness_ci95, 1),
            fmt_opt(r.paper_total_reward, 1),
            fmt_opt(r.paper_coverage_rate, 3),
            fmt_opt(r.paper_catch_rate, 3),
            fmt_opt(r.paper_catch_step, 0),
        ));
    }
    table
}

fn write_summaries(
    dir: &Path,
    spec: &Spec,
    rows: &[SummaryRow],
    n_runs: usize,
    top: Option<(f64, &[SummaryRow])>,
    plateaus: &[figures::Plateau],
) -> Result<()> {
    let partial = rows.iter().any(|r| !r.missing.is_empty());
    let mut csv = SummaryRow::csv_header(partial);
    for r in rows {
        csv.push_str(&r.csv_line(partial));
    }
    write_atomic(&dir.join(SUMMARY_CSV), csv.as_bytes())?;
    write_atomic(&dir.join(SUMMARY_JSON), serde_json::to_string_pretty(rows)?.as_bytes())?;
    let profile = match spec.profile {
        super::preset::Profile::Spec => String::new(),
        other => format!(", profile {other} (SPEC §13)"),
    };
    let mut md = format!(
        "# {} with {} agents, preset {}{profile}\n\n{} training seed(s) per learner; every algorithm evaluated on the same {} episode(s) per run (evaluation seed {}). Mean ± 95% CI over runs × episodes; paper numbers (Tables 2–5) beside ours.\n\n",
        spec.map_title(),
        spec.n_agents,
        spec.preset.name(),
        spec.seeds,
        spec.eval_episodes,
        spec.eval_seed
    );
    if partial {
        let missing: Vec<&str> = rows.iter().flat_map(|r| r.missing.iter().map(String::as_str)).collect();
        md.push_str(&format!(
            "**Partial report:** {} of {n_runs} runs are not finished and are left out: {}.\n\n",
            missing.len(),
            missing.join(", ")
        ));
    }
    md.push_str(&markdown_table(rows));
    if !plateaus.is_empty() {
        let each: Vec<String> = plateaus
            .iter()
            .map(|p| match p.at {
                Some(at) => format!("{} at {at} steps", p.learner),
                None => format!("{} not by {} steps", p.learner, p.last),
            })
            .collect();
        md.push_str(&format!(
            "\nPlateau of the greedy-evaluation return during training (`eval_return.png`; reached where the mean of the last three evaluations, seeds pooled, lies within the 95 % CI of the three before): {}.\n",
            each.join(", ")
        ));
    }
    if let Some((percent, top)) = top {
        md.push_str(&format!(
            "\n## The paper's protocol: the top {percent} % of the models by total reward\n\nPer learner, its runs ranked by mean total reward and the best {percent} % of them (at least one) pooled; the planners' rows are their one run. This table is beside the all-seeds table above, not instead of it: a best-of-seeds figure is biased upwards.\n\n"
        ));
        md.push_str(&markdown_table(top));
    }
    md.push_str("\nThe paper reports no total reward for GBNN and DARP; `greedy` is beyond the paper. `kan-mix-coverage` (with `--ablation`) is KAN-Mix trained and scored with the coverage reward, beside Table 5's coverage row.\n");
    write_atomic(&dir.join(SUMMARY_MD), md.as_bytes())
}

//! The benchmark's report: `summary.csv` (one row per cell and algorithm,
//! a learner's seeds pooled) from the evaluations' JSON, and
//! `GENERALISATION.md` with its figures from `summary.csv`, so the
//! committed document is rebuilt from the committed table (CI checks it).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};

use super::{Cell, LEARNERS, PLANNERS, Spec, cells, eval_path, outcome};
use crate::bench::DecisionRecord;
use crate::files::write_atomic;
use crate::layout::{
    DONE_FILE, Estimate, EvalRecord, METRICS_FILE, MetricsRow, SUMMARY_CSV, SUMMARY_JSON, SummaryRow,
};
use crate::run_kind::RunKind;
use learner::LearnerAlgorithm;
use mvpm_policy::ClassicAlgorithm;

const SUMMARY: &str = SUMMARY_CSV;
const TRAINING: &str = "training.csv";
const CURVES: &str = "curves.csv";
const DOC: &str = "GENERALISATION.md";
const COLUMNS: &str = "profile,set,map,n_agents,algorithm,runs,episodes,total_reward_mean,total_reward_ci95,coverage_rate_mean,catch_rate_mean,decision_us";

/// One algorithm on one cell, its runs pooled.
#[derive(Debug, Clone, PartialEq)]
struct Row {
    profile: String,
    set: String,
    map: String,
    n_agents: usize,
    algorithm: String,
    runs: usize,
    episodes: usize,
    reward: Estimate,
    coverage: f64,
    catch_rate: f64,
    decision_us: f64,
}

impl Row {
    fn key(&self) -> (String, String, usize) {
        (self.profile.clone(), self.map.clone(), self.n_agents)
    }
}

/// Writes `summary.csv` (when every evaluation is there), `training.csv`
/// (when every training is) and the report with its figures into `dir`,
/// and the report to `doc` too.
pub fn write_report(dir: &Path, spec: &Spec, specialists: &Path, doc: Option<&Path>) -> Result<()> {
    let cells = cells(dir, spec)?;
    let rows = match collect(dir, spec, &cells)? {
        Some(rows) => {
            write_atomic(&dir.join(SUMMARY), to_csv(&rows).as_bytes())?;
            rows
        }
        None if dir.join(SUMMARY).exists() => read_csv(&dir.join(SUMMARY))?,
        None => bail!("{}: evaluations are missing and there is no {SUMMARY}; run it first", dir.display()),
    };
    if let Some((table, curves)) = training_table(dir, spec)? {
        write_atomic(&dir.join(TRAINING), table.as_bytes())?;
        write_atomic(&dir.join(CURVES), curves.as_bytes())?;
    }
    let training = fs::read_to_string(dir.join(TRAINING)).ok();
    let curves = fs::read_to_string(dir.join(CURVES)).ok();
    let decisions = super::decisions::read(&dir.join(super::decisions::DECISION))?;
    let specialists = Specialists::load(specialists, &rows);
    let mut figures = figures(dir, &rows, spec, &specialists)?;
    if let Some(curves) = &curves {
        figures.curves = curve_figures(dir, spec, curves)?;
    }
    let ablation = ablation_section(dir, spec, &rows)?;
    let parts = Parts { training: training.as_deref(), decisions: &decisions, figures: &figures };
    let own = markdown(&rows, spec, &specialists, &parts, &PathBuf::new())? + &ablation;
    write_atomic(&dir.join(DOC), own.as_bytes())?;
    if let Some(doc) = doc {
        // The figures stay in `dir`; the document links them from where it lies.
        let doc_dir = doc.parent().unwrap_or(Path::new("."));
        let base = dir.strip_prefix(doc_dir).map_or_else(|_| dir.to_path_buf(), Path::to_path_buf);
        let text = markdown(&rows, spec, &specialists, &parts, &base)? + &ablation;
        write_atomic(doc, text.as_bytes())?;
    }
    crate::note!("universal: report in {}", dir.join(DOC).display());
    Ok(())
}

/// What the document is made of beside the summary's rows.
struct Parts<'a> {
    training: Option<&'a str>,
    decisions: &'a [DecisionRecord],
    figures: &'a Figures,
}

/// The ablation's section when `dir` holds its table, its planners and
/// the benchmark's KAN-Mix looked up in `rows` (held-out cells, `spec`).
fn ablation_section(dir: &Path, spec: &Spec, rows: &[Row]) -> Result<String> {
    let Some(ablation) = super::ablation::read(&dir.join(super::ablation::ABLATION))? else {
        return Ok(String::new());
    };
    let index = Index::of(rows);
    let key = |map: &str, n: usize| ("spec".to_string(), map.to_string(), n);
    let planners = |map: &str, n: usize| {
        let k = key(map, n);
        let get = |algo: &str| index.get(&k, algo).map(|r| r.reward);
        Some(super::ablation::Planners { greedy: get("greedy")?, gbnn: get("gbnn")?, darp: get("darp")? })
    };
    let benchmark = |map: &str, n: usize| index.get(&key(map, n), "kan-mix").map(|r| (r.reward, r.runs));
    let steps = spec.preset()?.plan(1000).budget.env_steps;
    Ok(super::ablation::section(&ablation, steps, spec.held_out_episodes, &planners, &benchmark))
}

/// Every cell's rows, or `None` while an evaluation is missing.
fn collect(dir: &Path, spec: &Spec, cells: &[Cell]) -> Result<Option<Vec<Row>>> {
    let mut rows = Vec::new();
    for cell in cells {
        let mut runs: Vec<(String, Vec<PathBuf>)> =
            PLANNERS.iter().map(|p| (p.to_string(), vec![eval_path(dir, cell, p, None)])).collect();
        for algo in LEARNERS {
            let paths = (0..spec.seeds).map(|s| eval_path(dir, cell, algo.name(), Some(s))).collect();
            runs.push((algo.name().to_string(), paths));
        }
        for (algorithm, paths) in runs {
            if paths.iter().any(|p| !p.exists()) {
                return Ok(None);
            }
            let records = paths.iter().map(|p| EvalRecord::read(p)).collect::<Result<Vec<_>>>()?;
            for (record, path) in records.iter().zip(&paths) {
                super::check_episodes(spec, cell, record, path)?;
            }
            let episodes: Vec<_> = records.iter().flat_map(|r| r.per_episode.iter()).collect();
            let rewards: Vec<f64> = episodes.iter().map(|e| e.total_reward).collect();
            let mean =
                |v: Vec<f64>| if v.is_empty() { f64::NAN } else { v.iter().sum::<f64>() / v.len() as f64 };
            let reward =
                Estimate::of(&rewards).with_context(|| format!("{}: no episodes", paths[0].display()))?;
            rows.push(Row {
                profile: cell.profile.name().into(),
                set: cell.set.into(),
                map: cell.map.clone(),
                n_agents: cell.n_agents,
                algorithm,
                runs: records.len(),
                episodes: rewards.len(),
                reward,
                coverage: mean(episodes.iter().map(|e| e.coverage_rate).collect()),
                catch_rate: mean(episodes.iter().filter_map(|e| e.catch_rate).collect()),
                decision_us: mean(records.iter().map(|r| r.decision_us).collect()),
            });
        }
    }
    Ok(Some(rows))
}

fn to_csv(rows: &[Row]) -> String {
    let mut out = format!("{COLUMNS}\n");
    for r in rows {
        let _ = writeln!(
            out,
            "{},{},{},{},{},{},{},{},{},{},{},{}",
            r.profile,
            r.set,
            r.map,
            r.n_agents,
            r.algorithm,
            r.runs,
            r.episodes,
            r.reward.mean,
            r.reward.ci95.map_or(String::new(), |c| c.to_string()),
            r.coverage,
            r.catch_rate,
            r.decision_us
        );
    }
    out
}

fn read_csv(path: &Path) -> Result<Vec<Row>> {
    let text = fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut lines = text.lines();
    if lines.next() != Some(COLUMNS) {
        bail!("{}: not a universal benchmark summary (its header differs)", path.display());
    }
    lines
        .enumerate()
        .map(|(i, line)| {
            let f: Vec<&str> = line.split(',').collect();
            let bad = || anyhow::anyhow!("{}: row {} is malformed", path.display(), i + 2);
            if f.len() != 12 {
                return Err(bad());
            }
            let num = |s: &str| s.parse::<f64>().map_err(|_| bad());
            Ok(Row {
                profile: f[0].into(),
                set: f[1].into(),
                map: f[2].into(),
                n_agents: f[3].parse().map_err(|_| bad())?,
                algorithm: f[4].into(),
                runs: f[5].parse().map_err(|_| bad())?,
                episodes: f[6].parse().map_err(|_| bad())?,
                reward: Estimate {
                    mean: num(f[7])?,
                    ci95: if f[8].is_empty() { None } else { Some(num(f[8])?) },
                },
                coverage: num(f[9])?,
                catch_rate: num(f[10])?,
                decision_us: num(f[11])?,
            })
        })
        .collect()
}

/// Each training's wall time and last greedy evaluation, and every greedy
/// evaluation during training (the curves), once all are done.
fn training_table(dir: &Path, spec: &Spec) -> Result<Option<(String, String)>> {
    let mut out =
        String::from("profile,algorithm,seed,env_steps,wall_min,last_eval_return,previous_evals_mean\n");
    let mut curves = String::from("profile,algorithm,seed,env_steps,eval_return\n");
    for profile in spec.profiles()? {
        for algo in LEARNERS {
            for seed in 0..spec.seeds {
                let run = super::train_dir(dir, profile, algo, seed);
                if !run.join(DONE_FILE).exists() {
                    return Ok(None);
                }
                let rows = MetricsRow::read(&run.join(METRICS_FILE))?;
                let last = rows.last().with_context(|| format!("{}: no metrics", run.display()))?;
                let evals: Vec<(u64, f64)> =
                    rows.iter().filter_map(|r| Some((r.env_steps, r.eval_return?))).collect();
                for (steps, value) in &evals {
                    let _ = writeln!(curves, "{},{},{seed},{steps},{value:.1}", profile.name(), algo.name());
                }
                let final_eval = evals.last().map_or(f64::NAN, |e| e.1);
                // Whether the curve still climbs: the three evaluations before the last.
                let before: Vec<f64> = evals.iter().rev().skip(1).take(3).map(|e| e.1).collect();
                let before = if before.is_empty() {
                    f64::NAN
                } else {
                    before.iter().sum::<f64>() / before.len() as f64
                };
                let _ = writeln!(
                    out,
                    "{},{},{seed},{},{:.1},{final_eval:.1},{before:.1}",
                    profile.name(),
                    algo.name(),
                    last.env_steps,
                    last.wall_s / 60.0
                );
            }
        }
    }
    Ok(Some((out, curves)))
}

/// Per profile, every training's greedy evaluations against its steps.
fn curve_figures(dir: &Path, spec: &Spec, curves: &str) -> Result<Vec<(String, PathBuf)>> {
    let mut series: BTreeMap<(String, String), Vec<(f64, f64)>> = BTreeMap::new();
    for line in curves.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        if let [profile, algo, seed, steps, value] = f[..]
            && let (Ok(x), Ok(y)) = (steps.parse::<f64>(), value.parse::<f64>())
        {
            series.entry((profile.to_string(), format!("{algo} s{seed}"))).or_default().push((x, y));
        }
    }
    let mut figures = Vec::new();
    for profile in &spec.profiles {
        let mine: Vec<(String, Vec<(f64, f64)>)> = series
            .iter()
            .filter(|((p, _), _)| p == profile)
            .map(|((_, name), pts)| (name.clone(), pts.clone()))
            .collect();
        if mine.is_empty() {
            continue;
        }
        let name = PathBuf::from(format!("training_{profile}.png"));
        let title = format!("universal trainings, {profile}: greedy evaluations on the training-eval map");
        crate::plots::curves(&dir.join(&name), &mine, &title, "environment steps", "evaluation return")?;
        figures.push((profile.clone(), name));
    }
    Ok(figures)
}

/// The committed grid's cells the paper cells are scored against: each
/// one's specialist (KAN-Mix trained on that cell) and random rows, read
/// once from its `summary.json`.
struct Specialists {
    /// Where the cells are (the document names it).
    dir: PathBuf,
    /// By (profile, map, team size): the specialist's and random's total
    /// reward, and the specialist's team decision time (µs).
    cells: BTreeMap<(String, String, usize), (f64, f64, f64)>,
}

impl Specialists {
    /// The cells of `rows`' paper cells found under `dir` (a cell the grid
    /// did not run has none).
    fn load(dir: &Path, rows: &[Row]) -> Specialists {
        let kan_mix = RunKind::learner_run(LearnerAlgorithm::KanMix);
        let random = RunKind::Classic(ClassicAlgorithm::Random);
        let mut cells = BTreeMap::new();
        for key in rows.iter().filter(|r| r.set == "paper").map(Row::key) {
            if cells.contains_key(&key) {
                continue;
            }
            let path = dir.join(&key.0).join(format!("{}-a{}", key.1, key.2)).join(SUMMARY_JSON);
            let Ok(text) = crate::files::read_text(&path, crate::files::MAX_EVAL_BYTES, "") else { continue };
            let Ok(summary) = serde_json::from_str::<Vec<SummaryRow>>(&text) else { continue };
            let row = |kind: RunKind| summary.iter().find(|r| r.algorithm == kind);
            if let (Some(k), Some(r)) = (row(kan_mix), row(random))
                && let (Some(kan), Some(random)) = (k.total_reward_mean, r.total_reward_mean)
            {
                cells.insert(key, (kan, random, k.decision_us));
            }
        }
        Specialists { dir: dir.to_path_buf(), cells }
    }

    fn get(&self, profile: &str, map: &str, n_agents: usize) -> Option<(f64, f64, f64)> {
        self.cells.get(&(profile.to_string(), map.to_string(), n_agents)).copied()
    }
}

struct Index<'a> {
    rows: BTreeMap<(String, String, usize), BTreeMap<String, &'a Row>>,
}

impl<'a> Index<'a> {
    fn of(rows: &'a [Row]) -> Index<'a> {
        let mut index: BTreeMap<_, BTreeMap<String, &Row>> = BTreeMap::new();
        for r in rows {
            index.entry(r.key()).or_default().insert(r.algorithm.clone(), r);
        }
        Index { rows: index }
    }

    fn get(&self, key: &(String, String, usize), algo: &str) -> Option<&'a Row> {
        self.rows.get(key).and_then(|m| m.get(algo).copied())
    }

    /// `algo` above every one of `planners` on a cell, the CIs apart
    /// (false where a row is missing).
    fn above(&self, key: &(String, String, usize), algo: &str, planners: &[&str]) -> bool {
        self.get(key, algo).is_some_and(|a| {
            planners.iter().all(|p| self.get(key, p).is_some_and(|b| outcome(&a.reward, &b.reward) == "W"))
        })
    }
}

/// Cells in the order the plan makes them.
fn ordered(rows: &[Row], set: &str, profile: &str) -> Vec<(String, String, usize)> {
    let mut keys: Vec<_> = Vec::new();
    for r in rows.iter().filter(|r| r.set == set && r.profile == profile) {
        if !keys.contains(&r.key()) {
            keys.push(r.key());
        }
    }
    keys
}

struct Figures {
    /// Per profile: the paper cells' normalised scores.
    normalised: Vec<(String, PathBuf)>,
    /// Held-out wins against each planner.
    held_out: Option<PathBuf>,
    /// Per profile: the trainings' greedy evaluations.
    curves: Vec<(String, PathBuf)>,
}

fn figures(dir: &Path, rows: &[Row], spec: &Spec, specialists: &Specialists) -> Result<Figures> {
    let index = Index::of(rows);
    let mut normalised = Vec::new();
    for profile in &spec.profiles {
        let keys = ordered(rows, "paper", profile);
        let labels: Vec<String> =
            keys.iter().map(|(_, m, n)| format!("{}×{n}", m.trim_start_matches("map"))).collect();
        let mut panels = Vec::new();
        for algo in LEARNERS {
            let values: Vec<f64> = keys
                .iter()
                .map(|key| {
                    let r = index.get(key, algo.name());
                    match (r, specialists.get(profile, &key.1, key.2)) {
                        (Some(r), Some((kan, random, _))) => {
                            ((r.reward.mean - random) / (kan - random)).max(0.0)
                        }
                        _ => 0.0,
                    }
                })
                .collect();
            panels.push((format!("{} (normalised)", algo.name()), values));
        }
        if keys.is_empty() {
            continue;
        }
        let name = format!("paper_cells_{profile}.png");
        crate::plots::bars_described(
            &dir.join(&name),
            &labels,
            &panels,
            &format!("universal teams on the paper cells, {profile}"),
            "map × agents (2×6: map2, 6 agents)",
        )?;
        normalised.push((profile.clone(), PathBuf::from(name)));
    }
    let keys = ordered(rows, "held-out", "spec");
    let held_out = if keys.is_empty() {
        None
    } else {
        let models: Vec<String> = LEARNERS.iter().map(|a| a.name().to_string()).collect();
        let mut panels = Vec::new();
        for planner in ["greedy", "gbnn", "darp"] {
            let values = LEARNERS
                .iter()
                .map(|algo| {
                    let wins = keys.iter().filter(|key| index.above(key, algo.name(), &[planner])).count();
                    wins as f64 / keys.len() as f64
                })
                .collect();
            panels.push((format!("share of cells above {planner}"), values));
        }
        let name = PathBuf::from("held_out_wins.png");
        crate::plots::bars(&dir.join(&name), &models, &panels, "held-out maps: wins with CIs apart")?;
        Some(name)
    };
    Ok(Figures { normalised, held_out, curves: Vec::new() })
}

/// The largest team the held-out targets count (issue 41: N from 2 to 12).
const TARGET_TEAMS: usize = 12;

fn markdown(
    rows: &[Row],
    spec: &Spec,
    specialists: &Specialists,
    parts: &Parts<'_>,
    base: &Path,
) -> Result<String> {
    let Parts { training, decisions, figures } = *parts;
    let index = Index::of(rows);
    let pm = |r: Option<&Row>| {
        r.map_or("n/a".to_string(), |r| crate::layout::pm(Some(r.reward.mean), r.reward.ci95, 1))
    };
    let mut out = String::new();
    let _ = writeln!(out, "# One team for any map and any team size (issue 41's benchmark)\n");
    let _ = writeln!(
        out,
        "Generated by `mvpm universal` from `summary.csv`; do not edit. Preset `{}`, {} training seed(s) per learner and profile; {} episodes per paper cell and {} per held-out cell per run, from evaluation seed {}; every algorithm of a cell plays the same episodes.\n",
        spec.preset, spec.seeds, spec.paper_episodes, spec.held_out_episodes, spec.eval_seed
    );
    let _ = writeln!(
        out,
        "Training: the universal observation layout, QMIX's mixer in its agents form (`mixer.form = \"agents\"`; IQL has none), {}team sizes {} drawn per batch, on the pool `{}` (generated, odd seeds; no paper map, no held-out map). The held-out maps: {} generated maps (even seeds) with {:?} agents, under `spec`. The normalised score is (R − R_random) / (R_specialist − R_random), the specialist being the committed `standard` KAN-Mix trained on that very cell (`{}`). W / L: above / below with the 95 % CIs apart; =: the CIs overlap.\n",
        spec.recipe_text(),
        spec.team_sizes,
        spec.pool,
        spec.held_out.len(),
        spec.held_out_teams,
        specialists.dir.display()
    );

    // The targets.
    let mut normalised: Vec<f64> = Vec::new();
    let (mut paper_cells, mut paper_beat) = (0, 0);
    let (mut all_cells, mut kan_ge_qmix) = (0usize, 0usize);
    for profile in &spec.profiles {
        for key in ordered(rows, "paper", profile) {
            paper_cells += 1;
            let kan = index.get(&key, "kan-mix");
            if let (Some(k), Some((spec_r, random, _))) = (kan, specialists.get(profile, &key.1, key.2)) {
                normalised.push((k.reward.mean - random) / (spec_r - random));
            }
            paper_beat += usize::from(index.above(&key, "kan-mix", &["gbnn", "darp"]));
        }
    }
    let held = ordered(rows, "held-out", "spec");
    // The targets are set for N up to TARGET_TEAMS; larger teams (never
    // drawn in training) are counted apart.
    let (targeted, beyond): (Vec<_>, Vec<_>) = held.iter().cloned().partition(|k| k.2 <= TARGET_TEAMS);
    let held_wins = |keys: &[(String, String, usize)]| {
        let count = |planners: &[&str]| keys.iter().filter(|k| index.above(k, "kan-mix", planners)).count();
        (count(&["gbnn", "darp"]), count(&["greedy"]))
    };
    let (held_beat, held_greedy) = held_wins(&targeted);
    for key in index.rows.keys() {
        if let (Some(k), Some(q)) = (index.get(key, "kan-mix"), index.get(key, "qmix")) {
            all_cells += 1;
            kan_ge_qmix += usize::from(k.reward.mean >= q.reward.mean);
        }
    }
    let mean = if normalised.is_empty() {
        f64::NAN
    } else {
        normalised.iter().sum::<f64>() / normalised.len() as f64
    };
    let min = normalised.iter().copied().fold(f64::INFINITY, f64::min);
    // "yes", or by how much it falls short.
    let short = |cells: usize, needed: usize| match cells >= needed {
        true => "yes".to_string(),
        false => format!("no, {} cell(s) short", needed - cells),
    };
    let _ = writeln!(out, "## Targets\n");
    let _ = writeln!(out, "| target | measured | met? |\n| --- | --- | --- |");
    let norm_met = match (mean >= 0.95, min >= 0.85) {
        (true, true) => "yes".to_string(),
        (m, n) => [
            (!m).then(|| format!("mean {:.3} short", 0.95 - mean)),
            (!n).then(|| format!("min {:.3} short", 0.85 - min)),
        ]
        .into_iter()
        .flatten()
        .collect::<Vec<_>>()
        .join(", "),
    };
    let norm_met = if norm_met == "yes" { norm_met } else { format!("no: {norm_met}") };
    let _ = writeln!(
        out,
        "| paper cells: universal KAN-Mix's normalised score ≥ 0.95 on average, ≥ 0.85 on every cell | mean {mean:.3}, min {min:.3} over {} cell-profiles | {norm_met} |",
        normalised.len()
    );
    let _ = writeln!(
        out,
        "| paper cells: above GBNN and DARP on every cell | {paper_beat} of {paper_cells} | {} |",
        short(paper_beat, paper_cells)
    );
    let _ = writeln!(
        out,
        "| held-out, N ≤ {TARGET_TEAMS}: above GBNN and DARP on every (map, N) | {held_beat} of {} | {} |",
        targeted.len(),
        short(held_beat, targeted.len())
    );
    let share =
        if targeted.is_empty() { f64::NAN } else { 100.0 * held_greedy as f64 / targeted.len() as f64 };
    let _ = writeln!(
        out,
        "| held-out, N ≤ {TARGET_TEAMS}: above greedy on ≥ 80 % | {held_greedy} of {} ({share:.0} %) | {} |",
        targeted.len(),
        short(held_greedy, (4 * targeted.len()).div_ceil(5))
    );
    if !beyond.is_empty() {
        let (beat, greedy) = held_wins(&beyond);
        let mut teams: Vec<usize> = beyond.iter().map(|k| k.2).collect();
        teams.sort_unstable();
        teams.dedup();
        let teams = teams.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ");
        let _ = writeln!(
            out,
            "| held-out, N = {teams} (beyond the targets' teams): above GBNN and DARP; above greedy | {beat} of {n}; {greedy} of {n} | no target |",
            n = beyond.len()
        );
    }
    let share = if all_cells == 0 { f64::NAN } else { 100.0 * kan_ge_qmix as f64 / all_cells as f64 };
    let _ = writeln!(
        out,
        "| universal KAN-Mix ≥ universal QMIX on ≥ 2/3 of all cells | {kan_ge_qmix} of {all_cells} ({share:.0} %) | {} |",
        short(kan_ge_qmix, (2 * all_cells).div_ceil(3))
    );
    let key = ("spec".to_string(), "map2".to_string(), 6usize);
    if let Some(row) = super::decisions::target_row(decisions) {
        out.push_str(&row);
    } else if let (Some(k), Some((_, _, decision))) =
        (index.get(&key, "kan-mix"), specialists.get("spec", "map2", 6))
    {
        let ratio = k.decision_us / decision;
        let _ = writeln!(
            out,
            "| team decision ≤ 1.5× the per-map policy's (map2 × 6, spec) | {:.1} µs against {decision:.1} µs ({ratio:.2}×; each measured in its own evaluation, perhaps on another day: `mvpm bench decision` times them side by side) | {} |",
            k.decision_us,
            if ratio <= 1.5 { "yes" } else { "no" }
        );
    }
    if let Some(training) = training {
        let minutes: Vec<f64> =
            training.lines().skip(1).filter_map(|l| l.split(',').nth(4)?.parse().ok()).collect();
        let most = minutes.iter().copied().fold(0.0, f64::max);
        let _ = writeln!(
            out,
            "| one universal training run ≤ 2 h | longest {most:.1} min of {} runs (`training.csv`) | {} |",
            minutes.len(),
            if most <= 120.0 { "yes" } else { "no" }
        );
    }
    out.push('\n');

    for profile in &spec.profiles {
        let keys = ordered(rows, "paper", profile);
        if keys.is_empty() {
            continue;
        }
        let _ = writeln!(out, "## Paper cells, `{profile}`\n");
        if let Some((_, path)) = figures.normalised.iter().find(|(p, _)| p == profile) {
            let _ = writeln!(out, "![normalised scores, {profile}]({})\n", base.join(path).display());
        }
        let _ = writeln!(
            out,
            "| cell | KAN-Mix | QMIX | IQL | specialist KAN-Mix | greedy | GBNN | DARP | normalised K / Q / I | KAN-Mix vs greedy / GBNN / DARP |"
        );
        let _ = writeln!(out, "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |");
        for key in keys {
            let sp = specialists.get(profile, &key.1, key.2);
            let norm: Vec<String> = LEARNERS
                .iter()
                .map(|a| match (index.get(&key, a.name()), sp) {
                    (Some(r), Some((s, random, _))) => {
                        format!("{:.3}", (r.reward.mean - random) / (s - random))
                    }
                    _ => "n/a".into(),
                })
                .collect();
            let _ = writeln!(
                out,
                "| {} × {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                key.1,
                key.2,
                pm(index.get(&key, "kan-mix")),
                pm(index.get(&key, "qmix")),
                pm(index.get(&key, "iql")),
                sp.map_or("n/a".into(), |s| format!("{:.1}", s.0)),
                pm(index.get(&key, "greedy")),
                pm(index.get(&key, "gbnn")),
                pm(index.get(&key, "darp")),
                norm.join(" / "),
                versus(&index, &key)
            );
        }
        out.push('\n');
    }

    if !held.is_empty() {
        let _ = writeln!(out, "## Held-out generated maps, `spec`\n");
        if let Some(path) = &figures.held_out {
            let _ = writeln!(out, "![held-out wins]({})\n", base.join(path).display());
        }
        let _ = writeln!(
            out,
            "| map | N | KAN-Mix | QMIX | IQL | greedy | GBNN | DARP | KAN-Mix vs greedy / GBNN / DARP |"
        );
        let _ = writeln!(out, "| --- | --- | --- | --- | --- | --- | --- | --- | --- |");
        for key in &held {
            let _ = writeln!(
                out,
                "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                key.1,
                key.2,
                pm(index.get(key, "kan-mix")),
                pm(index.get(key, "qmix")),
                pm(index.get(key, "iql")),
                pm(index.get(key, "greedy")),
                pm(index.get(key, "gbnn")),
                pm(index.get(key, "darp")),
                versus(&index, key)
            );
        }
        out.push('\n');
        // Where it falls short, by family and by team size.
        let _ = writeln!(out, "KAN-Mix above greedy (W of cells), by family and by team size:\n");
        let mut by: BTreeMap<String, (usize, usize)> = BTreeMap::new();
        for key in &held {
            let family = super::family_and_size(&key.1).0.to_string();
            let won = usize::from(index.above(key, "kan-mix", &["greedy"]));
            for group in [family, format!("N = {:>2}", key.2)] {
                let e = by.entry(group).or_default();
                e.0 += won;
                e.1 += 1;
            }
        }
        let line: Vec<String> = by.iter().map(|(g, (w, n))| format!("{g}: {w}/{n}")).collect();
        let _ = writeln!(out, "{}\n", line.join(", "));
    }
    out.push_str(&super::decisions::section(decisions));
    if let Some(training) = training {
        let _ = writeln!(out, "## Trainings\n");
        for (profile, path) in &figures.curves {
            let _ = writeln!(out, "![training curves, {profile}]({})\n", base.join(path).display());
        }
        let _ = writeln!(
            out,
            "| profile | algorithm | seed | steps | wall (min) | last greedy evaluation | mean of the three before |\n| --- | --- | --- | --- | --- | --- | --- |"
        );
        for line in training.lines().skip(1) {
            let _ = writeln!(out, "| {} |", line.split(',').collect::<Vec<_>>().join(" | "));
        }
        out.push('\n');
    }
    Ok(out)
}

/// KAN-Mix's W / L / = against greedy, GBNN and DARP on one cell.
fn versus(index: &Index<'_>, key: &(String, String, usize)) -> String {
    let Some(k) = index.get(key, "kan-mix") else { return "n/a".into() };
    ["greedy", "gbnn", "darp"]
        .iter()
        .map(|p| index.get(key, p).map_or("n/a", |r| outcome(&k.reward, &r.reward)))
        .collect::<Vec<_>>()
        .join(" / ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_summary_reads_back_what_it_wrote() {
        let row = Row {
            profile: "spec".into(),
            set: "held-out".into(),
            map: "rooms-24x24-s2000".into(),
            n_agents: 4,
            algorithm: "kan-mix".into(),
            runs: 3,
            episodes: 60,
            reward: Estimate { mean: 1234.5, ci95: Some(6.5) },
            coverage: 0.99,
            catch_rate: 0.8,
            decision_us: 40.25,
        };
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(SUMMARY);
        fs::write(&path, to_csv(std::slice::from_ref(&row))).unwrap();
        assert_eq!(read_csv(&path).unwrap(), vec![row]);
        fs::write(&path, "other,header\n").unwrap();
        assert!(read_csv(&path).unwrap_err().to_string().contains("header"));
    }

    #[test]
    fn outcomes_need_the_intervals_apart() {
        let e = |mean, ci| Estimate { mean, ci95: Some(ci) };
        assert_eq!(outcome(&e(10.0, 1.0), &e(5.0, 1.0)), "W");
        assert_eq!(outcome(&e(5.0, 1.0), &e(10.0, 1.0)), "L");
        assert_eq!(outcome(&e(10.0, 3.0), &e(5.0, 3.0)), "=");
    }
}

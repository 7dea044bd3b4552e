//! `mvpm report --tables DIR...`: the paper's Tables 2–5 rebuilt from many
//! experiment directories (one per map, agent count and profile), ours
//! beside the paper's, with the paper's claims checked cell by cell and
//! then read the other way, by outcome: for each claim the cells where it
//! holds, where it is within the CIs and where it fails, each with our two
//! numbers and the paper's. That block is what docs/REPRODUCTION.md quotes
//! (`scripts/build-docs.sh` copies it between its markers), so the
//! document's claims carry no number typed by hand.
//!
//! Each directory needs only what an experiment leaves and the repository
//! keeps of it (`docs/results/<profile>/<map>-a<N>/`): `experiment.toml`
//! (map, agents, profile, preset, seeds) and `summary.json` (the rows of
//! `mvpm report`). Cells not given are printed as not run, so the tables
//! always have the paper's full shape.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use env_grid::RewardKind;
use mvpm_policy::{Algorithm, ClassicAlgorithm, LearnerAlgorithm};
use serde::Deserialize;

use super::grid::RunKind;
use super::paper::{paper_ablation_row, paper_row};
use crate::files::write_atomic;
use crate::layout::SummaryRow as Row;
use crate::plots::{self, AgentSeries};

/// The paper's maps and team sizes (Tables 2–4).
const MAPS: [&str; 3] = ["map1", "map2", "map3"];
const AGENTS: [usize; 3] = [3, 6, 9];
/// Rows of Tables 2–4 in the paper's order, `greedy` (ours alone) last.
const RANDOM: RunKind = RunKind::Classic(ClassicAlgorithm::Random);
const GBNN: RunKind = RunKind::Classic(ClassicAlgorithm::Gbnn);
const DARP: RunKind = RunKind::Classic(ClassicAlgorithm::Darp);
const GREEDY: RunKind = RunKind::Classic(ClassicAlgorithm::Greedy);
const IQL: RunKind = RunKind::learner_run(LearnerAlgorithm::Iql);
const VDN: RunKind = RunKind::learner_run(LearnerAlgorithm::Vdn);
const QMIX: RunKind = RunKind::learner_run(LearnerAlgorithm::Qmix);
const KAN_MIX: RunKind = RunKind::learner_run(LearnerAlgorithm::KanMix);
const KAN_MIX_COVERAGE: RunKind =
    RunKind::Learner { algo: LearnerAlgorithm::KanMix, reward: RewardKind::Coverage };
/// The rows of Tables 2–4, in their order (ours beyond the paper's last).
const ALGORITHMS: [RunKind; 8] = [RANDOM, GBNN, DARP, IQL, VDN, QMIX, KAN_MIX, GREEDY];
const PROFILES: [&str; 2] = ["spec", "paper-fit"];

#[derive(Debug, Deserialize)]
struct CellSpec {
    map: String,
    n_agents: usize,
    #[serde(default = "default_profile")]
    profile: String,
    preset: String,
    seeds: u32,
    eval_episodes: u32,
    #[serde(default)]
    algorithms: Vec<Algorithm>,
}

impl CellSpec {
    /// Training seeds, or `—` where the directory holds no learner (its
    /// `seeds` then trained nothing).
    fn seeds_text(&self) -> String {
        if !self.algorithms.is_empty() && self.algorithms.iter().all(|a| matches!(a, Algorithm::Classic(_))) {
            "— (planners only)".into()
        } else {
            self.seeds.to_string()
        }
    }
}

fn default_profile() -> String {
    "spec".into()
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Value {
    mean: f64,
    ci95: f64,
}

impl Value {
    fn of(mean: Option<f64>, ci95: Option<f64>) -> Option<Value> {
        Some(Value { mean: mean?, ci95: ci95.unwrap_or(0.0) })
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Metric {
    TotalReward,
    Coverage,
    CatchRate,
    CatchStep,
}

impl Metric {
    const ALL: [Metric; 4] = [Metric::TotalReward, Metric::Coverage, Metric::CatchRate, Metric::CatchStep];

    fn name(self) -> &'static str {
        match self {
            Metric::TotalReward => "total reward",
            Metric::Coverage => "coverage rate",
            Metric::CatchRate => "catch rate",
            Metric::CatchStep => "catch step",
        }
    }

    fn digits(self) -> usize {
        match self {
            Metric::TotalReward | Metric::CatchStep => 1,
            Metric::Coverage | Metric::CatchRate => 3,
        }
    }

    fn of(self, row: &Row) -> Option<Value> {
        match self {
            Metric::TotalReward => Value::of(row.total_reward_mean, row.total_reward_ci95),
            Metric::Coverage => Value::of(row.coverage_rate_mean, row.coverage_rate_ci95),
            Metric::CatchRate => Value::of(row.catch_rate_mean, row.catch_rate_ci95),
            Metric::CatchStep => Value::of(row.catch_step_mean, row.catch_step_ci95),
        }
    }

    fn index(self) -> usize {
        self as usize
    }
}

/// The rows of one (profile, map, agents) cell, from one or more experiment
/// directories (say, the classic planners' and the learners' runs apart).
#[derive(Debug)]
struct Cell {
    dirs: Vec<(PathBuf, CellSpec)>,
    rows: BTreeMap<RunKind, Row>,
    /// The directory each row came from.
    origin: BTreeMap<RunKind, PathBuf>,
}

/// One experiment directory: what it asked for and its summary rows.
fn load_dir(dir: &Path) -> Result<(CellSpec, Vec<Row>)> {
    let spec_path = dir.join("experiment.toml");
    let text =
        fs::read_to_string(&spec_path).with_context(|| format!("cannot read {}", spec_path.display()))?;
    let spec: CellSpec = toml::from_str(&text)
        .map_err(|e| anyhow::anyhow!("{}: {}", spec_path.display(), e.message().replace('\n', " ")))?;
    let summary_path = dir.join("summary.json");
    let text = fs::read_to_string(&summary_path)
        .with_context(|| format!("cannot read {}", summary_path.display()))?;
    let mut rows: Vec<Row> =
        serde_json::from_str(&text).with_context(|| format!("{} is malformed", summary_path.display()))?;
    // An algorithm none of whose runs finished has nothing to show, and
    // must not hide its row from another directory of the same cell.
    rows.retain(|row| row.runs > 0);
    Ok((spec, rows))
}

impl Cell {
    fn value(&self, algorithm: RunKind, metric: Metric) -> Option<Value> {
        self.rows.get(&algorithm).and_then(|r| metric.of(r))
    }
}

type Key = (String, String, usize);

/// Builds the document (and, with `out`, writes it and the plots there).
pub fn tables(dirs: &[PathBuf], out: Option<&Path>, command: &str) -> Result<String> {
    if dirs.is_empty() {
        bail!("--tables needs at least one experiment directory");
    }
    let mut cells: BTreeMap<Key, Cell> = BTreeMap::new();
    for dir in dirs {
        let (spec, rows) = load_dir(dir)?;
        let key = (spec.profile.clone(), spec.map.clone(), spec.n_agents);
        let cell = cells.entry(key).or_insert_with(|| Cell {
            dirs: Vec::new(),
            rows: BTreeMap::new(),
            origin: BTreeMap::new(),
        });
        for row in rows {
            if let Some(other) = cell.origin.get(&row.algorithm) {
                bail!(
                    "{} and {} both have {} on {} with {} agents under profile {}",
                    other.display(),
                    dir.display(),
                    row.algorithm,
                    spec.map,
                    spec.n_agents,
                    spec.profile
                );
            }
            cell.origin.insert(row.algorithm, dir.clone());
            cell.rows.insert(row.algorithm, row);
        }
        cell.dirs.push((dir.clone(), spec));
    }
    let mut md = String::new();
    writeln!(md, "# The paper's tables, ours beside them\n")?;
    writeln!(md, "Generated by `{command}` from {} experiment directories.", dirs.len())?;
    writeln!(
        md,
        "Ours: mean ± 95 % CI over training seeds × evaluation episodes; the paper's numbers (Tables 2–5, \
         `data/paper/`) after the slash. `—`: the paper gives none; `not run`: no run of ours for that row yet; `n/a`: the runs define no such value (no intruder caught).\n"
    )?;
    writeln!(
        md,
        "| profile | map | agents | preset | training seeds | evaluation episodes per run | directory |"
    )?;
    writeln!(md, "| --- | --- | --- | --- | --- | --- | --- |")?;
    for ((profile, map, n), cell) in &cells {
        for (dir, spec) in &cell.dirs {
            writeln!(
                md,
                "| {profile} | {map} | {n} | {} | {} | {} | `{}` |",
                spec.preset,
                spec.seeds_text(),
                spec.eval_episodes,
                dir.display()
            )?;
        }
    }
    let profiles: Vec<&str> =
        PROFILES.iter().copied().filter(|p| cells.keys().any(|(profile, _, _)| profile == p)).collect();
    let mut checked = Vec::new();
    for profile in &profiles {
        let cell = |map: &str, n: usize| cells.get(&(profile.to_string(), map.to_string(), n));
        writeln!(md, "\n## Profile `{profile}`\n")?;
        tables_2_to_4(&mut md, &cell)?;
        table_5(&mut md, &cell)?;
        let grid = check_claims(&cell);
        claims(&mut md, &grid)?;
        checked.push((*profile, grid));
    }
    claims_by_outcome(&mut md, &checked)?;
    if let Some(out) = out {
        crate::files::create_dir(&out)?;
        let mut pictures = Vec::new();
        for profile in &profiles {
            for metric in [Metric::TotalReward, Metric::CatchRate] {
                let name = format!("tables-{profile}-{}.png", metric.name().replace(' ', "-"));
                plot(&out.join(&name), &cells, profile, metric)?;
                pictures.push(name);
            }
        }
        writeln!(md, "\n## Plots\n")?;
        for name in &pictures {
            writeln!(md, "![{name}]({name})")?;
        }
        write_atomic(&out.join("tables.md"), md.as_bytes())?;
    }
    Ok(md)
}

/// A cell of the profile being written, by map and team size.
type CellOf<'a> = dyn Fn(&str, usize) -> Option<&'a Cell> + 'a;

/// Tables 2–4: every algorithm at 3, 6 and 9 agents, one table per map.
fn tables_2_to_4(md: &mut String, cell: &CellOf<'_>) -> Result<()> {
    for (table_no, map) in MAPS.iter().enumerate() {
        writeln!(md, "### Table {} — {map}\n", table_no + 2)?;
        writeln!(
            md,
            "| algorithm | agents | total reward | coverage rate | catch rate | catch step |\n| --- | --- | --- | --- | --- | --- |"
        )?;
        for algorithm in ALGORITHMS {
            for n in AGENTS {
                let paper = paper_row(map, n, algorithm);
                let mut line = format!("| {algorithm} | {n} |");
                for metric in Metric::ALL {
                    let ours = ours_text(cell(map, n), algorithm, metric);
                    write!(line, " {ours} / {} |", paper_value(paper[metric.index()], metric))?;
                }
                writeln!(md, "{line}")?;
            }
        }
        writeln!(md)?;
    }
    Ok(())
}

/// Table 5: KAN-Mix trained with the entropy and with the coverage reward.
fn table_5(md: &mut String, cell: &CellOf<'_>) -> Result<()> {
    writeln!(md, "### Table 5 — KAN-Mix with the entropy and the coverage reward\n")?;
    writeln!(
        md,
        "| map | agents | reward | coverage rate | catch rate | catch step |\n| --- | --- | --- | --- | --- | --- |"
    )?;
    for map in MAPS {
        for n in AGENTS {
            for (reward, algorithm) in
                [(RewardKind::Entropy, KAN_MIX), (RewardKind::Coverage, KAN_MIX_COVERAGE)]
            {
                let paper = paper_ablation_row(map, n, reward);
                let mut line = format!("| {map} | {n} | {reward} |");
                for metric in [Metric::Coverage, Metric::CatchRate, Metric::CatchStep] {
                    let ours = ours_text(cell(map, n), algorithm, metric);
                    write!(line, " {ours} / {} |", paper_value(paper[metric.index()], metric))?;
                }
                writeln!(md, "{line}")?;
            }
        }
    }
    Ok(())
}

/// One claim's verdict on one cell: its mark (none where a side has not
/// run or has no value) and the two numbers compared, ours and the paper's.
#[derive(Debug, Clone)]
struct Verdict {
    mark: Option<&'static str>,
    ours: String,
    paper: Option<String>,
}

impl Verdict {
    fn unmarked(text: &str) -> Verdict {
        Verdict { mark: None, ours: text.into(), paper: None }
    }

    /// The claims table's entry, e.g. `✓ 1542.8 vs 1111.8`.
    fn entry(&self) -> String {
        match self.mark {
            Some(mark) => format!("{mark} {}", self.ours),
            None => self.ours.clone(),
        }
    }

    /// The by-outcome list's entry, e.g. `map1 × 3 (1542.8 vs 1111.8; paper 789.3 vs 700.1)`.
    fn listed(&self, map: &str, n: usize) -> String {
        match &self.paper {
            Some(paper) => format!("{map} × {n} ({}; paper {paper})", self.ours),
            None => format!("{map} × {n} ({})", self.ours),
        }
    }
}

/// The claims checked on one cell, each as its verdict.
struct CellClaims {
    /// KAN-Mix > QMIX on total reward, coverage, catch rate; entropy >
    /// coverage reward on coverage (Table 5).
    versus: [Verdict; 4],
    /// GBNN and DARP: full coverage and fewer catches than KAN-Mix.
    classic: Vec<(RunKind, Verdict)>,
    /// The algorithm with the most total reward, and that reward.
    best: Option<(RunKind, f64)>,
    /// The planners whose total reward is above every learner's in the
    /// cell, each with the two numbers.
    planners_above_learners: Vec<(RunKind, String)>,
    /// Whether the cell's learners have run (KAN-Mix stands for them; a
    /// planners-only directory has none).
    learners_run: bool,
}

/// Every (map, team size) of the paper's grid in table order, with its
/// claims where the profile has the cell.
type CheckedGrid = Vec<(&'static str, usize, Option<CellClaims>)>;

fn check_claims(cell: &CellOf<'_>) -> CheckedGrid {
    MAPS.iter()
        .flat_map(|map| AGENTS.iter().map(move |&n| (*map, n)))
        .map(|(map, n)| (map, n, cell(map, n).map(|c| cell_claims(c, map, n))))
        .collect()
}

/// The columns of the claims table that compare two rows, in order.
const VERSUS_CLAIMS: [&str; 4] = [
    "KAN-Mix > QMIX, total reward",
    "KAN-Mix > QMIX, coverage",
    "KAN-Mix > QMIX, catch rate",
    "entropy > coverage reward, coverage (Table 5)",
];
const CLASSIC_CLAIM: &str = "classic planners: full coverage, fewer catches than KAN-Mix";
const MARKS: [&str; 5] = ["✓", "≈", "=", "✗", "↯"];
const LEARNERS: [RunKind; 4] = [IQL, VDN, QMIX, KAN_MIX];
const PLANNERS: [RunKind; 3] = [GBNN, DARP, GREEDY];
/// The planners of the paper's claim: full coverage, fewer catches.
const FULL_COVERAGE_PLANNERS: [RunKind; 2] = [GBNN, DARP];

fn cell_claims(c: &Cell, map: &str, n: usize) -> CellClaims {
    let versus = |a: RunKind, b: RunKind, metric: Metric, paper: [Option<f64>; 2]| {
        if c.rows.contains_key(&a) && c.rows.contains_key(&b) {
            claim(c.value(a, metric), c.value(b, metric), paper, metric.digits())
        } else {
            Verdict::unmarked("not run")
        }
    };
    let kan_paper = paper_row(map, n, KAN_MIX);
    let qmix_paper = paper_row(map, n, QMIX);
    let both = |m: Metric| [kan_paper[m.index()], qmix_paper[m.index()]];
    let reward_paper = [
        paper_ablation_row(map, n, RewardKind::Entropy)[Metric::Coverage.index()],
        paper_ablation_row(map, n, RewardKind::Coverage)[Metric::Coverage.index()],
    ];
    let best_learner = LEARNERS
        .iter()
        .filter_map(|&a| c.value(a, Metric::TotalReward).map(|v| (a, v.mean)))
        .max_by(|x, y| x.1.total_cmp(&y.1));
    let planners_above_learners = best_learner.map_or_else(Vec::new, |(learner, best)| {
        PLANNERS
            .iter()
            .filter_map(|p| {
                let mean = c.value(*p, Metric::TotalReward)?.mean;
                (mean > best).then(|| (*p, format!("{mean:.1} vs {learner} {best:.1}")))
            })
            .collect()
    });
    CellClaims {
        versus: [
            versus(KAN_MIX, QMIX, Metric::TotalReward, both(Metric::TotalReward)),
            versus(KAN_MIX, QMIX, Metric::Coverage, both(Metric::Coverage)),
            versus(KAN_MIX, QMIX, Metric::CatchRate, both(Metric::CatchRate)),
            versus(KAN_MIX, KAN_MIX_COVERAGE, Metric::Coverage, reward_paper),
        ],
        classic: classic_claim(c, map, n),
        best: most_reward(c),
        planners_above_learners,
        learners_run: c.rows.contains_key(&KAN_MIX),
    }
}

/// The paper's claims, one row per cell.
fn claims(md: &mut String, grid: &CheckedGrid) -> Result<()> {
    writeln!(md, "\n### The paper's claims, cell by cell\n")?;
    writeln!(
        md,
        "Each entry compares two of our rows: ✓ the claim holds with disjoint 95 % CIs, ≈ the means are in the \
         claimed order but the CIs overlap, ✗ the opposite order (↯ with disjoint CIs), = equal means. The last \
         row counts each mark over the cells run (GBNN and DARP separately).\n"
    )?;
    writeln!(
        md,
        "| map | agents | {} | {CLASSIC_CLAIM} | most total reward of ours |\n| --- | --- | --- | --- | --- | --- | --- | --- |",
        VERSUS_CLAIMS.join(" | ")
    )?;
    // Each column's marks, for the tally under the table; the classic
    // column counts GBNN and DARP separately.
    let mut columns: [Vec<&'static str>; 5] = Default::default();
    for (map, n, claims) in grid {
        let Some(claims) = claims else {
            writeln!(md, "| {map} | {n} | not run | not run | not run | not run | not run | not run |")?;
            continue;
        };
        let [total, coverage, catch, reward] = claims.versus.each_ref().map(Verdict::entry);
        let classic = claims
            .classic
            .iter()
            .map(|(planner, v)| match v.mark {
                Some(mark) => format!("{planner} {mark} ({})", v.ours),
                None => format!("{planner}: {}", v.ours),
            })
            .collect::<Vec<_>>()
            .join("; ");
        let partial = if claims.learners_run { "" } else { " (learners not run)" };
        let best = claims
            .best
            .as_ref()
            .map_or_else(|| "n/a".into(), |(algorithm, mean)| format!("{algorithm} {mean:.1}{partial}"));
        writeln!(md, "| {map} | {n} | {total} | {coverage} | {catch} | {reward} | {classic} | {best} |")?;
        for (column, verdict) in columns.iter_mut().zip(&claims.versus) {
            column.extend(verdict.mark);
        }
        columns[4].extend(claims.classic.iter().filter_map(|(_, v)| v.mark));
    }
    let tallies: Vec<String> = columns.iter().map(|column| tally(column)).collect();
    writeln!(md, "| all cells run | | {} | |", tallies.join(" | "))?;
    Ok(())
}

/// The claims table read the other way, for prose to stand on: for each
/// claim the cells grouped by their mark, each with our two numbers and the
/// paper's, then which planners out-earn every learner. Between markers, so
/// that `scripts/build-docs.sh` can copy it into docs/REPRODUCTION.md.
fn claims_by_outcome(md: &mut String, checked: &[(&str, CheckedGrid)]) -> Result<()> {
    writeln!(md, "\n## The claims, by outcome\n")?;
    writeln!(md, "<!-- claims-by-outcome -->")?;
    for (profile, grid) in checked {
        let mut run: Vec<(&str, usize, &CellClaims)> = Vec::new();
        let mut not_run = Vec::new();
        for (map, n, claims) in grid {
            match claims {
                Some(claims) if claims.learners_run => run.push((map, *n, claims)),
                _ => not_run.push(format!("{map} × {n}")),
            }
        }
        let noun = if run.len() == 1 { "cell" } else { "cells" };
        write!(md, "\n**Profile `{profile}`**, {} {noun} with learners", run.len())?;
        if not_run.is_empty() {
            writeln!(md, " (all nine):\n")?;
        } else {
            writeln!(md, " (not run: {}):\n", not_run.join(", "))?;
        }
        let grouped = |verdicts: Vec<(&str, usize, &Verdict)>| -> String {
            MARKS
                .iter()
                .filter_map(|mark| {
                    let cells: Vec<String> = verdicts
                        .iter()
                        .filter(|(_, _, v)| v.mark == Some(*mark))
                        .map(|(map, n, v)| v.listed(map, *n))
                        .collect();
                    (!cells.is_empty()).then(|| format!("{mark} {}: {}", cells.len(), cells.join(", ")))
                })
                .collect::<Vec<_>>()
                .join("; ")
        };
        for (claim_no, name) in VERSUS_CLAIMS.iter().enumerate() {
            let verdicts = run.iter().map(|(map, n, c)| (*map, *n, &c.versus[claim_no])).collect();
            writeln!(md, "- **{name}**: {}.", grouped(verdicts))?;
        }
        for planner in FULL_COVERAGE_PLANNERS {
            let verdicts = run
                .iter()
                .flat_map(|(map, n, c)| {
                    c.classic.iter().filter(|(p, _)| *p == planner).map(move |(_, v)| (*map, *n, v))
                })
                .collect();
            writeln!(
                md,
                "- **{planner}: full coverage, fewer catches than KAN-Mix**: {}.",
                grouped(verdicts)
            )?;
        }
        // By label, so the list reads in alphabetical order.
        let mut best: BTreeMap<String, Vec<String>> = BTreeMap::new();
        for (map, n, c) in &run {
            if let Some((algorithm, mean)) = &c.best {
                best.entry(algorithm.label()).or_default().push(format!("{map} × {n} ({mean:.1})"));
            }
        }
        let best: Vec<String> =
            best.iter().map(|(a, cells)| format!("{a} on {}: {}", cells.len(), cells.join(", "))).collect();
        writeln!(md, "- **Most total reward of ours**: {}.", best.join("; "))?;
        let above: Vec<String> = PLANNERS
            .iter()
            .map(|planner| {
                let cells: Vec<String> = run
                    .iter()
                    .filter_map(|(map, n, c)| {
                        let (_, text) = c.planners_above_learners.iter().find(|(p, _)| p == planner)?;
                        Some(format!("{map} × {n} ({text})"))
                    })
                    .collect();
                if cells.is_empty() {
                    format!("{planner} on none")
                } else {
                    format!("{planner} on {}: {}", cells.len(), cells.join(", "))
                }
            })
            .collect();
        writeln!(md, "- **A planner earns more total reward than every learner**: {}.", above.join("; "))?;
    }
    writeln!(md, "<!-- /claims-by-outcome -->")?;
    Ok(())
}

/// The algorithm of a cell with the highest mean total reward and that
/// reward (KAN-Mix with the coverage reward left out: its reward is another
/// quantity).
fn most_reward(c: &Cell) -> Option<(RunKind, f64)> {
    c.rows
        .keys()
        .filter(|&&a| a != KAN_MIX_COVERAGE)
        .filter_map(|&a| c.value(a, Metric::TotalReward).map(|v| (a, v.mean)))
        .max_by(|x, y| x.1.total_cmp(&y.1))
}

/// How many entries of a claims column carry each mark, e.g. `✓ 3 · ≈ 1 · ↯ 2`
/// (entries without a mark, `not run` or `n/a`, are not in `marks`).
fn tally(marks: &[&str]) -> String {
    let counts: Vec<String> = MARKS
        .iter()
        .filter_map(|mark| {
            let n = marks.iter().filter(|m| *m == mark).count();
            (n > 0).then(|| format!("{mark} {n}"))
        })
        .collect();
    if counts.is_empty() { "none run".to_string() } else { counts.join(" · ") }
}

/// Our value of `metric` for `algorithm` in a cell, `n/a` where the row has
/// none (no intruder caught) and `not run` where the row is missing.
fn ours_text(cell: Option<&Cell>, algorithm: RunKind, metric: Metric) -> String {
    match cell.and_then(|c| c.rows.get(&algorithm)) {
        Some(row) => metric.of(row).map_or_else(|| "n/a".to_string(), |v| pm(v, metric.digits())),
        None => "not run".into(),
    }
}

fn pm(v: Value, digits: usize) -> String {
    format!("{:.digits$} ± {:.digits$}", v.mean, v.ci95)
}

fn paper_value(v: Option<f64>, metric: Metric) -> String {
    v.map_or_else(|| "—".into(), |x| format!("{x:.*}", metric.digits()))
}

/// Whether `a > b`, with the CIs' overlap stated, beside the paper's two
/// numbers for the same comparison where it gives both.
fn claim(a: Option<Value>, b: Option<Value>, paper: [Option<f64>; 2], digits: usize) -> Verdict {
    let (Some(a), Some(b)) = (a, b) else { return Verdict::unmarked("n/a") };
    let disjoint = (a.mean - b.mean).abs() > a.ci95 + b.ci95;
    let mark = match (a.mean > b.mean, disjoint) {
        _ if a.mean == b.mean => "=",
        (true, true) => "✓",
        (true, false) => "≈",
        (false, false) => "✗",
        (false, true) => "↯",
    };
    let paper = match paper {
        [Some(pa), Some(pb)] => Some(format!("{pa:.digits$} vs {pb:.digits$}")),
        _ => None,
    };
    Verdict { mark: Some(mark), ours: format!("{:.digits$} vs {:.digits$}", a.mean, b.mean), paper }
}

/// For GBNN and DARP: full coverage (≥ 0.999) and a lower catch rate than
/// KAN-Mix, each as its verdict (unmarked where KAN-Mix has not run).
fn classic_claim(c: &Cell, map: &str, n: usize) -> Vec<(RunKind, Verdict)> {
    let kan = c.value(KAN_MIX, Metric::CatchRate);
    let kan_paper = paper_row(map, n, KAN_MIX)[Metric::CatchRate.index()];
    let mut parts = Vec::new();
    for planner in FULL_COVERAGE_PLANNERS {
        let (Some(cov), Some(catch)) =
            (c.value(planner, Metric::Coverage), c.value(planner, Metric::CatchRate))
        else {
            parts.push((planner, Verdict::unmarked("n/a")));
            continue;
        };
        let full = cov.mean >= 0.999;
        parts.push((
            planner,
            match kan {
                Some(k) => {
                    let mark = if full && catch.mean < k.mean { "✓" } else { "✗" };
                    let planner_paper = paper_row(map, n, planner);
                    let paper = match (
                        planner_paper[Metric::Coverage.index()],
                        planner_paper[Metric::CatchRate.index()],
                        kan_paper,
                    ) {
                        (Some(pc), Some(pk), Some(kp)) => {
                            Some(format!("coverage {pc:.3}, catch {pk:.3} vs {kp:.3}"))
                        }
                        _ => None,
                    };
                    Verdict {
                        mark: Some(mark),
                        ours: format!("coverage {:.3}, catch {:.3} vs {:.3}", cov.mean, catch.mean, k.mean),
                        paper,
                    }
                }
                None => Verdict::unmarked(&format!(
                    "coverage {:.3}, catch {:.3} (KAN-Mix not run)",
                    cov.mean, catch.mean
                )),
            },
        ));
    }
    parts
}

fn plot(path: &Path, cells: &BTreeMap<Key, Cell>, profile: &str, metric: Metric) -> Result<()> {
    let mut panels = Vec::new();
    for map in MAPS {
        let mut series = Vec::new();
        for (color, &algorithm) in ALGORITHMS.iter().enumerate() {
            let ours: Vec<(f64, f64)> = AGENTS
                .iter()
                .filter_map(|&n| {
                    let cell = cells.get(&(profile.to_string(), map.to_string(), n))?;
                    Some((n as f64, cell.value(algorithm, metric)?.mean))
                })
                .collect();
            let paper: Vec<(f64, f64)> = AGENTS
                .iter()
                .filter_map(|&n| Some((n as f64, paper_row(map, n, algorithm)[metric.index()]?)))
                .collect();
            if !ours.is_empty() {
                series.push(AgentSeries { name: algorithm.to_string(), color, points: ours, paper: false });
            }
            if !paper.is_empty() {
                series.push(AgentSeries {
                    name: format!("{algorithm} (paper)"),
                    color,
                    points: paper,
                    paper: true,
                });
            }
        }
        panels.push((map.to_string(), series));
    }
    plots::by_agent_count(
        path,
        &panels,
        &format!(
            "{} against agent count, profile {profile}: ours (filled, solid) and the paper's (hollow, thin)",
            metric.name()
        ),
        metric.name(),
    )
}

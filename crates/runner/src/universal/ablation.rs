//! The report's ablation section, from `ablation.csv` beside `summary.csv`
//! (written by `scripts/universal-ablation.sh`): the universal KAN-Mix
//! retrained with one thing changed at a time, each variant on the same
//! probe cells and episodes as the benchmark, so the planners' rows of
//! `summary.csv` stand beside it. Absent file, absent section.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use anyhow::{Result, bail};

use crate::layout::Estimate;

pub(super) const ABLATION: &str = "ablation.csv";
const COLUMNS: &str = "variant,change,env_steps,runs,map,n_agents,episodes,mean,ci95";

/// The line of the benchmark's KAN-Mix on the recipe the ablation started
/// from (`scripts/universal-ablation.sh --previous`).
const PREVIOUS: &str = "previous";

/// The line of the recipe the ablation started from, which every variant
/// changes unless its change column names another.
const BASE: &str = "base";

/// One variant on one probe cell.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct AblationRow {
    pub variant: String,
    pub change: String,
    pub env_steps: u64,
    /// Training seeds whose episodes are pooled.
    pub runs: usize,
    pub map: String,
    pub n_agents: usize,
    /// Episodes pooled over the runs.
    pub episodes: usize,
    pub reward: Estimate,
}

/// The rows of `path`, or `None` when there is no such file.
pub(super) fn read(path: &Path) -> Result<Option<Vec<AblationRow>>> {
    let Ok(text) = std::fs::read_to_string(path) else { return Ok(None) };
    let mut lines = text.lines();
    if lines.next() != Some(COLUMNS) {
        bail!("{}: not the universal ablation (its header differs from `{COLUMNS}`)", path.display());
    }
    let rows = lines
        .enumerate()
        .map(|(i, line)| {
            let f: Vec<&str> = line.split(',').collect();
            let bad = || anyhow::anyhow!("{}: row {} is malformed", path.display(), i + 2);
            if f.len() != 9 {
                return Err(bad());
            }
            let num = |s: &str| s.parse::<f64>().map_err(|_| bad());
            Ok(AblationRow {
                variant: f[0].into(),
                change: f[1].into(),
                env_steps: f[2].parse().map_err(|_| bad())?,
                runs: f[3].parse().map_err(|_| bad())?,
                map: f[4].into(),
                n_agents: f[5].parse().map_err(|_| bad())?,
                episodes: f[6].parse().map_err(|_| bad())?,
                reward: Estimate {
                    mean: num(f[7])?,
                    ci95: if f[8].is_empty() { None } else { Some(num(f[8])?) },
                },
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok(Some(rows))
}

/// What a variant (or the benchmark's own KAN-Mix) scored on the probe.
#[derive(Default)]
struct Tally {
    cells: usize,
    above_greedy: usize,
    below_greedy: usize,
    above_both: usize,
    /// R / R_greedy per group ("all", a size, "N = n", a family).
    ratios: BTreeMap<String, Vec<f64>>,
}

impl Tally {
    fn add(&mut self, map: &str, n_agents: usize, reward: &Estimate, planners: &Planners) {
        self.cells += 1;
        let greedy = &planners.greedy;
        match super::outcome(reward, greedy) {
            "W" => self.above_greedy += 1,
            "L" => self.below_greedy += 1,
            _ => {}
        }
        let beats = |p: &Estimate| super::outcome(reward, p) == "W";
        self.above_both += usize::from(beats(&planners.gbnn) && beats(&planners.darp));
        let ratio = reward.mean / greedy.mean;
        let (family, size) = super::family_and_size(map);
        for group in ["all".to_string(), size.to_string(), format!("N = {n_agents}"), family.to_string()] {
            self.ratios.entry(group).or_default().push(ratio);
        }
    }

    fn mean_of(&self, group: &str) -> Option<f64> {
        self.ratios.get(group).filter(|v| !v.is_empty()).map(|v| v.iter().sum::<f64>() / v.len() as f64)
    }

    /// The same cells with the same rewards: the same runs (`ablation.csv`
    /// keeps four decimals, `summary.csv` every digit).
    fn same_as(&self, other: &Tally) -> bool {
        let close = |a: &[f64], b: &[f64]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-6 * y.abs())
        };
        (self.cells, self.above_greedy, self.below_greedy, self.above_both)
            == (other.cells, other.above_greedy, other.below_greedy, other.above_both)
            && self.ratios.len() == other.ratios.len()
            && self.ratios.iter().zip(&other.ratios).all(|((g, a), (h, b))| g == h && close(a, b))
    }

    fn mean(&self, group: &str) -> String {
        self.mean_of(group).map_or("n/a".into(), |m| format!("{m:.3}"))
    }
}

/// A learner's pooled estimate on a cell and how many seeds it pools.
pub(super) type Seeded = (Estimate, usize);

/// The planners of one probe cell, from `summary.csv`.
pub(super) struct Planners {
    pub greedy: Estimate,
    pub gbnn: Estimate,
    pub darp: Estimate,
}

/// The variant names of the yardstick rows `scripts/universal-ablation.sh`
/// writes when its variants play fewer episodes than the benchmark: the
/// planners and the benchmark's KAN-Mix over the variants' episodes.
const YARDSTICKS: [&str; 4] = ["greedy", "gbnn", "darp", "benchmark"];

/// Which episodes the variants played beside the planners. An evaluation
/// draws its episodes in order from one seed, so a variant that played
/// fewer than the benchmark played the benchmark's first ones.
fn episodes_text(rows: &[&AblationRow], benchmark_episodes: u32, yardsticks: bool) -> String {
    let mut per_run: Vec<usize> = rows.iter().map(|r| r.episodes / r.runs.max(1)).collect();
    per_run.sort_unstable();
    per_run.dedup();
    let bench = benchmark_episodes as usize;
    if per_run == [bench] {
        return "with the benchmark's episodes, so greedy, GBNN and DARP are the rows above".into();
    }
    let played: Vec<String> = per_run.iter().map(ToString::to_string).collect();
    let against = if yardsticks {
        "and greedy, GBNN, DARP and the `benchmark` line over those same episodes (the script's yardstick rows in `ablation.csv`), so that every line is counted with the same power"
    } else {
        "against greedy, GBNN and DARP as the rows above give them, over all of them"
    };
    format!(
        "with the first {} of the benchmark's {bench} episodes per cell and run (an evaluation draws its episodes in order from one seed: the same episodes), {against}",
        played.join(" or ")
    )
}

/// The section: one line per variant, the benchmark's KAN-Mix (trained
/// `benchmark_steps`, `benchmark_episodes` per held-out cell and run) first;
/// `planners` and `benchmark` look a cell up by (map, N).
pub(super) fn section(
    rows: &[AblationRow],
    benchmark_steps: u64,
    benchmark_episodes: u32,
    planners: &dyn Fn(&str, usize) -> Option<Planners>,
    benchmark: &dyn Fn(&str, usize) -> Option<Seeded>,
) -> String {
    // The yardstick rows of a cell, where the table holds them, stand in
    // for `planners` and `benchmark` (the first of a repeated row: the
    // tables of several runs of the script concatenate).
    let (yard, rows): (Vec<&AblationRow>, Vec<&AblationRow>) =
        rows.iter().partition(|r| YARDSTICKS.contains(&r.variant.as_str()));
    let yardstick = |name: &str, map: &str, n: usize| {
        yard.iter().find(|r| r.variant == name && r.map == map && r.n_agents == n).map(|r| (r.reward, r.runs))
    };
    let planners = |map: &str, n: usize| match (
        yardstick("greedy", map, n),
        yardstick("gbnn", map, n),
        yardstick("darp", map, n),
    ) {
        (Some(greedy), Some(gbnn), Some(darp)) => {
            Some(Planners { greedy: greedy.0, gbnn: gbnn.0, darp: darp.0 })
        }
        _ => planners(map, n),
    };
    let benchmark = |map: &str, n: usize| yardstick("benchmark", map, n).or_else(|| benchmark(map, n));
    let mut order: Vec<(&str, &str, u64, usize)> = Vec::new();
    // A variant at two budgets is two lines.
    let mut tallies: BTreeMap<(&str, u64), Tally> = BTreeMap::new();
    let mut probe: Vec<(&str, usize)> = Vec::new();
    for &r in &rows {
        let Some(p) = planners(&r.map, r.n_agents) else { continue };
        if !order.iter().any(|&(v, _, s, _)| v == r.variant && s == r.env_steps) {
            order.push((&r.variant, &r.change, r.env_steps, r.runs));
        }
        if !probe.contains(&(r.map.as_str(), r.n_agents)) {
            probe.push((&r.map, r.n_agents));
        }
        tallies.entry((&r.variant, r.env_steps)).or_default().add(&r.map, r.n_agents, &r.reward, &p);
    }
    if order.is_empty() {
        return String::new();
    }
    let mut bench = Tally::default();
    let mut bench_runs = 0;
    for &(map, n) in &probe {
        if let (Some((k, runs)), Some(p)) = (benchmark(map, n), planners(map, n)) {
            bench.add(map, n, &k, &p);
            bench_runs = runs;
        }
    }
    let mut groups: Vec<String> = Vec::new();
    for (map, n) in &probe {
        let size = super::family_and_size(map).1.to_string();
        if !groups.contains(&size) {
            groups.push(size);
        }
        let team = format!("N = {n}");
        if !groups.contains(&team) {
            groups.push(team);
        }
    }
    groups.sort_by_key(|g| g.starts_with("N = "));
    groups.extend(["maze".to_string(), "warehouse".to_string()]);

    let mut out = String::new();
    let _ = writeln!(out, "## What would close the gaps: an ablation\n");
    let _ = writeln!(
        out,
        "The universal KAN-Mix (`spec`; a line pools the training seeds of its seeds column) retrained with one thing changed at a time (`scripts/universal-ablation.sh`, read from `{ABLATION}`), at the budget of its steps column, each on {} probe cells (every family at the sizes below, N ∈ {{{}}}) {}. Each variant changes one thing of `base`, or of the variant its change column names; `{PREVIOUS}`, where there is one, is the benchmark's KAN-Mix trained on `base`'s recipe at the benchmark's budget, evaluated once more on the probe (no training of the ablation's own). R / greedy: the mean of the cells' reward over greedy's (1 = greedy's). W / L: above / below greedy with the CIs apart. The mixer form is not a variant: QMIX's slots form has one column per agent and cannot train on several team sizes.\n",
        probe.len(),
        {
            let mut ns: Vec<usize> = probe.iter().map(|&(_, n)| n).collect();
            ns.sort_unstable();
            ns.dedup();
            ns.iter().map(ToString::to_string).collect::<Vec<_>>().join(", ")
        },
        episodes_text(&rows, benchmark_episodes, !yard.is_empty())
    );
    let _ = write!(
        out,
        "| variant | change | steps | seeds | W / L vs greedy | W vs GBNN and DARP | R / greedy |"
    );
    for g in &groups {
        let _ = write!(out, " {g} |");
    }
    out.push('\n');
    let _ = write!(out, "| --- | --- | --- | --- | --- | --- | --- |");
    for _ in &groups {
        out.push_str(" --- |");
    }
    out.push('\n');
    let mut line = |name: &str, change: &str, steps: u64, runs: usize, t: &Tally| {
        let _ = write!(
            out,
            "| {name} | {change} | {steps} | {runs} | {} / {} of {} | {} of {} | {} |",
            t.above_greedy,
            t.below_greedy,
            t.cells,
            t.above_both,
            t.cells,
            t.mean("all")
        );
        for g in &groups {
            let _ = write!(out, " {} |", t.mean(g));
        }
        out.push('\n');
    };
    if bench.cells > 0 {
        line("benchmark", "the KAN-Mix above", benchmark_steps, bench_runs, &bench);
    }
    for &(variant, change, steps, runs) in &order {
        line(variant, change, steps, runs, &tallies[&(variant, steps)]);
    }
    out.push('\n');
    let columns: Vec<&str> = std::iter::once("all").chain(groups.iter().map(String::as_str)).collect();
    let label = |g: &str| if g == "all" { "R / greedy".to_string() } else { g.to_string() };
    // A variant whose change column starts with another variant's name
    // changes that one; every other changes `base`.
    let parent = |variant: &str, change: &str| -> &str {
        let first = change.split_whitespace().next().unwrap_or("");
        order.iter().map(|&(v, ..)| v).find(|&v| v == first && v != variant && v != PREVIOUS).unwrap_or(BASE)
    };
    if let Some((&(_, base_steps), base)) = tallies.iter().find(|((v, _), _)| *v == BASE) {
        // Per column, the variant that gains most over `base` at the same
        // budget, among those that change `base` itself.
        let mut best = Vec::new();
        for &g in &columns {
            let Some(b) = base.mean_of(g) else { continue };
            let top = order
                .iter()
                .filter(|&&(v, change, steps, _)| {
                    v != BASE && steps == base_steps && parent(v, change) == BASE
                })
                .filter_map(|&(v, _, steps, _)| Some((v, tallies[&(v, steps)].mean_of(g)?)))
                .max_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((v, m)) = top {
                best.push(format!("{}: {v} ({:+.1} %)", label(g), 100.0 * (m / b - 1.0)));
            }
        }
        if !best.is_empty() {
            let _ = writeln!(
                out,
                "The variant that gains most over `base` (same budget), per column: {}.\n",
                best.join("; ")
            );
        }
    }
    let gains = |t: &Tally, against: &Tally| -> Vec<String> {
        columns
            .iter()
            .filter_map(|&g| {
                Some(format!("{} {:+.1} %", label(g), 100.0 * (t.mean_of(g)? / against.mean_of(g)? - 1.0)))
            })
            .collect()
    };
    // A variant of another variant, against that one at the same budget
    // (at the benchmark's budget, the lines below compare it with the benchmark).
    for &(variant, change, steps, runs) in &order {
        let of = parent(variant, change);
        if of == BASE || steps == benchmark_steps {
            continue;
        }
        let Some(&(_, _, _, of_runs)) = order.iter().find(|&&(v, _, s, _)| v == of && s == steps) else {
            continue;
        };
        let gains = gains(&tallies[&(variant, steps)], &tallies[&(of, steps)]);
        per_column(
            &mut out,
            &format!(
                "`{variant}` ({runs} seed(s)) against `{of}` ({of_runs}), the variant it changes, at {steps} steps"
            ),
            &gains,
        );
    }
    // A variant trained as long as the benchmark, against the benchmark
    // itself, unless it is the benchmark's own runs (every cell the same).
    let full = order.iter().filter(|&&(v, _, steps, _)| v != PREVIOUS && steps == benchmark_steps);
    for &(variant, _, steps, runs) in full {
        let t = &tallies[&(variant, steps)];
        if bench.cells > 0 && t.same_as(&bench) {
            let _ = writeln!(
                out,
                "`{variant}` at the benchmark's budget is the benchmark's KAN-Mix: the same runs, the same {} cells to the digit.\n",
                t.cells
            );
            continue;
        }
        let gains = gains(t, &bench);
        per_column(
            &mut out,
            &format!(
                "`{variant}` at the benchmark's budget ({runs} seed(s)) against the benchmark's KAN-Mix ({bench_runs})"
            ),
            &gains,
        );
    }
    // A variant trained past the benchmark's budget, against itself at that
    // budget: what the longer training alone adds.
    for &(variant, _, steps, runs) in order.iter().filter(|&&(_, _, s, _)| s > benchmark_steps) {
        let Some(&(_, _, _, short_runs)) =
            order.iter().find(|&&(v, _, s, _)| v == variant && s == benchmark_steps)
        else {
            continue;
        };
        let gains = gains(&tallies[&(variant, steps)], &tallies[&(variant, benchmark_steps)]);
        per_column(
            &mut out,
            &format!(
                "`{variant}` at {steps} steps ({runs} seed(s)) against itself at the benchmark's {benchmark_steps} ({short_runs})"
            ),
            &gains,
        );
    }
    // The benchmark against the recipe the ablation started from.
    if let Some(&(_, _, steps, runs)) = order.iter().find(|&&(v, ..)| v == PREVIOUS) {
        let gains = gains(&bench, &tallies[&(PREVIOUS, steps)]);
        per_column(
            &mut out,
            &format!(
                "The benchmark's KAN-Mix ({bench_runs} seed(s)) against `{PREVIOUS}` ({runs} seed(s), {steps} steps)"
            ),
            &gains,
        );
    }
    out
}

/// A sentence of gains per column after `head`, unless there are none.
fn per_column(out: &mut String, head: &str, gains: &[String]) {
    if !gains.is_empty() {
        let _ = writeln!(out, "{head}, per column: {}.\n", gains.join(", "));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(mean: f64) -> Estimate {
        Estimate { mean, ci95: Some(1.0) }
    }

    #[test]
    fn the_ablation_reads_back_and_tallies_against_the_planners() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join(ABLATION);
        assert!(read(&path).unwrap().is_none());
        std::fs::write(
            &path,
            format!(
                "{COLUMNS}\nbase,the recipe,100000,1,maze-24x24-s2020,4,10,90.0,1.0\nbase,the recipe,100000,1,open-96x64-s2056,12,10,130.0,\nwide,window 7,100000,1,maze-24x24-s2020,4,10,120.0,1.0\nwide,window 7,400000,3,maze-24x24-s2020,4,30,200.0,1.0\nwider,wide with more,100000,1,maze-24x24-s2020,4,10,150.0,1.0\n"
            ),
        )
        .unwrap();
        let rows = read(&path).unwrap().unwrap();
        assert_eq!(rows.len(), 5);
        assert_eq!((rows[1].reward.ci95, rows[3].runs), (None, 3));
        let planners = |_: &str, _: usize| Some(Planners { greedy: e(100.0), gbnn: e(95.0), darp: e(80.0) });
        let benchmark = |_: &str, _: usize| Some((e(110.0), 3));
        let text = section(&rows, 400_000, 10, &planners, &benchmark);
        assert!(text.contains("N ∈ {4, 12}) with the benchmark's episodes, so greedy"), "{text}");
        // A benchmark that played more episodes than the variants: they played its first ones.
        let more = section(&rows, 400_000, 30, &planners, &benchmark);
        assert!(more.contains("with the first 10 of the benchmark's 30 episodes per cell and run"), "{more}");
        assert!(more.contains("against greedy, GBNN and DARP as the rows above give them"), "{more}");
        // Yardstick rows over the variants' episodes stand in for the
        // summary's planners and benchmark: greedy at 85 turns base's loss
        // on the first cell into a win, and the benchmark (here 80) a loss.
        let mut yard = rows.clone();
        for (name, mean, runs) in
            [("greedy", 85.0, 1), ("gbnn", 70.0, 1), ("darp", 60.0, 1), ("benchmark", 80.0, 3)]
        {
            let r = AblationRow {
                variant: name.into(),
                change: String::new(),
                runs,
                reward: e(mean),
                ..rows[0].clone()
            };
            yard.push(r.clone());
            // A repeated row (two tables concatenated) counts once.
            yard.push(AblationRow { reward: e(mean + 1000.0), ..r });
        }
        let yarded = section(&yard, 400_000, 30, &planners, &benchmark);
        assert!(yarded.contains("| base | the recipe | 100000 | 1 | 1 / 0 of 2 | 1 of 2 |"), "{yarded}");
        assert!(yarded.contains("| benchmark | the KAN-Mix above | 400000 | 3 | 1 / 1 of 2 |"), "{yarded}");
        assert!(yarded.contains("the `benchmark` line over those same episodes"), "{yarded}");
        assert!(!yarded.contains("| greedy |"), "a yardstick is no variant: {yarded}");
        // base: one loss (90 < 100) and one cell with no interval (=); wide: one win over all three.
        assert!(text.contains("| base | the recipe | 100000 | 1 | 0 / 1 of 2 | 0 of 2 | 1.100 |"), "{text}");
        assert!(text.contains("| wide | window 7 | 100000 | 1 | 1 / 0 of 1 | 1 of 1 | 1.200 |"), "{text}");
        // The same variant at another budget is a line of its own.
        assert!(text.contains("| wide | window 7 | 400000 | 3 | 1 / 0 of 1 | 1 of 1 | 2.000 |"), "{text}");
        assert!(text.contains("| benchmark | the KAN-Mix above | 400000 | 3 | 2 / 0 of 2 |"), "{text}");
        // Gains are counted against base at base's budget (wide at 400K would give +81.8 %),
        // among the variants of base (wider, a variant of wide, would give +36.4 %).
        assert!(text.contains("per column: R / greedy: wide (+9.1 %); 24x24: wide (+33.3 %);"), "{text}");
        // A variant of a variant is measured against it (1.5 against 1.2).
        assert!(text.contains("`wider` (1 seed(s)) against `wide` (1), the variant it changes, at 100000 steps, per column: R / greedy +25.0 %"), "{text}");
        assert!(!text.contains("`wide` (1 seed(s)) against"), "{text}");
        // And the variant at the benchmark's budget against the benchmark (2.0 against 1.1).
        assert!(text.contains("`wide` at the benchmark's budget (3 seed(s)) against the benchmark's KAN-Mix (3), per column: R / greedy +81.8 %"), "{text}");
        // The benchmark's own runs are named so, and `previous` is what the benchmark is measured against.
        let row = |variant: &str, map: &str, n_agents, mean| AblationRow {
            variant: variant.into(),
            change: format!("{variant}'s change"),
            env_steps: 400_000,
            runs: 3,
            map: map.into(),
            n_agents,
            episodes: 30,
            reward: e(mean),
        };
        let mut with_previous = rows.clone();
        with_previous.extend([
            row("same", "maze-24x24-s2020", 4, 110.00001),
            row("same", "open-96x64-s2056", 12, 110.0),
            row(PREVIOUS, "maze-24x24-s2020", 4, 100.0),
        ]);
        let text = section(&with_previous, 400_000, 10, &planners, &benchmark);
        assert!(
            text.contains(
                "`same` at the benchmark's budget is the benchmark's KAN-Mix: the same runs, the same 2 cells"
            ),
            "{text}"
        );
        assert!(!text.contains("`previous` at the benchmark's budget"), "{text}");
        assert!(text.contains("The benchmark's KAN-Mix (3 seed(s)) against `previous` (3 seed(s), 400000 steps), per column: R / greedy +10.0 %"), "{text}");
        // Past the benchmark's budget, against itself at that budget (2.2 against 2.0); below it, not.
        let mut longer = rows.clone();
        longer.push(AblationRow { env_steps: 800_000, runs: 2, reward: e(220.0), ..rows[3].clone() });
        let text = section(&longer, 400_000, 10, &planners, &benchmark);
        assert!(text.contains("`wide` at 800000 steps (2 seed(s)) against itself at the benchmark's 400000 (3), per column: R / greedy +10.0 %"), "{text}");
        assert!(!text.contains("`wide` at 100000 steps"), "{text}");
        std::fs::write(&path, "variant,other\n").unwrap();
        assert!(read(&path).unwrap_err().to_string().contains("header"));
    }
}

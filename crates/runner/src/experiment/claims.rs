//! The paper's claims checked on each cell of `report --tables`, and read
//! the other way, by outcome (the block docs/REPRODUCTION.md quotes).

use std::collections::BTreeMap;
use std::fmt::Write as _;

use anyhow::Result;
use env_grid::RewardKind;

use super::cells::*;
use super::grid::RunKind;
use super::paper::{paper_ablation_row, paper_row};

/// One claim's verdict on one cell: its mark (none where a side has not
/// run or has no value) and the two numbers compared, ours and the paper's.
#[derive(Debug, Clone)]
pub(super) struct Verdict {
    pub(super) mark: Option<&'static str>,
    pub(super) ours: String,
    pub(super) paper: Option<String>,
}

impl Verdict {
    pub(super) fn unmarked(text: &str) -> Verdict {
        Verdict { mark: None, ours: text.into(), paper: None }
    }

    /// The claims table's entry, e.g. `✓ 1542.8 vs 1111.8`.
    pub(super) fn entry(&self) -> String {
        match self.mark {
            Some(mark) => format!("{mark} {}", self.ours),
            None => self.ours.clone(),
        }
    }

    /// The by-outcome list's entry, e.g. `map1 × 3 (1542.8 vs 1111.8; paper 789.3 vs 700.1)`.
    pub(super) fn listed(&self, map: &str, n: usize) -> String {
        match &self.paper {
            Some(paper) => format!("{map} × {n} ({}; paper {paper})", self.ours),
            None => format!("{map} × {n} ({})", self.ours),
        }
    }
}

/// The claims checked on one cell, each as its verdict.
pub(super) struct CellClaims {
    /// KAN-Mix > QMIX on total reward, coverage, catch rate; entropy >
    /// coverage reward on coverage (Table 5).
    pub(super) versus: [Verdict; 4],
    /// GBNN and DARP: full coverage and fewer catches than KAN-Mix.
    pub(super) classic: Vec<(RunKind, Verdict)>,
    /// KAN-Mix and QMIX against GBNN and DARP in total reward, in
    /// [`LEARNER_TARGETS`]' order: our target, not the paper's claim (it
    /// reports no reward for its planners).
    pub(super) learners_vs_planners: [Verdict; 4],
    /// The algorithm with the most total reward, and that reward.
    pub(super) best: Option<(RunKind, f64)>,
    /// The planners whose total reward is above every learner's in the
    /// cell, each with the two numbers.
    pub(super) planners_above_learners: Vec<(RunKind, String)>,
    /// Whether the cell's learners have run (KAN-Mix stands for them; a
    /// planners-only directory has none).
    pub(super) learners_run: bool,
}

/// Every (map, team size) of the paper's grid in table order, with its
/// claims where the profile has the cell.
pub(super) type CheckedGrid = Vec<(&'static str, usize, Option<CellClaims>)>;

pub(super) fn check_claims(cell: &CellOf<'_>) -> CheckedGrid {
    MAPS.iter()
        .flat_map(|map| AGENTS.iter().map(move |&n| (*map, n)))
        .map(|(map, n)| (map, n, cell(map, n).map(|c| cell_claims(c, map, n))))
        .collect()
}

/// The columns of the claims table that compare two rows, in order.
pub(super) const VERSUS_CLAIMS: [&str; 4] = [
    "KAN-Mix > QMIX, total reward",
    "KAN-Mix > QMIX, coverage",
    "KAN-Mix > QMIX, catch rate",
    "entropy > coverage reward, coverage (Table 5)",
];
/// A learner against a planner in total reward: the learned teams should at
/// least match the planners the paper compares them with.
pub(super) const LEARNER_TARGETS: [(RunKind, RunKind); 4] =
    [(KAN_MIX, GBNN), (KAN_MIX, DARP), (QMIX, GBNN), (QMIX, DARP)];
pub(super) const CLASSIC_CLAIM: &str = "classic planners: full coverage, fewer catches than KAN-Mix";
pub(super) const MARKS: [&str; 5] = ["✓", "≈", "=", "✗", "↯"];
pub(super) const LEARNERS: [RunKind; 4] = [IQL, VDN, QMIX, KAN_MIX];
pub(super) const PLANNERS: [RunKind; 3] = [GBNN, DARP, GREEDY];
/// The planners of the paper's claim: full coverage, fewer catches.
pub(super) const FULL_COVERAGE_PLANNERS: [RunKind; 2] = [GBNN, DARP];

pub(super) fn cell_claims(c: &Cell, map: &str, n: usize) -> CellClaims {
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
        learners_vs_planners: LEARNER_TARGETS
            .map(|(learner, planner)| versus(learner, planner, Metric::TotalReward, [None, None])),
        best: most_reward(c),
        planners_above_learners,
        learners_run: c.rows.contains_key(&KAN_MIX),
    }
}

/// The paper's claims, one row per cell.
pub(super) fn claims(md: &mut String, grid: &CheckedGrid) -> Result<()> {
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
pub(super) fn claims_by_outcome(md: &mut String, checked: &[(&str, CheckedGrid)]) -> Result<()> {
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
        for (target_no, (learner, planner)) in LEARNER_TARGETS.iter().enumerate() {
            let verdicts =
                run.iter().map(|(map, n, c)| (*map, *n, &c.learners_vs_planners[target_no])).collect();
            writeln!(
                md,
                "- **{} > {planner}, total reward** (our target, not a claim of the paper): {}.",
                learner.label(),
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

/// Each claim's verdict on the cells of `now` that `before` (an earlier
/// training of the same cells, e.g. the quick grid against `standard`) has
/// too: per claim, the cells whose mark changed, from which to which, and
/// those where it stayed, each with both trainings' numbers. Between
/// markers, for docs/REPRODUCTION.md.
pub(super) fn claims_changed(
    md: &mut String,
    now: &[(&str, CheckedGrid)],
    before: &[(&str, CheckedGrid)],
) -> Result<()> {
    writeln!(md, "\n## The claims, before and after more training\n")?;
    writeln!(
        md,
        "Each claim on the cells both these tables and `--before`'s have (the earlier training): where its mark \
         changed, `before → now` with our two numbers of each, and where it stayed.\n"
    )?;
    writeln!(md, "<!-- claims-changed -->")?;
    for (profile, grid) in now {
        let Some((_, earlier)) = before.iter().find(|(p, _)| p == profile) else { continue };
        let pairs: Vec<(&str, usize, &CellClaims, &CellClaims)> = grid
            .iter()
            .zip(earlier)
            .filter_map(|((map, n, now), (_, _, then))| match (now, then) {
                (Some(now), Some(then)) if now.learners_run && then.learners_run => {
                    Some((*map, *n, now, then))
                }
                _ => None,
            })
            .collect();
        if pairs.is_empty() {
            continue;
        }
        let cells: Vec<String> = pairs.iter().map(|(map, n, _, _)| format!("{map} × {n}")).collect();
        writeln!(md, "\n**Profile `{profile}`**, {} in both: {}.\n", cells.len(), cells.join(", "))?;
        let line =
            |md: &mut String, name: &str, pick: &dyn Fn(&CellClaims) -> Option<&Verdict>| -> Result<()> {
                let (mut changed, mut same) = (Vec::new(), Vec::new());
                for (map, n, now, then) in &pairs {
                    let (Some(v), Some(w)) = (pick(now), pick(then)) else { continue };
                    let (Some(mark), Some(was)) = (v.mark, w.mark) else { continue };
                    if mark == was {
                        same.push(format!("{map} × {n} {mark} ({} → {})", w.ours, v.ours));
                    } else {
                        changed.push(format!("{map} × {n} {was} → {mark} ({} → {})", w.ours, v.ours));
                    }
                }
                let list =
                    |cells: &[String]| if cells.is_empty() { "none".to_string() } else { cells.join(", ") };
                writeln!(
                    md,
                    "- **{name}**: changed on {}: {}; the same on {}: {}.",
                    changed.len(),
                    list(&changed),
                    same.len(),
                    list(&same)
                )?;
                Ok(())
            };
        for (claim_no, name) in VERSUS_CLAIMS.iter().enumerate() {
            line(md, name, &|c| Some(&c.versus[claim_no]))?;
        }
        for planner in FULL_COVERAGE_PLANNERS {
            let name = format!("{planner}: full coverage, fewer catches than KAN-Mix");
            line(md, &name, &|c| c.classic.iter().find(|(p, _)| *p == planner).map(|(_, v)| v))?;
        }
        for (target_no, (learner, planner)) in LEARNER_TARGETS.iter().enumerate() {
            let name = format!("{} > {planner}, total reward (our target)", learner.label());
            line(md, &name, &|c| Some(&c.learners_vs_planners[target_no]))?;
        }
        let best: Vec<String> = pairs
            .iter()
            .map(|(map, n, now, then)| {
                let text = |c: &CellClaims| {
                    c.best.as_ref().map_or_else(|| "n/a".to_string(), |(a, mean)| format!("{a} {mean:.1}"))
                };
                format!("{map} × {n} {} → {}", text(then), text(now))
            })
            .collect();
        writeln!(md, "- **Most total reward of ours**: {}.", best.join(", "))?;
    }
    writeln!(md, "<!-- /claims-changed -->")?;
    Ok(())
}

/// The algorithm of a cell with the highest mean total reward and that
/// reward (KAN-Mix with the coverage reward left out: its reward is another
/// quantity).
pub(super) fn most_reward(c: &Cell) -> Option<(RunKind, f64)> {
    c.rows
        .keys()
        .filter(|&&a| a != KAN_MIX_COVERAGE)
        .filter_map(|&a| c.value(a, Metric::TotalReward).map(|v| (a, v.mean)))
        .max_by(|x, y| x.1.total_cmp(&y.1))
}

/// How many entries of a claims column carry each mark, e.g. `✓ 3 · ≈ 1 · ↯ 2`
/// (entries without a mark, `not run` or `n/a`, are not in `marks`).
pub(super) fn tally(marks: &[&str]) -> String {
    let counts: Vec<String> = MARKS
        .iter()
        .filter_map(|mark| {
            let n = marks.iter().filter(|m| *m == mark).count();
            (n > 0).then(|| format!("{mark} {n}"))
        })
        .collect();
    if counts.is_empty() { "none run".to_string() } else { counts.join(" · ") }
}

/// For GBNN and DARP: full coverage (≥ 0.999) and a lower catch rate than
/// KAN-Mix, each as its verdict (unmarked where KAN-Mix has not run).
pub(super) fn classic_claim(c: &Cell, map: &str, n: usize) -> Vec<(RunKind, Verdict)> {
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

/// Whether `a > b`, with the CIs' overlap stated, beside the paper's two
/// numbers for the same comparison where it gives both.
pub(super) fn claim(a: Option<Value>, b: Option<Value>, paper: [Option<f64>; 2], digits: usize) -> Verdict {
    let (Some(a), Some(b)) = (a, b) else { return Verdict::unmarked("n/a") };
    let disjoint = a.apart(&b);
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

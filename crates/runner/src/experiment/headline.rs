//! The two blocks a reader sees first (docs/REPRODUCTION.md quotes both):
//! the headline table, the total reward of KAN-Mix, QMIX and the three
//! planners on every cell, and the verdict counts of every claim per
//! profile, the long by-outcome lists condensed to one line each.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use anyhow::Result;

use super::cells::*;
use super::claims::{
    CheckedGrid, FULL_COVERAGE_PLANNERS, LEARNER_TARGETS, PLANNERS, VERSUS_CLAIMS, Verdict, tally,
};
use super::grid::RunKind;

/// The headline's columns.
const HEADLINE: [RunKind; 5] = [KAN_MIX, QMIX, GREEDY, GBNN, DARP];

/// Total reward per cell of the headline's algorithms, the highest mean in
/// bold, and whether KAN-Mix's interval is apart from each planner's.
pub(super) fn headline(md: &mut String, cells: &BTreeMap<Key, Cell>) -> Result<()> {
    writeln!(md, "\n## The headline\n")?;
    writeln!(md, "<!-- headline -->")?;
    let heads: Vec<String> = HEADLINE.iter().map(|a| a.label()).collect();
    writeln!(md, "| profile | cell | {} | KAN-Mix above, CIs apart |", heads.join(" | "))?;
    writeln!(md, "| --- | --- |{} --- |", " ---: |".repeat(heads.len()))?;
    for profile in PROFILES {
        for ((p, map, n), cell) in
            cells.iter().filter(|((p, _, _), c)| p.as_str() == profile && c.rows.contains_key(&KAN_MIX))
        {
            let best = HEADLINE
                .iter()
                .filter_map(|&a| cell.value(a, Metric::TotalReward).map(|v| v.mean))
                .fold(f64::NEG_INFINITY, f64::max);
            let entries: Vec<String> = HEADLINE
                .iter()
                .map(|&a| {
                    let text = ours_text(Some(cell), a, Metric::TotalReward);
                    match cell.value(a, Metric::TotalReward) {
                        Some(v) if v.mean == best => format!("**{text}**"),
                        _ => text,
                    }
                })
                .collect();
            let kan = cell.value(KAN_MIX, Metric::TotalReward);
            let above: Vec<String> = PLANNERS
                .iter()
                .filter(|&&planner| {
                    let planner = cell.value(planner, Metric::TotalReward);
                    matches!((&kan, &planner), (Some(k), Some(q)) if k.mean > q.mean && k.apart(q))
                })
                .map(|p| p.label())
                .collect();
            let above = if above.is_empty() { "none".to_string() } else { above.join(", ") };
            writeln!(md, "| {p} | {map} × {n} | {} | {above} |", entries.join(" | "))?;
        }
    }
    writeln!(md, "<!-- /headline -->")?;
    Ok(())
}

/// Every claim's marks counted per profile: ✓ holds with the CIs apart, ≈
/// holds within them, = equal, ✗ fails within them, ↯ fails with them apart.
pub(super) fn claims_verdicts(md: &mut String, checked: &[(&str, CheckedGrid)]) -> Result<()> {
    writeln!(md, "\n## The claims, counted\n")?;
    writeln!(md, "<!-- claims-verdicts -->")?;
    let profiles: Vec<&str> = checked.iter().map(|(p, _)| *p).collect();
    writeln!(
        md,
        "| claim | {} |",
        profiles.iter().map(|p| format!("`{p}`")).collect::<Vec<_>>().join(" | ")
    )?;
    writeln!(md, "| --- |{}", " --- |".repeat(profiles.len()))?;
    let mut rows: Vec<(String, Vec<String>)> = Vec::new();
    let column = |pick: &dyn Fn(&super::claims::CellClaims) -> Vec<&Verdict>| -> Vec<String> {
        checked
            .iter()
            .map(|(_, grid)| {
                let marks: Vec<&str> =
                    learner_cells(grid).flat_map(|c| pick(c).into_iter().filter_map(|v| v.mark)).collect();
                tally(&marks)
            })
            .collect()
    };
    for (k, name) in VERSUS_CLAIMS.iter().enumerate() {
        rows.push((name.to_string(), column(&|c| vec![&c.versus[k]])));
    }
    for planner in FULL_COVERAGE_PLANNERS {
        let entries = column(&|c| c.classic.iter().filter(|(p, _)| *p == planner).map(|(_, v)| v).collect());
        rows.push((format!("{planner}: full coverage, fewer catches than KAN-Mix"), entries));
    }
    for (k, (learner, planner)) in LEARNER_TARGETS.iter().enumerate() {
        let name = format!("{} > {planner}, total reward (ours, not the paper's)", learner.label());
        rows.push((name, column(&|c| vec![&c.learners_vs_planners[k]])));
    }
    for (name, entries) in rows {
        writeln!(md, "| {name} | {} |", entries.join(" | "))?;
    }
    let mut most = Vec::new();
    let mut beaten = Vec::new();
    for (_, grid) in checked {
        let run: Vec<_> = learner_cells(grid).collect();
        let mut counts: BTreeMap<String, usize> = BTreeMap::new();
        for c in &run {
            if let Some((a, _)) = &c.best {
                *counts.entry(a.label()).or_default() += 1;
            }
        }
        most.push(counts.iter().map(|(a, k)| format!("{a} {k}")).collect::<Vec<_>>().join(" · "));
        let above = run.iter().filter(|c| !c.planners_above_learners.is_empty()).count();
        beaten.push(format!("{above} of {}", run.len()));
    }
    writeln!(md, "| most total reward of all (cells) | {} |", most.join(" | "))?;
    writeln!(md, "| a planner above every learner (cells) | {} |", beaten.join(" | "))?;
    writeln!(md, "<!-- /claims-verdicts -->")?;
    Ok(())
}

/// The cells of a grid whose learners have run, the ones claims are counted on.
fn learner_cells(grid: &CheckedGrid) -> impl Iterator<Item = &super::claims::CellClaims> {
    grid.iter().filter_map(|(_, _, c)| c.as_ref().filter(|c| c.learners_run))
}

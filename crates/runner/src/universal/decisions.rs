//! The benchmark's team decisions: `mvpm bench decision`'s records
//! (`decision.jsonl`, timed once everything is evaluated, alone on the
//! machine), the decision target they give and the document's section.
//! A ratio of two times from one run: the evaluations' own decision times
//! share the machine with other jobs, and the specialists' were measured
//! another day.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;

use anyhow::{Context, Result};

use crate::bench::{DecisionRecord, Mode};

/// Where the side-by-side decision times go (`mvpm bench decision --json`).
pub const DECISION: &str = "decision.jsonl";

/// The records, a JSON object per line; none when the file is absent.
pub fn read(path: &Path) -> Result<Vec<DecisionRecord>> {
    let Ok(text) = fs::read_to_string(path) else { return Ok(Vec::new()) };
    text.lines()
        .enumerate()
        .filter(|(_, line)| !line.trim().is_empty())
        .map(|(i, line)| {
            serde_json::from_str(line)
                .with_context(|| format!("{} line {}: not a decision record", path.display(), i + 1))
        })
        .collect()
}

/// The targets table's line: the universal KAN-Mix against the per-map
/// one, both ways it decides; `None` without its records.
pub fn target_row(decisions: &[DecisionRecord]) -> Option<String> {
    let universal = |mode: Mode| {
        decisions.iter().find(|d| !d.per_map() && d.algo == "kan-mix" && d.mode == mode && d.ratio.is_some())
    };
    let exact = universal(Mode::Exact)?;
    let ratio = |d: &DecisionRecord| d.ratio.unwrap_or(f64::NAN);
    let per_map = |d: &DecisionRecord| d.decision_us / ratio(d);
    let split = universal(Mode::Split);
    let split_text = split.map_or(String::new(), |d| {
        format!(
            "; deciding split (`--split-decisions`, as training acts) {:.1} against {:.1} µs ({:.2}×)",
            d.decision_us,
            per_map(d),
            ratio(d)
        )
    });
    let verdict = match split {
        _ if ratio(exact) <= 1.5 => "yes".to_string(),
        Some(d) if ratio(d) <= 1.5 => format!("with `--split-decisions`; by default {:.2}×", ratio(exact)),
        _ => "no".to_string(),
    };
    Some(format!(
        "| team decision ≤ 1.5× the per-map policy's (map2 × 6, `mvpm bench decision`: side by side in one run, {} on {}, one thread; below) | {:.1} µs against {:.1} µs ({:.2}×){split_text} | {verdict} |\n",
        exact.isa,
        exact.cpu,
        exact.decision_us,
        per_map(exact),
        ratio(exact),
    ))
}

/// The document's section listing every record; empty without them.
pub fn section(decisions: &[DecisionRecord]) -> String {
    let mut out = String::new();
    let Some(first) = decisions.first() else { return out };
    let _ = writeln!(out, "## Team decision\n");
    let _ = writeln!(
        out,
        "`mvpm bench decision` ({DECISION}): each policy's median over rounds of its mean team decision (observation and network, every agent) on map2 × {}, the policies taking turns in one process. `exact` is how `mvpm eval` decides by default (every committed evaluation's bits); `split` is how training acts (`--split-decisions`): the columns a team's agents observe alike once per team, the discrete ones looked up; an action tied with another within rounding may differ. A per-map learner is built fresh (the networks' cost does not depend on what they learned).\n",
        first.n_agents
    );
    let _ = writeln!(out, "| policy | mode | observation | µs | ratio |\n| --- | --- | --- | --- | --- |");
    for d in decisions {
        let ratio = match (d.ratio, &d.against) {
            (Some(x), Some(a)) => format!("{x:.2}× {a}"),
            _ => String::new(),
        };
        let policy = if d.per_map() {
            d.policy.clone()
        } else {
            let run =
                Path::new(&d.policy).file_name().map_or(String::new(), |n| n.to_string_lossy().into_owned());
            format!("universal {run}")
        };
        let _ = writeln!(out, "| {policy} | {} | {} | {:.1} | {ratio} |", d.mode, d.obs_len, d.decision_us);
    }
    out.push('\n');
    out
}

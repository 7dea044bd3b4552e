//! `mvpm rollout` traces checked against SPEC §12 by an independent, naive
//! re-implementation of the world (λ by its recursion, footprints by brute
//! force), so the trace is verified rather than compared with itself.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use serde_json::Value;

mod support;

use support::{run as mvpm, stdout_of as rollout, workspace};

/// The naive world: obstacle mask from the map text.
struct NaiveMap {
    height: usize,
    width: usize,
    blocked: Vec<bool>,
}

impl NaiveMap {
    fn read(path: &Path) -> NaiveMap {
        let text = std::fs::read_to_string(path).expect("map readable");
        let rows: Vec<&str> =
            text.lines().map(str::trim_end).filter(|l| !l.is_empty() && !l.starts_with(';')).collect();
        let width = rows[0].len();
        let blocked = rows.iter().flat_map(|r| r.chars().map(|c| c == '#')).collect();
        NaiveMap { height: rows.len(), width, blocked }
    }

    fn free(&self, r: i64, c: i64) -> bool {
        r >= 0
            && c >= 0
            && (r as usize) < self.height
            && (c as usize) < self.width
            && !self.blocked[r as usize * self.width + c as usize]
    }

    fn footprint(&self, r: i64, c: i64) -> Vec<usize> {
        let mut cells = Vec::new();
        for dr in -1..=1 {
            for dc in -1..=1 {
                if self.free(r + dr, c + dc) {
                    cells.push((r + dr) as usize * self.width + (c + dc) as usize);
                }
            }
        }
        cells
    }

    fn available(&self, r: i64, c: i64, action: i64) -> Option<(i64, i64)> {
        let deltas = [(0, 0), (-1, 0), (-1, 1), (0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1)];
        let (dr, dc) = deltas[action as usize];
        let ok = self.free(r + dr, c + dc)
            && (dr == 0 || dc == 0 || (self.free(r + dr, c) && self.free(r, c + dc)));
        ok.then_some((r + dr, c + dc))
    }
}

fn e(lambda: f64) -> f64 {
    if lambda <= 0.0 { 0.0 } else { -lambda * lambda.ln() }
}

fn pairs(v: &Value) -> Vec<(i64, i64)> {
    v.as_array().unwrap().iter().map(|p| (p[0].as_i64().unwrap(), p[1].as_i64().unwrap())).collect()
}

fn triples(v: &Value) -> Vec<(i64, i64, i64)> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_i64().unwrap(), p[1].as_i64().unwrap(), p[2].as_i64().unwrap()))
        .collect()
}

fn close(a: f64, b: f64, what: &str, t: i64) {
    assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "{what} at t = {t}: trace {a}, naive {b}");
}

/// The keys of a JSON object line, in the order they appear.
fn assert_key_order(line: &str, keys: &[&str]) {
    let value: Value = serde_json::from_str(line).unwrap();
    let object = value.as_object().unwrap();
    assert_eq!(object.len(), keys.len(), "fields of {line}");
    let mut at = 0;
    for key in keys {
        let needle = format!("\"{key}\":");
        let found =
            line[at..].find(&needle).unwrap_or_else(|| panic!("{key} missing or out of order in {line}"));
        at += found + needle.len();
    }
}

/// Checks a whole trace of `map_path` with `n_agents` agents and horizon `horizon`.
fn check_trace(trace: &str, map_path: &Path, n_agents: usize, horizon: usize, seed: u64, steps: usize) {
    let map = NaiveMap::read(map_path);
    let lines: Vec<&str> = trace.lines().collect();
    assert_eq!(lines.len(), steps + 2, "reset, {steps} steps, summary");

    assert_key_order(
        lines[0],
        &["event", "height", "width", "n_agents", "horizon", "seed", "reward", "positions"],
    );
    let reset: Value = serde_json::from_str(lines[0]).unwrap();
    assert_eq!(reset["event"], "reset");
    assert_eq!(reset["height"], map.height);
    assert_eq!(reset["width"], map.width);
    assert_eq!(reset["n_agents"], n_agents);
    assert_eq!(reset["horizon"], horizon);
    assert_eq!(reset["seed"], seed);
    assert_eq!(reset["reward"], "entropy");
    let mut positions = pairs(&reset["positions"]);
    assert_eq!(positions.len(), n_agents);
    let distinct: BTreeSet<_> = positions.iter().collect();
    assert_eq!(distinct.len(), n_agents, "start cells are distinct");

    let n_cells = map.height * map.width;
    let free: Vec<bool> = map.blocked.iter().map(|b| !b).collect();
    let n_free = free.iter().filter(|f| **f).count() as f64;
    let mut lambda: Vec<f64> = free.iter().map(|&f| if f { 0.5 } else { 0.0 }).collect();
    let mut covered = vec![false; n_cells];
    let mut last_seen = vec![0usize; n_cells];
    let see = |positions: &[(i64, i64)],
               lambda: &mut Vec<f64>,
               covered: &mut Vec<bool>,
               last: &mut Vec<usize>,
               t| {
        for &(r, c) in positions {
            for cell in map.footprint(r, c) {
                lambda[cell] = 0.0;
                covered[cell] = true;
                last[cell] = t;
            }
        }
    };
    see(&positions, &mut lambda, &mut covered, &mut last_seen, 0);

    let mut live: BTreeMap<i64, (i64, i64, usize)> = BTreeMap::new();
    let (mut total_reward, mut sum_idleness, mut max_idleness) = (0.0, 0.0, 0usize);
    let (mut spawned, mut caught, mut catch_steps) = (0usize, 0usize, 0usize);
    let mut previous_coverage = 0.0;
    let step_keys = [
        "event",
        "t",
        "actions",
        "positions",
        "team_reward",
        "agent_rewards",
        "coverage",
        "lambda_mean",
        "entropy_total",
        "spawned",
        "caught",
        "intruders",
    ];
    for (k, line) in lines[1..=steps].iter().enumerate() {
        let t = k + 1;
        assert_key_order(line, &step_keys);
        let step: Value = serde_json::from_str(line).unwrap();
        assert_eq!(step["event"], "step");
        assert_eq!(step["t"], t);
        let actions: Vec<i64> =
            step["actions"].as_array().unwrap().iter().map(|a| a.as_i64().unwrap()).collect();
        let new_positions = pairs(&step["positions"]);
        for ((&(r, c), &a), &new) in positions.iter().zip(&actions).zip(&new_positions) {
            assert_eq!(map.available(r, c, a), Some(new), "t = {t}: action {a} from ({r}, {c})");
        }
        positions = new_positions;

        // Reward from λ(t−1), split between observers.
        let footprints: Vec<Vec<usize>> = positions.iter().map(|&(r, c)| map.footprint(r, c)).collect();
        let mut observers = vec![0u32; n_cells];
        for cell in footprints.iter().flatten() {
            observers[*cell] += 1;
        }
        let rewards: Vec<f64> = footprints
            .iter()
            .map(|fp| fp.iter().map(|&c| e(lambda[c]) / f64::from(observers[c])).sum())
            .collect();
        let traced: Vec<f64> =
            step["agent_rewards"].as_array().unwrap().iter().map(|r| r.as_f64().unwrap()).collect();
        for (a, b) in traced.iter().zip(&rewards) {
            close(*a, *b, "agent reward", t as i64);
        }
        let team = step["team_reward"].as_f64().unwrap();
        close(traced.iter().sum::<f64>(), team, "Σ agent rewards against the team reward", t as i64);
        let union_gain: f64 = (0..n_cells).filter(|&c| observers[c] > 0).map(|c| e(lambda[c])).sum();
        close(team, union_gain, "team reward", t as i64);
        total_reward += team;

        // λ recursion, coverage, idleness.
        for cell in 0..n_cells {
            if free[cell] {
                lambda[cell] = (lambda[cell] + 1.0 / horizon as f64).min(0.5);
            }
        }
        for cell in 0..n_cells {
            if free[cell] && observers[cell] == 0 {
                let idle = t - last_seen[cell];
                max_idleness = max_idleness.max(idle);
            }
        }
        see(&positions, &mut lambda, &mut covered, &mut last_seen, t);
        let in_view = |r: i64, c: i64| observers[r as usize * map.width + c as usize] > 0;
        let coverage = (0..n_cells).filter(|&c| free[c] && covered[c]).count() as f64 / n_free;
        close(step["coverage"].as_f64().unwrap(), coverage, "coverage", t as i64);
        assert!(coverage >= previous_coverage);
        previous_coverage = coverage;
        let lambda_mean = (0..n_cells).filter(|&c| free[c]).map(|c| lambda[c]).sum::<f64>() / n_free;
        close(step["lambda_mean"].as_f64().unwrap(), lambda_mean, "lambda_mean", t as i64);
        let entropy_total: f64 = (0..n_cells).filter(|&c| free[c]).map(|c| e(lambda[c])).sum();
        close(step["entropy_total"].as_f64().unwrap(), entropy_total, "entropy_total", t as i64);
        sum_idleness +=
            (0..n_cells).filter(|&c| free[c]).map(|c| (t - last_seen[c]) as f64).sum::<f64>() / n_free;

        // Intruders: legal moves, caught exactly when in view, spawned outside it.
        let caught_now: BTreeSet<i64> =
            step["caught"].as_array().unwrap().iter().map(|c| c.as_i64().unwrap()).collect();
        let after: BTreeMap<i64, (i64, i64)> =
            triples(&step["intruders"]).into_iter().map(|(id, r, c)| (id, (r, c))).collect();
        let spawned_now = triples(&step["spawned"]);
        assert!(spawned_now.len() <= 1, "at most one intruder spawns per step");
        for &(id, r, c) in &spawned_now {
            assert!(map.free(r, c) && !in_view(r, c), "t = {t}: spawn in view or on an obstacle");
            assert_eq!(after.get(&id), Some(&(r, c)));
        }
        for id in &caught_now {
            let (_, _, born) =
                live.remove(id).unwrap_or_else(|| panic!("t = {t}: caught unknown intruder {id}"));
            catch_steps += t - born;
            caught += 1;
        }
        for (id, &(r, c, _)) in &live {
            let &(nr, nc) = after.get(id).unwrap_or_else(|| panic!("t = {t}: intruder {id} vanished"));
            assert!((nr - r).abs() <= 1 && (nc - c).abs() <= 1 && map.free(nr, nc));
            assert!(!in_view(nr, nc), "t = {t}: intruder {id} in view but not caught");
        }
        for &(id, r, c) in &spawned_now {
            live.insert(id, (r, c, t));
            spawned += 1;
        }
        for (id, &(r, c)) in &after {
            let entry = live.get_mut(id).expect("every live intruder spawned earlier");
            (entry.0, entry.1) = (r, c);
        }
    }
    for cell in 0..n_cells {
        if free[cell] {
            max_idleness = max_idleness.max(steps - last_seen[cell]);
        }
    }

    let summary_line = lines[steps + 1];
    assert_key_order(
        summary_line,
        &[
            "event",
            "total_reward",
            "coverage_rate",
            "spawned",
            "caught",
            "catch_rate",
            "mean_catch_step",
            "mean_idleness",
            "max_idleness",
        ],
    );
    let summary: Value = serde_json::from_str(summary_line).unwrap();
    assert_eq!(summary["event"], "summary");
    close(summary["total_reward"].as_f64().unwrap(), total_reward, "total_reward", steps as i64);
    close(summary["coverage_rate"].as_f64().unwrap(), previous_coverage, "coverage_rate", steps as i64);
    assert_eq!(summary["spawned"], spawned);
    assert_eq!(summary["caught"], caught);
    if spawned == 0 {
        assert!(summary["catch_rate"].is_null());
    } else {
        close(summary["catch_rate"].as_f64().unwrap(), caught as f64 / spawned as f64, "catch_rate", 0);
    }
    if caught == 0 {
        assert!(summary["mean_catch_step"].is_null());
    } else {
        close(
            summary["mean_catch_step"].as_f64().unwrap(),
            catch_steps as f64 / caught as f64,
            "catch step",
            0,
        );
    }
    close(summary["mean_idleness"].as_f64().unwrap(), sum_idleness / steps as f64, "mean_idleness", 0);
    assert_eq!(summary["max_idleness"], max_idleness);
}

#[test]
fn map2_trace_satisfies_the_spec() {
    let trace = rollout(&["rollout", "--map", "maps/map2.txt", "--agents", "6", "--seed", "3"]);
    check_trace(&trace, &workspace().join("maps/map2.txt"), 6, 1000, 3, 1000);
}

#[test]
fn map3_trace_uses_its_horizon() {
    let trace = rollout(&["rollout", "--map", "maps/map3.txt", "--agents", "9", "--seed", "11"]);
    check_trace(&trace, &workspace().join("maps/map3.txt"), 9, 400, 11, 400);
}

#[test]
fn any_valid_map_file_works() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("corridor.txt");
    // Non-square, one-cell corridors, start cells, comments and trailing spaces.
    std::fs::write(&path, "; a test map\n.S.#......   \n.#.#.####.\n...#......\n##.....#S.\n").unwrap();
    let map = path.to_str().unwrap();
    let trace = rollout(&["rollout", "--map", map, "--agents", "2", "--seed", "5", "--steps", "300"]);
    check_trace(&trace, &path, 2, 1000, 5, 300);
    // Two S cells for two agents: they start there.
    let reset: Value = serde_json::from_str(trace.lines().next().unwrap()).unwrap();
    let starts: BTreeSet<_> = pairs(&reset["positions"]).into_iter().collect();
    assert_eq!(starts, BTreeSet::from([(0, 1), (3, 8)]));
}

#[test]
fn greedy_trace_satisfies_the_spec() {
    let trace =
        rollout(&["rollout", "--map", "maps/map2.txt", "--agents", "6", "--seed", "8", "--policy", "greedy"]);
    check_trace(&trace, &workspace().join("maps/map2.txt"), 6, 1000, 8, 1000);
    let summary: Value = serde_json::from_str(trace.lines().last().unwrap()).unwrap();
    assert_eq!(summary["coverage_rate"], 1.0, "greedy covers map2");
}

/// The trace of greedy's episode on map3 × 3 that an eval file's
/// `per_episode` entry names by its seed.
fn greedy_map3_trace(episode: &Value) -> String {
    let seed = episode["seed"].as_u64().unwrap().to_string();
    rollout(&["rollout", "--map", "maps/map3.txt", "--agents", "3", "--seed", &seed, "--policy", "greedy"])
}

#[test]
fn eval_json_has_every_metric_with_a_ci() {
    let out = rollout(&[
        "eval",
        "--algo",
        "greedy",
        "--map",
        "maps/map3.txt",
        "--agents",
        "3",
        "--episodes",
        "4",
        "--seed",
        "2",
        "--json",
    ]);
    let record: Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(record["algorithm"], "greedy");
    for key in ["total_reward", "coverage_rate", "catch_rate", "catch_step", "mean_idleness", "max_idleness"]
    {
        let field = &record[key];
        assert!(field["mean"].is_number() && field["ci95"].as_f64().unwrap() >= 0.0, "{key}: {field}");
    }
    // The same seeds for every algorithm: the random policy's episodes start alike.
    let random = rollout(&[
        "eval",
        "--algo",
        "random",
        "--map",
        "maps/map3.txt",
        "--agents",
        "3",
        "--episodes",
        "4",
        "--seed",
        "2",
        "--json",
    ]);
    let random: Value = serde_json::from_str(random.trim()).unwrap();
    assert_eq!(random["episodes"], 4);
    assert!(record["coverage_rate"]["mean"].as_f64() > random["coverage_rate"]["mean"].as_f64());
    let seeds = |r: &Value| {
        r["per_episode"].as_array().unwrap().iter().map(|e| e["seed"].as_u64().unwrap()).collect::<Vec<_>>()
    };
    assert_eq!(seeds(&record), seeds(&random));

    // An episode's recorded seed replays it.
    let episode = &record["per_episode"][1];
    let trace = greedy_map3_trace(episode);
    let summary: Value = serde_json::from_str(trace.lines().last().unwrap()).unwrap();
    assert_eq!(summary["coverage_rate"], episode["coverage_rate"]);
    assert_eq!(summary["total_reward"], episode["total_reward"]);
}

#[test]
fn report_pool_pools_the_episodes_of_eval_files_and_refuses_a_mix() {
    let dir = tempfile::tempdir().unwrap();
    let eval = |algo: &str, seed: &str| {
        let args = ["eval", "--algo", algo, "--map", "maps/map3.txt", "--agents", "3", "--episodes", "3"];
        let out = rollout(&[&args[..], &["--seed", seed, "--json"]].concat());
        let path = dir.path().join(format!("{algo}-{seed}.json"));
        std::fs::write(&path, &out).unwrap();
        (path.display().to_string(), serde_json::from_str::<Value>(out.trim()).unwrap())
    };
    let ((a, first), (b, second)) = (eval("greedy", "2"), eval("greedy", "3"));
    let row: Value = serde_json::from_str(rollout(&["report", "--json", "--pool", &a, &b]).trim()).unwrap();
    let rewards: Vec<f64> = [&first, &second]
        .iter()
        .flat_map(|r| {
            r["per_episode"].as_array().unwrap().iter().map(|e| e["total_reward"].as_f64().unwrap())
        })
        .collect();
    let n = rewards.len() as f64;
    let mean = rewards.iter().sum::<f64>() / n;
    let sd = (rewards.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    assert_eq!(
        (row["algorithm"].as_str(), row["runs"].as_u64(), row["episodes"].as_u64()),
        (Some("greedy"), Some(2), Some(6))
    );
    assert!((row["total_reward_mean"].as_f64().unwrap() - mean).abs() < 1e-9 * mean.abs());
    assert!((row["total_reward_ci95"].as_f64().unwrap() - 1.96 * sd / n.sqrt()).abs() < 1e-9 * sd);
    let markdown = rollout(&["report", "--pool", &a, &b]);
    assert!(markdown.lines().any(|l| l.starts_with("| greedy | 6 | ")), "{markdown}");
    // Two algorithms are not one row.
    let (c, _) = eval("random", "2");
    let o = mvpm(&["report", "--pool", &a, &c]);
    let stderr = String::from_utf8(o.stderr).unwrap();
    assert!(!o.status.success() && o.status.code() != Some(101) && stderr.lines().count() == 1, "{stderr}");
    assert!(stderr.contains("random-2.json evaluates random"), "{stderr}");
}

#[test]
fn reward_windows_split_each_episode_and_pool_like_the_totals() {
    let dir = tempfile::tempdir().unwrap();
    // map3's horizon is 400 steps: windows of 150 are 1–150, 151–300 and a short 301–400.
    let eval = |seed: &str, window: &[&str]| {
        let args = ["eval", "--algo", "greedy", "--map", "maps/map3.txt", "--agents", "3", "--episodes", "3"];
        let out = rollout(&[&args[..], &["--seed", seed, "--json"], window].concat());
        let path = dir.path().join(format!("greedy-{seed}-{}.json", window.len()));
        std::fs::write(&path, &out).unwrap();
        (path.display().to_string(), serde_json::from_str::<Value>(out.trim()).unwrap())
    };
    let ((a, first), (b, second)) =
        (eval("2", &["--reward-window", "150"]), eval("3", &["--reward-window", "150"]));
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * y.abs().max(1.0);
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    for record in [&first, &second] {
        assert_eq!(
            (record["reward_windows"]["steps"].as_u64(), record["reward_windows"]["horizon"].as_u64()),
            (Some(150), Some(400))
        );
        let episodes: Vec<Vec<f64>> = record["per_episode"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| {
                let windows: Vec<f64> =
                    e["reward_windows"].as_array().unwrap().iter().map(|w| w.as_f64().unwrap()).collect();
                assert_eq!(windows.len(), 3);
                assert!(close(windows.iter().sum(), e["total_reward"].as_f64().unwrap()), "{e}");
                windows
            })
            .collect();
        let estimates = record["reward_windows"]["windows"].as_array().unwrap();
        for (w, estimate) in estimates.iter().enumerate() {
            let column: Vec<f64> = episodes.iter().map(|e| e[w]).collect();
            assert!(close(estimate["mean"].as_f64().unwrap(), mean(&column)), "window {w}: {estimate}");
        }
        // The first sweep finds fresh cells: the first window earns more than the last, shorter one.
        assert!(estimates[0]["mean"].as_f64() > estimates[2]["mean"].as_f64());
    }
    // Steps 1–150 of the first episode, as its trace gives them.
    let episode = &first["per_episode"][0];
    let trace = greedy_map3_trace(episode);
    let steps: Vec<Value> = trace.lines().map(|l| serde_json::from_str(l).unwrap()).collect();
    let window = |from: u64, to: u64| -> f64 {
        let in_window = |e: &&Value| e["event"] == "step" && (from..=to).contains(&e["t"].as_u64().unwrap());
        steps.iter().filter(in_window).map(|e| e["team_reward"].as_f64().unwrap()).sum()
    };
    assert!(close(episode["reward_windows"][0].as_f64().unwrap(), window(1, 150)));
    assert!(close(episode["reward_windows"][2].as_f64().unwrap(), window(301, 400)));
    // The windows do not change what the evaluation measures.
    let (_, plain) = eval("2", &[]);
    assert!(plain.get("reward_windows").is_none() && plain["per_episode"][0].get("reward_windows").is_none());
    assert_eq!(plain["total_reward"], first["total_reward"]);

    // Pooled: over the six episodes, and the windows' means add up to the total's.
    let row: Value = serde_json::from_str(rollout(&["report", "--json", "--pool", &a, &b]).trim()).unwrap();
    let pooled: Vec<f64> = row["reward_windows"]["windows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["mean"].as_f64().unwrap())
        .collect();
    assert_eq!(pooled.len(), 3);
    assert!(close(pooled.iter().sum(), row["total_reward_mean"].as_f64().unwrap()), "{row}");
    let first_windows = |r: &Value| -> Vec<f64> {
        r["per_episode"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| e["reward_windows"][0].as_f64().unwrap())
            .collect()
    };
    assert!(close(pooled[0], mean(&[first_windows(&first), first_windows(&second)].concat())));
    let markdown = rollout(&["report", "--pool", &a, &b]);
    assert!(markdown.contains("| algorithm | steps 1–150 | steps 151–300 | steps 301–400 |"), "{markdown}");
    // With and without windows, or windows of other lengths, are not one row.
    let (c, _) = eval("4", &["--reward-window", "100"]);
    let plain_path = dir.path().join("greedy-2-0.json").display().to_string();
    for other in [c, plain_path] {
        let o = mvpm(&["report", "--pool", &a, &other]);
        let stderr = String::from_utf8(o.stderr).unwrap();
        assert!(
            !o.status.success() && o.status.code() != Some(101) && stderr.lines().count() == 1,
            "{stderr}"
        );
        assert!(stderr.contains("reward windows of 150 of 400 steps"), "{stderr}");
    }
}

#[test]
fn same_arguments_same_bytes() {
    let args = ["rollout", "--map", "maps/map2.txt", "--agents", "6", "--seed", "42", "--steps", "200"];
    assert_eq!(rollout(&args), rollout(&args));
    let other = ["rollout", "--map", "maps/map2.txt", "--agents", "6", "--seed", "43", "--steps", "200"];
    assert_ne!(rollout(&args), rollout(&other));
}

#[test]
fn flags_change_reward_and_intruders() {
    let trace = rollout(&[
        "rollout",
        "--map",
        "maps/map1.txt",
        "--agents",
        "3",
        "--seed",
        "1",
        "--steps",
        "50",
        "--reward",
        "coverage",
        "--intruders",
        "static",
    ]);
    let reset: Value = serde_json::from_str(trace.lines().next().unwrap()).unwrap();
    assert_eq!(reset["reward"], "coverage");
    // With the coverage reward a step's team reward counts newly covered cells.
    for line in trace.lines().skip(1).take(50) {
        let step: Value = serde_json::from_str(line).unwrap();
        let r = step["team_reward"].as_f64().unwrap();
        assert_eq!(r, r.round(), "coverage rewards are whole cells");
    }
}

#[test]
fn bench_env_prints_one_json_line() {
    let out = rollout(&["bench", "env", "--map", "maps/map2.txt", "--agents", "6", "--steps", "2000"]);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 1);
    let record: Value = serde_json::from_str(lines[0]).unwrap();
    assert!(record["env_steps_per_s"].as_f64().unwrap() > 0.0);
    assert_eq!(record["obs_len"], 369);
    assert_eq!(record["n_agents"], 6);
}

/// SPEC §13's trace fields under the paper-fit profile: the intruder of
/// reset in the reset line, `missed` lists, iid cells re-drawn each step,
/// `lambda_mean` following λ's own horizon L.
#[test]
fn paper_fit_traces_report_reset_spawns_and_misses() {
    let map = workspace().join("maps/map2.txt");
    let naive = NaiveMap::read(&map);
    let (mut saw_missed, mut saw_live) = (false, false);
    for seed in 0..40 {
        let seed = seed.to_string();
        let trace = rollout(&[
            "rollout",
            "--map",
            "maps/map2.txt",
            "--agents",
            "6",
            "--seed",
            &seed,
            "--steps",
            "120",
            "--config",
            "configs/paper-fit.toml",
        ]);
        let mut lines = trace.lines();
        let reset_line = lines.next().unwrap();
        assert_key_order(
            reset_line,
            &[
                "event",
                "height",
                "width",
                "n_agents",
                "horizon",
                "seed",
                "reward",
                "positions",
                "spawned",
                "caught",
                "missed",
                "intruders",
            ],
        );
        let reset: Value = serde_json::from_str(reset_line).unwrap();
        let spawned = triples(&reset["spawned"]);
        assert_eq!(spawned.len(), 1, "one intruder at reset");
        let missed = reset["missed"].as_array().unwrap().len();
        let live = triples(&reset["intruders"]).len();
        assert_eq!(missed + live, 1, "missed at its spawn, or live");
        saw_missed |= missed == 1;
        let mut alive = live == 1;
        let mut last_cell = triples(&reset["intruders"]).first().map(|t| (t.1, t.2));
        let mut redrawn = false;
        for line in lines.by_ref().take(120) {
            assert_key_order(
                line,
                &[
                    "event",
                    "t",
                    "actions",
                    "positions",
                    "team_reward",
                    "agent_rewards",
                    "coverage",
                    "lambda_mean",
                    "entropy_total",
                    "spawned",
                    "caught",
                    "missed",
                    "intruders",
                ],
            );
            let step: Value = serde_json::from_str(line).unwrap();
            assert!(step["spawned"].as_array().unwrap().is_empty(), "no spawns after reset");
            assert!(step["missed"].as_array().unwrap().is_empty());
            let now = triples(&step["intruders"]);
            if let Some(&(_, r, c)) = now.first() {
                assert!(r >= 0 && c >= 0 && (r as usize) < naive.height && (c as usize) < naive.width);
                redrawn |= last_cell.is_some_and(|cell| cell != (r, c));
                last_cell = Some((r, c));
                saw_live = true;
            } else if alive {
                assert_eq!(step["caught"].as_array().unwrap().len(), 1, "gone only when caught");
                alive = false;
            }
        }
        if live == 1 && alive {
            assert!(redrawn, "an iid intruder moves");
        }
        let summary: Value = serde_json::from_str(lines.next().unwrap()).unwrap();
        assert_eq!(summary["spawned"], 1);
    }
    assert!(saw_missed && saw_live);
    // λ grows by 1/10,000: after 120 steps the mean λ of a map2 episode is far below the spec's.
    let lambda_at = |extra: &[&str]| {
        let mut args =
            vec!["rollout", "--map", "maps/map2.txt", "--agents", "6", "--seed", "1", "--steps", "120"];
        args.extend_from_slice(extra);
        let trace = rollout(&args);
        let step: Value = serde_json::from_str(trace.lines().nth(120).unwrap()).unwrap();
        step["lambda_mean"].as_f64().unwrap()
    };
    let (fit, spec) = (lambda_at(&["--config", "configs/paper-fit.toml"]), lambda_at(&[]));
    assert!(fit < spec && fit > 0.0, "paper-fit λ̄ {fit}, spec λ̄ {spec}");
}

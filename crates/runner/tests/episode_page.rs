//! Episodes to watch: `mvpm render --html` checked in a real browser, and
//! `--gif` checked as a GIF.
//!
//! The page is opened in headless Chromium at `#step=K&probe=...`; it seeks
//! with its own scrubber and reports the pixels it drew. Those are checked
//! against what happened at step K, found without the page: the agents'
//! cells from `mvpm rollout`'s trace of the same episode, λ of the probed
//! cells from the environment stepped through the library, and the running
//! reward from the trace. Without Chromium the browser test says so and
//! passes, unless `MVPM_REQUIRE_BROWSER` is set (as `.ci/run` does where it
//! could install Chromium).

mod support;

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::process::Command;

use env_grid::Action;
use mvpm_policy::{Algorithm, ClassicAlgorithm};
use serde_json::Value;
use support::*;

const MAP: &str = "map3";
const AGENTS: usize = 3;
const SEED: u64 = 11;
const STEP: usize = 137;

fn chromium() -> Option<PathBuf> {
    if let Some(path) = std::env::var_os("MVPM_CHROMIUM") {
        return Some(PathBuf::from(path));
    }
    let path = std::env::var_os("PATH")?;
    for dir in std::env::split_paths(&path) {
        for name in ["chromium", "chromium-browser", "google-chrome"] {
            if dir.join(name).is_file() {
                return Some(dir.join(name));
            }
        }
    }
    None
}

/// The page's report of step `step` with `probe` cells, through `--dump-dom`.
fn probe_page(browser: &Path, page: &Path, step: usize, probe: &[usize], profile: &Path) -> Value {
    let cells: Vec<String> = probe.iter().map(usize::to_string).collect();
    let url = format!("file://{}#step={step}&probe={}", page.display(), cells.join(","));
    let out = Command::new(browser)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=10000", "--dump-dom"])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(&url)
        .output()
        .expect("Chromium runs");
    let dom = String::from_utf8_lossy(&out.stdout);
    let start = dom.find("<pre id=\"probe\">").unwrap_or_else(|| {
        panic!("no probe in the page: {}\n{}", dom.chars().take(400).collect::<String>(), stderr(&out))
    }) + "<pre id=\"probe\">".len();
    let end = start + dom[start..].find("</pre>").expect("the probe closes");
    let text = dom[start..end].replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&");
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("the probe is JSON ({e}): {text}"))
}

/// Per step of `mvpm rollout`'s trace (0 = reset): the agents' cells, the
/// live intruders' cells and the running team reward.
struct Trace {
    agents: Vec<Vec<usize>>,
    intruders: Vec<Vec<usize>>,
    total: Vec<f64>,
}

fn trace(policy: &str, width: usize) -> Trace {
    let seed = SEED.to_string();
    let text = stdout_of(&["rollout", "--map", MAP, "--agents", "3", "--seed", &seed, "--policy", policy]);
    let mut trace = Trace { agents: Vec::new(), intruders: Vec::new(), total: Vec::new() };
    let cells = |v: &Value, at: usize| -> Vec<usize> {
        v.as_array().map_or_else(Vec::new, |list| {
            list.iter()
                .map(|p| p[at].as_u64().unwrap() as usize * width + p[at + 1].as_u64().unwrap() as usize)
                .collect()
        })
    };
    for line in text.lines() {
        let record: Value = serde_json::from_str(line).expect("JSON lines");
        match record["event"].as_str() {
            Some("reset") => {
                trace.agents.push(cells(&record["positions"], 0));
                trace.intruders.push(Vec::new());
                trace.total.push(0.0);
            }
            Some("step") => {
                trace.agents.push(cells(&record["positions"], 0));
                trace.intruders.push(cells(&record["intruders"], 1));
                let before = trace.total.last().copied().unwrap_or(0.0);
                trace.total.push(before + record["team_reward"].as_f64().unwrap());
            }
            _ => {}
        }
    }
    trace
}

/// λ of every cell after `step` steps of `algorithm`, from the environment.
fn lambda_after(algorithm: ClassicAlgorithm, step: usize) -> (Vec<f64>, f64, usize) {
    let args = runner::EnvArgs::for_map(PathBuf::from(MAP), AGENTS);
    let built = runner::build_policy(&args, Algorithm::Classic(algorithm), None).expect("a classic planner");
    let (mut env, mut policy) = (built.env, built.policy);
    env.reset(SEED);
    policy.reset(&env, SEED);
    let mut actions = vec![Action::Stay; AGENTS];
    for _ in 0..step {
        policy.act(&env, &mut actions).expect("the planner acts");
        env.step(&actions).expect("a legal step");
    }
    let width = env.world().grid().width();
    (env.lambda_map().iter().copied().collect(), env.world().config().lambda_max, width)
}

fn rgb(v: &Value) -> [u8; 3] {
    let list = v.as_array().expect("an RGB triple");
    [0, 1, 2].map(|k| list[k].as_u64().unwrap() as u8)
}

#[test]
fn the_page_draws_what_happened_at_the_step_it_is_scrubbed_to() {
    let Some(browser) = chromium() else {
        assert!(
            std::env::var_os("MVPM_REQUIRE_BROWSER").is_none(),
            "MVPM_REQUIRE_BROWSER is set but no Chromium was found (PATH or MVPM_CHROMIUM)"
        );
        eprintln!("skipped: no Chromium on PATH (set MVPM_CHROMIUM to its binary to run this test)");
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let page = dir.path().join("episode.html");
    let seed = SEED.to_string();
    let page_arg = page.to_str().unwrap();
    let args =
        ["render", "--algo", "greedy", "--compare", "gbnn", "--map", MAP, "--agents", "3", "--seed", &seed];
    stdout_of(&[&args[..], &["--html", page_arg]].concat());

    let heat = runner::heat_table();
    for (panel_index, (name, algorithm)) in
        [("greedy", ClassicAlgorithm::Greedy), ("gbnn", ClassicAlgorithm::Gbnn)].into_iter().enumerate()
    {
        let (lambda, lambda_max, width) = lambda_after(algorithm, STEP);
        let trace = trace(name, width);
        // Probe cells the agents, their trails, their footprints, the
        // intruders and the catch rings leave alone: free cells at least
        // two cells from anything drawn over the map in the last 24 steps.
        let mut covered = BTreeSet::new();
        for s in STEP.saturating_sub(24)..=STEP {
            for &cell in trace.agents[s].iter().chain(&trace.intruders[s]) {
                covered.insert(cell);
            }
        }
        let near = |cell: usize| {
            covered
                .iter()
                .any(|&c| (c / width).abs_diff(cell / width) <= 2 && (c % width).abs_diff(cell % width) <= 2)
        };
        let probe: Vec<usize> =
            (0..lambda.len()).filter(|&c| lambda[c] > 0.0 && !near(c)).step_by(97).take(10).collect();
        let distinct: BTreeSet<u64> = probe.iter().map(|&c| lambda[c].to_bits()).collect();
        assert!(probe.len() >= 6 && distinct.len() >= 3, "probe cells {probe:?} show too little of λ");

        let report = probe_page(&browser, &page, STEP, &probe, &dir.path().join("profile"));
        assert_eq!(report["step"], STEP as u64, "{report}");
        assert_eq!(report["label"], format!("step {STEP} / 400"));
        let panel = &report["panels"][panel_index];
        assert_eq!(panel["label"], name);
        let drawn_agents: Vec<usize> = panel["agents"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a["cell"].as_u64().unwrap() as usize)
            .collect();
        assert_eq!(drawn_agents, trace.agents[STEP], "{name}: agents at step {STEP}");
        for (i, agent) in panel["agents"].as_array().unwrap().iter().enumerate() {
            // Where agents share a cell, the last one drawn shows.
            let cell = trace.agents[STEP][i];
            let top = trace.agents[STEP].iter().rposition(|&c| c == cell).unwrap();
            assert_eq!(rgb(&agent["rgb"]), runner::agent_colour(top), "{name}: agent {i} on cell {cell}");
        }
        for probed in panel["cells"].as_array().unwrap() {
            let cell = probed["cell"].as_u64().unwrap() as usize;
            let level = (255.0 * (lambda[cell] / lambda_max).clamp(0.0, 1.0)).round() as usize;
            assert_eq!(rgb(&probed["rgb"]), heat[level], "{name}: cell {cell}, λ = {}", lambda[cell]);
        }
        let reward = format!("reward {:.1} ", trace.total[STEP]);
        assert!(
            panel["stats"].as_str().unwrap().starts_with(&reward),
            "{name}: {} vs {reward}",
            panel["stats"]
        );
    }
}

#[test]
fn the_gif_animates_every_frame_and_a_refused_render_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let gif = dir.path().join("episode.gif");
    let args = ["render", "--algo", "greedy", "--map", MAP, "--agents", "3", "--seed", "2", "--every", "40"];
    stdout_of(&[&args[..], &["--gif", gif.to_str().unwrap()]].concat());
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options.read_info(std::fs::File::open(&gif).unwrap()).expect("a GIF");
    let (width, height) = (decoder.width(), decoder.height());
    let mut frames = Vec::new();
    while let Some(frame) = decoder.read_next_frame().expect("a frame") {
        frames.push((frame.left, frame.top, frame.width, frame.height, frame.transparent, frame.delay));
    }
    // 400 steps, a frame every 40: steps 0, 40, ..., 400; the last held.
    assert_eq!(frames.len(), 11, "{frames:?}");
    assert_eq!(frames[0], (0, 0, width, height, None, 8), "the first frame is whole");
    for &(left, top, w, h, transparent, _) in &frames[1..] {
        assert!(transparent.is_some() && left + w <= width && top + h <= height, "{frames:?}");
    }
    assert!(frames[10].5 > frames[9].5, "the last frame is held");

    let none = fails_alone(&["render", "--algo", "greedy", "--map", MAP, "--agents", "3"]);
    assert!(none.contains("--out DIR, --gif FILE or --html FILE"), "{none}");
    let zero = fails_alone(&[&args[..9], &["--every", "0", "--gif", gif.to_str().unwrap()]].concat());
    assert!(zero.contains("--every"), "{zero}");
    let learned = fails_alone(&[&args[..9], &["--compare", "qmix", "--html", "x.html"]].concat());
    assert!(learned.contains("--compare-checkpoint DIR"), "{learned}");
}

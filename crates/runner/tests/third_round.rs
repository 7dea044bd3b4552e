//! Nothing lost, nothing mixed: the third hostile round. Each case is one
//! a user hit, checked end to end on the `mvpm` binary: a refused extension
//! that must leave a finished run as it was, experiments and evaluation
//! files bound to the map and settings they were made with, partial results
//! marked as partial, a CI never shown from one sample, empty observations,
//! unbounded inputs, settings that would do nothing, and messages that
//! named the wrong thing.

mod support;

use std::collections::BTreeMap;
use std::fs;
use std::path::Path;

use support::*;

fn s(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Every file under `dir` but the lock, with its bytes.
fn snapshot(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, dir: &Path, into: &mut BTreeMap<String, Vec<u8>>) {
        for entry in fs::read_dir(dir).unwrap().flatten() {
            let path = entry.path();
            let name = path.strip_prefix(root).unwrap().to_string_lossy().into_owned();
            if path.is_dir() {
                walk(root, &path, into);
            } else if name != ".lock" {
                into.insert(name, fs::read(&path).unwrap());
            }
        }
    }
    let mut files = BTreeMap::new();
    walk(dir, dir, &mut files);
    files
}

#[test]
fn a_refused_extension_leaves_the_finished_run_as_it_was() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env, out) = trained_tiny(dir.path(), 200, &["--drop-final-replay"]);
    let before = snapshot(&out);
    // Its replay buffer is gone: extending is refused, and nothing is touched.
    let line = fails(&refs(&train_args(&map, &env, &out, 400, &["--resume"])));
    assert!(line.contains("no replay buffer") && line.contains("left finished as it was"), "{line}");
    assert_eq!(snapshot(&out), before, "the refusal wrote nothing");
    // The run is still finished with its budget, and still resumes as done.
    let text = succeeds(&refs(&train_args(&map, &env, &out, 200, &["--resume"])));
    assert!(text.contains("already done"), "{text}");
    assert_eq!(snapshot(&out), before);
}

#[test]
fn a_damaged_newest_checkpoint_is_refused_before_anything_is_written() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env, out) = trained_tiny(dir.path(), 200, &["--drop-final-replay"]);
    let model = checkpoint_dirs(&out).pop().unwrap().join("model.safetensors");
    let mut bytes = fs::read(&model).unwrap();
    let last = bytes.len() - 1;
    bytes[last] ^= 0x55;
    fs::write(&model, bytes).unwrap();
    let before = snapshot(&out);
    for budget in [200, 400] {
        let line = fails(&refs(&train_args(&map, &env, &out, budget, &["--resume"])));
        assert!(line.contains("fails its checksum") && line.contains("left finished as it was"), "{line}");
        assert_eq!(snapshot(&out), before, "budget {budget}: the refusal wrote nothing");
    }
}

#[test]
fn an_empty_observation_is_refused_naming_its_keys() {
    let dir = tempfile::tempdir().unwrap();
    let (map, _) = tiny(dir.path());
    let parts = ["window", "global_map", "own_position", "other_positions", "last_action", "agent_id"];
    let config = |on: &[&str]| {
        let table: String = parts.iter().map(|p| format!("{p} = {}\n", on.contains(p))).collect();
        let path = dir.path().join(format!("obs-{}.toml", on.len()));
        fs::write(&path, format!("[env]\nhorizon = 50\n[env.observation]\n{table}")).unwrap();
        path.to_str().unwrap().to_string()
    };
    let none = config(&[]);
    let out = dir.path().join("run");
    for algo in ["vdn", "kan-mix"] {
        let line = fails(&[
            "train",
            "--algo",
            algo,
            "--map",
            &map,
            "--agents",
            "2",
            "--config",
            &none,
            "--out",
            s(&out),
        ]);
        assert!(
            line.contains("observation is empty") && line.contains("observation.agent_id"),
            "{algo}: {line}"
        );
        assert!(!line.contains("--agents"), "{algo}: blames the observation, not the team: {line}");
    }
    assert!(!out.exists() || fs::read_dir(&out).unwrap().next().is_none(), "nothing written");
    let line = fails(&[
        "bench",
        "update",
        "--map",
        &map,
        "--agents",
        "2",
        "--config",
        &none,
        "--updates",
        "1",
        "--rounds",
        "1",
    ]);
    assert!(line.contains("observation is empty"), "{line}");
    // Only the teammates' positions, and a team of one: empty too.
    let teammates = config(&["other_positions"]);
    let line = fails(&[
        "train",
        "--algo",
        "qmix",
        "--map",
        &map,
        "--agents",
        "1",
        "--config",
        &teammates,
        "--out",
        s(&out),
    ]);
    assert!(line.contains("observation.other_positions") && line.contains("1 agent"), "{line}");
}

#[test]
fn one_episode_shows_no_ci() {
    let line = succeeds(&["eval", "--algo", "greedy", "--map", "map3", "--agents", "3", "--episodes", "1"]);
    assert!(line.is_empty(), "{line}");
    let out = run(&["eval", "--algo", "greedy", "--map", "map3", "--agents", "3", "--episodes", "1"]);
    let table = String::from_utf8(out.stdout).unwrap();
    assert!(table.contains("± n/a") && !table.contains("± 0.0000"), "{table}");
    let out =
        run(&["eval", "--algo", "greedy", "--map", "map3", "--agents", "3", "--episodes", "1", "--json"]);
    let record: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(record["total_reward"]["ci95"].is_null(), "{record}");
    assert!(record["total_reward"]["mean"].is_number(), "{record}");
}

/// `mvpm eval --json` of greedy on `map` into `path`, with `extra` flags.
fn eval_into(path: &Path, map: &str, agents: &str, extra: &[&str]) {
    let mut args =
        vec!["eval", "--algo", "greedy", "--map", map, "--agents", agents, "--episodes", "2", "--json"];
    args.extend(extra);
    let out = run(&args);
    assert!(out.status.success(), "{}", stderr(&out));
    fs::write(path, out.stdout).unwrap();
}

#[test]
fn pooled_evaluations_must_be_comparable_and_distinct() {
    let dir = tempfile::tempdir().unwrap();
    let file = |name: &str| dir.path().join(name);
    eval_into(&file("a.json"), "map3", "3", &[]);
    eval_into(&file("b.json"), "map3", "3", &["--seed", "7"]);
    eval_into(&file("agents.json"), "map3", "4", &[]);
    eval_into(&file("coverage.json"), "map3", "3", &["--reward", "coverage"]);
    let fit = file("fit.toml");
    fs::write(&fit, "[env]\nhorizon = 300\n").unwrap();
    eval_into(&file("horizon.json"), "map3", "3", &["--config", s(&fit)]);
    let pool = |names: &[&str]| {
        let mut args = vec!["report".to_string(), "--pool".into()];
        args.extend(names.iter().map(|n| s(&file(n)).to_string()));
        args
    };
    let text = succeeds(&refs(&pool(&["a.json", "b.json"])));
    assert!(!text.contains("does not pool"), "{text}");
    let line = fails(&refs(&pool(&["a.json", "agents.json"])));
    assert!(line.contains("4 agents, not 3"), "{line}");
    let line = fails(&refs(&pool(&["a.json", "coverage.json"])));
    assert!(line.contains("another environment") && line.contains("reward"), "{line}");
    let line = fails(&refs(&pool(&["a.json", "horizon.json"])));
    assert!(line.contains("horizon is 300 there, 400 here"), "{line}");
    // The same file twice, however spelled, and a copy of it, are refused.
    let twice = vec![
        "report".into(),
        "--pool".into(),
        s(&file("a.json")).to_string(),
        format!("{}/./a.json", s(dir.path())),
    ];
    assert!(fails(&refs(&twice)).contains("the same evaluation"));
    fs::copy(file("a.json"), file("copy.json")).unwrap();
    assert!(fails(&refs(&pool(&["a.json", "copy.json"]))).contains("the same evaluation"));
}

#[test]
fn an_experiment_is_bound_to_its_maps_contents() {
    let dir = tempfile::tempdir().unwrap();
    let work = dir.path();
    fs::create_dir(work.join("maps")).unwrap();
    let paper = fs::read_to_string(workspace().join("maps/map3.txt")).unwrap();
    // The first cell of the first row of cells becomes an obstacle.
    let edit = |text: &str| {
        let at = text.lines().take_while(|l| l.starts_with(';')).map(|l| l.len() + 1).sum::<usize>();
        let mut text = text.to_string();
        let cell = text[at..].find('.').unwrap() + at;
        text.replace_range(cell..cell + 1, "#");
        text
    };
    let edited = edit(&paper);
    fs::write(work.join("maps/map3.txt"), &edited).unwrap();
    let in_work = |args: &[&str]| mvpm().args(args).current_dir(work).output().unwrap();
    let experiment = |map: &str, out: &str| {
        in_work(&["experiment", map, "--agents", "3", "--preset", "smoke", "--algos", "random", "--out", out])
    };
    // A paper map's name is the paper's map; the edited file beside it is said, not used.
    let named = experiment("map3", "named");
    assert!(named.status.success(), "{}", stderr(&named));
    assert!(stderr(&named).contains("differs from the paper's map3"), "{}", stderr(&named));
    assert_eq!(fs::read_to_string(work.join("named/map.txt")).unwrap(), paper);
    let summary = fs::read_to_string(work.join("named/summary.md")).unwrap();
    assert!(summary.starts_with("# map3 with 3 agents"), "{summary}");
    // The file, named as a path, is another map: no paper numbers, no paper tables.
    let own = experiment("./maps/map3.txt", "own");
    assert!(own.status.success(), "{}", stderr(&own));
    let summary = fs::read_to_string(work.join("own/summary.md")).unwrap();
    assert!(summary.starts_with("# map3 (not the paper's map3"), "{summary}");
    let json: serde_json::Value =
        serde_json::from_slice(&fs::read(work.join("own/summary.json")).unwrap()).unwrap();
    assert!(json[0]["paper_total_reward"].is_null(), "{json}");
    let tables = in_work(&["report", "--tables", "own"]);
    assert!(
        !tables.status.success() && stderr(&tables).contains("not one of the paper's maps"),
        "{}",
        stderr(&tables)
    );
    // The file changed between two invocations: refused, naming the row.
    fs::write(work.join("maps/map3.txt"), edit(&edited)).unwrap();
    let again = experiment("./maps/map3.txt", "own");
    assert!(!again.status.success(), "{}", stderr(&again));
    assert!(
        stderr(&again).contains("row 1 is") && stderr(&again).contains("was made with"),
        "{}",
        stderr(&again)
    );
}

#[test]
fn an_experiment_evaluates_again_what_was_made_elsewhere_and_marks_what_is_partial() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let o = s(&out);
    let mut args = smoke("random,greedy,vdn", o);
    args.extend(["--seeds".into(), "2".into()]);
    succeeds(&refs(&args));
    // An evaluation of another team size dropped in: evaluated again.
    eval_into(&out.join("eval/greedy.json"), "map2", "4", &["--seed", "20250101"]);
    let text = succeeds(&refs(&args));
    assert!(
        text.contains("eval/greedy.json")
            && text.contains("4 agents, not 3")
            && text.contains("evaluating again"),
        "{text}"
    );
    let greedy: serde_json::Value =
        serde_json::from_slice(&fs::read(out.join("eval/greedy.json")).unwrap()).unwrap();
    assert_eq!(greedy["n_agents"], 3);
    // A learner without DONE, and one whose training directory is gone, are missing, not finished.
    fs::remove_file(out.join("train/vdn-s1/DONE")).unwrap();
    let report = run(&["report", o, "--json"]);
    assert!(report.status.success(), "{}", stderr(&report));
    let json: serde_json::Value = serde_json::from_slice(&report.stdout).unwrap();
    assert_eq!(json["missing"], serde_json::json!(["vdn-s1"]), "{json}");
    // The pictures a collected cell keeps are named by the binary.
    let pictures = json["summary_pictures"].as_array().unwrap();
    assert!(pictures.iter().any(|p| p == "training_return.png"), "{json}");
    assert!(pictures.iter().all(|p| out.join(p.as_str().unwrap()).is_file()), "{json}");
    fs::remove_dir_all(out.join("train/vdn-s1")).unwrap();
    let report = run(&["report", o, "--json"]);
    assert!(report.status.success(), "{}", stderr(&report));
    let json: serde_json::Value = serde_json::from_slice(&report.stdout).unwrap();
    assert_eq!(json["missing"], serde_json::json!(["vdn-s1"]), "{json}");
    // The paper's tables say the cell has 1 of its 2 seeds.
    let tables = run(&["report", "--tables", o]);
    assert!(tables.status.success(), "{}", stderr(&tables));
    let md = String::from_utf8(tables.stdout).unwrap();
    assert!(md.contains("| 1 of 2 (partial) |"), "{md}");
}

#[test]
fn identical_options_in_another_spelling_are_the_same_experiment() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let o = s(&out);
    let with = |algos: &str, sets: &[&str]| {
        let mut args = smoke(algos, o);
        for set in sets {
            args.extend(["--set".into(), set.to_string()]);
        }
        args
    };
    succeeds(&refs(&with(
        "random,greedy,vdn",
        &["train.gamma=0.90", "train.lr=0.001", "vdn:train.gamma=0.95"],
    )));
    let text = succeeds(&refs(&with(
        "vdn,greedy,random",
        &["vdn:train.gamma=0.95", "train.lr=1e-3", "train.gamma=0.9"],
    )));
    assert!(text.contains("3 already done"), "{text}");
    // The learner's own key wins over the general one, whatever their order.
    let config = fs::read_to_string(out.join("train/vdn-s0/config.toml")).unwrap();
    assert!(config.contains("gamma = 0.95"), "{config}");
    // The one option that changed is named, with both values.
    let line = fails(&refs(&with(
        "random,greedy,vdn",
        &["train.gamma=0.8", "train.lr=0.001", "vdn:train.gamma=0.95"],
    )));
    assert!(line.contains("budget.recipe") && line.contains("train.gamma=0.8"), "{line}");
    let mut seeds = with("random,greedy,vdn", &["train.gamma=0.9", "train.lr=0.001", "vdn:train.gamma=0.95"]);
    seeds.extend(["--seeds".into(), "3".into()]);
    let line = fails(&refs(&seeds));
    assert!(line.contains("seeds = 1") && line.contains("gives 3"), "{line}");
    // --check on a directory with no experiment yet: exit 1, saying so.
    let fresh = dir.path().join("fresh");
    let mut check = smoke("random", s(&fresh));
    check.push("--check".into());
    assert!(fails(&refs(&check)).contains("holds no experiment yet"));
}

#[test]
fn inputs_are_bounded_and_devices_refused() {
    let dir = tempfile::tempdir().unwrap();
    let line = fails(&["rollout", "--map", "/dev/zero", "--agents", "1", "--seed", "1"]);
    assert!(line.contains("/dev/zero is a device"), "{line}");
    let line = fails(&["rollout", "--map", "map2", "--agents", "1", "--seed", "1", "--config", "/dev/zero"]);
    assert!(line.contains("/dev/zero is a device"), "{line}");
    let line = fails(&["rollout", "--map", s(dir.path()), "--agents", "1", "--seed", "1"]);
    assert!(line.contains("is a directory"), "{line}");
    let big = dir.path().join("big.toml");
    fs::write(&big, vec![b'#'; 5 << 20]).unwrap();
    let line = fails(&["rollout", "--map", "map2", "--agents", "1", "--seed", "1", "--config", s(&big)]);
    assert!(line.contains("larger than the 4 MiB"), "{line}");
    // A FIFO the user names is read, with or without a `./`.
    let fifo = dir.path().join("fifo");
    let status = std::process::Command::new("mkfifo").arg(&fifo).status().unwrap();
    assert!(status.success());
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || fs::write(fifo, "....\n....\n").unwrap())
    };
    let out = mvpm()
        .args(["rollout", "--map", "fifo", "--agents", "1", "--seed", "1", "--steps", "1"])
        .current_dir(dir.path())
        .output()
        .unwrap();
    writer.join().unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    // Sizes without bound are refused before anything is allocated.
    let huge = dir.path().join("huge.toml");
    fs::write(&huge, "[env]\nintruder_count = 100000000\n").unwrap();
    let line = fails(&["rollout", "--map", "map2", "--agents", "1", "--seed", "1", "--config", s(&huge)]);
    assert!(line.contains("intruder_count"), "{line}");
    let line = fails(&["bench", "env", "--map", "map2", "--agents", "1", "--steps", "1000000000000"]);
    assert!(line.contains("--steps must lie in"), "{line}");
    let line = fails(&["bench", "update", "--map", "map2", "--agents", "1", "--updates", "100000000"]);
    assert!(line.contains("--updates must be at most"), "{line}");
    for ratio in ["nan", "-1", "inf", "0"] {
        let line = fails(&[
            "bench",
            "update",
            "--map",
            "map2",
            "--agents",
            "1",
            "--updates",
            "1",
            "--rounds",
            "1",
            "--require-speedup",
            ratio,
        ]);
        assert!(line.contains("--require-speedup must be a positive number"), "{ratio}: {line}");
    }
}

#[test]
fn settings_that_would_do_nothing_are_refused_or_said() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env) = tiny(dir.path());
    let out = dir.path().join("run");
    let train = |extra: &[&str]| {
        refs(&train_args(&map, &env, &out, 200, extra)).iter().map(|s| s.to_string()).collect::<Vec<_>>()
    };
    let refused = [
        ("train.n_step=60", "train.n_step = 60 exceeds the episode's horizon of 50"),
        ("train.lr_finish=0.01", "never rises"),
        ("train.epsilon_start=0.01", "exploration anneals"),
        ("train.lr_schedule=cosine", "needs train.lr_finish"),
        ("train.lr=1e309", "not a finite number"),
    ];
    for (set, needle) in refused {
        let line = fails(&refs(&train(&["--set", set])));
        assert!(line.contains(needle), "{set}: {line}");
    }
    // A misspelt key for another map is refused too.
    let other = dir.path().join("other.toml");
    fs::write(&other, "[env]\nhorizon = 50\n[map.map3]\nhorizn = 5\n").unwrap();
    let line = fails(&["rollout", "--map", &map, "--agents", "1", "--seed", "1", "--config", s(&other)]);
    assert!(line.contains("[map.map3]") && line.contains("horizn"), "{line}");
    // A budget between whole batches, and a KAN left one wide, are said.
    let text = succeeds(&refs(&train(&["--set", "train.env_steps=130"])));
    assert!(
        text.contains("train.env_steps = 130 is not a whole number of batches")
            && text.contains("training runs 200"),
        "{text}"
    );
    let kan = dir.path().join("kan");
    let mut args = train_args(&map, &env, &kan, 100, &["--set", "agent.kan_grid_size=1000"]);
    args[2] = "kan-mix".into();
    let text = succeeds(&refs(&args));
    assert!(text.contains("agent.kan_grid_size = 1000 leaves the KAN agent width 1"), "{text}");
}

#[test]
fn checkpoints_are_found_however_they_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let (map, env, out) = trained_tiny(dir.path(), 200, &[]);
    let rollout = |checkpoint: &Path, extra: &[&str]| {
        let mut args = vec![
            "rollout",
            "--map",
            &map,
            "--agents",
            "2",
            "--seed",
            "3",
            "--steps",
            "5",
            "--checkpoint",
            s(checkpoint),
        ];
        args.extend(extra);
        let out = run(&args);
        assert!(out.status.success(), "{checkpoint:?}: {}", stderr(&out));
        out.stdout
    };
    // Without --policy the checkpoint's own learner acts.
    let named = rollout(&out, &["--policy", "vdn"]);
    assert_eq!(rollout(&out, &[]), named);
    // One checkpoint of the run, by its path or through a link, acts with that checkpoint.
    let newest = checkpoint_dirs(&out).pop().unwrap();
    assert_eq!(rollout(&newest, &[]), named);
    let linked = dir.path().join("linked");
    std::os::unix::fs::symlink(&out, &linked).unwrap();
    assert_eq!(rollout(&linked, &[]), named);
    let moved = dir.path().join("moved-checkpoint");
    fs::rename(&newest, &moved).unwrap();
    std::os::unix::fs::symlink(&moved, &newest).unwrap();
    assert_eq!(rollout(&out, &[]), named, "a linked checkpoint directory counts");
    // A map with a byte-order mark and comments is the same map on resume.
    let marked = dir.path().join("marked.txt");
    let text = fs::read_to_string(&map).unwrap();
    fs::write(&marked, format!("\u{feff}; the same rows\n{text}; the end\n")).unwrap();
    let text = succeeds(&refs(&train_args(s(&marked), &env, &out, 300, &["--resume"])));
    assert!(text.contains("extending the run from 200 to 300"), "{text}");
}

#[test]
fn a_checkpoint_acts_as_the_learner_its_checksummed_state_names() {
    let dir = tempfile::tempdir().unwrap();
    let (map, _env, out) = trained_tiny(dir.path(), 200, &[]);
    let config = out.join("config.toml");
    let text = fs::read_to_string(&config).unwrap();
    assert!(text.contains("algo = \"vdn\""), "{text}");
    fs::write(&config, text.replace("algo = \"vdn\"", "algo = \"qmix\"")).unwrap();
    let eval = |algo: &str| {
        fails(&[
            "eval",
            "--algo",
            algo,
            "--map",
            &map,
            "--agents",
            "2",
            "--episodes",
            "1",
            "--checkpoint",
            s(&out),
        ])
    };
    let line = eval("qmix");
    assert!(line.contains("the run trained vdn, not qmix"), "{line}");
    let line = eval("vdn");
    assert!(line.contains("config.toml says qmix") && line.contains("holds vdn"), "{line}");
}

//! Bad input: one line on stderr naming what and where, a non-zero exit, no panic.

mod support;

use std::path::{Path, PathBuf};
use std::process::Command;

use support::{fails_alone as fails, workspace};

fn rollout_on(map: &Path, agents: &str) -> String {
    fails(&["rollout", "--map", map.to_str().unwrap(), "--agents", agents, "--seed", "1"])
}

fn map_file(dir: &tempfile::TempDir, name: &str, text: &str) -> PathBuf {
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn bad_maps_name_file_line_and_column() {
    let dir = tempfile::tempdir().unwrap();
    let cases = [
        ("char.txt", "...\n.x.\n", "char.txt:2:2: unknown character 'x'"),
        ("ragged.txt", "; c\n....\n..\n", "ragged.txt:3:3: row has 2 cells but the first row (line 2) has 4"),
        ("empty.txt", "; nothing\n\n", "empty.txt:2:1: empty map: no rows"),
        ("blocked.txt", "###\n###\n", "blocked.txt:1:1: map has no free cell"),
        ("blank.txt", "....\n\n....\n....\n", "blank.txt:2:1: blank line inside the map"),
        (
            "split.txt",
            "..#..\n..#..\n",
            "split.txt:1:4: free cells are not 4-connected: 2 components of sizes 4, 4",
        ),
    ];
    for (name, text, expected) in cases {
        let path = map_file(&dir, name, text);
        let line = rollout_on(&path, "1");
        assert!(line.contains(expected), "{name}: {line}");
        assert!(line.contains(path.to_str().unwrap()), "{name}: names the file: {line}");
    }
}

#[test]
fn map_bytes_are_checked_and_a_byte_order_mark_skipped() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("latin1.txt");
    std::fs::write(&bad, b"....\n..\xe9.\n").unwrap();
    let line = rollout_on(&bad, "1");
    assert!(line.contains("latin1.txt:2:3: not UTF-8"), "{line}");
    let bom = dir.path().join("bom.txt");
    std::fs::write(&bom, b"\xEF\xBB\xBF....\n....\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_mvpm"))
        .args(["rollout", "--map", bom.to_str().unwrap(), "--agents", "1", "--seed", "1", "--steps", "2"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("\"width\":4"));
}

#[test]
fn missing_map_file() {
    let line = fails(&["rollout", "--map", "maps/nope.txt", "--agents", "3", "--seed", "1"]);
    assert!(line.contains("cannot read map file maps/nope.txt"), "{line}");
}

#[test]
fn agent_counts_out_of_range() {
    let zero = fails(&["rollout", "--map", "maps/map2.txt", "--agents", "0", "--seed", "1"]);
    assert!(zero.contains("--agents 0") && zero.contains("at least one agent"), "{zero}");
    let many = fails(&["rollout", "--map", "maps/map2.txt", "--agents", "2000", "--seed", "1"]);
    assert!(many.contains("only 1933 free cells"), "{many}");
    let text = fails(&["rollout", "--map", "maps/map2.txt", "--agents", "six", "--seed", "1"]);
    assert!(text.contains("invalid value 'six' for '--agents <N>'"), "{text}");
    let negative = fails(&["bench", "env", "--map", "maps/map2.txt", "--agents", "-3"]);
    assert!(negative.contains("--agents"), "{negative}");
}

#[test]
fn unknown_flags_and_values() {
    let base = ["rollout", "--map", "maps/map2.txt", "--agents", "3", "--seed", "1"];
    let with = |extra: &[&str]| fails(&[&base[..], extra].concat());
    assert!(with(&["--frobnicate"]).contains("unexpected argument '--frobnicate'"));
    assert!(with(&["--reward", "money"]).contains("invalid value 'money' for '--reward"));
    assert!(with(&["--intruders", "ninja"]).contains("invalid value 'ninja' for '--intruders"));
    assert!(with(&["--policy", "oracle"]).contains("invalid value 'oracle' for '--policy"));
    assert!(with(&["--steps", "0"]).contains("--steps must be at least 1"));
    assert!(
        with(&["--steps", "1001"]).contains("--steps 1001 exceeds the horizon T = 1000 of maps/map2.txt")
    );
    let bad_seed = fails(&["rollout", "--map", "maps/map2.txt", "--agents", "3", "--seed", "x"]);
    assert!(bad_seed.contains("invalid value 'x' for '--seed"), "{bad_seed}");
    let no_seed = fails(&["rollout", "--map", "maps/map2.txt", "--agents", "3"]);
    assert!(no_seed.contains("--seed"), "{no_seed}");
    assert!(fails(&["teleport"]).contains("unrecognized subcommand 'teleport'"));
}

#[test]
fn bad_configs_name_the_key_or_position() {
    let dir = tempfile::tempdir().unwrap();
    let run = |name: &str, text: &str| {
        let path = map_file(&dir, name, text);
        fails(&[
            "rollout",
            "--map",
            "maps/map2.txt",
            "--agents",
            "3",
            "--seed",
            "1",
            "--config",
            path.to_str().unwrap(),
        ])
    };
    let unknown = run("unknown.toml", "[env]\nhorizn = 5\n");
    assert!(unknown.contains("unknown.toml") && unknown.contains("horizn"), "{unknown}");
    let nested = run("nested.toml", "[env.intruders]\nspawn_prob = 2.0\n");
    assert!(nested.contains("intruders.spawn_prob must lie in [0, 1]"), "{nested}");
    let syntax = run("syntax.toml", "[env]\nhorizon = = 3\n");
    assert!(syntax.contains("syntax.toml:2:"), "{syntax}");
    let table = run("table.toml", "[train]\nx = 1\n");
    assert!(table.contains("unknown table or key `train`"), "{table}");
    let wrong_type = run("type.toml", "[env]\nhorizon = \"long\"\n");
    assert!(wrong_type.contains("type.toml: [env]: invalid type"), "{wrong_type}");
    let missing = fails(&[
        "rollout",
        "--map",
        "maps/map2.txt",
        "--agents",
        "3",
        "--seed",
        "1",
        "--config",
        "nope.toml",
    ]);
    assert!(missing.contains("cannot read config file nope.toml"), "{missing}");
}

#[test]
fn experiment_and_report_errors_are_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("exp");
    let out = out.to_str().unwrap();
    let cases: [(&[&str], &str); 12] = [
        (&["experiment", "nosuchmap", "--agents", "6", "--out", out], "nosuchmap"),
        (&["experiment", "map2", "--agents", "6", "--set", "train.gamma=0.9"], "--out"),
        (&["experiment", "map2", "--agents", "6", "--set", "train.gama=0.9", "--out", out], "gama"),
        (&["experiment", "map2", "--agents", "6", "--set", "train.gamma=2", "--out", out], "train.gamma"),
        (&["experiment", "map2", "--agents", "6", "--set", "env.horizon=5", "--out", out], "env.horizon"),
        (&["experiment", "map2", "--agents", "6", "--set", "train.env_steps=5", "--out", out], "--preset"),
        (&["experiment", "map2", "--agents", "6", "--set", "dqn:train.n_step=3", "--out", out], "dqn"),
        (&["experiment", "map2", "--agents", "0", "--out", out], "--agents"),
        (&["experiment", "map2", "--agents", "6", "--shard", "2/2", "--out", out], "--shard"),
        (&["experiment", "map2", "--agents", "6", "--algos", "random,qtran", "--out", out], "qtran"),
        (&["experiment", "map2", "--agents", "6", "--preset", "huge", "--out", out], "huge"),
        (&["report", out], "experiment.toml"),
    ];
    for (args, needle) in cases {
        let line = fails(args);
        assert!(line.contains(needle), "mvpm {args:?}: {line}");
    }
}

#[test]
fn reward_windows_out_of_range_are_refused() {
    let eval = ["eval", "--algo", "greedy", "--map", "maps/map3.txt", "--agents", "3", "--episodes", "1"];
    // map3's horizon is 400 steps.
    for (k, needle) in
        [("0", "at least 1"), ("-5", "at least 1"), ("401", "horizon 400, got 401"), ("x", "x")]
    {
        let line = fails(&[&eval[..], &["--reward-window", k]].concat());
        assert!(line.contains("--reward-window") && line.contains(needle), "--reward-window {k}: {line}");
    }
    // A re-evaluation's windows need the re-evaluation.
    let line = fails(&["report", "runs/none", "--reward-window", "100"]);
    assert!(line.contains("--episodes"), "{line}");
}

#[test]
fn an_instruction_set_the_cpu_lacks_or_an_unknown_one_is_refused() {
    let run = |isa: &str| {
        Command::new(env!("CARGO_BIN_EXE_mvpm"))
            .args(["rollout", "--map", "maps/map2.txt", "--agents", "3", "--seed", "1", "--steps", "2"])
            .current_dir(workspace())
            .env("MVPM_ISA", isa)
            .output()
            .expect("mvpm runs")
    };
    let unknown = run("sse9");
    let stderr = String::from_utf8_lossy(&unknown.stderr);
    assert_eq!(unknown.status.code(), Some(2), "{stderr}");
    assert_eq!(stderr.lines().count(), 1, "{stderr}");
    assert!(stderr.contains("MVPM_ISA=\"sse9\" is not an instruction set"), "{stderr}");
    for isa in fast_kernels::Isa::ALL {
        let out = run(isa.name());
        let stderr = String::from_utf8_lossy(&out.stderr);
        if isa.is_supported() {
            assert!(out.status.success(), "{isa}: {stderr}");
        } else {
            assert_eq!(out.status.code(), Some(2), "{isa}: {stderr}");
            assert!(stderr.contains(&format!("this CPU has no {isa}")), "{stderr}");
        }
    }
}

#[test]
fn bench_update_counts_are_checked() {
    let line = fails(&[
        "bench",
        "update",
        "--map",
        "maps/map2.txt",
        "--agents",
        "2",
        "--updates",
        "3",
        "--rounds",
        "4",
    ]);
    assert!(line.contains("--updates must be at least --rounds"), "{line}");
}

#[test]
fn bench_update_times_both_paths_and_enforces_the_ratio() {
    let bench = |extra: &[&str]| {
        let mut args =
            vec!["bench", "update", "--map", "maps/map2.txt", "--agents", "2", "--algos", "vdn", "--json"];
        args.extend_from_slice(extra);
        Command::new(env!("CARGO_BIN_EXE_mvpm")).args(&args).current_dir(workspace()).output().unwrap()
    };
    let out = bench(&["--updates", "2", "--rounds", "2"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let record: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(record["algo"], "vdn");
    assert_eq!(record["updates"], 2);
    assert_eq!(record["isa"], fast_kernels::isa().name());
    let (fast, reference) = (record["fast_ms"].as_f64().unwrap(), record["reference_ms"].as_f64().unwrap());
    assert!(fast > 0.0 && reference > 0.0);
    assert!((record["speedup"].as_f64().unwrap() - reference / fast).abs() < 1e-9);
    // No path is a million times faster than the other: the check bites.
    let out = bench(&["--updates", "1", "--rounds", "1", "--require-speedup", "1e6"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("is below 1000000x the reference for vdn"), "{stderr}");
}

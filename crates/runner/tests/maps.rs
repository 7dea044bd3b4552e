//! `mvpm maps`: generated maps load wherever a map does and repeat byte
//! for byte; MovingAI maps load, and keep their largest part on request.

mod support;

use std::fs;

use support::*;

#[test]
fn generated_maps_repeat_and_load() {
    let dir = tempfile::tempdir().unwrap();
    for family in ["rooms", "caves", "maze", "random", "warehouse", "open"] {
        let out = |name: &str| dir.path().join(format!("{family}-{name}.txt")).to_str().unwrap().to_string();
        let generate = |seed: &str, path: &str| {
            succeeds(&[
                "maps", "generate", "--family", family, "--size", "37x23", "--seed", seed, "--out", path,
            ]);
            fs::read(path).unwrap()
        };
        let (a, b, other) = (generate("5", &out("a")), generate("5", &out("b")), generate("6", &out("c")));
        assert_eq!(a, b, "{family}: the same arguments, the same bytes");
        if family != "open" && family != "warehouse" {
            assert_ne!(a, other, "{family}: another seed, another map");
        }
        let trace =
            stdout_of(&["rollout", "--map", &out("a"), "--agents", "3", "--seed", "1", "--steps", "5"]);
        assert!(trace.starts_with("{\"event\":\"reset\",\"height\":23,\"width\":37"), "{family}: {trace}");
    }
    let path = dir.path().join("x.txt");
    let p = path.to_str().unwrap();
    let bad: [(&[&str], &str); 4] = [
        (&["--family", "mall", "--size", "20x20", "--seed", "1"], "mall"),
        (&["--family", "maze", "--size", "20by20", "--seed", "1"], "expected WxH"),
        (&["--family", "maze", "--size", "2x20", "--seed", "1"], "width must lie in 4..=4096"),
        (&["--family", "random", "--size", "20x20", "--seed", "1", "--density", "0.95"], "--density"),
    ];
    for (args, needle) in bad {
        let line = fails_alone(&[&["maps", "generate"], args, &["--out", p]].concat());
        assert!(line.contains(needle), "{args:?}: {line}");
    }
}

#[test]
fn movingai_maps_load_and_keep_their_largest_part() {
    let dir = tempfile::tempdir().unwrap();
    let split = dir.path().join("arena.map");
    fs::write(&split, "type octile\nheight 3\nwidth 6\nmap\n...@TT\n.G.@..\n..S@.W\n").unwrap();
    let s = split.to_str().unwrap();
    let line = fails_alone(&["rollout", "--map", s, "--agents", "1", "--seed", "1"]);
    assert!(
        line.contains("arena.map:6:5: free cells are not 4-connected: 2 components of sizes 9, 3"),
        "{line}"
    );
    let kept = dir.path().join("kept.txt");
    let k = kept.to_str().unwrap();
    succeeds(&["maps", "largest-component", "--map", s, "--out", k]);
    let trace = stdout_of(&["rollout", "--map", k, "--agents", "2", "--seed", "1", "--steps", "3"]);
    assert!(trace.starts_with("{\"event\":\"reset\",\"height\":3,\"width\":6"), "{trace}");
    let bad = dir.path().join("bad.map");
    fs::write(&bad, "type octile\nheight 1\nwidth 3\nmap\n.x.\n").unwrap();
    let line = fails_alone(&["rollout", "--map", bad.to_str().unwrap(), "--agents", "1", "--seed", "1"]);
    assert!(line.contains("bad.map:5:2: unknown character 'x' in a MovingAI map"), "{line}");
}

/// A team trained under the universal layout acts on a map and with a team
/// size it never trained on; a team of the paper's layout is refused there
/// with a message that names the universal layout.
#[test]
fn a_universal_team_acts_on_any_map_with_any_team_and_a_per_map_one_says_how_to_get_one() {
    let dir = tempfile::tempdir().unwrap();
    let (map, _) = tiny(dir.path());
    let env = dir.path().join("universal.toml");
    fs::write(&env, "[env]\nhorizon = 50\n\n[env.observation]\nlayout = \"universal\"\n").unwrap();
    let universal = dir.path().join("universal");
    succeeds(&refs(&train_args(&map, env.to_str().unwrap(), &universal, 300, &[])));
    let eval = |run: &std::path::Path| -> Vec<String> {
        ["eval", "--algo", "vdn", "--checkpoint", run.to_str().unwrap(), "--map", "map3", "--agents", "5"]
            .iter()
            .map(|s| s.to_string())
            .chain(["--episodes".into(), "1".into(), "--json".into()])
            .collect()
    };
    let out: serde_json::Value = serde_json::from_str(&stdout_of(&refs(&eval(&universal)))).unwrap();
    assert_eq!(out["n_agents"], 5, "{out}");
    assert!(out["total_reward"]["mean"].as_f64().unwrap() > 0.0, "{out}");

    let (_, paper_env) = tiny(dir.path());
    let paper = dir.path().join("paper");
    succeeds(&refs(&train_args(&map, &paper_env, &paper, 300, &[])));
    let refused = fails(&refs(&eval(&paper)));
    assert!(refused.contains("observation.layout = \"universal\""), "{refused}");
}

/// `mvpm train --maps LIST`: episodes drawn from generated maps and files,
/// the same bits from the same arguments, the pool recorded in
/// `config.toml`; a paper map or the paper's layout refused in a pool.
#[test]
fn training_on_a_pool_of_maps_is_reproducible_and_refuses_the_papers_maps() {
    let dir = tempfile::tempdir().unwrap();
    let (map, paper_env) = tiny(dir.path());
    let env = dir.path().join("universal.toml");
    fs::write(&env, "[env]\nhorizon = 50\n\n[env.observation]\nlayout = \"universal\"\n").unwrap();
    let list = format!("open:12x10*2,rooms:16x16,{map}");
    let run = |name: &str, env: &str, list: &str| {
        let out = dir.path().join(name);
        let args = train_args(&map, env, &out, 300, &["--maps", list]);
        (run(&refs(&args)), out)
    };
    let ((first, a), (second, b)) =
        (run("a", env.to_str().unwrap(), &list), run("b", env.to_str().unwrap(), &list));
    assert!(first.status.success() && second.status.success(), "{}", stderr(&first));
    assert_eq!(metrics_but_wall(&a.join("metrics.csv")), metrics_but_wall(&b.join("metrics.csv")));
    let config = fs::read_to_string(a.join("config.toml")).unwrap();
    assert!(config.contains("maps = ") && config.contains("maps_crc32 = ["), "{config}");
    let eval =
        ["eval", "--algo", "vdn", "--checkpoint", a.to_str().unwrap(), "--map", "map3", "--agents", "4"];
    succeeds(&[&eval[..], &["--episodes", "1"]].concat());

    let (paper, _) = run(
        "paper",
        env.to_str().unwrap(),
        &format!("open:12x10,{}", workspace().join("maps/map1.txt").display()),
    );
    assert!(stderr(&paper).contains("the paper's map1"), "{}", stderr(&paper));
    let (sized, _) = run("sized", &paper_env, "open:12x10");
    assert!(stderr(&sized).contains("universal"), "{}", stderr(&sized));
}

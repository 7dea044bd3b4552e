//! `mvpm render`: one episode as pictures — the agents' trajectories
//! (paper Fig. 10) and the final entropy map (Fig. 12) — as an animated
//! GIF, or as a web page to play and scrub; `--compare` puts a second team
//! beside the first on the same episode seed.

use std::path::Path;

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::Args;
use env_grid::Env;
use mvpm_policy::{Algorithm, Policy};
use ndarray::Array2;

use crate::args::{EnvArgs, PolicyArgs};
use crate::episode::Film;
use crate::episode::gif::GifOptions;
use crate::plots;

#[derive(Debug, Args)]
pub struct RenderArgs {
    #[command(flatten)]
    pub env: EnvArgs,
    #[command(flatten)]
    pub policy: PolicyArgs,
    /// Episode seed.
    #[arg(long, value_name = "S", allow_negative_numbers = true, default_value_t = 0)]
    pub seed: u64,
    /// Directory the PNGs (trajectories, final entropy) go to.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// An animated GIF of the episode, frame by frame.
    #[arg(long, value_name = "FILE")]
    pub gif: Option<PathBuf>,
    /// A self-contained web page of the episode: play, pause, a step
    /// scrubber, agent toggles and the running reward.
    #[arg(long, value_name = "FILE")]
    pub html: Option<PathBuf>,
    /// A second team beside the first, on the same episode seed.
    #[arg(long, value_name = "ALGO", value_parser = crate::args::algorithm())]
    pub compare: Option<Algorithm>,
    /// The run directory of a learned --compare team.
    #[arg(long, value_name = "DIR", requires = "compare")]
    pub compare_checkpoint: Option<PathBuf>,
    /// One GIF frame every K steps (default: about 100 frames an episode).
    #[arg(long, value_name = "K", allow_negative_numbers = true)]
    pub every: Option<u64>,
}

/// What one episode leaves for the pictures.
#[derive(Debug)]
pub struct EpisodeRecord {
    /// Per agent: its cell after reset and after every step.
    pub paths: Vec<Vec<(usize, usize)>>,
    /// Final e(λ) of every cell, H×W.
    pub entropy: Array2<f64>,
    /// Steps since each free cell was last seen, at the end, H×W.
    pub idleness: Array2<u32>,
    pub coverage: f64,
    pub total_reward: f64,
}

/// Plays one episode of `policy` in `env` from `seed` and keeps what the
/// pictures need (the episode is played once, as a [`Film`]).
pub fn record_episode(env: &mut Env, policy: &mut dyn Policy, seed: u64) -> Result<EpisodeRecord> {
    let film = Film::record(env, policy, seed)?;
    Ok(EpisodeRecord::of(&film, env))
}

impl EpisodeRecord {
    /// The pictures' record of `film`, whose episode `env` has just ended.
    fn of(film: &Film, env: &Env) -> EpisodeRecord {
        let width = film.width;
        let paths = (0..film.n_agents())
            .map(|agent| {
                film.shots
                    .iter()
                    .map(|s| (s.agents[agent] as usize / width, s.agents[agent] as usize % width))
                    .collect()
            })
            .collect();
        let metrics = env.metrics();
        EpisodeRecord {
            paths,
            entropy: env.entropy_map(),
            idleness: env.idleness_map(),
            coverage: metrics.coverage_rate,
            total_reward: metrics.total_reward,
        }
    }
}

/// Writes `trajectories_<name>.png`, `entropy_<name>.png` and
/// `idleness_<name>.png` into `dir`.
pub fn write_pictures(dir: &Path, name: &str, env: &Env, record: &EpisodeRecord) -> Result<()> {
    crate::files::create_dir(dir)?;
    let grid = env.world().grid();
    let config = env.world().config();
    let max = config.entropy.max_on(config.lambda_max);
    let caption = format!(
        "{name}: {} agents, T = {}, coverage {:.3}, reward {:.0}",
        env.n_agents(),
        env.horizon(),
        record.coverage,
        record.total_reward
    );
    plots::trajectories(&dir.join(format!("trajectories_{name}.png")), grid, &record.paths, &caption)?;
    plots::entropy_map(
        &dir.join(format!("entropy_{name}.png")),
        grid,
        record.entropy.view(),
        max,
        &format!("{name}: final entropy e(λ)"),
    )?;
    let idleness = record.idleness.mapv(f64::from);
    let longest = idleness.iter().copied().fold(1.0, f64::max);
    plots::idleness_map(
        &dir.join(format!("idleness_{name}.png")),
        grid,
        idleness.view(),
        longest,
        &format!("{name}: steps since each cell was last seen, at the end"),
    )?;
    Ok(())
}

pub fn run(args: &RenderArgs) -> Result<()> {
    if args.out.is_none() && args.gif.is_none() && args.html.is_none() {
        bail!("render writes nothing: pass --out DIR, --gif FILE or --html FILE");
    }
    if args.compare.is_some() && args.out.is_some() && args.gif.is_none() && args.html.is_none() {
        bail!("--compare draws the teams side by side in --gif or --html, not in the PNGs of --out");
    }
    if let Some(every) = args.every {
        crate::args::check_count("--every", every, 1, 1_000_000)?;
    }
    let built = crate::policies::build(&args.env, args.policy.algo, args.policy.checkpoint.as_deref())?;
    let (mut env, mut policy) = (built.env, built.policy);
    let mut lines = Vec::new();
    let mut films = vec![Film::record(&mut env, policy.as_mut(), args.seed)?];
    if let Some(out) = &args.out {
        let record = EpisodeRecord::of(&films[0], &env);
        let name = policy.name();
        write_pictures(out, name, &env, &record)?;
        lines.push(format!(
            "{}: wrote trajectories_{name}.png, entropy_{name}.png and idleness_{name}.png (coverage {:.3}, reward {:.1})",
            out.display(),
            record.coverage,
            record.total_reward
        ));
    }
    if args.gif.is_some() || args.html.is_some() {
        if let Some(algorithm) = args.compare {
            let mut other = compared(args, algorithm, &env)?;
            films.push(Film::record(&mut env, other.as_mut(), args.seed)?);
        }
        let teams =
            films.iter().map(|f| format!("{} {:.1}", f.label, f.shots.last().map_or(0.0, |s| s.total)));
        let teams = teams.collect::<Vec<_>>().join(", ");
        if let Some(path) = &args.gif {
            let options = match args.every {
                Some(every) => GifOptions { every: every as usize, ..GifOptions::for_horizon(env.horizon()) },
                None => GifOptions::for_horizon(env.horizon()),
            };
            let bytes = crate::episode::gif::encode(&films, options)?;
            crate::files::write_atomic(path, &bytes)?;
            lines.push(format!(
                "{}: wrote the episode as a GIF ({} KiB; reward {teams})",
                path.display(),
                bytes.len() / 1024
            ));
        }
        if let Some(path) = &args.html {
            let page = crate::episode::html::page(&films)?;
            crate::files::write_atomic(path, page.as_bytes())?;
            lines.push(format!(
                "{}: wrote the episode as a page ({} KiB; reward {teams})",
                path.display(),
                page.len() / 1024
            ));
        }
    }
    use std::io::Write as _;
    writeln!(std::io::stdout(), "{}", lines.join("\n")).context("writing to stdout")
}

/// The --compare team, acting in an environment of the same settings as
/// the first team's (a learner brings its run's; they must agree).
fn compared(args: &RenderArgs, algorithm: Algorithm, env: &Env) -> Result<Box<dyn Policy>> {
    if let (Algorithm::Learner(algo), None) = (algorithm, &args.compare_checkpoint) {
        bail!(
            "--compare {} is a learner: pass --compare-checkpoint DIR (a run directory of `mvpm train`)",
            algo.name()
        );
    }
    let built = crate::policies::build(&args.env, algorithm, args.compare_checkpoint.as_deref())?;
    let (theirs, ours) = (built.env.world().config(), env.world().config());
    if theirs != ours {
        let (a, b) = (toml::Table::try_from(ours)?, toml::Table::try_from(theirs)?);
        let difference = crate::config::first_difference(&a, &b).map_or_else(String::new, |(key, x, y)| {
            format!(": {key} is {x} for {}, {y} for {}", args.policy.algo.name(), algorithm.name())
        });
        bail!(
            "--compare {} acts under other environment settings than --algo {}{difference}",
            algorithm.name(),
            args.policy.algo.name()
        );
    }
    if built.env.world().grid() != env.world().grid() || built.env.n_agents() != env.n_agents() {
        bail!("--compare {} plays another map or team size", algorithm.name());
    }
    Ok(built.policy)
}

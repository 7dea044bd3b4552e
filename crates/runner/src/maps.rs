//! `mvpm maps`: maps drawn from a family (SPEC §15), written in section 1's
//! format, and maps (MovingAI's among them) cut to their largest component.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use clap::{Args, Subcommand};
use env_grid::{MapFamily, MapSpec};

use crate::args::named;
use crate::files::write_atomic;

#[derive(Debug, Subcommand)]
pub enum MapsCommand {
    /// Write a map drawn from a family: the same arguments give the same bytes.
    Generate(GenerateArgs),
    /// Write a map (section 1's format or a MovingAI `.map`) with only its
    /// largest 4-connected part free, in section 1's format.
    LargestComponent(LargestArgs),
}

#[derive(Debug, Args)]
pub struct LargestArgs {
    /// The map file to read.
    #[arg(long, value_name = "PATH")]
    pub map: PathBuf,
    /// The map file to write.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
}

#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// The family (docs/GENERATED_MAPS.md shows one of each).
    #[arg(long, value_parser = named::<MapFamily>())]
    pub family: MapFamily,
    /// Columns × rows, e.g. 64x48.
    #[arg(long, value_name = "WxH")]
    pub size: String,
    /// The seed of the map.
    #[arg(long, value_name = "S", allow_negative_numbers = true)]
    pub seed: u64,
    /// The family's density (random, caves, open: obstacles; rooms: extra doors).
    #[arg(long, value_name = "D", allow_negative_numbers = true)]
    pub density: Option<f64>,
    /// The corridor (maze), room (rooms) or aisle (warehouse) width.
    #[arg(long, value_name = "C", allow_negative_numbers = true)]
    pub corridor: Option<i64>,
    /// The map file to write.
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,
    /// Also draw the map into this PNG (obstacles dark, free cells light).
    #[arg(long, value_name = "FILE")]
    pub png: Option<PathBuf>,
}

/// `WxH` as (width, height).
fn size(text: &str) -> Result<(usize, usize)> {
    let parse = |part: Option<&str>| part.and_then(|p| p.trim().parse::<usize>().ok());
    let mut parts = text.split(['x', 'X']);
    match (parse(parts.next()), parse(parts.next()), parts.next()) {
        (Some(w), Some(h), None) => Ok((w, h)),
        _ => bail!("--size {text}: expected WxH, e.g. 64x48"),
    }
}

pub fn run(command: &MapsCommand) -> Result<()> {
    match command {
        MapsCommand::Generate(args) => {
            let (width, height) = size(&args.size)?;
            let corridor = match args.corridor {
                Some(c) if c < 0 => bail!("--corridor must be at least 1, got {c}"),
                other => other.map(|c| c as usize),
            };
            let spec = MapSpec {
                family: args.family,
                width,
                height,
                seed: args.seed,
                density: args.density,
                corridor,
            };
            let text = spec.text().with_context(|| format!("--family {}", args.family))?;
            write_atomic(&args.out, text.as_bytes())?;
            if let Some(png) = &args.png {
                let grid = spec.generate()?;
                let title = format!(
                    "{} {width}x{height}, seed {} ({} free cells)",
                    args.family,
                    args.seed,
                    grid.n_free()
                );
                crate::plots::trajectories(png, &grid, &[], &title)?;
            }
            Ok(())
        }
        MapsCommand::LargestComponent(args) => {
            let bytes = crate::files::read_bounded(&args.map, crate::files::MAX_MAP_BYTES, "map file ")?;
            let text =
                String::from_utf8_lossy(bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(&bytes)).into_owned();
            let origin = args.map.display().to_string();
            let grid = env_grid::Grid::parse_largest_component(&text, &origin)?;
            let out = format!(
                "; the largest 4-connected part of {origin} (mvpm maps largest-component)\n; {} free cells of {}\n{}",
                grid.n_free(),
                grid.n_cells(),
                grid.to_text()
            );
            write_atomic(&args.out, out.as_bytes())
        }
    }
}

//! `mvpm train --maps LIST`: the maps a run's training episodes draw from.
//!
//! LIST is comma-separated; each item is
//! - `FAMILY:WxH` or `FAMILY:WxH*K`: K maps (default 1) drawn by the
//!   generator (`mvpm maps generate`), the i-th generated map of the list
//!   with seed 2i + 1. Training maps have odd seeds; held-out evaluation
//!   maps take even ones, so no generated evaluation map is ever trained on;
//! - a directory: its `.txt` and `.map` files, in name order;
//! - a glob pattern (`maps/train/*.map`), its matches in name order;
//! - a map file.
//!
//! Every episode of every environment draws one map of the pool from the
//! run's map-draw stream (`learner::Trainer::on_maps`). A paper map is
//! refused in a pool, by its contents, under any name: the paper's cells
//! are for evaluating a policy trained elsewhere.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use env_grid::{Grid, MapFamily, MapSpec};

/// One map of a pool: its name for messages and its text.
pub struct PoolMap {
    pub label: String,
    pub text: Vec<u8>,
    pub grid: Grid,
}

/// The maps of `list`, in list order.
pub fn load(list: &str) -> Result<Vec<PoolMap>> {
    let mut maps = Vec::new();
    let mut generated = 0u64;
    for item in list.split(',').map(str::trim).filter(|s| !s.is_empty()) {
        if let Some((family, size)) = generator_item(item) {
            let (size, count) = size.split_once('*').unwrap_or((size, "1"));
            let count: u64 =
                count.parse().with_context(|| format!("--maps {item}: the count after * is not a number"))?;
            let (width, height) = parse_size(size).with_context(|| format!("--maps {item}"))?;
            for _ in 0..count.max(1) {
                let seed = 2 * generated + 1;
                generated += 1;
                let spec = MapSpec { family, width, height, seed, density: None, corridor: None };
                let grid = spec.generate().with_context(|| format!("--maps {item}"))?;
                let label = format!("{family}:{width}x{height} seed {seed}");
                maps.push(PoolMap { label, text: grid.to_text().into_bytes(), grid });
            }
            continue;
        }
        for path in paths_of(item)? {
            let text = crate::files::read_bounded(&path, crate::files::MAX_MAP_BYTES, "map")?;
            let label = path.display().to_string();
            let grid = Grid::parse(&String::from_utf8_lossy(&text), &label)
                .with_context(|| format!("--maps {item}"))?;
            maps.push(PoolMap { label, text, grid });
        }
    }
    if maps.is_empty() {
        bail!("--maps {list}: no map in the list");
    }
    for map in &maps {
        if let Some(paper) = crate::env_source::paper_map_of(crc32fast::hash(&map.text)) {
            bail!(
                "--maps: {} is the paper's {paper}; the paper's maps are for evaluation, not training",
                map.label
            );
        }
    }
    Ok(maps)
}

/// `FAMILY:SIZE` when the part before the colon names a generator family
/// (a Windows drive or a path with a colon is left to be a file).
fn generator_item(item: &str) -> Option<(MapFamily, &str)> {
    let (family, size) = item.split_once(':')?;
    family.parse::<MapFamily>().ok().map(|f| (f, size))
}

fn parse_size(size: &str) -> Result<(usize, usize)> {
    let (w, h) = size.split_once(['x', 'X']).with_context(|| format!("size {size} is not WxH"))?;
    Ok((w.trim().parse().context("width")?, h.trim().parse().context("height")?))
}

/// The files an item names: a directory's maps, a pattern's matches, a file.
fn paths_of(item: &str) -> Result<Vec<PathBuf>> {
    let path = Path::new(item);
    if path.is_dir() {
        let mut files: Vec<PathBuf> = std::fs::read_dir(path)
            .with_context(|| format!("--maps {item}"))?
            .flatten()
            .map(|e| e.path())
            .filter(|p| p.is_file() && matches!(p.extension().and_then(|e| e.to_str()), Some("txt" | "map")))
            .collect();
        files.sort();
        if files.is_empty() {
            bail!("--maps {item}: the directory holds no .txt or .map file");
        }
        return Ok(files);
    }
    if item.contains(['*', '?', '[']) {
        let mut files: Vec<PathBuf> = glob::glob(item)
            .with_context(|| format!("--maps {item}: not a pattern"))?
            .filter_map(Result::ok)
            .filter(|p| p.is_file())
            .collect();
        files.sort();
        if files.is_empty() {
            bail!("--maps {item}: the pattern matches no file");
        }
        return Ok(files);
    }
    if !path.exists() {
        bail!(
            "--maps {item}: no such file, directory or generator family (rooms, caves, maze, random, warehouse, open)"
        );
    }
    Ok(vec![path.to_path_buf()])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_training_maps_have_odd_seeds_and_paper_maps_are_refused() {
        let maps = load("open:12x10*2, rooms:16x16").unwrap();
        let seeds: Vec<&str> = maps.iter().map(|m| m.label.rsplit(' ').next().unwrap()).collect();
        assert_eq!(seeds, ["1", "3", "5"]);
        assert!(maps.iter().all(|m| m.grid.n_free() > 0));
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(
            dir.path().join("copy.txt"),
            crate::env_source::MapSource::from_arg(Path::new("map2")).unwrap().bytes().unwrap(),
        )
        .unwrap();
        let refused = load(dir.path().to_str().unwrap()).err().unwrap().to_string();
        assert!(refused.contains("the paper's map2"), "{refused}");
        assert!(load("nosuch:3x3").is_err() && load("").is_err());
    }
}

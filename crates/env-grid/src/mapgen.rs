//! Maps drawn from a family and a seed (SPEC §15): the held-out maps a
//! planner or a universal policy is tested on, and the distribution one is
//! trained on. The same (family, size, seed, parameters) give the same map
//! on every CPU: one ChaCha stream of the seed ([`Stream::MapGen`]), integer
//! arithmetic only where a shape is decided.
//!
//! Every map is section 1's: free cells 4-connected, at least one. A family
//! whose draw can cut the free cells apart (`random`, `caves`) keeps the
//! largest component and turns the rest into obstacles.
//!
//! The families and their parameters (`density` D, `corridor` C):
//! - `open`: no obstacle but single-cell pillars, each cell one with
//!   probability D (default 0), never two side by side;
//! - `random`: each cell an obstacle with probability D (default 0.2);
//! - `caves`: cellular automaton: cells start as obstacles with probability
//!   D (default 0.45), then five rounds of "an obstacle where five or more of
//!   the 3×3 block are": rounded caverns joined by narrow passages;
//! - `maze`: a perfect maze (one path between any two cells, recursive
//!   backtracking) of corridors C wide (default 3) between walls 1 thick;
//!   the rows and columns the lattice leaves over are spread over its
//!   corridors, so no strip of wall is left at the far border;
//! - `rooms`: a lattice of rooms C wide (default 7, widened as a maze's
//!   corridors are) behind walls 1
//!   thick, each joined to a neighbour through a door of one cell along a
//!   spanning tree, and with probability D (default 0.3) through another
//!   (loops a patrol can use);
//! - `warehouse`: shelves 2 deep in rows along the width, aisles C wide
//!   between them (default 1), a cross aisle C wide every 12 columns and
//!   an aisle around the whole.

use rand::{Rng, RngCore};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::grid::keep_largest_component;
use crate::seeding::{Stream, indexed_rng};
use crate::{EnvError, Grid};

/// A family of generated maps.
#[derive(
    Debug,
    Clone,
    Copy,
    PartialEq,
    Eq,
    Hash,
    PartialOrd,
    Ord,
    Serialize,
    Deserialize,
    strum::Display,
    strum::EnumString,
    strum::VariantNames,
    strum::VariantArray,
    strum::IntoStaticStr
)]
#[serde(rename_all = "snake_case")]
#[strum(serialize_all = "snake_case")]
pub enum MapFamily {
    /// Rooms joined by one-cell doors.
    Rooms,
    /// Cellular-automaton caves.
    Caves,
    /// A perfect maze of corridors.
    Maze,
    /// Obstacles scattered uniformly.
    Random,
    /// Rows of shelves with aisles.
    Warehouse,
    /// An open floor with pillars.
    Open,
}

/// What a generated map is drawn from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MapSpec {
    /// The family.
    pub family: MapFamily,
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// The seed of the map's stream.
    pub seed: u64,
    /// The family's density (see the module docs); `None`: its default.
    pub density: Option<f64>,
    /// The family's corridor, aisle or room width; `None`: its default.
    pub corridor: Option<usize>,
}

/// The smallest side a generated map may have.
pub const MIN_SIDE: usize = 4;
/// The largest side a generated map may have.
pub const MAX_SIDE: usize = 4096;

impl MapFamily {
    /// The density a family draws with when none is given.
    pub fn default_density(self) -> f64 {
        match self {
            MapFamily::Open | MapFamily::Maze | MapFamily::Warehouse => 0.0,
            MapFamily::Random => 0.2,
            MapFamily::Caves => 0.45,
            MapFamily::Rooms => 0.3,
        }
    }

    /// The corridor (maze), room (rooms) or aisle (warehouse) width a family
    /// draws with when none is given; 0 where it has none.
    pub fn default_corridor(self) -> usize {
        match self {
            MapFamily::Maze => 3,
            MapFamily::Rooms => 7,
            MapFamily::Warehouse => 1,
            MapFamily::Open | MapFamily::Random | MapFamily::Caves => 0,
        }
    }
}

impl MapSpec {
    /// The spec's density and corridor, its family's defaults filled in,
    /// or an error naming what is out of range.
    fn parameters(&self) -> Result<(f64, usize), EnvError> {
        let bad = |what: String| Err(EnvError::Config(what));
        for (side, name) in [(self.width, "width"), (self.height, "height")] {
            if !(MIN_SIDE..=MAX_SIDE).contains(&side) {
                return bad(format!(
                    "a generated map's {name} must lie in {MIN_SIDE}..={MAX_SIDE}, got {side}"
                ));
            }
        }
        let density = self.density.unwrap_or(self.family.default_density());
        let limit = if self.family == MapFamily::Caves { 0.7 } else { 0.6 };
        if !(0.0..=limit).contains(&density) {
            return bad(format!("--density for {} must lie in [0, {limit}], got {density}", self.family));
        }
        let smaller = self.width.min(self.height);
        // A default too wide for a small map narrows to fit; a given one is refused.
        let corridor = self.corridor.unwrap_or(self.family.default_corridor().min(smaller - 2));
        if self.family.default_corridor() > 0 && corridor == 0 {
            return bad(format!("--corridor for {} must be at least 1", self.family));
        }
        if self.family.default_corridor() == 0 && self.corridor.is_some() {
            return bad(format!("--corridor applies to maze, rooms and warehouse, not {}", self.family));
        }
        if corridor + 2 > smaller && self.family.default_corridor() > 0 {
            return bad(format!(
                "--corridor {corridor} leaves no room for {} on a side of {smaller}",
                self.family
            ));
        }
        Ok((density, corridor))
    }

    /// The obstacle mask (row-major), before the largest component is kept.
    fn draw(&self, rng: &mut ChaCha8Rng) -> Result<Vec<bool>, EnvError> {
        let (density, corridor) = self.parameters()?;
        let (h, w) = (self.height, self.width);
        Ok(match self.family {
            MapFamily::Open => pillars(h, w, density, rng),
            MapFamily::Random => (0..h * w).map(|_| rng.random::<f64>() < density).collect(),
            MapFamily::Caves => caves(h, w, density, rng),
            MapFamily::Maze => maze(h, w, corridor, rng),
            MapFamily::Rooms => rooms(h, w, corridor, density, rng),
            MapFamily::Warehouse => warehouse(h, w, corridor),
        })
    }

    /// The map: its grid, free cells 4-connected (the largest component of
    /// the draw). A draw with no free cell at all (a dense `random` map of a
    /// few cells) is drawn again from the next sub-stream, up to 64 times.
    pub fn generate(&self) -> Result<Grid, EnvError> {
        for attempt in 0..64 {
            let mut rng = indexed_rng(self.seed, Stream::MapGen, attempt);
            let mut obstacle = self.draw(&mut rng)?;
            if keep_largest_component(self.height, self.width, &mut obstacle) {
                return Grid::from_obstacles(self.height, self.width, obstacle, &[])
                    .map_err(|e| EnvError::Config(e.to_string()));
            }
        }
        Err(EnvError::Config(format!(
            "{} at {}x{}: 64 draws gave no free cell",
            self.family, self.width, self.height
        )))
    }

    /// The map as section 1's text, a comment line saying how it was made.
    pub fn text(&self) -> Result<String, EnvError> {
        let grid = self.generate()?;
        let (density, corridor) = self.parameters()?;
        let mut made = format!(
            "; mvpm maps generate --family {} --size {}x{} --seed {} --density {density}",
            self.family, self.width, self.height, self.seed
        );
        if corridor > 0 {
            made.push_str(&format!(" --corridor {corridor}"));
        }
        Ok(format!("{made}\n; {} free cells of {}\n{}", grid.n_free(), grid.n_cells(), grid.to_text()))
    }
}

/// Single-cell pillars with probability `density`, none beside another (so
/// no pillar pair walls off a cell).
fn pillars(h: usize, w: usize, density: f64, rng: &mut ChaCha8Rng) -> Vec<bool> {
    let mut obstacle = vec![false; h * w];
    for r in 0..h {
        for c in 0..w {
            let draw = rng.random::<f64>() < density;
            let crowded = (r > 0 && c > 0 && obstacle[(r - 1) * w + c - 1])
                || (r > 0 && obstacle[(r - 1) * w + c])
                || (r > 0 && c + 1 < w && obstacle[(r - 1) * w + c + 1])
                || (c > 0 && obstacle[r * w + c - 1]);
            obstacle[r * w + c] = draw && !crowded;
        }
    }
    obstacle
}

fn caves(h: usize, w: usize, density: f64, rng: &mut ChaCha8Rng) -> Vec<bool> {
    let mut obstacle: Vec<bool> = (0..h * w).map(|_| rng.random::<f64>() < density).collect();
    for _ in 0..5 {
        let before = obstacle.clone();
        for r in 0..h {
            for c in 0..w {
                // Outside the map counts as rock, so caves close at the border.
                let mut rock = 0;
                for dr in -1i64..=1 {
                    for dc in -1i64..=1 {
                        let (rr, cc) = (r as i64 + dr, c as i64 + dc);
                        let outside = rr < 0 || cc < 0 || rr >= h as i64 || cc >= w as i64;
                        if outside || before[rr as usize * w + cc as usize] {
                            rock += 1;
                        }
                    }
                }
                obstacle[r * w + c] = rock >= 5;
            }
        }
    }
    obstacle
}

/// Cells of a lattice on one axis of `length` cells: walls 1 thick around
/// cells `side` wide, the length the lattice leaves over spread one cell at
/// a time over them (so no strip of wall is left at the far border).
/// (start, width) each.
fn lattice_axis(length: usize, side: usize) -> Vec<(usize, usize)> {
    let n = (length.saturating_sub(1) / (side + 1)).max(1);
    let leftover = length.saturating_sub(1).saturating_sub(n * (side + 1));
    let mut start = 1;
    (0..n)
        .map(|k| {
            let width = side + (k + 1) * leftover / n - k * leftover / n;
            let cell = (start, width);
            start += width + 1;
            cell
        })
        .collect()
}

/// A lattice of cells behind walls 1 thick.
struct Lattice {
    rows: Vec<(usize, usize)>,
    cols: Vec<(usize, usize)>,
    width: usize,
}

impl Lattice {
    fn new(h: usize, w: usize, side: usize) -> Lattice {
        Lattice { rows: lattice_axis(h, side), cols: lattice_axis(w, side), width: w }
    }

    /// Clears lattice cell (i, j).
    fn clear_cell(&self, obstacle: &mut [bool], i: usize, j: usize) {
        let ((r0, hr), (c0, wc)) = (self.rows[i], self.cols[j]);
        for r in r0..r0 + hr {
            for c in c0..c0 + wc {
                obstacle[r * self.width + c] = false;
            }
        }
    }

    /// Opens the wall between 4-neighbouring lattice cells `a` and `b`: the
    /// whole side (a maze's corridor), or one cell of it (a door) at
    /// `door` (taken modulo the side's length).
    fn open_wall(&self, obstacle: &mut [bool], a: (usize, usize), b: (usize, usize), door: Option<usize>) {
        let (i, j) = (a.0.min(b.0), a.1.min(b.1));
        let cells: Vec<(usize, usize)> = if a.0 != b.0 {
            let ((r0, hr), (c0, wc)) = (self.rows[i], self.cols[j]);
            let span: Vec<usize> = door.map_or_else(|| (0..wc).collect(), |d| vec![d % wc]);
            span.into_iter().map(|k| (r0 + hr, c0 + k)).collect()
        } else {
            let ((r0, hr), (c0, wc)) = (self.rows[i], self.cols[j]);
            let span: Vec<usize> = door.map_or_else(|| (0..hr).collect(), |d| vec![d % hr]);
            span.into_iter().map(|k| (r0 + k, c0 + wc)).collect()
        };
        for (r, c) in cells {
            obstacle[r * self.width + c] = false;
        }
    }
}

fn lattice_neighbours(i: usize, j: usize, rows: usize, cols: usize) -> Vec<(usize, usize)> {
    let mut out = Vec::with_capacity(4);
    if i > 0 {
        out.push((i - 1, j));
    }
    if i + 1 < rows {
        out.push((i + 1, j));
    }
    if j > 0 {
        out.push((i, j - 1));
    }
    if j + 1 < cols {
        out.push((i, j + 1));
    }
    out
}

/// A spanning tree of the lattice by recursive backtracking (iteratively):
/// the (cell, neighbour) pairs it joins.
fn spanning_tree(rows: usize, cols: usize, rng: &mut ChaCha8Rng) -> Vec<((usize, usize), (usize, usize))> {
    let mut seen = vec![false; rows * cols];
    let mut stack = vec![(0usize, 0usize)];
    seen[0] = true;
    let mut joined = Vec::new();
    while let Some(&(i, j)) = stack.last() {
        let fresh: Vec<(usize, usize)> =
            lattice_neighbours(i, j, rows, cols).into_iter().filter(|&(a, b)| !seen[a * cols + b]).collect();
        if fresh.is_empty() {
            stack.pop();
            continue;
        }
        let next = fresh[(rng.next_u64() % fresh.len() as u64) as usize];
        seen[next.0 * cols + next.1] = true;
        joined.push(((i, j), next));
        stack.push(next);
    }
    joined
}

fn maze(h: usize, w: usize, corridor: usize, rng: &mut ChaCha8Rng) -> Vec<bool> {
    let mut obstacle = vec![true; h * w];
    let lattice = Lattice::new(h, w, corridor);
    let (rows, cols) = (lattice.rows.len(), lattice.cols.len());
    for i in 0..rows {
        for j in 0..cols {
            lattice.clear_cell(&mut obstacle, i, j);
        }
    }
    for (a, b) in spanning_tree(rows, cols, rng) {
        lattice.open_wall(&mut obstacle, a, b, None);
    }
    obstacle
}

fn rooms(h: usize, w: usize, side: usize, loops: f64, rng: &mut ChaCha8Rng) -> Vec<bool> {
    let mut obstacle = vec![true; h * w];
    let lattice = Lattice::new(h, w, side);
    let (rows, cols) = (lattice.rows.len(), lattice.cols.len());
    for i in 0..rows {
        for j in 0..cols {
            lattice.clear_cell(&mut obstacle, i, j);
        }
    }
    let tree = spanning_tree(rows, cols, rng);
    for &(a, b) in &tree {
        let door = (rng.next_u64() % side as u64) as usize;
        lattice.open_wall(&mut obstacle, a, b, Some(door));
    }
    // Extra doors, each wall not on the tree with probability `loops`.
    for i in 0..rows {
        for j in 0..cols {
            for b in [(i + 1, j), (i, j + 1)] {
                if b.0 >= rows
                    || b.1 >= cols
                    || tree.iter().any(|&(x, y)| (x, y) == ((i, j), b) || (x, y) == (b, (i, j)))
                {
                    continue;
                }
                if rng.random::<f64>() < loops {
                    let door = (rng.next_u64() % side as u64) as usize;
                    lattice.open_wall(&mut obstacle, (i, j), b, Some(door));
                }
            }
        }
    }
    obstacle
}

fn warehouse(h: usize, w: usize, aisle: usize) -> Vec<bool> {
    const SHELF_DEPTH: usize = 2;
    const SECTION: usize = 12;
    let mut obstacle = vec![false; h * w];
    for r in aisle..h.saturating_sub(aisle) {
        // Rows of shelves: `SHELF_DEPTH` rows of shelf, `aisle` rows of aisle.
        let in_shelf = (r - aisle) % (SHELF_DEPTH + aisle) < SHELF_DEPTH;
        if !in_shelf {
            continue;
        }
        for c in aisle..w.saturating_sub(aisle) {
            // A cross aisle after every section of shelf.
            let cross = (c - aisle) % (SECTION + aisle) >= SECTION;
            obstacle[r * w + c] = !cross;
        }
    }
    obstacle
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use strum::VariantArray;

    fn spec(family: MapFamily, width: usize, height: usize, seed: u64) -> MapSpec {
        MapSpec { family, width, height, seed, density: None, corridor: None }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(48))]

        /// Whatever the family, size and seed: a map the loader accepts
        /// (its text parses back to the same grid: 4-connected, a free
        /// cell), the same bytes from the same arguments.
        #[test]
        fn every_generated_map_loads_and_repeats(
            family in prop::sample::select(MapFamily::VARIANTS.to_vec()),
            width in 8usize..90,
            height in 8usize..90,
            seed in any::<u64>(),
        ) {
            let spec = spec(family, width, height, seed);
            let text = spec.text().unwrap();
            let grid = Grid::parse(&text, "generated").unwrap();
            prop_assert_eq!((grid.height(), grid.width()), (height, width));
            prop_assert!(grid.n_free() > 0);
            prop_assert_eq!(spec.text().unwrap(), text);
        }
    }

    #[test]
    fn families_have_their_shapes() {
        let free = |s: MapSpec| s.generate().unwrap().n_free() as f64 / (s.width * s.height) as f64;
        assert_eq!(free(spec(MapFamily::Open, 40, 30, 1)), 1.0);
        let random = free(spec(MapFamily::Random, 64, 64, 1));
        assert!((0.6..0.85).contains(&random), "{random}");
        // A perfect maze of 3-wide corridors: a tree of corridors, so its
        // free share is about (3/4)² + walls opened.
        let maze = spec(MapFamily::Maze, 49, 49, 2).generate().unwrap();
        assert!(maze.n_free() > 49 * 49 / 2, "{}", maze.n_free());
        // Warehouse rows of shelves 2 deep with 1-wide aisles.
        let house = spec(MapFamily::Warehouse, 61, 31, 0).generate().unwrap();
        assert!(!house.is_free(1, 1) && house.is_free(0, 0) && house.is_free(3, 1));
        let other = MapSpec { seed: 9, ..spec(MapFamily::Caves, 50, 50, 8) };
        assert_ne!(other.text().unwrap(), spec(MapFamily::Caves, 50, 50, 8).text().unwrap(), "seeds differ");
    }

    #[test]
    fn out_of_range_parameters_are_refused_naming_them() {
        let err = |s: MapSpec| s.generate().unwrap_err().to_string();
        assert!(err(spec(MapFamily::Maze, 2, 40, 0)).contains("width must lie in 4..=4096"));
        assert!(
            err(MapSpec { density: Some(0.9), ..spec(MapFamily::Random, 20, 20, 0) }).contains("--density")
        );
        assert!(
            err(MapSpec { corridor: Some(0), ..spec(MapFamily::Maze, 20, 20, 0) }).contains("--corridor")
        );
        assert!(
            err(MapSpec { corridor: Some(2), ..spec(MapFamily::Caves, 20, 20, 0) }).contains("not caves")
        );
    }
}

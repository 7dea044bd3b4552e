//! Which cells an agent sees from each cell (SPEC §2), precomputed per map.

use crate::Grid;

/// The sensor footprint of every cell, as indices into the padded layout of
/// the information map, computed once per map and shared by environments.
#[derive(Debug, Clone)]
pub(crate) struct FootprintTable {
    /// `cells[starts[i]..starts[i + 1]]` is the footprint from map cell i.
    starts: Vec<u32>,
    cells: Vec<u32>,
    max_len: usize,
}

impl FootprintTable {
    /// Footprints of radius `radius`, clipped to the map; with `occlusion`,
    /// cells hidden behind obstacles are left out. `to_info` maps (row, col)
    /// to the information map's cell index.
    pub(crate) fn new(
        grid: &Grid,
        radius: u32,
        occlusion: bool,
        to_info: impl Fn(usize, usize) -> u32,
    ) -> Self {
        let r = radius as i32;
        let mut starts = Vec::with_capacity(grid.n_cells() + 1);
        let mut cells = Vec::new();
        let mut max_len = 0;
        starts.push(0);
        for cell in 0..grid.n_cells() as u32 {
            let (row, col) = grid.position(cell);
            if grid.is_free(row, col) {
                let before = cells.len();
                for dr in -r..=r {
                    for dc in -r..=r {
                        let Some((tr, tc)) = grid.neighbour(row, col, dr, dc) else { continue };
                        if occlusion && !line_of_sight(grid, (row, col), (tr, tc)) {
                            continue;
                        }
                        cells.push(to_info(tr, tc));
                    }
                }
                max_len = max_len.max(cells.len() - before);
            }
            starts.push(cells.len() as u32);
        }
        FootprintTable { starts, cells, max_len }
    }

    /// The footprint seen from map cell `cell` (empty on obstacles).
    #[inline]
    pub(crate) fn get(&self, cell: u32) -> &[u32] {
        let c = cell as usize;
        &self.cells[self.starts[c] as usize..self.starts[c + 1] as usize]
    }

    pub(crate) fn max_len(&self) -> usize {
        self.max_len
    }

    pub(crate) fn heap_bytes(&self) -> usize {
        (self.starts.capacity() + self.cells.capacity()) * size_of::<u32>()
    }
}

/// Whether the segment between the centres of `from` and `to` stays clear of
/// every obstacle cell in between. A segment that only grazes an obstacle's
/// corner or edge is clear: the obstacle must cut it over a positive length.
/// The end cells themselves never block, so an obstacle cell can be seen.
pub(crate) fn line_of_sight(grid: &Grid, from: (usize, usize), to: (usize, usize)) -> bool {
    let (r0, c0) = (from.0 as f64 + 0.5, from.1 as f64 + 0.5);
    let (dr, dc) = (to.0 as f64 - from.0 as f64, to.1 as f64 - from.1 as f64);
    let (row_lo, row_hi) = (from.0.min(to.0), from.0.max(to.0));
    let (col_lo, col_hi) = (from.1.min(to.1), from.1.max(to.1));
    for row in row_lo..=row_hi {
        for col in col_lo..=col_hi {
            if (row, col) == from || (row, col) == to || grid.is_free(row, col) {
                continue;
            }
            let (ry_lo, ry_hi) = slab(row as f64, r0, dr);
            let (rx_lo, rx_hi) = slab(col as f64, c0, dc);
            let lo = ry_lo.max(rx_lo).max(0.0);
            let hi = ry_hi.min(rx_hi).min(1.0);
            if lo < hi {
                return false;
            }
        }
    }
    true
}

/// The open parameter interval in which p + s·d lies strictly inside (lo, lo + 1).
fn slab(lo: f64, p: f64, d: f64) -> (f64, f64) {
    if d == 0.0 {
        if lo < p && p < lo + 1.0 { (f64::NEG_INFINITY, f64::INFINITY) } else { (1.0, 0.0) }
    } else {
        let (a, b) = ((lo - p) / d, (lo + 1.0 - p) / d);
        (a.min(b), a.max(b))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_wall_hides_what_is_behind_it() {
        let grid = Grid::parse(".....\n..#..\n.....\n", "t").unwrap();
        // From (1, 0) looking right along the row: the wall at (1, 2) hides (1, 3).
        assert!(line_of_sight(&grid, (1, 0), (1, 1)));
        assert!(line_of_sight(&grid, (1, 0), (1, 2)));
        assert!(!line_of_sight(&grid, (1, 0), (1, 3)));
        assert!(line_of_sight(&grid, (0, 0), (0, 4)));
    }

    #[test]
    fn grazing_a_corner_does_not_block() {
        // The segment (0, 0) -> (1, 3) passes exactly through the lattice point
        // (1, 2): it cuts cells (0, 1) and (1, 2) and only touches (1, 1).
        let grazed = Grid::parse("....\n.#..\n", "t").unwrap();
        assert!(line_of_sight(&grazed, (0, 0), (1, 3)));
        let cut = Grid::parse("....\n..#.\n", "t").unwrap();
        assert!(!line_of_sight(&cut, (0, 0), (1, 3)));
    }

    #[test]
    fn radius_one_occlusion_changes_nothing() {
        let grid = Grid::parse(".#.\n...\n#..\n", "t").unwrap();
        let index = |r: usize, c: usize| (r * grid.width() + c) as u32;
        let plain = FootprintTable::new(&grid, 1, false, index);
        let occluded = FootprintTable::new(&grid, 1, true, index);
        for cell in 0..grid.n_cells() as u32 {
            assert_eq!(plain.get(cell), occluded.get(cell));
        }
    }
}

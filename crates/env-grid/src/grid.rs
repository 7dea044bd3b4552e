//! The occupancy grid and its text format (SPEC §1).

use crate::{Action, ActionMask, MapError};

/// Maps larger than this are refused: cell indices are `u32` and the
/// per-environment state grows with the map.
pub const MAX_CELLS: usize = 1 << 24;

/// An H×W occupancy grid with its preferred start cells.
///
/// Immutable once built; environments share it. Cells are addressed by
/// `row * width + col` (0-indexed from the top-left).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Grid {
    height: usize,
    width: usize,
    obstacle: Vec<bool>,
    start_cells: Vec<u32>,
    free_cells: Vec<u32>,
    action_masks: Vec<ActionMask>,
}

impl Grid {
    /// Parses a map file's bytes: UTF-8 (a leading byte-order mark is
    /// skipped), else an error naming the line and column of the first
    /// invalid byte; then [`Grid::parse`].
    pub fn parse_bytes(bytes: &[u8], origin: &str) -> Result<Grid, MapError> {
        let bytes = bytes.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(bytes);
        match std::str::from_utf8(bytes) {
            Ok(text) => Grid::parse(text, origin),
            Err(e) => {
                let valid = &bytes[..e.valid_up_to()];
                let line = valid.iter().filter(|&&b| b == b'\n').count() + 1;
                let line_start = valid.iter().rposition(|&b| b == b'\n').map_or(0, |at| at + 1);
                // Columns count characters, as in every other map error.
                let column = String::from_utf8_lossy(&valid[line_start..]).chars().count() + 1;
                Err(MapError::InvalidUtf8 { origin: origin.into(), line, column })
            }
        }
    }

    /// Parses a map: section 1's text format (one line per row, `.` free,
    /// `#` obstacle, `S` preferred start cell; lines starting with `;` are
    /// comments, blank lines before the first row and after the last are
    /// skipped, a blank line between rows is an error, trailing whitespace
    /// is ignored), or a MovingAI benchmark map (SPEC §15: a `type` line,
    /// `height H`, `width W`, `map`, then H rows; `.` `G` `S` free, where a
    /// MovingAI `S` is swamp, not a start cell; `@` `O` `T` `W` obstacle).
    /// `origin` (a file name) prefixes every error message.
    pub fn parse(text: &str, origin: &str) -> Result<Grid, MapError> {
        let read = read(text, origin)?;
        read.build(origin)
    }

    /// [`Grid::parse`], keeping the largest 4-connected component of the
    /// free cells (the first in reading order among equals) where the map
    /// has several, the rest turned into obstacles: for a MovingAI map
    /// whose small islands a team could never reach.
    pub fn parse_largest_component(text: &str, origin: &str) -> Result<Grid, MapError> {
        let mut read = read(text, origin)?;
        keep_largest_component(read.height, read.width, &mut read.obstacle);
        read.build(origin)
    }

    /// A grid from an obstacle mask (row-major, `height * width` long) and
    /// start cells given as (row, col), validated like a parsed map.
    pub fn from_obstacles(
        height: usize,
        width: usize,
        obstacle: Vec<bool>,
        start_cells: &[(usize, usize)],
    ) -> Result<Grid, MapError> {
        let origin = "<grid>";
        if height == 0 || width == 0 || obstacle.len() != height * width {
            return Err(MapError::Empty { origin: origin.into(), line: 1 });
        }
        if obstacle.len() > MAX_CELLS {
            return Err(MapError::TooLarge { origin: origin.into(), height, width, max: MAX_CELLS });
        }
        let starts = start_cells.iter().map(|&(r, c)| (r * width + c) as u32).collect();
        Grid::build(height, width, obstacle, starts, origin, |row| row + 1)
    }

    fn build(
        height: usize,
        width: usize,
        obstacle: Vec<bool>,
        mut start_cells: Vec<u32>,
        origin: &str,
        line_of_row: impl Fn(usize) -> usize,
    ) -> Result<Grid, MapError> {
        let free_cells: Vec<u32> = (0..obstacle.len()).filter(|&i| !obstacle[i]).map(|i| i as u32).collect();
        if free_cells.is_empty() {
            return Err(MapError::NoFreeCell { origin: origin.into(), line: line_of_row(0), column: 1 });
        }
        start_cells.retain(|&s| (s as usize) < obstacle.len() && !obstacle[s as usize]);
        start_cells.sort_unstable();
        start_cells.dedup();

        let components = components(height, width, &obstacle);
        if components.len() > 1 {
            // Point at the first cell of the largest component but one, so the
            // message names a cell that cannot be reached from the bulk of the map.
            let mut sizes: Vec<usize> = components.iter().map(|c| c.1).collect();
            sizes.sort_unstable_by(|a, b| b.cmp(a));
            let mut by_size: Vec<&(u32, usize)> = components.iter().collect();
            by_size.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
            let (first_cell, size) = *by_size[1];
            let (row, col) = (first_cell as usize / width, first_cell as usize % width);
            return Err(MapError::Disconnected {
                origin: origin.into(),
                line: line_of_row(row),
                column: col + 1,
                sizes,
                size,
            });
        }

        let mut grid = Grid { height, width, obstacle, start_cells, free_cells, action_masks: Vec::new() };
        grid.action_masks = (0..grid.n_cells()).map(|i| grid.compute_mask(i / width, i % width)).collect();
        Ok(grid)
    }

    fn compute_mask(&self, row: usize, col: usize) -> ActionMask {
        let mut mask = ActionMask::STAY_ONLY;
        if self.obstacle[row * self.width + col] {
            return mask;
        }
        for action in &Action::ALL[1..] {
            let (dr, dc) = action.delta();
            let free_target = self.neighbour(row, col, dr, dc).is_some_and(|(r, c)| self.is_free(r, c));
            if free_target && self.corner_clear(row, col, dr, dc) {
                mask.insert(*action);
            }
        }
        mask
    }

    /// The cell at (row + dr, col + dc), free or not, if it lies inside the map.
    #[inline]
    pub fn neighbour(&self, row: usize, col: usize, dr: i32, dc: i32) -> Option<(usize, usize)> {
        let r = row.checked_add_signed(dr as isize)?;
        let c = col.checked_add_signed(dc as isize)?;
        (r < self.height && c < self.width).then_some((r, c))
    }

    /// The corner rule of diagonal moves (SPEC §2): a step by (dr, dc) from
    /// (row, col) cuts no obstacle's corner, i.e. when it is diagonal both
    /// orthogonal side cells are inside and free. Always true for straight steps.
    #[inline]
    pub fn corner_clear(&self, row: usize, col: usize, dr: i32, dc: i32) -> bool {
        let free = |dr, dc| self.neighbour(row, col, dr, dc).is_some_and(|(r, c)| self.is_free(r, c));
        dr == 0 || dc == 0 || (free(dr, 0) && free(0, dc))
    }

    /// Rows.
    pub fn height(&self) -> usize {
        self.height
    }

    /// Columns.
    pub fn width(&self) -> usize {
        self.width
    }

    /// Cells, free and obstacle (height × width).
    pub fn n_cells(&self) -> usize {
        self.height * self.width
    }

    /// Free cells.
    pub fn n_free(&self) -> usize {
        self.free_cells.len()
    }

    /// Whether (row, col) is inside the map and free.
    pub fn is_free(&self, row: usize, col: usize) -> bool {
        row < self.height && col < self.width && !self.obstacle[row * self.width + col]
    }

    /// Free cells in reading order, as `row * width + col`.
    pub fn free_cells(&self) -> &[u32] {
        &self.free_cells
    }

    /// The free `S` cells, in reading order.
    pub fn start_cells(&self) -> &[u32] {
        &self.start_cells
    }

    /// Row-major obstacle mask.
    pub fn obstacles(&self) -> &[bool] {
        &self.obstacle
    }

    /// The moves available from (row, col) (SPEC §2); only `Stay` on an obstacle.
    pub fn available(&self, row: usize, col: usize) -> ActionMask {
        self.action_masks[row * self.width + col]
    }

    /// The cell index an action leads to from `cell`; `None` if it is not available.
    pub fn apply(&self, cell: u32, action: Action) -> Option<u32> {
        let (row, col) = self.position(cell);
        if !self.available(row, col).contains(action) {
            return None;
        }
        let (dr, dc) = action.delta();
        Some(
            ((row as i64 + i64::from(dr)) as usize * self.width + (col as i64 + i64::from(dc)) as usize)
                as u32,
        )
    }

    /// (row, col) of a cell index.
    pub fn position(&self, cell: u32) -> (usize, usize) {
        (cell as usize / self.width, cell as usize % self.width)
    }

    /// The map in its text format, without comments.
    pub fn to_text(&self) -> String {
        let mut text = String::with_capacity(self.height * (self.width + 1));
        for row in 0..self.height {
            for col in 0..self.width {
                let i = row * self.width + col;
                text.push(if self.obstacle[i] {
                    '#'
                } else if self.start_cells.binary_search(&(i as u32)).is_ok() {
                    'S'
                } else {
                    '.'
                });
            }
            text.push('\n');
        }
        text
    }
}

fn read_section_1(text: &str, origin: &str) -> Result<Read, MapError> {
    let origin = origin.to_string();
    let mut obstacle = Vec::new();
    let mut start_cells = Vec::new();
    let mut row_lines = Vec::new();
    let mut width = 0;
    let mut last_line = 0;
    let mut blank_after_row = None;
    for (line_idx, raw) in text.lines().enumerate() {
        let line = line_idx + 1;
        last_line = line;
        let row = raw.trim_end();
        if row.starts_with(';') {
            continue;
        }
        if row.is_empty() {
            if !row_lines.is_empty() && blank_after_row.is_none() {
                blank_after_row = Some(line);
            }
            continue;
        }
        if let Some(blank) = blank_after_row {
            return Err(MapError::BlankLine { origin, line: blank });
        }
        let row_idx = row_lines.len();
        let mut n_cells = 0;
        for (col, ch) in row.chars().enumerate() {
            let blocked = match ch {
                '.' => false,
                '#' => true,
                'S' => {
                    start_cells.push((row_idx, col));
                    false
                }
                found => {
                    return Err(MapError::UnknownChar { origin, line, column: col + 1, found });
                }
            };
            obstacle.push(blocked);
            n_cells += 1;
        }
        if row_idx == 0 {
            width = n_cells;
        } else if n_cells != width {
            return Err(MapError::RaggedRow {
                origin,
                line,
                column: n_cells.min(width) + 1,
                found: n_cells,
                expected: width,
                first_line: row_lines[0],
            });
        }
        row_lines.push(line);
        if obstacle.len() > MAX_CELLS {
            return Err(MapError::TooLarge { origin, height: row_lines.len(), width, max: MAX_CELLS });
        }
    }
    if row_lines.is_empty() {
        return Err(MapError::Empty { origin, line: last_line.max(1) });
    }
    let height = row_lines.len();
    let start_cells = start_cells.iter().map(|&(r, c)| (r * width + c) as u32).collect();
    Ok(Read { height, width, obstacle, start_cells, row_lines })
}

/// A map read, before it is checked: its cells, start cells and the line
/// each row came from (for messages).
struct Read {
    height: usize,
    width: usize,
    obstacle: Vec<bool>,
    start_cells: Vec<u32>,
    row_lines: Vec<usize>,
}

impl Read {
    fn build(self, origin: &str) -> Result<Grid, MapError> {
        let Read { height, width, obstacle, start_cells, row_lines } = self;
        Grid::build(height, width, obstacle, start_cells, origin, |row| row_lines[row])
    }
}

/// Either format, told apart by a MovingAI map's first line (`type ...`).
fn read(text: &str, origin: &str) -> Result<Read, MapError> {
    match text.lines().find(|l| !l.trim().is_empty()) {
        Some(first) if first.trim_start().starts_with("type ") || first.trim() == "type" => {
            read_movingai(text, origin)
        }
        _ => read_section_1(text, origin),
    }
}

/// A MovingAI map: `type`, `height H`, `width W` and `map` lines, then H
/// rows of W cells.
fn read_movingai(text: &str, origin: &str) -> Result<Read, MapError> {
    let header = |line: usize, message: String| MapError::Header { origin: origin.into(), line, message };
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim_end()));
    let (mut height, mut width) = (None, None);
    let mut last = 0;
    loop {
        let Some((line, raw)) = lines.next() else {
            return Err(header(last.max(1), "no `map` line: the MovingAI header ends with `map`".into()));
        };
        last = line;
        let mut words = raw.split_whitespace();
        match (words.next(), words.next(), words.next()) {
            (Some("type"), Some(_), None) => {}
            (Some(key @ ("height" | "width")), Some(value), None) => {
                let n = value.parse::<usize>().ok().filter(|&n| n > 0).ok_or_else(|| {
                    header(line, format!("`{key} {value}`: a positive number of cells is expected"))
                })?;
                if key == "height" { height = Some(n) } else { width = Some(n) }
            }
            (Some("map"), None, None) => break,
            (None, _, _) => {}
            _ => {
                return Err(header(
                    line,
                    format!("`{raw}` is no MovingAI header line (type, height, width, map)"),
                ));
            }
        }
    }
    let (Some(height), Some(width)) = (height, width) else {
        return Err(header(last, "the header gives no `height` or no `width`".into()));
    };
    if height.saturating_mul(width) > MAX_CELLS {
        return Err(MapError::TooLarge { origin: origin.into(), height, width, max: MAX_CELLS });
    }
    let mut obstacle = Vec::with_capacity(height * width);
    let mut row_lines = Vec::with_capacity(height);
    for (line, row) in lines.by_ref() {
        if row_lines.len() == height {
            if row.is_empty() {
                continue;
            }
            return Err(header(line, format!("more rows than the header's height {height}")));
        }
        let mut n = 0;
        for (col, ch) in row.chars().enumerate() {
            obstacle.push(match ch {
                '.' | 'G' | 'S' => false,
                '@' | 'O' | 'T' | 'W' => true,
                found => {
                    return Err(MapError::UnknownMovingAi {
                        origin: origin.into(),
                        line,
                        column: col + 1,
                        found,
                    });
                }
            });
            n += 1;
        }
        if n != width {
            return Err(MapError::RaggedRow {
                origin: origin.into(),
                line,
                column: n.min(width) + 1,
                found: n,
                expected: width,
                first_line: row_lines.first().copied().unwrap_or(line),
            });
        }
        row_lines.push(line);
    }
    if row_lines.len() < height {
        return Err(header(
            last.max(row_lines.last().copied().unwrap_or(last)),
            format!("{} rows, but the header's height is {height}", row_lines.len()),
        ));
    }
    Ok(Read { height, width, obstacle, start_cells: Vec::new(), row_lines })
}

/// Keeps the largest 4-connected component of the free cells (the first in
/// reading order among equals), turning the rest into obstacles; false
/// when no cell is free.
pub(crate) fn keep_largest_component(h: usize, w: usize, obstacle: &mut [bool]) -> bool {
    let found = components(h, w, obstacle);
    let Some(&(keep, _)) = found.iter().max_by_key(|&&(first, size)| (size, std::cmp::Reverse(first))) else {
        return false;
    };
    // Flood the kept component from its first cell; everything else is blocked.
    let mut kept = vec![false; h * w];
    let mut stack = vec![keep as usize];
    kept[keep as usize] = true;
    while let Some(cell) = stack.pop() {
        let (r, c) = (cell / w, cell % w);
        let next = [
            (r > 0).then(|| cell - w),
            (r + 1 < h).then(|| cell + w),
            (c > 0).then(|| cell - 1),
            (c + 1 < w).then(|| cell + 1),
        ];
        for n in next.into_iter().flatten() {
            if !obstacle[n] && !kept[n] {
                kept[n] = true;
                stack.push(n);
            }
        }
    }
    for (cell, blocked) in obstacle.iter_mut().enumerate() {
        *blocked |= !kept[cell];
    }
    true
}

/// The 4-connected components of the free cells, each as (first cell in
/// reading order, size), in order of first cell.
fn components(height: usize, width: usize, obstacle: &[bool]) -> Vec<(u32, usize)> {
    let mut label = vec![false; obstacle.len()];
    let mut stack = Vec::new();
    let mut found = Vec::new();
    for start in 0..obstacle.len() {
        if obstacle[start] || label[start] {
            continue;
        }
        label[start] = true;
        stack.push(start);
        let mut size = 0;
        while let Some(i) = stack.pop() {
            size += 1;
            let (r, c) = (i / width, i % width);
            let mut visit = |j: usize| {
                if !obstacle[j] && !label[j] {
                    label[j] = true;
                    stack.push(j);
                }
            };
            if r > 0 {
                visit(i - width);
            }
            if r + 1 < height {
                visit(i + width);
            }
            if c > 0 {
                visit(i - 1);
            }
            if c + 1 < width {
                visit(i + 1);
            }
        }
        found.push((start as u32, size));
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn movingai_maps_load_with_their_characters() {
        let text = "type octile\nheight 4\nwidth 4\nmap\n....\n.G@S\n.TW.\n.O..\n";
        let grid = Grid::parse(text, "arena.map").unwrap();
        assert_eq!((grid.height(), grid.width(), grid.n_free()), (4, 4, 12));
        // A MovingAI `S` is swamp: free, and no start cell.
        assert!(grid.is_free(1, 3) && grid.start_cells().is_empty());
        assert!(!grid.is_free(1, 2) && !grid.is_free(2, 1) && !grid.is_free(2, 2) && !grid.is_free(3, 1));
        let err = |text: &str| Grid::parse(text, "m.map").unwrap_err().to_string();
        assert!(
            err("type octile\nheight 2\nwidth 2\nmap\n..\n.#\n")
                .contains("m.map:6:2: unknown character '#' in a MovingAI map")
        );
        assert!(err("type octile\nheight 2\nwidth 3\nmap\n..\n...\n").contains("m.map:5:3: row has 2 cells"));
        assert!(
            err("type octile\nheight 3\nwidth 2\nmap\n..\n..\n")
                .contains("2 rows, but the header's height is 3")
        );
        assert!(
            err("type octile\nheight x\nwidth 2\nmap\n").contains("m.map:2:1: MovingAI header: `height x`")
        );
        assert!(err("type octile\nwidth 2\nmap\n..\n").contains("no `height` or no `width`"));
        // Not 4-connected: refused as section 1's maps are, or cut to the largest part.
        let split = "type octile\nheight 2\nwidth 5\nmap\n..@..\n.@@@.\n";
        assert!(err(split).contains("free cells are not 4-connected"));
        let kept =
            Grid::parse_largest_component("type octile\nheight 2\nwidth 5\nmap\n..@.G\n.@@@.\n", "m.map")
                .unwrap();
        assert_eq!(kept.n_free(), 3);
        assert!(kept.is_free(0, 0) && !kept.is_free(0, 4), "the larger (first among equals) part stays");
    }

    #[test]
    fn parses_comments_starts_and_trailing_space() {
        let grid = Grid::parse("; a comment\n.S.  \n#..\n\n", "t.txt").unwrap();
        assert_eq!((grid.height(), grid.width()), (2, 3));
        assert_eq!(grid.start_cells(), &[1]);
        assert!(!grid.is_free(1, 0));
        assert_eq!(grid.n_free(), 5);
        assert_eq!(grid.to_text(), ".S.\n#..\n");
    }

    #[test]
    fn start_cells_on_later_rows_are_indexed_by_row() {
        let grid = Grid::parse("...\n..S\nS..\n", "t").unwrap();
        assert_eq!(grid.start_cells(), &[5, 6]);
    }

    #[test]
    fn blank_lines_between_rows_are_errors_and_bytes_are_checked() {
        let err = Grid::parse("....\n\n....\n....\n", "m.txt").unwrap_err();
        assert_eq!(err, MapError::BlankLine { origin: "m.txt".into(), line: 2 });
        assert!(err.to_string().starts_with("m.txt:2:1:"), "{err}");
        // Blank lines around the map, and comments between rows, are fine.
        let grid = Grid::parse("\n; c\n..\n; inside\n..\n\n\n", "m").unwrap();
        assert_eq!((grid.height(), grid.width()), (2, 2));
        let bom = Grid::parse_bytes(b"\xEF\xBB\xBF..\n..\n", "m").unwrap();
        assert_eq!(bom.n_free(), 4);
        let err = Grid::parse_bytes(b"..\n.\xFF\n", "bad.txt").unwrap_err();
        assert_eq!(err, MapError::InvalidUtf8 { origin: "bad.txt".into(), line: 2, column: 2 });
        assert!(err.to_string().contains("bad.txt:2:2"), "{err}");
    }

    #[test]
    fn errors_name_file_line_and_column() {
        let err = |text: &str| Grid::parse(text, "m.txt").unwrap_err().to_string();
        assert_eq!(err("...\n.x.\n"), "m.txt:2:2: unknown character 'x' (expected '.', '#' or 'S')");
        assert_eq!(err("; c\n...\n..\n"), "m.txt:3:3: row has 2 cells but the first row (line 2) has 3");
        assert_eq!(err("; only a comment\n"), "m.txt:1:1: empty map: no rows");
        assert_eq!(err(""), "m.txt:1:1: empty map: no rows");
        assert_eq!(err("##\n##\n"), "m.txt:1:1: map has no free cell");
        assert_eq!(
            err("..#.\n..#.\n###.\n"),
            "m.txt:1:4: free cells are not 4-connected: 2 components of sizes 4, 3 (this cell is in the one of 3)"
        );
    }

    #[test]
    fn diagonal_moves_need_both_sides_free() {
        let grid = Grid::parse("..\n#.\n", "t").unwrap();
        let mask = grid.available(0, 0);
        assert!(mask.contains(Action::Right));
        assert!(!mask.contains(Action::DownRight));
        assert!(!mask.contains(Action::Down));
        assert!(!mask.contains(Action::Up));
        assert!(mask.contains(Action::Stay));
        assert_eq!(grid.apply(0, Action::Right), Some(1));
        assert_eq!(grid.apply(0, Action::DownRight), None);
    }
}

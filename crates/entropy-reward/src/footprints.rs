//! [`Footprints`]: what each agent sees in one step, as flat cell indices.

/// The cells each agent sees in one step, agent after agent (compressed rows).
///
/// A footprint is a set: one agent lists a cell at most once. Different agents
/// may list the same cell.
#[derive(Debug, Clone, Default)]
pub struct Footprints {
    cells: Vec<u32>,
    ends: Vec<u32>,
}

impl Footprints {
    /// Room for `n_agents` footprints of up to `cells_per_agent` cells, so
    /// that filling them never allocates.
    pub fn with_capacity(n_agents: usize, cells_per_agent: usize) -> Self {
        Footprints {
            cells: Vec::with_capacity(n_agents * cells_per_agent),
            ends: Vec::with_capacity(n_agents),
        }
    }

    /// Forgets every footprint, keeping the room.
    pub fn clear(&mut self) {
        self.cells.clear();
        self.ends.clear();
    }

    /// Appends the footprint of the next agent.
    pub fn push_agent(&mut self, cells: &[u32]) {
        self.cells.extend_from_slice(cells);
        self.ends.push(self.cells.len() as u32);
    }

    /// Footprints pushed so far.
    pub fn n_agents(&self) -> usize {
        self.ends.len()
    }

    /// The cells agent `agent_idx` sees.
    pub fn agent(&self, agent_idx: usize) -> &[u32] {
        let start = if agent_idx == 0 { 0 } else { self.ends[agent_idx - 1] as usize };
        &self.cells[start..self.ends[agent_idx] as usize]
    }

    /// Every listed cell, agent after agent, repeats included.
    pub fn all_cells(&self) -> &[u32] {
        &self.cells
    }
}

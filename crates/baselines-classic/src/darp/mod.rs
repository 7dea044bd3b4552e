//! DARP area division (Kapoutsis et al. 2017) with one Spanning Tree
//! Coverage cycle (Gabriely & Rimon 2003) per region.
//!
//! # Units and groups
//!
//! The map is tiled into units ([`Tiling`]), each visited at one viewpoint:
//! for `darp` (SPEC §14) the (2r+1)×(2r+1) sensing blocks of a radius-r
//! sensor, seen whole from their centres, so a lap of a region takes
//! (2r+1) steps per block instead of one per cell; for `darp-cell` (SPEC
//! §10's variant, kept for comparison) the map cells themselves. Units are
//! grouped 2×2 ([`MegaGrid`]); a group is usable when all four of its units
//! have viewpoints. DARP divides the largest 4-connected component of
//! usable groups among the agents; each agent's region is covered by
//! circumnavigating a spanning tree of its groups on the unit grid, a closed
//! loop through every unit of the region, moving viewpoint to viewpoint
//! (neighbouring blocks' centres are 2r+1 straight moves apart; other
//! viewpoints are joined by shortest paths).
//!
//! # Cells lost to coarse graining
//!
//! Free cells outside that component (in blocks that no one cell sees whole,
//! in groups holding such a block or an obstacle cell for `darp-cell`, on
//! the odd last row or column of units, in small pockets, along corridors
//! narrower than a block) are still seen: every free
//! cell that no agent's cycle sees is attached to the route whose cells are
//! nearest to it (a breadth-first search over legal moves from all routes at
//! once), and that route makes a detour there and back at the attachment
//! point, in cycle order. Agents without a region (more agents than usable
//! mega cells, or a map of one-cell corridors with none) share one tour
//! instead: the Euler tour of a spanning tree of the free cells, pruned of
//! the leaves the rest of the tree sees, cut into one piece per agent, each
//! entered at its nearer end and walked forth and back (on a 49 × 49 maze of
//! one-cell corridors each agent doing the whole tour on its own saw 63 %
//! of the cells in T = 1000, the pieces see all of them; `tests/mazes.rs`). Because every free cell is
//! either seen from a viewpoint on some route or attached to one by a
//! detour, a lap of the routes sees the whole map, on any map
//! (`tests/any_map.rs`: random caves, perfect mazes of 1- and 2-wide
//! corridors, rooms with doors, scattered obstacles). Each route is a closed walk of
//! legal moves, followed forever, so the planner is persistent and never
//! deadlocks.
//!
//! # The division
//!
//! E_i(x) starts as the geodesic distance (breadth-first over legal moves on
//! the map, not Euclidean, which fails on cluttered maps) from agent i's
//! origin mega cell to x. Each iteration assigns every mega cell to the
//! agent with the smallest E_i, then updates
//! E_i ← E_i · m_i · C_i · rnd with the balance term
//! m_i = 1 + c·(k_i/f − 1) (k_i the region's size, f the fair share;
//! exactly 1 for a region at its share), the connectivity matrix C_i (1 for a
//! connected region, else the min-max normalised difference of the distances
//! to the component holding the agent and to its other components, in
//! [1 − 0.01, 1 + 0.01], as in the reference) and a random factor within
//! ±10⁻⁴; all E are renormalised by their maximum every iteration so they
//! never overflow. It stops when every region is connected and the largest
//! and smallest regions differ by at most the threshold, which starts at
//! max(1, 1% of the cells) and is relaxed by one cell every
//! [`DarpParams::relax_every`] iterations. After
//! [`DarpParams::max_iterations`] it stops anyway and reports
//! `converged: false` (on map3 this happens for about one start in six with
//! 6 or 9 agents, when several agents start in one room). It then falls back
//! to the best assignment it saw, judged after making every region
//! connected (each stray component goes to the smallest region it touches),
//! and balances that by moving boundary mega cells from larger regions to
//! smaller neighbours while every region stays connected. Keeping the raw
//! best assignment instead left regions of 7 to 176 mega cells on one such
//! start, and loops too long for map3's T = 400.

mod division;
mod stc;
mod units;

pub(crate) use division::region_components;
pub use division::{DarpOutcome, DarpParams, divide, grow, spread_seeds};
pub(crate) use stc::origins;
pub use stc::stc_cycle;
pub use units::{MegaGrid, Tiling};

//! Scenarios: (start, goal) pairs on a map, sampled from a seed or read from `.scen` files.

use crate::grid::{Cell, CornerRule, Grid};
use crate::planner;
use rand::Rng;

/// A start and a goal on one map, with the optimal length when known.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Task {
    pub start: Cell,
    pub goal: Cell,
}

/// A random task: the goal uniform over free cells, the start uniform over the free cells
/// connected to it at octile distance at least `min_distance`. `None` when there is no such
/// pair after a few tries.
pub fn random_task<R: Rng>(
    grid: &Grid,
    rule: CornerRule,
    min_distance: f64,
    rng: &mut R,
) -> Option<Task> {
    let free: Vec<Cell> = grid.free_cells().collect();
    if free.len() < 2 {
        return None;
    }
    for _ in 0..20 {
        let goal = free[rng.random_range(0..free.len())];
        let reach = planner::flood(grid, goal, rule);
        let starts: Vec<Cell> = free
            .iter()
            .copied()
            .filter(|&c| c != goal && reach[grid.index(c)] && c.octile(goal) >= min_distance)
            .collect();
        if !starts.is_empty() {
            let start = starts[rng.random_range(0..starts.len())];
            return Some(Task { start, goal });
        }
    }
    None
}

/// How much longer a way of length `optimal` is than the straight line of length `straight`
/// (the octile distance between its ends): 1 when nothing stands in the way, and 1 when the
/// ends coincide.
///
/// ```
/// use goselo::{scenarios::detour, Cell};
/// assert_eq!(detour(20.0, Cell::new(0, 0).octile(Cell::new(10, 0))), 2.0);
/// assert_eq!(detour(0.0, 0.0), 1.0);
/// ```
pub fn detour(optimal: f64, straight: f64) -> f64 {
    if straight > 0.0 {
        // A path can be no shorter than the straight line; a sum of many √2 steps can come
        // out a few ulps below the octile distance, which would put it below every band.
        (optimal / straight).max(1.0)
    } else {
        1.0
    }
}

/// A deterministic far-apart pair: the start is the free cell nearest the top-left corner, the
/// goal the cell connected to it nearest the bottom-right corner.
pub fn far_pair(grid: &Grid, rule: CornerRule) -> Option<(Cell, Cell)> {
    let corner = |c: Cell, x: u32, y: u32| c.octile(Cell::new(x, y));
    let start = grid
        .free_cells()
        .min_by(|a, b| corner(*a, 0, 0).total_cmp(&corner(*b, 0, 0)))?;
    let reach = planner::flood(grid, start, rule);
    let (w, h) = (grid.width() - 1, grid.height() - 1);
    let goal = grid
        .free_cells()
        .filter(|&c| reach[grid.index(c)] && c != start)
        .min_by(|a, b| corner(*a, w, h).total_cmp(&corner(*b, w, h)))?;
    Some((start, goal))
}

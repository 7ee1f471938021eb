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
        let starts: Vec<Cell> = connected(grid, goal, rule)
            .into_iter()
            .filter(|c| c.octile(goal) >= min_distance)
            .collect();
        if !starts.is_empty() {
            let start = starts[rng.random_range(0..starts.len())];
            return Some(Task { start, goal });
        }
    }
    None
}

/// A random goal for a robot at `from`: uniform over the free cells connected to it at
/// octile distance at least `min_distance`, or, where none is that far, over all the cells
/// connected to it. `None` when no other cell is (the robot is walled in alone, or `from` is
/// an obstacle).
///
/// ```
/// use goselo::{generate::rng, scenarios::random_goal, Cell, CornerRule, Grid};
/// let grid = Grid::new(16, 16).unwrap();
/// let goal = random_goal(&grid, Cell::new(0, 0), CornerRule::NoCut, 8.0, &mut rng(3)).unwrap();
/// assert!(goal.octile(Cell::new(0, 0)) >= 8.0);
/// ```
pub fn random_goal<R: Rng>(
    grid: &Grid,
    from: Cell,
    rule: CornerRule,
    min_distance: f64,
    rng: &mut R,
) -> Option<Cell> {
    if grid.is_blocked(from) {
        return None;
    }
    let connected = connected(grid, from, rule);
    let far: Vec<Cell> = connected
        .iter()
        .copied()
        .filter(|c| c.octile(from) >= min_distance)
        .collect();
    let pool = if far.is_empty() { &connected } else { &far };
    if pool.is_empty() {
        return None;
    }
    Some(pool[rng.random_range(0..pool.len())])
}

/// The free cells other than `from` that a robot at `from` can reach, in row-major order.
fn connected(grid: &Grid, from: Cell, rule: CornerRule) -> Vec<Cell> {
    let reach = planner::flood(grid, from, rule);
    grid.free_cells()
        .filter(|&c| c != from && reach[grid.index(c)])
        .collect()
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

/// A deterministic far-apart pair: the start is the free cell nearest the top-left corner that
/// has a legal move (moves go both ways, so a cell without one is cut off alone), the goal the
/// cell connected to it nearest the bottom-right corner. None when no free cell has a move.
pub fn far_pair(grid: &Grid, rule: CornerRule) -> Option<(Cell, Cell)> {
    let corner = |c: Cell, x: u32, y: u32| c.octile(Cell::new(x, y));
    let start = grid
        .free_cells()
        .filter(|&c| grid.moves(c, rule).next().is_some())
        .min_by(|a, b| corner(*a, 0, 0).total_cmp(&corner(*b, 0, 0)))?;
    let reach = planner::flood(grid, start, rule);
    let (w, h) = (grid.width() - 1, grid.height() - 1);
    let goal = grid
        .free_cells()
        .filter(|&c| reach[grid.index(c)] && c != start)
        .min_by(|a, b| corner(*a, w, h).total_cmp(&corner(*b, w, h)))?;
    Some((start, goal))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::generate::rng;

    /// A 20×10 map split by a full wall at x = 10: the left half cannot reach the right.
    fn halves() -> Grid {
        crate::grid::walled_map(20, 10, 10, 10)
    }

    #[test]
    fn a_far_pair_starts_at_the_corner_cell_that_can_move_and_ends_far_in_its_region() {
        let g = halves();
        assert_eq!(
            far_pair(&g, CornerRule::NoCut),
            Some((Cell::new(0, 0), Cell::new(9, 9))),
            "the left half: its corner cells"
        );
        // The top-left cell walled off alone (a one-cell pocket, as game maps have): the pair
        // is the next nearest cell's, not none ("no two connected free cells").
        let mut g = Grid::new(6, 4).unwrap();
        for c in [(1, 0), (0, 1), (1, 1)] {
            g.set_blocked(Cell::new(c.0, c.1), true);
        }
        assert_eq!(
            far_pair(&g, CornerRule::NoCut),
            Some((Cell::new(2, 0), Cell::new(5, 3)))
        );
        // Every free cell alone (a chequerboard, no corner cutting): none.
        let mut g = Grid::new(4, 4).unwrap();
        for y in 0..4 {
            for x in 0..4 {
                g.set_blocked(Cell::new(x, y), (x + y) % 2 == 1);
            }
        }
        assert_eq!(far_pair(&g, CornerRule::NoCut), None);
        assert!(
            far_pair(&g, CornerRule::Cut).is_some(),
            "diagonals join them"
        );
    }

    #[test]
    fn a_random_goal_is_connected_far_enough_and_repeats_with_its_seed() {
        let g = halves();
        let from = Cell::new(2, 5);
        let draw = |seed| random_goal(&g, from, CornerRule::NoCut, 5.0, &mut rng(seed)).unwrap();
        let goals: Vec<Cell> = (0..50).map(draw).collect();
        for c in &goals {
            assert!(c.x < 10, "{c:?} is beyond the wall");
            assert!(g.is_free(*c) && c.octile(from) >= 5.0, "{c:?}");
        }
        assert_eq!(goals, (0..50).map(draw).collect::<Vec<_>>(), "same seeds");
        let distinct: std::collections::HashSet<_> = goals.iter().collect();
        assert!(distinct.len() > 10, "{} distinct goals", distinct.len());
    }

    #[test]
    fn a_random_goal_comes_nearer_when_none_is_far_and_none_when_walled_in() {
        let mut g = Grid::new(10, 10).unwrap();
        // A 2×1 pocket at (1..=2, 1), walled all round.
        for y in 0..3 {
            for x in 0..4 {
                if y != 1 || x == 0 || x == 3 {
                    g.set_blocked(Cell::new(x, y), true);
                }
            }
        }
        let goal = random_goal(&g, Cell::new(1, 1), CornerRule::Cut, 5.0, &mut rng(1));
        assert_eq!(goal, Some(Cell::new(2, 1)), "the only other cell");
        g.set_blocked(Cell::new(2, 1), true);
        assert_eq!(
            random_goal(&g, Cell::new(1, 1), CornerRule::Cut, 5.0, &mut rng(1)),
            None
        );
        assert_eq!(
            random_goal(&g, Cell::new(0, 0), CornerRule::Cut, 1.0, &mut rng(1)),
            None,
            "from an obstacle"
        );
    }
}

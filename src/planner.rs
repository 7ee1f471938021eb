//! The expert planner: Dijkstra from the goal over the whole grid (the cost-to-go of every cell
//! and the best move from any cell) and A* for one query, under either corner rule.
//!
//! Both corner rules give a symmetric move relation (a move from `a` to `b` is legal exactly
//! when the move back is), so the distance from the goal equals the distance to the goal.
//!
//! The whole-grid Dijkstra runs on flat arrays with a bucket queue; A* uses the `pathfinding`
//! crate. The benchmark (`goselo bench --with-crate`) times both this Dijkstra and
//! `pathfinding::dijkstra_all` on the same maps: the crate's hash-map version measured 7–18×
//! slower on 32² to 1024² maps (and this one with a binary heap 2.0–2.7× slower), which is why
//! the whole-grid field is hand-written. After an edit a field is repaired where the edit
//! changed it ([`CostField::repair`], in planner/repair.rs), not searched again.

use crate::grid::{Cell, CornerRule, Dir, Grid};
use std::f64::consts::SQRT_2;

mod repair;
pub use repair::{Repair, GIVE_UP_SHARE};

/// Cost-to-go of every cell to one goal.
#[derive(Clone, Debug)]
pub struct CostField {
    width: u32,
    height: u32,
    goal: Cell,
    rule: CornerRule,
    dist: Vec<f64>,
}

impl CostField {
    /// Dijkstra from `goal` over every cell reachable from it. A blocked or outside goal gives
    /// a field where every cell is unreachable.
    pub fn new(grid: &Grid, goal: Cell, rule: CornerRule) -> CostField {
        Self::search(grid, goal, rule, None)
    }

    /// Dijkstra from `goal` that may stop as soon as `stop` is settled: `distance(stop)` is
    /// exact, other cells may be unsettled (infinite or an upper bound).
    pub fn until(grid: &Grid, goal: Cell, rule: CornerRule, stop: Cell) -> CostField {
        Self::search(grid, goal, rule, Some(stop))
    }

    /// Dijkstra with a bucket queue: bucket `k` holds the cells whose tentative cost lies in
    /// `[k, k + 1)`. Every move costs at least 1, so when bucket `k` is reached its cells are
    /// final (the cell before one on a shortest way costs at least 1 less, so it lay in an
    /// earlier bucket and has been relaxed), and they relax cells only into buckets `k + 1`
    /// and `k + 2` (a move costs less than 2): three buckets, used in turn, are the whole
    /// queue. Each cost is the same sum of the same float steps as a binary heap's Dijkstra
    /// gives (a test checks it bit for bit), at O(1) a queue operation.
    fn search(grid: &Grid, goal: Cell, rule: CornerRule, stop: Option<Cell>) -> CostField {
        let (w, h) = (grid.width() as usize, grid.height() as usize);
        let mut field = CostField {
            width: grid.width(),
            height: grid.height(),
            goal,
            rule,
            dist: vec![f64::INFINITY; grid.len()],
        };
        if grid.is_blocked(goal) {
            return field;
        }
        let stop = stop.filter(|&s| grid.contains(s)).map(|s| grid.index(s));
        let dist = &mut field.dist;
        let blocked = grid.cells();
        let cut = rule == CornerRule::Cut;
        let mut settled = vec![false; grid.len()];
        let mut buckets: [Vec<usize>; 3] = Default::default();
        let gi = grid.index(goal);
        dist[gi] = 0.0;
        buckets[0].push(gi);
        let mut k = 0;
        while buckets.iter().any(|b| !b.is_empty()) {
            let mut cells = std::mem::take(&mut buckets[k % 3]);
            for &i in &cells {
                if std::mem::replace(&mut settled[i], true) {
                    continue;
                }
                if Some(i) == stop {
                    return field;
                }
                let d = dist[i];
                for (legal, j, cost) in moves_from(blocked, w, h, cut, i) {
                    let nd = d + cost;
                    if legal && nd < dist[j] {
                        dist[j] = nd;
                        buckets[nd as usize % 3].push(j);
                    }
                }
            }
            // Nothing was pushed into this bucket meanwhile (costs rise by at least 1).
            cells.clear();
            buckets[k % 3] = cells;
            k += 1;
        }
        field
    }

    pub fn goal(&self) -> Cell {
        self.goal
    }

    pub fn rule(&self) -> CornerRule {
        self.rule
    }

    /// The cost-to-go of a cell (`f64::INFINITY` when unreachable or outside).
    pub fn distance(&self, c: Cell) -> f64 {
        if c.x < self.width && c.y < self.height {
            self.dist[c.y as usize * self.width as usize + c.x as usize]
        } else {
            f64::INFINITY
        }
    }

    /// Whether the goal can be reached from `c`.
    pub fn reachable(&self, c: Cell) -> bool {
        self.distance(c).is_finite()
    }

    /// `step cost + cost-to-go` for each legal move from `c` (infinite for illegal moves).
    pub fn move_costs(&self, grid: &Grid, c: Cell) -> [f64; 8] {
        let mut out = [f64::INFINITY; 8];
        for (d, n) in grid.moves(c, self.rule) {
            out[d.index()] = d.cost() + self.distance(n);
        }
        out
    }

    /// The optimal moves from `c`, by direction index: the legal moves whose step cost +
    /// cost-to-go is within 1e-9 of the best (none at the goal or where it is unreachable).
    pub fn optimal_moves(&self, grid: &Grid, c: Cell) -> [bool; 8] {
        let mut out = [false; 8];
        if c == self.goal || !self.reachable(c) {
            return out;
        }
        let costs = self.move_costs(grid, c);
        let best = costs.iter().copied().fold(f64::INFINITY, f64::min);
        for (o, v) in out.iter_mut().zip(costs) {
            *o = v.is_finite() && v <= best + 1e-9;
        }
        out
    }

    /// The best move from `c`: the legal neighbour minimising step cost + cost-to-go (the first
    /// direction in index order on ties). `None` at the goal or where the goal is unreachable.
    pub fn best_move(&self, grid: &Grid, c: Cell) -> Option<Dir> {
        let optimal = self.optimal_moves(grid, c);
        Dir::ALL.into_iter().find(|d| optimal[d.index()])
    }

    /// The optimal path from `start` to the goal (both included), if the goal is reachable.
    pub fn path(&self, grid: &Grid, start: Cell) -> Option<Vec<Cell>> {
        if !self.reachable(start) {
            return None;
        }
        let mut path = vec![start];
        let mut c = start;
        while c != self.goal {
            let d = self.best_move(grid, c)?;
            c = grid.neighbour(c, d)?;
            path.push(c);
            if path.len() > grid.len() {
                return None;
            }
        }
        Some(path)
    }
}

/// The legal moves from cell `i` of a row-major map `blocked` of width `w` and height `h`,
/// diagonals cutting corners where `cut`, as `Grid::step` has them: each as whether it is
/// legal, the target's index and the step's cost (the straight four first). Flat indices,
/// no `Cell`s: the searches' inner loop.
#[inline(always)]
pub(crate) fn moves_from(
    blocked: &[bool],
    w: usize,
    h: usize,
    cut: bool,
    i: usize,
) -> [(bool, usize, f64); 8] {
    let (x, y) = (i % w, i / w);
    let (west, east, north, south) = (x > 0, x + 1 < w, y > 0, y + 1 < h);
    let (we, ea) = (i.wrapping_sub(1), i + 1);
    let (no, so) = (i.wrapping_sub(w), i + w);
    let open = |inside: bool, j: usize| inside && !blocked[j];
    let (fw, fe, fn_, fs) = (
        open(west, we),
        open(east, ea),
        open(north, no),
        open(south, so),
    );
    // A diagonal move needs its target free and, without corner cutting, both straight
    // cells beside it.
    let diag = |a: bool, b: bool, inside: bool, j: usize| {
        (inside && (cut || (a && b)) && !blocked[j], j, SQRT_2)
    };
    [
        (fw, we, 1.0),
        (fe, ea, 1.0),
        (fn_, no, 1.0),
        (fs, so, 1.0),
        diag(fn_, fw, north && west, no.wrapping_sub(1)),
        diag(fn_, fe, north && east, no.wrapping_add(1)),
        diag(fs, fw, south && west, so.wrapping_sub(1)),
        diag(fs, fe, south && east, so.wrapping_add(1)),
    ]
}

/// Length of a path of 8-neighbour moves (1 straight, sqrt(2) diagonal).
pub fn path_length(path: &[Cell]) -> f64 {
    path.windows(2)
        .map(|w| {
            if w[0].x != w[1].x && w[0].y != w[1].y {
                std::f64::consts::SQRT_2
            } else {
                1.0
            }
        })
        .sum()
}

/// A* for one query with the octile heuristic (the `pathfinding` crate). Returns the path
/// (start and goal included) and its length.
///
/// ```
/// use goselo::{Cell, CornerRule, Grid};
/// let g = Grid::new(5, 5).unwrap();
/// let (path, len) = goselo::planner::astar(&g, Cell::new(0, 0), Cell::new(4, 2), CornerRule::NoCut).unwrap();
/// assert_eq!(path.len(), 5);
/// assert!((len - (2.0 + 2.0 * 2f64.sqrt())).abs() < 1e-9);
/// ```
pub fn astar(grid: &Grid, start: Cell, goal: Cell, rule: CornerRule) -> Option<(Vec<Cell>, f64)> {
    if grid.is_blocked(start) || grid.is_blocked(goal) {
        return None;
    }
    // Costs in fixed point (1e-9 cells) so that they are `Ord`; exact to far below 1e-4 for
    // any path on a 4096² grid.
    const SCALE: f64 = 1e9;
    let straight = SCALE as u64;
    let diagonal = (std::f64::consts::SQRT_2 * SCALE).round() as u64;
    let (path, _) = pathfinding::directed::astar::astar(
        &start,
        |&c| {
            grid.moves(c, rule)
                .map(|(d, n)| (n, if d.is_diagonal() { diagonal } else { straight }))
                .collect::<Vec<_>>()
        },
        |&c| (c.octile(goal) * SCALE).floor() as u64,
        |&c| c == goal,
    )?;
    let len = path_length(&path);
    Some((path, len))
}

/// The cells connected to `from` (row-major flags): a flat breadth-first flood fill, O(cells).
///
/// It works on row-major indices and the grid's flags directly rather than through
/// [`Grid::moves`], and reaches the same cells: a straight move needs its target free; a
/// diagonal one under [`CornerRule::Cut`] too, and under [`CornerRule::NoCut`] also both
/// orthogonal neighbours, through either of which two straight moves reach its target, so
/// that without corner cutting the straight moves alone connect the same cells.
pub fn flood(grid: &Grid, from: Cell, rule: CornerRule) -> Vec<bool> {
    let mut seen = vec![false; grid.len()];
    if grid.is_free(from) {
        let i = grid.index(from);
        seen[i] = true;
        spread(grid, &mut seen, vec![i], rule);
    }
    seen
}

/// The eight cells around `c`, in turn round it in the order of [`Dir::ALL`] (E, SE, S, …, NE:
/// the straight neighbours at even places), `None` outside the grid.
fn ring(grid: &Grid, c: Cell) -> [Option<Cell>; 8] {
    Dir::ALL.map(|d| grid.neighbour(c, d))
}

/// Grows `seen`, a set [`flood`] made (closed under the moves), after the cell `freed` became
/// free: the cells now connected to it. Only the newly connected cells are visited.
///
/// Every move that freeing a cell makes legal starts or ends within one cell of it, so the
/// set's cells there are the only ones the new cells can be reached from.
pub fn flood_after_freeing(grid: &Grid, seen: &mut [bool], freed: Cell, rule: CornerRule) {
    let seeds = ring(grid, freed)
        .into_iter()
        .flatten()
        .map(|c| grid.index(c))
        .filter(|&i| seen[i])
        .collect();
    spread(grid, seen, seeds, rule);
}

/// Whether blocking the free cell `c` leaves every other cell connected as before: true when
/// the cells one move from `c` stay connected to each other through the cells around it.
/// Then a path through `c` can go round it. A false answer means only that this local test
/// cannot tell.
///
/// Connected means 4-connected without corner cutting (the straight moves connect the same
/// cells, [`flood`]) and 8-connected with it. Around `c`, two cells next to each other in
/// turn are 4-adjacent; with corner cutting the straight neighbours two apart in turn (N and
/// E, say) are adjacent too.
pub fn blocking_keeps_connected(grid: &Grid, c: Cell, rule: CornerRule) -> bool {
    let free = ring(grid, c).map(|n| n.is_some_and(|n| grid.is_free(n)));
    let cut = rule == CornerRule::Cut;
    // The cells one move from c: the straight neighbours (even places), and with corner
    // cutting the diagonal ones too.
    let Some(first) = (0..8).find(|&k| free[k] && (cut || k % 2 == 0)) else {
        return true;
    };
    // The cells around c connected to the first, by a search over the eight.
    let mut reached = [false; 8];
    reached[first] = true;
    let mut stack = vec![first];
    while let Some(k) = stack.pop() {
        let two_apart = cut && k % 2 == 0;
        let next = [(k + 1) % 8, (k + 7) % 8, (k + 2) % 8, (k + 6) % 8];
        for (m, n) in next.into_iter().enumerate() {
            if (m < 2 || two_apart) && free[n] && !reached[n] {
                reached[n] = true;
                stack.push(n);
            }
        }
    }
    (0..8).all(|k| !free[k] || !(cut || k % 2 == 0) || reached[k])
}

/// The breadth-first part of [`flood`]: marks in `seen` every cell connected to the cells of
/// `queue` (already marked), visiting only unmarked ones.
fn spread(grid: &Grid, seen: &mut [bool], mut queue: Vec<usize>, rule: CornerRule) {
    let (w, h) = (grid.width() as usize, grid.height() as usize);
    let blocked = grid.cells();
    let cut = rule == CornerRule::Cut;
    // Each cell enters the queue at most once, so a vector and a read position will do.
    let mut head = 0;
    while let Some(&i) = queue.get(head) {
        head += 1;
        let (x, y) = (i % w, i / w);
        let (west, east, north, south) = (x > 0, x + 1 < w, y > 0, y + 1 < h);
        let mut visit = |inside: bool, j: usize| {
            if inside && !blocked[j] && !seen[j] {
                seen[j] = true;
                queue.push(j);
            }
        };
        visit(west, i.wrapping_sub(1));
        visit(east, i + 1);
        visit(north, i.wrapping_sub(w));
        visit(south, i + w);
        if cut {
            visit(north && west, i.wrapping_sub(w + 1));
            visit(north && east, i.wrapping_sub(w).wrapping_add(1));
            visit(south && west, (i + w).wrapping_sub(1));
            visit(south && east, i + w + 1);
        }
    }
}

/// Breadth-first reachability of `goal` from `start` (cheap check, no costs).
pub fn connected(grid: &Grid, start: Cell, goal: Cell, rule: CornerRule) -> bool {
    if grid.is_blocked(start) || grid.is_blocked(goal) {
        return false;
    }
    pathfinding::directed::bfs::bfs_reach(start, |&c| {
        grid.moves(c, rule).map(|(_, n)| n).collect::<Vec<_>>()
    })
    .any(|c| c == goal)
}

#[cfg(test)]
mod tests;

//! Repairing a cost field after cells of its map changed, in place of a search over the whole
//! map: only the cells whose cost-to-go the change alters are computed again.
//!
//! A field is the one solution of `d(goal) = 0`, `d(c) = min over legal moves c → n of
//! (d(n) + step cost)` in floating point (each move costs at least 1 and float addition is
//! monotone, so the cells settle one by one in order of cost). A repair ends with every cell
//! meeting that equation on the new map, so it gives the field a new search would, bit for bit.
//!
//! - **Blocked cells** remove the moves into them and, without corner cutting, the diagonals
//!   past them, all within one cell of them. The cells that may now cost more are those left
//!   with no *support* (a legal move to a cell not raised, whose cost plus the step is theirs):
//!   found in order of their old cost from the cells around the change, each cell without
//!   support bringing in its costlier neighbours. Those cells are searched again (Dijkstra)
//!   from what the rest of the field offers them.
//! - **Freed cells** add moves, again within one cell of them: the cells there take what a
//!   new move offers them, and the lower costs spread from them (Dijkstra).
//!
//! Blocking first, then freeing: after the first pass every cost is still one some way on the
//! new map achieves, which the second pass needs to only lower costs.

use super::{moves_from, CostField};
use crate::grid::{Cell, CornerRule, Grid};

/// A repair gives up, and the field is made anew, once it has raised or lowered more than
/// this share (one in `GIVE_UP_SHARE`) of the map's cells: a raised cell costs about as many
/// times a cell of the whole-map search as this (found, then searched again; `goselo bench
/// --routes` times both), so past it the search is as cheap, and the time spent finding
/// that out stays a fraction of it.
pub const GIVE_UP_SHARE: usize = 8;

/// How [`CostField::repair`] brought a field up to date.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Repair {
    /// Repaired in place, with this many costs computed again (a cell lowered twice counts
    /// twice).
    Cells(usize),
    /// Made anew by a search over the whole map: the change reached too many cells, moved
    /// the goal's own cell, or the map's size changed.
    Remade,
}

/// A queue of cells by cost for the searches here, whose moves cost from 1 to less than 2:
/// the cells whose cost lies in `[k, k + 1)` (bucket `k`) come out after those of every
/// bucket below, in any order among themselves. That is order enough: a cell's support, and
/// the cell before it on a shortest way, cost at least 1 less, so they lie in an earlier
/// bucket. A cell put in while bucket `k` is out costs less than `k + 3`: three buckets in
/// turn hold them (as in the whole-map search). The cells a pass starts from may cost
/// anything: they wait, sorted, until their bucket comes.
struct Buckets {
    /// The starting cells not yet in a bucket, by cost, the cheapest last.
    waiting: Vec<(f64, usize)>,
    ring: [Vec<usize>; 3],
    /// The bucket coming out.
    k: usize,
}

impl Buckets {
    fn new(mut start: Vec<(f64, usize)>) -> Buckets {
        start.sort_unstable_by(|a, b| b.0.total_cmp(&a.0));
        Buckets {
            waiting: start,
            ring: Default::default(),
            k: 0,
        }
    }

    /// Puts in cell `i` at `cost`, no less than the bucket coming out.
    fn push(&mut self, cost: f64, i: usize) {
        debug_assert!(cost as usize >= self.k && (cost as usize) < self.k + 3);
        self.ring[cost as usize % 3].push(i);
    }

    /// The next cell and its bucket.
    fn pop(&mut self) -> Option<(usize, usize)> {
        loop {
            if let Some(i) = self.ring[self.k % 3].pop() {
                return Some((self.k, i));
            }
            if self.ring.iter().all(Vec::is_empty) {
                // Nothing until the next starting cell's bucket.
                let &(cost, _) = self.waiting.last()?;
                self.k = self.k.max(cost as usize);
            } else {
                self.k += 1;
            }
            while let Some(&(cost, i)) = self.waiting.last() {
                if cost as usize > self.k {
                    break;
                }
                self.waiting.pop();
                self.ring[self.k % 3].push(i);
            }
        }
    }
}

/// Cell `i` of a `w` × `h` map and the cells around it that lie on the map, each with the
/// cost of the step to it from `i` (0 for `i` itself).
fn window(w: usize, h: usize, i: usize) -> impl Iterator<Item = (usize, f64)> {
    let (x, y) = (i % w, i / w);
    let xs = x.saturating_sub(1)..=(x + 1).min(w - 1);
    (y.saturating_sub(1)..=(y + 1).min(h - 1)).flat_map(move |row| {
        xs.clone().map(move |col| {
            let cost = match (col != x, row != y) {
                (true, true) => std::f64::consts::SQRT_2,
                (false, false) => 0.0,
                _ => 1.0,
            };
            (row * w + col, cost)
        })
    })
}

impl CostField {
    /// Brings the field up to date with `grid` after the cells in `changed` were blocked or
    /// freed since it was computed (or last repaired). Every cell whose state differs must be
    /// listed; a listed cell whose state did not change costs only time. Afterwards the field
    /// is exactly what [`CostField::new`] makes on `grid`.
    ///
    /// ```
    /// use goselo::planner::{CostField, Repair};
    /// use goselo::{Cell, CornerRule, Grid};
    /// let mut grid = Grid::new(64, 64).unwrap();
    /// let goal = Cell::new(0, 0);
    /// let mut field = CostField::new(&grid, goal, CornerRule::NoCut);
    /// let wall = Cell::new(10, 10);
    /// grid.set_blocked(wall, true);
    /// // Cells behind the wall cost more now; the rest of the 4 096 are not searched again.
    /// assert!(matches!(field.repair(&grid, &[wall]), Repair::Cells(n) if n < 400));
    /// let made_anew = CostField::new(&grid, goal, CornerRule::NoCut);
    /// let far = Cell::new(63, 63);
    /// assert_eq!(field.distance(far), made_anew.distance(far));
    /// ```
    pub fn repair(&mut self, grid: &Grid, changed: &[Cell]) -> Repair {
        self.repair_within(grid, changed, grid.len() / GIVE_UP_SHARE)
    }

    /// [`CostField::repair`], giving up past `limit` cells computed again.
    pub(crate) fn repair_within(&mut self, grid: &Grid, changed: &[Cell], limit: usize) -> Repair {
        let remade = (grid.width(), grid.height()) != (self.width, self.height)
            || changed.contains(&self.goal)
            || changed.iter().any(|&c| !grid.contains(c));
        let repaired = if remade {
            None
        } else {
            let blocked: Vec<Cell> = changed
                .iter()
                .copied()
                .filter(|&c| grid.is_blocked(c))
                .collect();
            let freed: Vec<Cell> = changed
                .iter()
                .copied()
                .filter(|&c| grid.is_free(c))
                .collect();
            self.raise(grid, &blocked, limit).and_then(|raised| {
                Some(raised + self.lower(grid, &freed, limit.saturating_sub(raised))?)
            })
        };
        match repaired {
            Some(cells) => Repair::Cells(cells),
            None => {
                *self = CostField::new(grid, self.goal, self.rule);
                Repair::Remade
            }
        }
    }

    /// The first pass, for cells newly `blocked`: the cells that lost their support, searched
    /// again. Their number, or `None` past `limit` (the field then half repaired).
    fn raise(&mut self, grid: &Grid, blocked: &[Cell], limit: usize) -> Option<usize> {
        const QUEUED: u8 = 1;
        const RAISED: u8 = 2;
        const DONE: u8 = 3;
        let (w, h) = (grid.width() as usize, grid.height() as usize);
        let mut mark = vec![0u8; grid.len()];
        let mut start = Vec::new();
        for &c in blocked {
            for (i, _) in window(w, h, grid.index(c)) {
                if mark[i] == 0 && self.dist[i].is_finite() {
                    mark[i] = QUEUED;
                    start.push((self.dist[i], i));
                }
            }
        }
        let mut queue = Buckets::new(start);
        // In order of old cost: a cell's possible supports cost less, so they are settled
        // (kept or raised) before it is looked at.
        let mut raised = Vec::new();
        let goal = grid.index(self.goal);
        while let Some((_, i)) = queue.pop() {
            let d = self.dist[i];
            let supported = !grid.cells()[i]
                && (i == goal
                    || self
                        .moves(grid, i)
                        .any(|(j, cost)| mark[j] != RAISED && self.dist[j] + cost == d));
            if supported {
                continue;
            }
            mark[i] = RAISED;
            raised.push(i);
            if raised.len() > limit {
                return None;
            }
            // What may have rested on `i`: the cells a step from it that cost that step more
            // (the moves were legal both ways; those from a cell whose move changed were
            // queued above).
            for (j, step) in window(w, h, i) {
                if mark[j] == 0 && self.dist[j] == d + step {
                    mark[j] = QUEUED;
                    queue.push(self.dist[j], j);
                }
            }
        }
        for &i in &raised {
            self.dist[i] = f64::INFINITY;
        }
        // Each raised cell starts from the best move to a cell kept, then Dijkstra among them.
        let mut start = Vec::new();
        for &i in &raised {
            let best = if grid.cells()[i] {
                f64::INFINITY
            } else {
                self.best_offer(grid, i)
            };
            if best.is_finite() {
                self.dist[i] = best;
                start.push((best, i));
            }
        }
        let mut queue = Buckets::new(start);
        while let Some((_, i)) = queue.pop() {
            if mark[i] == DONE {
                continue; // in twice: lowered after it was put in
            }
            mark[i] = DONE;
            let d = self.dist[i];
            for (j, cost) in self.moves(grid, i) {
                let nd = d + cost;
                if mark[j] == RAISED && nd < self.dist[j] {
                    self.dist[j] = nd;
                    queue.push(nd, j);
                }
            }
        }
        Some(raised.len())
    }

    /// The second pass, for cells newly `freed`: the cells around them take the new moves'
    /// offers and lower costs spread. The cells lowered, or `None` past `limit`.
    fn lower(&mut self, grid: &Grid, freed: &[Cell], limit: usize) -> Option<usize> {
        let (w, h) = (grid.width() as usize, grid.height() as usize);
        let mut start = Vec::new();
        let mut lowered = 0;
        for &c in freed {
            for (i, _) in window(w, h, grid.index(c)) {
                if grid.cells()[i] {
                    continue;
                }
                let best = self.best_offer(grid, i);
                if best < self.dist[i] {
                    self.dist[i] = best;
                    lowered += 1;
                }
                if self.dist[i].is_finite() {
                    start.push((self.dist[i], i));
                }
            }
        }
        let mut queue = Buckets::new(start);
        while let Some((k, i)) = queue.pop() {
            if self.dist[i] as usize != k {
                continue; // lowered into an earlier bucket after it was put in, and done there
            }
            let d = self.dist[i];
            for (j, cost) in self.moves(grid, i) {
                let nd = d + cost;
                if nd < self.dist[j] {
                    self.dist[j] = nd;
                    queue.push(nd, j);
                    lowered += 1;
                    if lowered > limit {
                        return None;
                    }
                }
            }
        }
        Some(lowered)
    }

    /// The legal moves from cell `i` on `grid`: each target's index and the step's cost.
    fn moves(&self, grid: &Grid, i: usize) -> impl Iterator<Item = (usize, f64)> {
        let (w, h) = (grid.width() as usize, grid.height() as usize);
        let cut = self.rule == CornerRule::Cut;
        moves_from(grid.cells(), w, h, cut, i)
            .into_iter()
            .filter_map(|(legal, j, cost)| legal.then_some((j, cost)))
    }

    /// The least cost-to-go a legal move from cell `i` offers (infinite when none reaches
    /// the goal).
    fn best_offer(&self, grid: &Grid, i: usize) -> f64 {
        self.moves(grid, i)
            .map(|(j, cost)| self.dist[j] + cost)
            .fold(f64::INFINITY, f64::min)
    }
}

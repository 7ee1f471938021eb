//! The world: a grid of free and blocked cells, the eight moves, and the two corner rules.
//!
//! Coordinates are image coordinates: `x` grows to the right, `y` grows downwards, and cell
//! `(0, 0)` is the top-left corner. A cell's centre is at `(x + 0.5, y + 0.5)` in continuous
//! map coordinates.

use serde::{Deserialize, Serialize};
use std::f64::consts::SQRT_2;

/// The largest width or height a grid may have.
pub const MAX_SIDE: u32 = 2048;

/// A cell of the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Cell {
    pub x: u32,
    pub y: u32,
}

impl Cell {
    pub const fn new(x: u32, y: u32) -> Self {
        Cell { x, y }
    }

    /// The centre of the cell in continuous map coordinates.
    pub fn centre(self) -> glam::DVec2 {
        glam::DVec2::new(self.x as f64 + 0.5, self.y as f64 + 0.5)
    }

    /// Chebyshev (king-move) distance.
    pub fn chebyshev(self, other: Cell) -> u32 {
        self.x.abs_diff(other.x).max(self.y.abs_diff(other.y))
    }

    /// Octile distance: the length of the shortest 8-connected path on an empty grid.
    pub fn octile(self, other: Cell) -> f64 {
        let dx = self.x.abs_diff(other.x) as f64;
        let dy = self.y.abs_diff(other.y) as f64;
        dx.max(dy) + (SQRT_2 - 1.0) * dx.min(dy)
    }
}

/// One of the eight moves, numbered as in the paper's released code (image coordinates).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[repr(u8)]
pub enum Dir {
    E = 0,
    SE = 1,
    S = 2,
    SW = 3,
    W = 4,
    NW = 5,
    N = 6,
    NE = 7,
}

impl Dir {
    /// All directions, in index order.
    pub const ALL: [Dir; 8] = [
        Dir::E,
        Dir::SE,
        Dir::S,
        Dir::SW,
        Dir::W,
        Dir::NW,
        Dir::N,
        Dir::NE,
    ];

    /// The direction with this index modulo 8.
    pub const fn from_index(i: usize) -> Dir {
        Dir::ALL[i % 8]
    }

    pub const fn index(self) -> usize {
        self as usize
    }

    /// `(dx, dy)` of the move.
    pub const fn offset(self) -> (i32, i32) {
        match self {
            Dir::E => (1, 0),
            Dir::SE => (1, 1),
            Dir::S => (0, 1),
            Dir::SW => (-1, 1),
            Dir::W => (-1, 0),
            Dir::NW => (-1, -1),
            Dir::N => (0, -1),
            Dir::NE => (1, -1),
        }
    }

    pub const fn is_diagonal(self) -> bool {
        self.index() % 2 == 1
    }

    /// Step cost: 1 straight, sqrt(2) diagonal.
    pub const fn cost(self) -> f64 {
        if self.is_diagonal() {
            SQRT_2
        } else {
            1.0
        }
    }

    /// This direction turned by `k` steps of 45 degrees (clockwise on screen for positive `k`).
    pub const fn rotate(self, k: i32) -> Dir {
        Dir::from_index((self.index() as i32 + k).rem_euclid(8) as usize)
    }

    /// The angle of the move in degrees, image coordinates (0 = east, 90 = south).
    pub const fn degrees(self) -> f64 {
        45.0 * self.index() as f64
    }

    /// The direction closest to the angle `deg` (image coordinates, degrees).
    pub fn from_degrees(deg: f64) -> Dir {
        Dir::from_index(((deg / 45.0).round() as i64).rem_euclid(8) as usize)
    }

    /// The direction of a single move from `a` to `b`, if they are 8-neighbours.
    pub fn between(a: Cell, b: Cell) -> Option<Dir> {
        let dx = b.x as i64 - a.x as i64;
        let dy = b.y as i64 - a.y as i64;
        Dir::ALL
            .into_iter()
            .find(|d| d.offset() == (dx as i32, dy as i32))
    }
}

/// Whether a diagonal move may cut a corner.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum CornerRule {
    /// A diagonal move needs both orthogonal neighbours free (MovingAI rule, what a robot needs).
    #[default]
    NoCut,
    /// Only the target cell is checked (VIN's and the GOSELO demos' rule).
    Cut,
}

impl CornerRule {
    pub const ALL: [CornerRule; 2] = [CornerRule::NoCut, CornerRule::Cut];

    /// Other names `--corner` and `setCornerRule` take.
    pub const ALIASES: [(&'static str, CornerRule); 2] = [
        ("no-cut", CornerRule::NoCut),
        ("nocorner", CornerRule::NoCut),
    ];

    /// The name `--corner` and `setCornerRule` take (and serde writes).
    pub fn name(self) -> &'static str {
        match self {
            CornerRule::NoCut => "nocut",
            CornerRule::Cut => "cut",
        }
    }
}

impl std::str::FromStr for CornerRule {
    type Err = crate::names::UnknownName;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let (all, aliases) = (&CornerRule::ALL, &CornerRule::ALIASES);
        crate::names::parse_or_alias("corner rule", s, all, CornerRule::name, aliases)
    }
}

/// Why a grid could not be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum GridError {
    #[error("a map must be at least 1x1 cells, got {width}x{height}")]
    Empty { width: u32, height: u32 },
    #[error("a map may be at most {max}x{max} cells, got {width}x{height}", max = MAX_SIDE)]
    TooLarge { width: u32, height: u32 },
    #[error("expected {expected} cells for {width}x{height}, got {got}")]
    WrongLength {
        width: u32,
        height: u32,
        expected: usize,
        got: usize,
    },
}

/// A rectangular occupancy grid.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Grid {
    width: u32,
    height: u32,
    blocked: Vec<bool>,
}

impl Grid {
    /// An all-free grid.
    pub fn new(width: u32, height: u32) -> Result<Grid, GridError> {
        Self::check_size(width, height)?;
        Ok(Grid {
            width,
            height,
            blocked: vec![false; width as usize * height as usize],
        })
    }

    /// A grid from row-major blocked flags.
    pub fn from_cells(width: u32, height: u32, blocked: Vec<bool>) -> Result<Grid, GridError> {
        Self::check_size(width, height)?;
        let expected = width as usize * height as usize;
        if blocked.len() != expected {
            return Err(GridError::WrongLength {
                width,
                height,
                expected,
                got: blocked.len(),
            });
        }
        Ok(Grid {
            width,
            height,
            blocked,
        })
    }

    /// Checks that `width` x `height` is an allowed grid size.
    pub fn check_size(width: u32, height: u32) -> Result<(), GridError> {
        if width == 0 || height == 0 {
            return Err(GridError::Empty { width, height });
        }
        if width > MAX_SIDE || height > MAX_SIDE {
            return Err(GridError::TooLarge { width, height });
        }
        Ok(())
    }

    pub fn width(&self) -> u32 {
        self.width
    }

    pub fn height(&self) -> u32 {
        self.height
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.blocked.len()
    }

    /// Never true: a grid has at least one cell.
    pub fn is_empty(&self) -> bool {
        self.blocked.is_empty()
    }

    pub fn contains(&self, c: Cell) -> bool {
        c.x < self.width && c.y < self.height
    }

    /// Row-major index of a cell inside the grid.
    pub fn index(&self, c: Cell) -> usize {
        c.y as usize * self.width as usize + c.x as usize
    }

    /// The cell at a row-major index.
    pub fn cell(&self, i: usize) -> Cell {
        Cell::new(
            (i % self.width as usize) as u32,
            (i / self.width as usize) as u32,
        )
    }

    /// True for obstacle cells and for every cell outside the grid.
    pub fn is_blocked(&self, c: Cell) -> bool {
        !self.contains(c) || self.blocked[self.index(c)]
    }

    /// True for free cells inside the grid.
    pub fn is_free(&self, c: Cell) -> bool {
        !self.is_blocked(c)
    }

    /// Sets a cell; returns whether it changed. Cells outside the grid are ignored.
    pub fn set_blocked(&mut self, c: Cell, blocked: bool) -> bool {
        if !self.contains(c) {
            return false;
        }
        let i = self.index(c);
        let changed = self.blocked[i] != blocked;
        self.blocked[i] = blocked;
        changed
    }

    /// The row-major blocked flags.
    pub fn cells(&self) -> &[bool] {
        &self.blocked
    }

    /// Every free cell, row-major.
    pub fn free_cells(&self) -> impl Iterator<Item = Cell> + '_ {
        (0..self.len())
            .filter(|&i| !self.blocked[i])
            .map(|i| self.cell(i))
    }

    /// The neighbour of `c` in direction `d`, if it lies inside the grid.
    pub fn neighbour(&self, c: Cell, d: Dir) -> Option<Cell> {
        let (dx, dy) = d.offset();
        let x = c.x.checked_add_signed(dx)?;
        let y = c.y.checked_add_signed(dy)?;
        let n = Cell::new(x, y);
        self.contains(n).then_some(n)
    }

    /// The cell reached by moving from `c` in direction `d`, if that move is legal under `rule`:
    /// the target is free and, without corner cutting, both orthogonal neighbours of a diagonal
    /// move are free too.
    pub fn step(&self, c: Cell, d: Dir, rule: CornerRule) -> Option<Cell> {
        let n = self.neighbour(c, d)?;
        if self.is_blocked(n) {
            return None;
        }
        if d.is_diagonal() && rule == CornerRule::NoCut {
            let (dx, dy) = d.offset();
            let a = Cell::new(n.x, c.y);
            let b = Cell::new(c.x, n.y);
            debug_assert!(dx != 0 && dy != 0);
            if self.is_blocked(a) || self.is_blocked(b) {
                return None;
            }
        }
        Some(n)
    }

    /// Whether the move from `a` to its diagonal neighbour `b` passes between two blocked
    /// cells, a squeeze only corner cutting allows (`false` for a straight move).
    ///
    /// ```
    /// use goselo::grid::{Cell, Grid};
    /// let g = Grid::from_cells(2, 2, vec![false, true, true, false]).unwrap();
    /// assert!(g.squeezes(Cell::new(0, 0), Cell::new(1, 1)));
    /// assert!(!g.squeezes(Cell::new(0, 0), Cell::new(1, 0)));
    /// ```
    pub fn squeezes(&self, a: Cell, b: Cell) -> bool {
        a.x != b.x
            && a.y != b.y
            && self.is_blocked(Cell::new(b.x, a.y))
            && self.is_blocked(Cell::new(a.x, b.y))
    }

    /// How many moves of `path` [squeeze](Grid::squeezes) between two blocked cells.
    ///
    /// ```
    /// use goselo::grid::{Cell, Grid};
    /// let g = Grid::from_cells(2, 2, vec![false, true, true, false]).unwrap();
    /// assert_eq!(g.squeezes_along(&[Cell::new(0, 0), Cell::new(1, 1)]), 1);
    /// assert_eq!(g.squeezes_along(&[Cell::new(0, 0)]), 0);
    /// ```
    pub fn squeezes_along(&self, path: &[Cell]) -> u32 {
        path.windows(2)
            .filter(|m| self.squeezes(m[0], m[1]))
            .count() as u32
    }

    /// Legal moves from `c` with their targets.
    pub fn moves(&self, c: Cell, rule: CornerRule) -> impl Iterator<Item = (Dir, Cell)> + '_ {
        Dir::ALL
            .into_iter()
            .filter_map(move |d| self.step(c, d, rule).map(|n| (d, n)))
    }

    /// The grid turned by 90 degrees clockwise on screen: cell `(x, y)` goes to `(h-1-y, x)`.
    pub fn rotated_cw(&self) -> Grid {
        let (w, h) = (self.width, self.height);
        let mut out = Grid::new(h, w).expect("rotating keeps a valid size");
        for y in 0..h {
            for x in 0..w {
                let c = Cell::new(x, y);
                out.set_blocked(rotate_cell_cw(c, h), self.is_blocked(c));
            }
        }
        out
    }
}

/// Where cell `c` of a grid of height `height` lands when the grid turns 90 degrees clockwise.
pub fn rotate_cell_cw(c: Cell, height: u32) -> Cell {
    Cell::new(height - 1 - c.y, c.x)
}

/// A tests' fixture: a `width`×`height` open map with a wall down column `x` from the top,
/// `length` cells long (`length == height` splits the map in two).
#[cfg(test)]
pub(crate) fn walled_map(width: u32, height: u32, x: u32, length: u32) -> Grid {
    let mut g = Grid::new(width, height).unwrap();
    for y in 0..length {
        g.set_blocked(Cell::new(x, y), true);
    }
    g
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn corner_rule_blocks_diagonal_past_obstacle() {
        let mut g = Grid::new(3, 3).unwrap();
        g.set_blocked(Cell::new(1, 0), true);
        let c = Cell::new(0, 0);
        assert_eq!(g.step(c, Dir::SE, CornerRule::Cut), Some(Cell::new(1, 1)));
        assert_eq!(g.step(c, Dir::SE, CornerRule::NoCut), None);
        let c = Cell::new(0, 1);
        assert_eq!(g.step(c, Dir::NE, CornerRule::Cut), None, "target blocked");
        assert_eq!(g.step(Cell::new(0, 0), Dir::W, CornerRule::Cut), None);
    }

    #[test]
    fn directions_match_the_paper_table() {
        assert_eq!(Dir::from_index(6).offset(), (0, -1));
        assert_eq!(Dir::from_degrees(-90.0), Dir::N);
        assert_eq!(Dir::from_degrees(44.0), Dir::SE);
        assert_eq!(Dir::E.rotate(-1), Dir::NE);
        assert_eq!(
            Dir::between(Cell::new(2, 2), Cell::new(1, 3)),
            Some(Dir::SW)
        );
    }

    #[test]
    fn bad_sizes_are_errors() {
        assert!(matches!(Grid::new(0, 5), Err(GridError::Empty { .. })));
        assert!(matches!(
            Grid::new(MAX_SIDE + 1, 5),
            Err(GridError::TooLarge { .. })
        ));
        assert!(Grid::from_cells(2, 2, vec![false; 3]).is_err());
    }

    #[test]
    fn rotation_moves_cells() {
        let mut g = Grid::new(4, 2).unwrap();
        g.set_blocked(Cell::new(3, 0), true);
        let r = g.rotated_cw();
        assert_eq!((r.width(), r.height()), (2, 4));
        assert!(r.is_blocked(Cell::new(1, 3)));
        assert_eq!(r.cells().iter().filter(|&&b| b).count(), 1);
    }
}

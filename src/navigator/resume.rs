//! Taking up an episode where it was: the robot's way so far and, in unknown terrain, what it
//! had seen, handed to a fresh navigator (the page does so when it drops a slow decision and
//! rebuilds its worker).

use super::{EditError, Navigator};
use crate::encoder::Encoder;
use crate::grid::{Cell, Dir};
use crate::sensor::{SEEN_FREE, SEEN_OBSTACLE, UNSEEN};

/// Why [`Navigator::resume`] refused; the navigator is then unchanged.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ResumeError {
    #[error("the path is empty (it needs at least the robot's cell)")]
    EmptyPath,
    #[error("path cell {index}: {source}")]
    Cell { index: usize, source: EditError },
    #[error(
        "path cell {index}, ({x}, {y}), is neither one move from the cell before it nor that cell"
    )]
    NotAMove { index: usize, x: u32, y: u32 },
    #[error("the robot's cell ({0}, {1}), the path's last, is an obstacle")]
    RobotBlocked(u32, u32),
    #[error(
        "what the robot knew is given, but the terrain is known (turn unknown terrain on first)"
    )]
    TerrainKnown,
    #[error("what the robot knew has {got} cells, the map {expected}")]
    KnownSize { got: usize, expected: usize },
    #[error(
        "what the robot knew of cell {index} reads {value} (expected 0 unseen, 1 free, 2 obstacle)"
    )]
    KnownValue { index: usize, value: u8 },
}

impl Navigator {
    /// Takes up an episode: `path` is the robot's way from the episode's start to where it
    /// stands, as [`Navigator::path`] gives it (each cell one move, of any of the eight
    /// directions, from the one before, or that cell again for a step spent standing, a bump;
    /// the cells may have been walled over since, the last may not); `known` is, in unknown
    /// terrain, what it had seen of each cell, row-major ([`UNSEEN`], [`SEEN_FREE`],
    /// [`SEEN_OBSTACLE`], as [`Navigator::known`] gives it), `None` to keep what this
    /// navigator has seen.
    ///
    /// The robot stands at the path's end facing along its last move (after a bump at the
    /// path's end the original faced the wall it bumped into, which the path does not say);
    /// each cell of the path but the last counts one visit (a step spent on it, bumps
    /// included), the steps are the path's cells after the first and the path length the sum
    /// of its moves. On an error nothing changes.
    ///
    /// ```
    /// use goselo::{Cell, CornerRule, GreedyPolicy, Grid, Navigator};
    /// let mut nav = Navigator::new(Grid::new(8, 8).unwrap(), Cell::new(0, 0), Cell::new(7, 0),
    ///     CornerRule::NoCut, Box::new(GreedyPolicy), 8).unwrap();
    /// let way = [Cell::new(0, 0), Cell::new(1, 1), Cell::new(2, 1)];
    /// nav.resume(&way, None).unwrap();
    /// assert_eq!((nav.agent(), nav.steps()), (Cell::new(2, 1), 2));
    /// assert_eq!(nav.visits()[nav.grid().index(Cell::new(1, 1))], 1);
    /// assert!(nav.resume(&[Cell::new(0, 0), Cell::new(2, 0)], None).is_err());
    /// ```
    pub fn resume(&mut self, path: &[Cell], known: Option<&[u8]>) -> Result<(), ResumeError> {
        self.check_resume(path, known)?;
        if let Some(known) = known {
            self.restore_known(known);
        }
        let robot = *path.last().expect("checked: not empty");
        self.agent = robot;
        self.new_episode();
        // The way so far is one leg toward the target the route layer now gives (the goal: the
        // route is laid again at the next step), as the pure mode's whole episode is.
        let target = self.target();
        for &c in &path[..path.len() - 1] {
            let i = self.grid.index(c);
            self.visits[i] = self.visits[i].saturating_add(1);
            self.legs.stand(i, target);
        }
        // Once for the whole map and path (one cell at a time, a flat table costs O(W·H)
        // each).
        let size = self.encoder.size();
        self.encoder = Encoder::new(&self.grid, &self.visits, size).expect("size already valid");
        self.path = path.to_vec();
        // A repeated cell is a bump: a step, no move.
        let moves: Vec<Dir> = path
            .windows(2)
            .filter_map(|w| Dir::between(w[0], w[1]))
            .collect();
        self.path_length = moves.iter().map(|d| d.cost()).sum();
        self.steps = path.len() as u64 - 1;
        self.heading = moves
            .last()
            .copied()
            .unwrap_or_else(|| self.initial_heading());
        self.status = self.current_status();
        Ok(())
    }

    fn check_resume(&self, path: &[Cell], known: Option<&[u8]>) -> Result<(), ResumeError> {
        let robot = *path.last().ok_or(ResumeError::EmptyPath)?;
        for (index, &c) in path.iter().enumerate() {
            self.check_inside(c.x as i64, c.y as i64)
                .map_err(|source| ResumeError::Cell { index, source })?;
            if index > 0 && path[index - 1] != c && Dir::between(path[index - 1], c).is_none() {
                return Err(ResumeError::NotAMove {
                    index,
                    x: c.x,
                    y: c.y,
                });
            }
        }
        if self.truth().is_blocked(robot) {
            return Err(ResumeError::RobotBlocked(robot.x, robot.y));
        }
        let Some(known) = known else {
            return Ok(());
        };
        if self.unknown.is_none() {
            return Err(ResumeError::TerrainKnown);
        }
        if known.len() != self.grid.len() {
            return Err(ResumeError::KnownSize {
                got: known.len(),
                expected: self.grid.len(),
            });
        }
        match known.iter().position(|&v| v > SEEN_OBSTACLE) {
            Some(index) => Err(ResumeError::KnownValue {
                index,
                value: known[index],
            }),
            None => Ok(()),
        }
    }

    /// In unknown terrain, what the robot knows of each cell, row-major: [`UNSEEN`],
    /// [`SEEN_FREE`] or [`SEEN_OBSTACLE`] (what [`Navigator::resume`] takes back); `None` when
    /// the terrain is known.
    pub fn known(&self) -> Option<Vec<u8>> {
        let seen = self.seen()?;
        let code = |(&s, &b): (&bool, &bool)| match (s, b) {
            (false, _) => UNSEEN,
            (true, false) => SEEN_FREE,
            (true, true) => SEEN_OBSTACLE,
        };
        Some(seen.iter().zip(self.grid.cells()).map(code).collect())
    }

    /// Unknown terrain: the known map and the seen cells become `known` (checked).
    fn restore_known(&mut self, known: &[u8]) {
        let Some(u) = self.unknown.as_mut() else {
            return;
        };
        for (i, &v) in known.iter().enumerate() {
            u.seen[i] = v != UNSEEN;
            let c = self.grid.cell(i);
            // The encoder is made anew once the path is in (`resume`).
            if self.grid.set_blocked(c, v == SEEN_OBSTACLE) {
                self.map_version += 1;
            }
        }
    }
}

//! Edits between steps: cells painted or erased, the goal and the robot moved, a new task
//! (a scenario's, or a random goal). Each is checked first and refused whole with an
//! [`EditError`] or a [`TaskError`]; a changed goal or robot starts a new episode.

use super::Navigator;
use crate::grid::Cell;
use crate::{generate, planner, scenarios};

/// How far [`Navigator::random_goal`] draws a goal at least: this share of the map's shorter
/// side (octile distance), so that a tour's tasks are not a few steps long.
pub const RANDOM_GOAL_SPREAD: f64 = 0.25;

/// Why an edit was refused.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EditError {
    #[error("cell ({x}, {y}) is outside the {width}x{height} map")]
    Outside {
        x: i64,
        y: i64,
        width: u32,
        height: u32,
    },
    #[error("cell ({0}, {1}) is an obstacle")]
    Blocked(u32, u32),
}

/// Why a new task (start and goal) was refused: which of the two, and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TaskError {
    #[error("the start: {0}")]
    Start(EditError),
    #[error("the goal: {0}")]
    Goal(EditError),
}

impl Navigator {
    /// Blocks or frees one cell. The robot's and the goal's cells cannot be blocked (returns
    /// `Ok(false)` for them); returns whether the map changed.
    pub fn set_cell(&mut self, c: Cell, blocked: bool) -> Result<bool, EditError> {
        self.check_inside(c.x as i64, c.y as i64)?;
        if blocked && (c == self.agent || c == self.goal) {
            return Ok(false);
        }
        let before = self.truth_key();
        if let Some(u) = self.unknown.as_mut() {
            // The robot learns of it when its laser (or a bump) reaches the cell.
            if !u.truth.set_blocked(c, blocked) {
                return Ok(false);
            }
            self.truth_version += 1;
        } else if self.grid.set_blocked(c, blocked) {
            self.encoder.set_blocked(c, blocked);
            self.map_version += 1;
        } else {
            return Ok(false);
        }
        self.keep_reach(before, c, blocked);
        Ok(true)
    }

    /// Carries [`Navigator::goal_reachable`]'s flood over one changed cell `c` of the true
    /// map, made for the map `before` ([`Navigator::truth_key`]), where that is cheap: a
    /// freed cell grows it by the cells newly connected
    /// ([`planner::flood_after_freeing`]), a blocked cell it had not reached changes nothing
    /// else, and one it had reached nothing else either when a way round it is at hand
    /// ([`planner::blocking_keeps_connected`]). Otherwise the flood is dropped, to be made
    /// anew when next asked for.
    fn keep_reach(&mut self, before: (bool, u64), c: Cell, blocked: bool) {
        let Some(mut reach) = self.reach.take() else {
            return;
        };
        if reach.truth != before || reach.goal != self.goal || reach.rule != self.rule {
            return;
        }
        let truth = self.truth();
        let i = truth.index(c);
        if blocked {
            if reach.cells[i] && !planner::blocking_keeps_connected(truth, c, self.rule) {
                return;
            }
            reach.cells[i] = false;
        } else {
            planner::flood_after_freeing(truth, &mut reach.cells, c, self.rule);
        }
        reach.truth = self.truth_key();
        self.reach = Some(reach);
    }

    /// Blocks or frees every cell within `radius` (Euclidean, cells) of `centre`; cells
    /// outside the map are skipped. Returns how many cells changed. Only the map's cells
    /// are visited, so a radius larger than the map costs no more than one that covers it.
    pub fn paint(&mut self, centre: Cell, radius: u32, blocked: bool) -> Result<u32, EditError> {
        self.check_inside(centre.x as i64, centre.y as i64)?;
        let (w, h) = (self.grid.width() as i64, self.grid.height() as i64);
        // Past the map's width plus height every cell of it is within the radius.
        let r = (radius as i64).min(w + h);
        let (cx, cy) = (centre.x as i64, centre.y as i64);
        let mut changed = 0;
        for y in (cy - r).max(0)..=(cy + r).min(h - 1) {
            for x in (cx - r).max(0)..=(cx + r).min(w - 1) {
                let (dx, dy) = (x - cx, y - cy);
                if dx * dx + dy * dy <= r * r
                    && self.set_cell(Cell::new(x as u32, y as u32), blocked)?
                {
                    changed += 1;
                }
            }
        }
        Ok(changed)
    }

    /// Moves the goal (a free cell). Starts a new episode: visits and the path so far reset.
    pub fn set_goal(&mut self, c: Cell) -> Result<(), EditError> {
        self.check_free(c)?;
        self.goal = c;
        self.new_episode();
        Ok(())
    }

    /// Moves the robot (to a free cell). Starts a new episode.
    pub fn set_robot(&mut self, c: Cell) -> Result<(), EditError> {
        self.check_free(c)?;
        self.agent = c;
        self.heading = self.initial_heading();
        self.new_episode();
        Ok(())
    }

    /// A new task: the robot to `start` and the goal to `goal` (free cells of the true map,
    /// the same cell allowed), one new episode. Both are checked first: on an error nothing
    /// changes.
    ///
    /// ```
    /// # use goselo::{Cell, CornerRule, Grid, Navigator, policy::GreedyPolicy};
    /// let mut grid = Grid::new(8, 8).unwrap();
    /// grid.set_blocked(Cell::new(6, 6), true);
    /// let mut nav = Navigator::new(grid, Cell::new(1, 1), Cell::new(5, 1), CornerRule::NoCut,
    ///     Box::new(GreedyPolicy), 16).unwrap();
    /// nav.set_task(Cell::new(2, 6), Cell::new(6, 2)).unwrap();
    /// assert_eq!((nav.agent(), nav.goal()), (Cell::new(2, 6), Cell::new(6, 2)));
    /// let err = nav.set_task(Cell::new(1, 1), Cell::new(6, 6)).unwrap_err();
    /// assert_eq!(err.to_string(), "the goal: cell (6, 6) is an obstacle");
    /// assert_eq!(nav.agent(), Cell::new(2, 6));
    /// ```
    pub fn set_task(&mut self, start: Cell, goal: Cell) -> Result<(), TaskError> {
        self.check_free(start).map_err(TaskError::Start)?;
        self.check_free(goal).map_err(TaskError::Goal)?;
        self.goal = goal;
        self.agent = start;
        self.heading = self.initial_heading();
        self.new_episode();
        Ok(())
    }

    /// A new random goal from `seed` ([`scenarios::random_goal`] on the true map, at least
    /// [`RANDOM_GOAL_SPREAD`] of the map's shorter side from the robot where the map allows),
    /// one new episode: the page's tour draws each next goal so. `None` when no other cell is
    /// connected to the robot's; nothing changes then.
    ///
    /// ```
    /// # use goselo::{Cell, CornerRule, Grid, Navigator, policy::GreedyPolicy};
    /// let mut nav = Navigator::new(Grid::new(16, 16).unwrap(), Cell::new(1, 1), Cell::new(5, 1),
    ///     CornerRule::NoCut, Box::new(GreedyPolicy), 16).unwrap();
    /// let goal = nav.random_goal(7).unwrap();
    /// assert_eq!(nav.goal(), goal);
    /// assert!(goal.octile(Cell::new(1, 1)) >= 4.0);
    /// ```
    pub fn random_goal(&mut self, seed: u64) -> Option<Cell> {
        let side = self.grid.width().min(self.grid.height()) as f64;
        let min_distance = (side * RANDOM_GOAL_SPREAD).max(1.0);
        let goal = scenarios::random_goal(
            self.truth(),
            self.agent,
            self.rule,
            min_distance,
            &mut generate::rng(seed),
        )?;
        self.goal = goal;
        self.new_episode();
        Some(goal)
    }

    /// Checks that `c` is a free cell of the true map.
    pub(super) fn check_free(&self, c: Cell) -> Result<(), EditError> {
        self.check_inside(c.x as i64, c.y as i64)?;
        if self.truth().is_blocked(c) {
            return Err(EditError::Blocked(c.x, c.y));
        }
        Ok(())
    }

    pub(super) fn check_inside(&self, x: i64, y: i64) -> Result<(), EditError> {
        if x < 0 || y < 0 || x >= self.grid.width() as i64 || y >= self.grid.height() as i64 {
            return Err(EditError::Outside {
                x,
                y,
                width: self.grid.width(),
                height: self.grid.height(),
            });
        }
        Ok(())
    }
}

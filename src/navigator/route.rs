//! Route-guided driving: the navigator's side of the route layer ([`crate::route`]).

use super::Navigator;
use crate::grid::Cell;
use crate::route::{Known, Route, SpacingError};

impl Navigator {
    /// Route-guided driving with waypoints `spacing` cells apart along the route
    /// ([`crate::route`]), or with `None` the paper's pure mode: the policy drives for the
    /// goal itself. The episode goes on; a spacing out of range is refused and changes nothing.
    pub fn set_route(&mut self, spacing: Option<u32>) -> Result<(), SpacingError> {
        self.route = match spacing {
            None => None,
            Some(s) if self.route.as_ref().is_some_and(|r| r.spacing() == s) => return Ok(()),
            Some(s) => Some(Route::new(s)?),
        };
        Ok(())
    }

    /// The route layer, when driving route-guided.
    pub fn route(&self) -> Option<&Route> {
        self.route.as_ref()
    }

    /// The cell the policy drives to: the route's current waypoint (as of the last step or
    /// [`Navigator::update_route`]), else the goal.
    pub fn target(&self) -> Cell {
        self.route
            .as_ref()
            .and_then(Route::target)
            .unwrap_or(self.goal)
    }

    /// The waypoints still ahead, the one driven to first and the goal last (empty in the
    /// pure mode, or where the goal cannot be reached on the known map).
    pub fn waypoints(&self) -> Vec<Cell> {
        self.route.as_ref().map_or_else(Vec::new, Route::waypoints)
    }

    /// Brings the route up to date with the map, robot and goal ([`Route::update`]) and
    /// returns the cell the policy drives to; each step does this first, so calling it
    /// before a step only moves that work out of the step (the route's upkeep, timed apart).
    pub fn update_route(&mut self) -> Cell {
        match self.route.as_mut() {
            None => self.goal,
            Some(route) => route.update(&Known {
                grid: &self.grid,
                map_version: self.map_version,
                agent: self.agent,
                goal: self.goal,
                rule: self.rule,
            }),
        }
    }
}

//! The route layer: sparse waypoints along a shortest route on the map the robot knows, and
//! the one the policy drives to now. The policy still decides every step; the route only
//! names its goal: the next waypoint, the one after once the robot stands within a cell of
//! it (or is as close to the goal along the route as it is), the true goal last.
//!
//! The route comes from one cost-to-go field to the goal on the known map (the project's
//! bucket-queue Dijkstra, [`CostField`]), chosen over HPA* (`hierarchical_pathfinding`) and
//! `pathfinding`'s A* by the figures of `goselo bench --routes` (ARCHITECTURE.md): the field
//! gives the route from any cell, so a robot that strays is routed again without a search,
//! and the field is brought up to date only when the map changes under the route: repaired
//! where the change alters it ([`CostField::repair`]), made anew only when that reaches far.
//!
//! Re-routing happens only when needed: a new goal, corner rule or robot cell (a new episode,
//! [`Route::forget`]), a map change that cuts the rest of the route (an edit, or in unknown
//! terrain a newly seen wall: unseen cells count as free), and a robot that strays
//! ([`STRAY_SPACINGS`]).
//!
//! ```
//! use goselo::route::Route;
//! use goselo::{Cell, CornerRule, Grid};
//! let grid = Grid::new(64, 8).unwrap();
//! let mut route = Route::new(16).unwrap();
//! let (agent, goal) = (Cell::new(0, 0), Cell::new(63, 0));
//! let target = route.update(&goselo::route::Known { grid: &grid, map_version: 0, agent, goal, rule: CornerRule::NoCut });
//! assert_eq!(target, Cell::new(16, 0));
//! assert_eq!(route.waypoints(), [Cell::new(16, 0), Cell::new(32, 0), Cell::new(48, 0), goal]);
//! ```

use crate::grid::{Cell, CornerRule, Dir, Grid};
use crate::planner::{CostField, Repair};

/// The waypoint spacing the page, the package and `goselo eval --route` use unless told
/// otherwise, in cells along the route: the shortest at which the network, not the route,
/// does the driving (the horizon curve, docs/horizon.md).
pub const DEFAULT_SPACING: u32 = 16;

/// The widest spacing taken: past the largest map's side every route is one waypoint, the goal.
pub const MAX_SPACING: u32 = 4096;

/// The robot takes the next waypoint once it stands within this many cells (Chebyshev) of
/// the current one: one cell, as the authors' demos score arriving.
pub const NEAR: u32 = 1;

/// The robot has strayed, and is routed again from where it stands, when its cost-to-go
/// exceeds the current waypoint's by more than this many spacings (at the route's making it
/// exceeds it by about one spacing): a quarter of a spacing off its way. 1.25 over 1.1, 1.5,
/// 2 and 3 by measurement in unknown terrain (docs/experiments/route-guided.md, tries 6 and 8).
pub const STRAY_SPACINGS: f64 = 1.25;

/// A spacing that is not a whole number of cells from 1 to [`MAX_SPACING`].
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
#[error("the waypoint spacing must be a whole number of cells from 1 to {MAX_SPACING}, not {0}")]
pub struct SpacingError(pub f64);

/// What the route is laid on: the map the robot knows (the true map in known terrain; in
/// unknown terrain the seen walls, unseen cells free), its version, the robot, goal and rule.
#[derive(Clone, Copy)]
pub struct Known<'a> {
    pub grid: &'a Grid,
    /// Changes whenever a cell of `grid` changes.
    pub map_version: u64,
    pub agent: Cell,
    pub goal: Cell,
    pub rule: CornerRule,
}

/// How often the route was made: cost fields computed (a search over the known map), fields
/// repaired after a change of the map (only where it changed them) and routes laid from one (a
/// walk down the field).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct RouteCounts {
    pub fields: u64,
    pub repairs: u64,
    pub routes: u64,
}

/// The route's cost field, the map version it is up to date with, and that map (to find the
/// cells a later change touched, which a repair needs).
struct Field {
    map_version: u64,
    field: CostField,
    map: Grid,
}

impl Field {
    fn new(k: &Known) -> Field {
        Field {
            map_version: k.map_version,
            field: CostField::new(k.grid, k.goal, k.rule),
            map: k.grid.clone(),
        }
    }

    /// Brings the field up to date with `k`'s map: repaired where the cells that changed
    /// alter it ([`CostField::repair`]), made anew when that reaches too far. Whether it
    /// was a repair.
    fn refresh(&mut self, k: &Known) -> bool {
        self.map_version = k.map_version;
        if (self.map.width(), self.map.height()) != (k.grid.width(), k.grid.height()) {
            *self = Field::new(k);
            return false;
        }
        let changed = changed_cells(&self.map, k.grid);
        for &c in &changed {
            self.map.set_blocked(c, k.grid.is_blocked(c));
        }
        self.field.repair(k.grid, &changed) != Repair::Remade
    }
}

/// The cells whose state differs between two maps of one size (rows compared whole first:
/// an edit touches few of them).
fn changed_cells(old: &Grid, new: &Grid) -> Vec<Cell> {
    let w = old.width() as usize;
    let mut out = Vec::new();
    for (y, (a, b)) in old.cells().chunks(w).zip(new.cells().chunks(w)).enumerate() {
        if a != b {
            let row = a.iter().zip(b).enumerate().filter(|(_, (p, q))| p != q);
            out.extend(row.map(|(x, _)| Cell::new(x as u32, y as u32)));
        }
    }
    out
}

/// One laid route.
struct Plan {
    /// Every cell of the route from the robot's cell when it was laid to the goal.
    path: Vec<Cell>,
    /// Indices into `path` of the waypoints, the goal last.
    waypoints: Vec<usize>,
    /// The waypoint the robot drives to (an index into `waypoints`).
    next: usize,
    /// The map version the rest of `path` was last found legal on.
    checked: u64,
}

/// The route layer of one robot ([module docs](self)).
pub struct Route {
    spacing: u32,
    field: Option<Field>,
    plan: Option<Plan>,
    counts: RouteCounts,
}

impl Route {
    /// A route layer with waypoints `spacing` cells apart along the route.
    pub fn new(spacing: u32) -> Result<Route, SpacingError> {
        Self::check_spacing(spacing as f64)?;
        Ok(Route {
            spacing,
            field: None,
            plan: None,
            counts: RouteCounts::default(),
        })
    }

    /// `spacing` as a spacing, or why it is none (for arguments from JavaScript and the
    /// command line, which come as numbers of any kind).
    pub fn check_spacing(spacing: f64) -> Result<u32, SpacingError> {
        if spacing.fract() == 0.0 && (1.0..=MAX_SPACING as f64).contains(&spacing) {
            Ok(spacing as u32)
        } else {
            Err(SpacingError(spacing))
        }
    }

    pub fn spacing(&self) -> u32 {
        self.spacing
    }

    pub fn counts(&self) -> RouteCounts {
        self.counts
    }

    /// Forgets the laid route (the robot or the goal moved: a new episode); the field is
    /// kept while the goal, rule and map stay.
    pub fn forget(&mut self) {
        self.plan = None;
    }

    /// The waypoints still ahead, the one driven to first and the goal last; empty when no
    /// route is laid (none asked for yet, or the goal cannot be reached on the known map).
    pub fn waypoints(&self) -> Vec<Cell> {
        self.plan.as_ref().map_or_else(Vec::new, |p| {
            p.waypoints[p.next..].iter().map(|&i| p.path[i]).collect()
        })
    }

    /// The cell the policy drives to, as of the last [`Route::update`] (`None` before one,
    /// or where no route could be laid).
    pub fn target(&self) -> Option<Cell> {
        self.plan.as_ref().map(|p| p.path[p.waypoints[p.next]])
    }

    /// Brings the route up to date with `k` and returns the cell the policy drives to now:
    /// the current waypoint, or the goal when no route can be laid (the goal is cut off on
    /// the known map). Cheap when nothing changed: the field is made anew only for a new goal
    /// or rule, and repaired when a change of the map under the route asks for it.
    pub fn update(&mut self, k: &Known) -> Cell {
        if k.agent == k.goal {
            self.plan = None;
            return k.goal;
        }
        let stale_key = match &self.field {
            Some(f) => f.field.goal() != k.goal || f.field.rule() != k.rule,
            None => true,
        };
        if stale_key {
            self.field = None;
            self.plan = None;
        }
        if let Some(p) = &mut self.plan {
            if p.checked != k.map_version {
                let from = p.waypoints[..p.next].last().copied().unwrap_or(0);
                if cut(k.grid, k.rule, &p.path[from..]) {
                    // The field is stale where the map changed: bring it up to date.
                    self.refresh_field(k);
                    self.plan = None;
                } else {
                    p.checked = k.map_version;
                }
            }
        }
        for _ in 0..2 {
            if self.field.is_none() {
                self.field = Some(Field::new(k));
                self.counts.fields += 1;
            }
            let field = &self.field.as_ref().expect("just set").field;
            let here = field.distance(k.agent);
            if let Some(p) = &mut self.plan {
                // Past waypoints: within a cell of the robot, or no nearer the goal than it.
                while p.next + 1 < p.waypoints.len() {
                    let w = p.path[p.waypoints[p.next]];
                    if k.agent.chebyshev(w) <= NEAR || here <= field.distance(w) {
                        p.next += 1;
                    } else {
                        break;
                    }
                }
                let ahead = field.distance(p.path[p.waypoints[p.next]]);
                // NaN where the field reaches neither (a robot on a cell freed since).
                let behind = here - ahead;
                let strayed = behind.is_nan() || behind > STRAY_SPACINGS * self.spacing as f64;
                if !strayed {
                    return p.path[p.waypoints[p.next]];
                }
                self.plan = None;
            }
            if here.is_finite() {
                self.plan = Some(self.lay(k, field));
                self.counts.routes += 1;
                let p = self.plan.as_ref().expect("just laid");
                return p.path[p.waypoints[p.next]];
            }
            // The robot stands where the field does not reach: on a cell freed since it was
            // made (make it again, once), or cut off from the goal.
            let fresh = self
                .field
                .as_ref()
                .is_some_and(|f| f.map_version == k.map_version);
            if fresh {
                break;
            }
            self.refresh_field(k);
        }
        k.goal
    }

    /// Brings the kept field up to date with `k`'s map, counting how.
    fn refresh_field(&mut self, k: &Known) {
        let field = self.field.as_mut().expect("a field to bring up to date");
        if field.refresh(k) {
            self.counts.repairs += 1;
        } else {
            self.counts.fields += 1;
        }
    }

    /// The route from the robot down `field`, its waypoints every `spacing` cells of route.
    fn lay(&self, k: &Known, field: &CostField) -> Plan {
        let path = field
            .path(k.grid, k.agent)
            .unwrap_or_else(|| vec![k.agent, k.goal]);
        let mut waypoints = Vec::new();
        let mut since = 0.0;
        for (i, w) in path.windows(2).enumerate() {
            since += if w[0].x != w[1].x && w[0].y != w[1].y {
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            if since >= self.spacing as f64 - 1e-9 && i + 2 < path.len() {
                waypoints.push(i + 1);
                since = 0.0;
            }
        }
        waypoints.push(path.len() - 1);
        Plan {
            path,
            waypoints,
            next: 0,
            checked: k.map_version,
        }
    }
}

/// Whether some move of `path` is no longer legal on `grid` under `rule`.
fn cut(grid: &Grid, rule: CornerRule, path: &[Cell]) -> bool {
    path.windows(2)
        .any(|w| Dir::between(w[0], w[1]).and_then(|d| grid.step(w[0], d, rule)) != Some(w[1]))
}

#[cfg(test)]
mod tests;

//! The navigator: the map, visit counts, agent, heading, goal and a policy; one [`step`] =
//! record the visit, decide, forced avoidance, move.
//!
//! Edits (cells, goal, robot) between steps take effect on the next step. The navigator never
//! panics and always acts when a legal move exists; when the goal cannot be reached it says
//! why in [`Status`].
//!
//! [`step`]: Navigator::step

use crate::encoder::{Encoder, EncoderError, Encoding, InputKind};
use crate::grid::{Cell, CornerRule, Dir, Grid};
use crate::planner;
use crate::policy::{Observation, Policy};
use crate::route::Route;
use crate::sensor::Unknown;
use serde::{Deserialize, Serialize};
use std::rc::Rc;

mod avoid;
mod edit;
mod measure;
mod resume;
mod route;
mod unknown;

pub use edit::{EditError, TaskError, RANDOM_GOAL_SPREAD};
pub use resume::ResumeError;

/// Where the navigator stands after a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// On its way; the goal is reachable.
    Moving,
    /// On the goal cell.
    Arrived,
    /// No path from the robot to the goal on the current map; it still moves.
    NoPath,
    /// Every neighbouring move is blocked; it cannot move at all.
    Boxed,
}

impl Status {
    /// A sentence for the user.
    pub fn message(self) -> &'static str {
        match self {
            Status::Moving => "driving to the goal",
            Status::Arrived => "goal reached",
            Status::NoPath => "no path to the goal: it is walled off, the robot keeps exploring",
            Status::Boxed => "boxed in: every neighbouring cell is blocked",
        }
    }
}

/// What one step did.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StepReport {
    pub status: Status,
    /// The move taken, if any.
    pub dir: Option<Dir>,
    /// Whether forced avoidance replaced the policy's choice.
    pub avoided: bool,
    /// Unknown terrain: the move ran into an obstacle the robot had not seen (it stays, now
    /// knowing the cell).
    pub bumped: bool,
    /// The robot's cell after the step.
    pub at: Cell,
    /// The moves that were not legal where the robot decided, one per [`Dir`] in index
    /// order: on the map it knew then, under the corner rule (the page's move rose greys
    /// them out).
    pub blocked: [bool; 8],
}

pub use avoid::{AVOIDANCE_ORDER, LOOP_TOP, LOOP_VISITS};

/// The robot and its world.
pub struct Navigator {
    grid: Grid,
    visits: Vec<u32>,
    legs: avoid::Legs,
    encoder: Encoder,
    agent: Cell,
    goal: Cell,
    heading: Dir,
    rule: CornerRule,
    policy: Box<dyn Policy>,
    path: Vec<Cell>,
    /// Counts the episodes begun (each replaced the path).
    episode: u64,
    path_length: f64,
    steps: u64,
    map_version: u64,
    last_scores: [f32; 8],
    last_encoding: Option<Encoding>,
    keep_encoding: Option<InputKind>,
    status: Status,
    reach: Option<Reach>,
    /// Unknown terrain: the true map (`grid` is then the known map).
    unknown: Option<Unknown>,
    /// Changes whenever a cell of the true map changes in unknown terrain.
    truth_version: u64,
    /// Route-guided driving: the policy's goal is the route's next waypoint; `None` drives
    /// straight for the goal (the paper's pure mode).
    route: Option<Route>,
    /// The true map's cost-to-go field to the goal and what it was computed for (`measure`;
    /// a cell, so that the measuring calls, which take `&self`, can keep it).
    goal_field: std::cell::RefCell<Option<(measure::FieldKey, Rc<planner::CostField>)>>,
}

impl Navigator {
    /// A navigator on `grid` from `start` to `goal` (both must be free) with input side
    /// `encoding_size`.
    pub fn new(
        grid: Grid,
        start: Cell,
        goal: Cell,
        rule: CornerRule,
        policy: Box<dyn Policy>,
        encoding_size: usize,
    ) -> Result<Navigator, NavigatorError> {
        check_free(&grid, start)?;
        check_free(&grid, goal)?;
        let visits = vec![0; grid.len()];
        let encoder = Encoder::new(&grid, &visits, encoding_size)?;
        policy
            .check_encoding_size(encoding_size)
            .map_err(NavigatorError::Policy)?;
        let mut nav = Navigator {
            legs: avoid::Legs::new(grid.len()),
            grid,
            visits,
            encoder,
            agent: start,
            goal,
            heading: Dir::E,
            rule,
            policy,
            path: vec![start],
            episode: 0,
            path_length: 0.0,
            steps: 0,
            map_version: 0,
            last_scores: [0.0; 8],
            last_encoding: None,
            keep_encoding: None,
            status: Status::Moving,
            reach: None,
            unknown: None,
            truth_version: 0,
            route: None,
            goal_field: Default::default(),
        };
        nav.heading = nav.initial_heading();
        nav.status = nav.current_status();
        Ok(nav)
    }

    fn initial_heading(&self) -> Dir {
        if self.agent == self.goal {
            return self.heading;
        }
        let d = self.goal.centre() - self.agent.centre();
        Dir::from_degrees(d.y.atan2(d.x).to_degrees())
    }

    /// The map the robot plans on: the true map, or in unknown terrain what it knows.
    pub fn grid(&self) -> &Grid {
        &self.grid
    }
    /// The true map (the same as [`Navigator::grid`] unless the terrain is unknown).
    pub fn truth(&self) -> &Grid {
        self.unknown.as_ref().map_or(&self.grid, |u| &u.truth)
    }
    /// Whether the robot explores unknown terrain with its laser.
    pub fn unknown_terrain(&self) -> bool {
        self.unknown.is_some()
    }
    pub fn visits(&self) -> &[u32] {
        &self.visits
    }
    pub fn agent(&self) -> Cell {
        self.agent
    }
    pub fn goal(&self) -> Cell {
        self.goal
    }
    pub fn heading(&self) -> Dir {
        self.heading
    }
    pub fn rule(&self) -> CornerRule {
        self.rule
    }
    pub fn policy_name(&self) -> &'static str {
        self.policy.name()
    }
    /// Where the robot stood after each step, the start first: one cell per step, so a step
    /// that bumped into an unseen obstacle (unknown terrain) repeats the cell it was spent on.
    pub fn path(&self) -> &[Cell] {
        &self.path
    }
    /// Changes whenever an episode begins ([`Navigator::new_episode`], which a new robot cell,
    /// a resumed path and the terrain switch call too): until then [`Navigator::path`] only
    /// grows, so a copy of its first cells stays a prefix of it.
    pub fn episode(&self) -> u64 {
        self.episode
    }
    pub fn path_length(&self) -> f64 {
        self.path_length
    }
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Changes whenever a cell of the map the robot plans on changes.
    pub fn map_version(&self) -> u64 {
        self.map_version
    }
    /// Changes whenever a cell of the true map changes in unknown terrain.
    pub fn truth_version(&self) -> u64 {
        self.truth_version
    }
    /// The policy's scores at the last step (world directions).
    pub fn last_scores(&self) -> [f32; 8] {
        self.last_scores
    }
    /// The encoding of the last step, when kept (see [`Navigator::keep_encoding`]) or when
    /// the policy needs one.
    pub fn last_encoding(&self) -> Option<&Encoding> {
        self.last_encoding.as_ref()
    }
    /// The status as of the last step, new episode or change of rule or terrain: an edit of
    /// the map counts from the next step on, which floods the map (when it must) once however
    /// many cells a stroke painted.
    pub fn status(&self) -> Status {
        self.status
    }
    pub fn encoder(&self) -> &Encoder {
        &self.encoder
    }

    /// Keep the encoding of every step for display even when the policy does not need it.
    pub fn keep_encoding(&mut self, keep: bool) {
        self.keep_encoding = keep.then_some(InputKind::Goselo);
    }

    /// Keep the encoding of input `kind` of every step (unless the policy asks for its own).
    pub fn keep_encoding_as(&mut self, kind: InputKind) {
        self.keep_encoding = Some(kind);
    }

    /// The encoding of the current state (computed now), of the input the policy sees (else
    /// the kept one's, else GOSELO's).
    pub fn encode_now(&self) -> Encoding {
        let kind = self
            .policy
            .input()
            .or(self.keep_encoding)
            .unwrap_or_default();
        self.encoder
            .encode_as(kind, self.agent, self.target(), self.heading, self.rule)
    }

    /// Drives with `policy` from the next step; an error, and the policy unchanged, if it
    /// cannot take this navigator's encodings.
    pub fn set_policy(&mut self, policy: Box<dyn Policy>) -> Result<(), NavigatorError> {
        policy
            .check_encoding_size(self.encoder.size())
            .map_err(NavigatorError::Policy)?;
        self.policy = policy;
        Ok(())
    }

    pub fn set_rule(&mut self, rule: CornerRule) {
        self.rule = rule;
        self.status = self.current_status();
    }

    /// Clears the visits and the path; the robot stays where it is.
    pub fn new_episode(&mut self) {
        for (i, v) in self.visits.iter_mut().enumerate() {
            if *v != 0 {
                *v = 0;
                let c = self.grid.cell(i);
                self.encoder.set_visits(c, 0);
            }
        }
        self.legs.clear();
        self.path = vec![self.agent];
        if let Some(r) = self.route.as_mut() {
            r.forget();
        }
        self.episode += 1;
        self.path_length = 0.0;
        self.steps = 0;
        self.last_encoding = None;
        self.last_scores = [0.0; 8];
        self.status = self.current_status();
    }

    /// Whether the goal can be reached from the robot's cell on the true map (a flood fill
    /// from the goal, recomputed only after the true map, goal or rule changed: in unknown
    /// terrain what the laser reveals changes only the known map).
    pub fn goal_reachable(&mut self) -> bool {
        let (truth, goal, rule) = (self.truth_key(), self.goal, self.rule);
        let fresh = matches!(&self.reach, Some(r)
            if r.truth == truth && r.goal == goal && r.rule == rule);
        if !fresh {
            let cells = planner::flood(self.truth(), goal, rule);
            self.reach = Some(Reach {
                truth,
                goal,
                rule,
                cells,
            });
        }
        self.reach.as_ref().expect("just set").cells[self.grid.index(self.agent)]
    }

    /// Which version of the true map this is: the known map's version in known terrain (the
    /// two are one), the true map's in unknown terrain. Switching the terrain bumps both. What
    /// is computed on the true map may be kept while this stays the same.
    pub fn truth_key(&self) -> (bool, u64) {
        match self.unknown {
            Some(_) => (true, self.truth_version),
            None => (false, self.map_version),
        }
    }

    fn current_status(&mut self) -> Status {
        if self.agent == self.goal {
            Status::Arrived
        } else if self.truth().moves(self.agent, self.rule).next().is_none() {
            Status::Boxed
        } else if !self.goal_reachable() {
            Status::NoPath
        } else {
            Status::Moving
        }
    }

    /// One step: record the visit, decide, apply forced avoidance, move.
    pub fn step(&mut self) -> StepReport {
        if self.agent == self.goal {
            self.status = Status::Arrived;
            return self.standing(self.blocked_moves());
        }
        self.sense();
        let blocked = self.blocked_moves();
        if blocked.iter().all(|&b| b) {
            // Boxed in: no move to decide, so no step and no visit (the path accounts for
            // every visit, as `resume` rebuilds them).
            self.status = self.current_status();
            return self.standing(blocked);
        }
        let ai = self.grid.index(self.agent);
        self.visits[ai] = self.visits[ai].saturating_add(1);
        self.encoder.set_visits(self.agent, self.visits[ai]);

        let target = self.update_route();
        self.legs.stand(ai, target);
        let encoding = self.policy.input().or(self.keep_encoding).map(|kind| {
            self.encoder
                .encode_as(kind, self.agent, target, self.heading, self.rule)
        });
        let obs = Observation {
            grid: &self.grid,
            visits: &self.visits,
            agent: self.agent,
            goal: target,
            heading: self.heading,
            rule: self.rule,
            map_version: self.map_version,
            encoding: encoding.as_ref(),
        };
        let scores = self.policy.scores(&obs);
        self.last_scores = scores;
        self.last_encoding = encoding;

        let escape = self.policy.escapes_loops();
        let here = avoid::Surroundings {
            grid: &self.grid,
            rule: self.rule,
            agent: self.agent,
            visits: &self.visits,
            legs: escape.then_some(&self.legs),
        };
        let (choice, avoided) = avoid::decide(&here, &scores, escape);
        let mut bumped = false;
        if let Some(d) = choice {
            // Legal on the known map; in unknown terrain the true map may still say no.
            match self.truth().step(self.agent, d, self.rule) {
                Some(next) => {
                    self.agent = next;
                    self.path.push(next);
                    self.path_length += d.cost();
                }
                None => {
                    // The step is spent where the robot stands: on the path again, so that
                    // the path accounts for every step and every visit (resume, the page's
                    // heat map).
                    bumped = true;
                    self.path.push(self.agent);
                    if let Some(n) = self.grid.neighbour(self.agent, d) {
                        let at = self.agent;
                        for c in [n, Cell::new(n.x, at.y), Cell::new(at.x, n.y)] {
                            self.learn(c);
                        }
                    }
                }
            }
            self.heading = d;
            self.steps += 1;
        }
        self.status = self.current_status();
        StepReport {
            status: self.status,
            dir: choice,
            avoided,
            bumped,
            at: self.agent,
            blocked,
        }
    }

    /// The report of a step in which there is nothing to decide and the robot stays.
    fn standing(&self, blocked: [bool; 8]) -> StepReport {
        StepReport {
            status: self.status,
            dir: None,
            avoided: false,
            bumped: false,
            at: self.agent,
            blocked,
        }
    }

    /// Which of the eight moves from the robot's cell the known map and the corner rule
    /// refuse, in [`Dir`] index order.
    fn blocked_moves(&self) -> [bool; 8] {
        Dir::ALL.map(|d| self.grid.step(self.agent, d, self.rule).is_none())
    }

    /// Runs until arrival or `max_steps` steps; returns the final status.
    pub fn run(&mut self, max_steps: u64) -> Status {
        for _ in 0..max_steps {
            let r = self.step();
            if r.status == Status::Arrived || r.status == Status::Boxed {
                break;
            }
        }
        self.status
    }
}

/// The cells connected to the goal on the true map ([`Navigator::goal_reachable`]'s cache),
/// and what they were flooded for.
struct Reach {
    /// [`Navigator::truth_key`] of the map flooded.
    truth: (bool, u64),
    goal: Cell,
    rule: CornerRule,
    cells: Vec<bool>,
}

/// A navigator could not be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum NavigatorError {
    #[error("{0}")]
    Edit(#[from] EditError),
    #[error("{0}")]
    Encoder(#[from] EncoderError),
    /// The policy cannot take this navigator's encodings.
    #[error("{0}")]
    Policy(#[from] crate::policy::EncodingMismatch),
}

fn check_free(grid: &Grid, c: Cell) -> Result<(), EditError> {
    if !grid.contains(c) {
        return Err(EditError::Outside {
            x: c.x as i64,
            y: c.y as i64,
            width: grid.width(),
            height: grid.height(),
        });
    }
    if grid.is_blocked(c) {
        return Err(EditError::Blocked(c.x, c.y));
    }
    Ok(())
}

#[cfg(test)]
mod tests;

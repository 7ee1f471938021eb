//! Evaluation: run a policy on scenarios and report success rate, path-length ratio to the
//! optimum and time per decision.

use crate::grid::{Cell, CornerRule, Grid};
use crate::navigator::{Navigator, Status};
use crate::planner::CostField;
use crate::policy::Policy;
use serde::Serialize;
use std::time::Instant;

/// One scenario to run.
#[derive(Clone, Copy, Debug)]
pub struct Episode<'a> {
    pub grid: &'a Grid,
    pub start: Cell,
    pub goal: Cell,
    /// Unknown terrain: the robot starts knowing nothing and sees with its laser.
    pub unknown: bool,
}

/// What one episode did.
#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    pub success: bool,
    pub path_length: f64,
    pub optimal: f64,
    pub steps: u64,
    /// Milliseconds of each decision (encode + policy + avoidance + move).
    #[serde(skip)]
    pub decision_ms: Vec<f64>,
}

/// Runs one episode with a step budget of `budget` times the optimal number of moves
/// (`None` when the goal cannot be reached from the start at all).
pub fn run_episode(
    ep: Episode,
    rule: CornerRule,
    policy: Box<dyn Policy>,
    budget: f64,
    encoding_size: usize,
) -> Option<Outcome> {
    let field = CostField::new(ep.grid, ep.goal, rule);
    let path = field.path(ep.grid, ep.start)?;
    let optimal = field.distance(ep.start);
    let max_steps = ((path.len() - 1) as f64 * budget).ceil().max(1.0) as u64;
    let mut nav = Navigator::new(
        ep.grid.clone(),
        ep.start,
        ep.goal,
        rule,
        policy,
        encoding_size,
    )
    .ok()?;
    nav.set_unknown_terrain(ep.unknown);
    let mut decision_ms = Vec::with_capacity(max_steps as usize);
    for _ in 0..max_steps {
        let t = Instant::now();
        let r = nav.step();
        decision_ms.push(t.elapsed().as_secs_f64() * 1e3);
        if r.status == Status::Arrived || r.status == Status::Boxed {
            break;
        }
    }
    Some(Outcome {
        success: nav.status() == Status::Arrived,
        path_length: nav.path_length(),
        optimal,
        steps: nav.steps(),
        decision_ms,
    })
}

/// The figures of a set of episodes.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    pub episodes: usize,
    pub success_rate: f64,
    /// Mean of path length / optimal length over the successful episodes.
    pub mean_path_ratio: f64,
    pub median_ms_per_decision: f64,
}

/// Summarises outcomes.
pub fn summarise(outcomes: &[Outcome]) -> Summary {
    let n = outcomes.len();
    let wins: Vec<&Outcome> = outcomes.iter().filter(|o| o.success).collect();
    let ratio = if wins.is_empty() {
        f64::NAN
    } else {
        wins.iter()
            .map(|o| {
                if o.optimal > 0.0 {
                    o.path_length / o.optimal
                } else {
                    1.0
                }
            })
            .sum::<f64>()
            / wins.len() as f64
    };
    let mut ms: Vec<f64> = outcomes
        .iter()
        .flat_map(|o| o.decision_ms.iter().copied())
        .collect();
    ms.sort_by(f64::total_cmp);
    Summary {
        episodes: n,
        success_rate: if n == 0 {
            f64::NAN
        } else {
            wins.len() as f64 / n as f64
        },
        mean_path_ratio: ratio,
        median_ms_per_decision: ms.get(ms.len() / 2).copied().unwrap_or(f64::NAN),
    }
}

/// Closed-loop success on `count` VIN-style worlds of side `n` drawn from `seed` (corner
/// cutting, budget 2x), a fresh policy from `make` per episode: the trainers' validation.
pub fn vin_worlds_success(
    n: u32,
    count: usize,
    seed: u64,
    encoding_size: usize,
    make: &dyn Fn() -> Box<dyn Policy>,
) -> Summary {
    use crate::generate::{generate, rng, MapKind};
    use rand::Rng;
    let mut r = rng(seed);
    let mut outcomes = Vec::new();
    let mut tries = 0;
    while outcomes.len() < count && tries < count * 5 {
        tries += 1;
        let Ok(grid) = generate(MapKind::Vin, n, n, r.random()) else {
            continue;
        };
        let Some(task) = crate::scenarios::random_task(&grid, CornerRule::Cut, 2.0, &mut r) else {
            continue;
        };
        let ep = Episode {
            grid: &grid,
            start: task.start,
            goal: task.goal,
            unknown: false,
        };
        if let Some(o) = run_episode(ep, CornerRule::Cut, make(), 2.0, encoding_size) {
            outcomes.push(o);
        }
    }
    summarise(&outcomes)
}

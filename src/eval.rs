//! One episode: a policy drives a fresh robot from a start to a goal under a budget of moves,
//! and what it did (reached or not, path length, the optimum, time per decision); several
//! policies on one task, as the page compares them. Summaries over many episodes are the lab's
//! (`goselo_lab::summary`).

use crate::grid::{Cell, CornerRule, Grid};
use crate::navigator::{Navigator, Status};
use crate::planner::CostField;
use crate::policy::Policy;
use serde::Serialize;

/// One scenario to run.
#[derive(Clone, Copy, Debug)]
pub struct Episode<'a> {
    pub grid: &'a Grid,
    pub start: Cell,
    pub goal: Cell,
    /// Unknown terrain: the robot starts knowing nothing and sees with its laser.
    pub unknown: bool,
    /// Route-guided driving with waypoints this many cells apart ([`crate::route`]); `None`:
    /// the paper's pure mode, the policy drives for the goal itself.
    pub route: Option<u32>,
}

/// What one episode did.
#[derive(Clone, Debug, Serialize)]
pub struct Outcome {
    pub success: bool,
    pub path_length: f64,
    pub optimal: f64,
    /// The octile distance from start to goal: the optimal length were there no obstacles.
    pub straight: f64,
    pub steps: u64,
    /// How many moves of the expert's path (one shortest way, [`CostField::path`]) squeeze
    /// diagonally between two blocked cells ([`Grid::squeezes`]), which only corner cutting
    /// allows.
    pub squeezes: u32,
    /// Milliseconds of each decision (encode + policy + avoidance + move).
    #[serde(skip)]
    pub decision_ms: Vec<f64>,
}

/// The most moves an episode may take: `budget` times the optimal number of moves (at least 1).
pub fn budget_steps(optimal_moves: usize, budget: f64) -> u64 {
    (optimal_moves as f64 * budget).ceil().max(1.0) as u64
}

/// Runs one episode with a step budget of `budget` times the optimal number of moves
/// (`None` when the goal cannot be reached from the start at all), timed by the system clock
/// (native only: WebAssembly has none, see [`run_episode_timed`]).
#[cfg(not(target_arch = "wasm32"))]
pub fn run_episode(
    ep: Episode,
    rule: CornerRule,
    policy: Box<dyn Policy>,
    budget: f64,
    encoding_size: usize,
) -> Option<Outcome> {
    run_episode_timed(ep, rule, policy, budget, encoding_size, &mut system_clock())
}

/// Milliseconds since the clock was made, by the system clock (native only).
#[cfg(not(target_arch = "wasm32"))]
pub fn system_clock() -> impl FnMut() -> f64 {
    let origin = std::time::Instant::now();
    move || origin.elapsed().as_secs_f64() * 1e3
}

/// `run_episode` (native only) with the decisions timed by `now` (milliseconds from any origin): the
/// system clock natively, `performance.now()` in WebAssembly, where `std::time` has none.
pub fn run_episode_timed(
    ep: Episode,
    rule: CornerRule,
    policy: Box<dyn Policy>,
    budget: f64,
    encoding_size: usize,
    now: &mut dyn FnMut() -> f64,
) -> Option<Outcome> {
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
    nav.set_route(ep.route).ok()?;
    // The episode's measures as the page takes them: the navigator's, from one field.
    let path = nav.expert_path()?;
    let optimal = nav.optimal_length()?;
    let max_steps = nav.budget_steps(budget)?;
    let mut decision_ms = Vec::with_capacity(max_steps as usize);
    for _ in 0..max_steps {
        let t = now();
        let r = nav.step();
        decision_ms.push(now() - t);
        if r.status == Status::Arrived || r.status == Status::Boxed {
            break;
        }
    }
    Some(Outcome {
        success: nav.status() == Status::Arrived,
        path_length: nav.path_length(),
        optimal,
        straight: ep.start.octile(ep.goal),
        steps: nav.steps(),
        squeezes: ep.grid.squeezes_along(&path),
        decision_ms,
    })
}

/// One policy's run of a task, as the page's side-by-side comparison shows it.
#[derive(Clone, Debug, Serialize, PartialEq)]
#[serde(rename_all = "camelCase")]
pub struct Comparison {
    /// [`Policy::name`].
    pub policy: String,
    pub reached: bool,
    pub steps: u64,
    /// The most moves the policy had: the budget times the optimal number of moves.
    pub budget_steps: u64,
    pub path_length: f64,
    pub optimal: f64,
    /// Path length over the optimal length; `None` when the goal was not reached.
    pub path_ratio: Option<f64>,
    pub median_ms_per_decision: f64,
    /// All decisions together: a policy that plans once (VIN, the expert) pays it here.
    pub total_ms: f64,
}

/// Runs every policy of `policies` on the same task under the same rule and budget, in that
/// order, each with a fresh robot; `None` when the goal cannot be reached from the start.
///
/// ```
/// use goselo::eval::{compare, Episode};
/// use goselo::formats::parse_movingai_map;
/// use goselo::grid::{Cell, CornerRule};
/// use goselo::policy::{ExpertPolicy, GreedyPolicy, Policy};
/// let map = "type octile\nheight 3\nwidth 8\nmap\n........\n..@@@@..\n........\n";
/// let grid = parse_movingai_map(map).unwrap();
/// let ep = Episode { grid: &grid, start: Cell::new(0, 1), goal: Cell::new(7, 1), unknown: false, route: None };
/// let policies: Vec<Box<dyn Policy>> = vec![Box::new(ExpertPolicy::new()), Box::new(GreedyPolicy)];
/// let mut clock = 0.0;
/// let runs = compare(ep, CornerRule::NoCut, 2.0, 16, policies, &mut || { clock += 0.25; clock })
///     .unwrap();
/// assert_eq!(runs[0].policy, "expert");
/// assert!(runs[0].reached);
/// assert!((runs[0].path_ratio.unwrap() - 1.0).abs() < 1e-9);
/// assert_eq!(runs[0].median_ms_per_decision, 0.25);
/// assert_eq!(runs[0].total_ms, 0.25 * runs[0].steps as f64);
/// assert_eq!(runs[1].policy, "greedy");
/// ```
pub fn compare(
    ep: Episode,
    rule: CornerRule,
    budget: f64,
    encoding_size: usize,
    policies: Vec<Box<dyn Policy>>,
    now: &mut dyn FnMut() -> f64,
) -> Option<Vec<Comparison>> {
    let field = CostField::new(ep.grid, ep.goal, rule);
    let moves = field.path(ep.grid, ep.start)?.len() - 1;
    let mut out = Vec::with_capacity(policies.len());
    for policy in policies {
        let name = policy.name().to_string();
        let o = run_episode_timed(ep, rule, policy, budget, encoding_size, now)?;
        out.push(Comparison {
            policy: name,
            reached: o.success,
            steps: o.steps,
            budget_steps: budget_steps(moves, budget),
            path_length: o.path_length,
            optimal: o.optimal,
            path_ratio: o.success.then(|| o.path_ratio()),
            median_ms_per_decision: median(o.decision_ms.clone()),
            total_ms: o.decision_ms.iter().sum(),
        });
    }
    Some(out)
}

/// The median of `v`, its upper middle value for an even count; NaN when `v` is empty.
pub fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

impl Outcome {
    /// Path length over the optimal length (1 when start and goal coincide).
    pub fn path_ratio(&self) -> f64 {
        if self.optimal > 0.0 {
            self.path_length / self.optimal
        } else {
            1.0
        }
    }

    /// How much longer the optimal path is than the straight line (1 = nothing in the way;
    /// 1 also when start and goal coincide).
    pub fn detour(&self) -> f64 {
        crate::scenarios::detour(self.optimal, self.straight)
    }
}

#[cfg(test)]
mod tests;

//! Evaluation: run a policy on scenarios and report success rate, path-length ratio to the
//! optimum and time per decision.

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
        let s = summarise(std::slice::from_ref(&o));
        out.push(Comparison {
            policy: name,
            reached: o.success,
            steps: o.steps,
            budget_steps: budget_steps(moves, budget),
            path_length: o.path_length,
            optimal: o.optimal,
            path_ratio: o.success.then_some(s.mean_path_ratio),
            median_ms_per_decision: s.median_ms_per_decision,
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

/// The figures of a set of episodes.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    pub episodes: usize,
    pub success_rate: f64,
    /// Mean of path length / optimal length over the successful episodes.
    pub mean_path_ratio: f64,
    pub median_ms_per_decision: f64,
}

impl Outcome {
    /// How much longer the optimal path is than the straight line (1 = nothing in the way;
    /// 1 also when start and goal coincide).
    pub fn detour(&self) -> f64 {
        crate::scenarios::detour(self.optimal, self.straight)
    }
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
    let ms: Vec<f64> = outcomes
        .iter()
        .flat_map(|o| o.decision_ms.iter().copied())
        .collect();
    Summary {
        episodes: n,
        success_rate: if n == 0 {
            f64::NAN
        } else {
            wins.len() as f64 / n as f64
        },
        mean_path_ratio: ratio,
        median_ms_per_decision: median(ms),
    }
}

/// Upper edges (cells of optimal length, exclusive) of the bands [`by_length`] splits
/// episodes into; each band is twice as long as the one before, the last is open.
pub const LENGTH_BAND_EDGES: [f64; 6] = [32.0, 64.0, 128.0, 256.0, 512.0, 1024.0];

/// Upper edges of the bands [`by_detour`] splits episodes into: the optimal length over the
/// straight-line (octile) distance, 1 where nothing stands in the way.
pub const DETOUR_BAND_EDGES: [f64; 5] = [1.05, 1.25, 1.5, 2.0, 4.0];

/// The figures of the episodes whose measure (optimal length, detour) lies in `[min, max)`.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Band {
    pub min: f64,
    /// `None`: no upper edge.
    pub max: Option<f64>,
    #[serde(flatten)]
    pub summary: Summary,
}

/// Outcomes grouped by `measure` into the bands `[first, edges[0])`, `[edges[0], edges[1])`,
/// …, `[last edge, ∞)`, lowest first, empty bands left out.
pub fn bands(
    outcomes: &[Outcome],
    first: f64,
    edges: &[f64],
    measure: impl Fn(&Outcome) -> f64,
) -> Vec<Band> {
    let mut out = Vec::new();
    let mut min = first;
    for i in 0..=edges.len() {
        let max = edges.get(i).copied();
        let band: Vec<Outcome> = outcomes
            .iter()
            .filter(|o| {
                let v = measure(o);
                v >= min && max.is_none_or(|m| v < m)
            })
            .cloned()
            .collect();
        if !band.is_empty() {
            out.push(Band {
                min,
                max,
                summary: summarise(&band),
            });
        }
        min = max.unwrap_or(f64::INFINITY);
    }
    out
}

/// Outcomes by optimal length, in the bands of [`LENGTH_BAND_EDGES`] from 0: where along the
/// path length a policy stops reaching the goal.
///
/// ```
/// use goselo::eval::{by_length, Outcome};
/// let o = |optimal: f64, success: bool| Outcome {
///     success,
///     path_length: optimal,
///     optimal,
///     straight: optimal,
///     steps: optimal as u64,
///     squeezes: 0,
///     decision_ms: vec![],
/// };
/// let bands = by_length(&[o(10.0, true), o(20.0, false), o(700.0, false)]);
/// assert_eq!(bands.len(), 2);
/// assert_eq!((bands[0].min, bands[0].max), (0.0, Some(32.0)));
/// assert_eq!(bands[0].summary.success_rate, 0.5);
/// assert_eq!((bands[1].min, bands[1].max), (512.0, Some(1024.0)));
/// assert_eq!(bands[1].summary.success_rate, 0.0);
/// ```
pub fn by_length(outcomes: &[Outcome]) -> Vec<Band> {
    bands(outcomes, 0.0, &LENGTH_BAND_EDGES, |o| o.optimal)
}

/// Outcomes by [`Outcome::detour`], in the bands of [`DETOUR_BAND_EDGES`] from 1: how far
/// the way round may stray from the straight line before a policy loses it.
pub fn by_detour(outcomes: &[Outcome]) -> Vec<Band> {
    bands(outcomes, 1.0, &DETOUR_BAND_EDGES, Outcome::detour)
}

/// Outcomes by [`Outcome::squeezes`], in the bands 0, 1 and 2 or more: whether a policy
/// takes the diagonal squeezes between two walls that corner cutting opens.
pub fn by_squeezes(outcomes: &[Outcome]) -> Vec<Band> {
    bands(outcomes, 0.0, &[1.0, 2.0], |o| f64::from(o.squeezes))
}

/// Closed-loop success on `count` VIN-style worlds of side `n` drawn from `seed` (corner
/// cutting, budget 2x), a fresh policy from `make` per episode: the trainers' validation.
#[cfg(not(target_arch = "wasm32"))]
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
            route: None,
        };
        if let Some(o) = run_episode(ep, CornerRule::Cut, make(), 2.0, encoding_size) {
            outcomes.push(o);
        }
    }
    summarise(&outcomes)
}

#[cfg(test)]
mod tests;

//! Figures over many episodes: success rate, mean path ratio and median decision time; the
//! same split into bands of optimal length, detour or squeezes; the trainers' validation on
//! VIN-style worlds.

use goselo::eval::{median, run_episode, Episode, Outcome};
use goselo::grid::CornerRule;
use goselo::policy::Policy;
use serde::Serialize;

/// The figures of a set of episodes.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Summary {
    pub episodes: usize,
    pub success_rate: f64,
    /// Mean of path length / optimal length over the successful episodes.
    pub mean_path_ratio: f64,
    pub median_ms_per_decision: f64,
}

impl Summary {
    /// The 95 % Wilson score interval of the success rate, `(low, high)`; `None` for no
    /// episodes. Unlike the normal approximation it stays inside `[0, 1]` and is not empty
    /// at 0 % or 100 %.
    ///
    /// ```
    /// use goselo_lab::summary::Summary;
    /// let s = Summary { episodes: 1000, success_rate: 0.99, mean_path_ratio: 1.0, median_ms_per_decision: 0.1 };
    /// let (lo, hi) = s.wilson().unwrap();
    /// assert!((lo - 0.9817).abs() < 1e-4 && (hi - 0.9946).abs() < 1e-4);
    /// ```
    pub fn wilson(&self) -> Option<(f64, f64)> {
        if self.episodes == 0 {
            return None;
        }
        const Z: f64 = 1.959_963_984_540_054;
        let n = self.episodes as f64;
        // The count of successes the rate was made of.
        let p = (self.success_rate * n).round() / n;
        let z2 = Z * Z;
        let centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
        let half = Z / (1.0 + z2 / n) * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
        Some(((centre - half).max(0.0), (centre + half).min(1.0)))
    }
}

/// Summarises outcomes.
pub fn summarise(outcomes: &[Outcome]) -> Summary {
    let n = outcomes.len();
    let wins: Vec<&Outcome> = outcomes.iter().filter(|o| o.success).collect();
    let ratio = if wins.is_empty() {
        f64::NAN
    } else {
        wins.iter().map(|o| o.path_ratio()).sum::<f64>() / wins.len() as f64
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
/// use goselo::eval::Outcome;
/// use goselo_lab::summary::by_length;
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
pub fn vin_worlds_success(
    n: u32,
    count: usize,
    seed: u64,
    encoding_size: usize,
    make: &dyn Fn() -> Box<dyn Policy>,
) -> Summary {
    use goselo::generate::{generate, rng, MapKind};
    use rand::Rng;
    let mut r = rng(seed);
    let mut outcomes = Vec::new();
    let mut tries = 0;
    while outcomes.len() < count && tries < count * 5 {
        tries += 1;
        let Ok(grid) = generate(MapKind::Vin, n, n, r.random()) else {
            continue;
        };
        let Some(task) = goselo::scenarios::random_task(&grid, CornerRule::Cut, 2.0, &mut r) else {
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

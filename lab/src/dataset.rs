//! Training data: GOSELO encodings along trajectories, each labelled with the expert's
//! optimal moves as a set of goal-frame classes (paper III.C labels one best move; with ties
//! between equally short moves a single label would depend on the world orientation, which the
//! goal-aligned encoding hides).
//!
//! Round 0 follows the expert; later rounds follow the network and ask the expert at every
//! step (the paper's self-training, DAgger-style), so that the network learns to recover from
//! its own mistakes. Every episode is reproducible from `(seed, index)`.

use goselo::encoder::{is_obstacle_channel, mirror_class, InputKind};
use goselo::grid::Grid;
use goselo::navigator::Navigator;
use goselo::planner::CostField;
use goselo::policy::{ExpertPolicy, Policy};

mod mix;
pub use mix::*;

/// Obstacle channels are stored as `round(v * 255)`, visit channels as `round(v * 255 / 4)`.
pub const OBSTACLE_SCALE: f32 = 255.0;
pub const VISIT_SCALE: f32 = 255.0 / goselo::encoder::VISIT_CAP;

/// Samples, quantised to bytes.
#[derive(Clone, Debug, Default)]
pub struct Samples {
    pub size: usize,
    /// Channels per sample (the input kind's).
    pub channels: usize,
    pub x: Vec<u8>,
    /// Per sample, the optimal goal-frame classes as bits (bit `k` = class `k`).
    pub optimal: Vec<u8>,
}

impl Samples {
    pub fn new(size: usize, channels: usize) -> Self {
        Samples {
            size,
            channels,
            x: Vec::new(),
            optimal: Vec::new(),
        }
    }

    pub fn len(&self) -> usize {
        self.optimal.len()
    }

    pub fn is_empty(&self) -> bool {
        self.optimal.is_empty()
    }

    fn plane(&self) -> usize {
        self.size * self.size
    }

    /// Adds one encoding with its optimal classes (bits, see [`optimal_classes`]).
    pub fn push(&mut self, data: &[f32], optimal: u8) {
        let p = self.plane();
        for (c, chunk) in data.chunks(p).enumerate() {
            let scale = if is_obstacle_channel(c) {
                OBSTACLE_SCALE
            } else {
                VISIT_SCALE
            };
            self.x.extend(
                chunk
                    .iter()
                    .map(|&v| (v * scale).round().clamp(0.0, 255.0) as u8),
            );
        }
        self.optimal.push(optimal);
    }

    pub fn extend(&mut self, other: Samples) {
        self.x.extend(other.x);
        self.optimal.extend(other.optimal);
    }

    /// Sample `i` as floats into `out`, mirrored left-right when `mirror`; returns its optimal
    /// classes (mirrored too: goal-frame class `k` becomes `(4 - k) mod 8`).
    pub fn get(&self, i: usize, mirror: bool, out: &mut [f32]) -> u8 {
        let (s, p) = (self.size, self.plane());
        let per = self.channels * p;
        let src = &self.x[i * per..(i + 1) * per];
        for c in 0..self.channels {
            let scale = if is_obstacle_channel(c) {
                OBSTACLE_SCALE
            } else {
                VISIT_SCALE
            };
            for r in 0..s {
                for j in 0..s {
                    let sj = if mirror { s - 1 - j } else { j };
                    out[c * p + r * s + j] = src[c * p + r * s + sj] as f32 / scale;
                }
            }
        }
        let bits = self.optimal[i];
        if mirror {
            mirror_bits(bits)
        } else {
            bits
        }
    }
}

/// A set of classes (bits) mirrored class by class.
pub fn mirror_bits(bits: u8) -> u8 {
    (0..8)
        .filter(|k| bits & (1 << k) != 0)
        .fold(0, |m, k| m | 1 << mirror_class(k))
}

/// The label at `at`: the optimal moves (ties within 1e-9) as goal-frame classes, bit `k` for
/// class `k`.
pub fn optimal_classes(
    field: &CostField,
    grid: &Grid,
    at: goselo::grid::Cell,
    frame: &goselo::encoder::Frame,
) -> u8 {
    classes(&field.optimal_moves(grid, at), frame)
}

/// How the robot drives in the episodes [`collect`] records.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Driving {
    /// Route-guided with this waypoint spacing ([`goselo::route`]); `None`: the pure mode.
    pub route: Option<u32>,
    /// Unknown terrain: the robot sees with its laser and the expert plans on what it has
    /// seen, as [`ExpertPolicy`] does there.
    pub unknown: bool,
}

impl Driving {
    /// "known" or "unknown", the terrain driven in (training's progress lines).
    pub fn terrain(self) -> &'static str {
        if self.unknown {
            "unknown"
        } else {
            "known"
        }
    }
}

/// Samples of `episodes` episodes starting at `first`, following `make_policy()` (the expert
/// when `None`) for at most `budget` times the optimal number of moves (at least twice in
/// unknown terrain, where the way is found as it is seen), labelled by the expert; the
/// encodings are those of `input` at side `size`. The label is the expert's toward the cell
/// the encoding is built toward (the goal, or route-guided the current waypoint), on the map
/// the robot knows as the decision was made.
#[allow(clippy::too_many_arguments)]
pub fn collect(
    mix: &MapMix,
    seed: u64,
    first: u64,
    episodes: u64,
    size: usize,
    input: InputKind,
    budget: f64,
    driving: Driving,
    mut make_policy: Option<&mut dyn FnMut() -> Box<dyn Policy>>,
) -> Samples {
    let mut out = Samples::new(size, input.channels());
    let budget = if driving.unknown {
        budget.max(2.0)
    } else {
        budget
    };
    for index in first..first + episodes {
        let Some((grid, rule, task)) = episode_setup(mix, seed, index) else {
            continue;
        };
        let field = CostField::new(&grid, task.goal, rule);
        let Some(path) = field.path(&grid, task.start) else {
            continue;
        };
        let policy: Box<dyn Policy> = match make_policy.as_mut() {
            Some(f) => f(),
            None => Box::new(ExpertPolicy::new()),
        };
        let learner = make_policy.is_some();
        let Ok(mut nav) = Navigator::new(grid.clone(), task.start, task.goal, rule, policy, size)
        else {
            continue;
        };
        if nav.set_route(driving.route).is_err() {
            continue;
        }
        nav.set_unknown_terrain(driving.unknown);
        nav.keep_encoding_as(input);
        let max_steps = ((path.len() - 1) as f64 * budget).ceil() as u64;
        // Long episodes keep every `stride`-th step, so that big maps do not crowd out the rest.
        let stride = mix
            .samples_per_path
            .map_or(1, |k| (path.len() - 1).div_ceil(k.max(1)).max(1)) as u64;
        let pure = driving == Driving::default();
        for step in 0..max_steps {
            let at = nav.agent();
            if at == task.goal {
                break;
            }
            // What the step will see and drive to: the scan it begins with, the route after it.
            nav.look();
            let target = nav.update_route();
            // The pure mode's label comes from the one field to the goal; otherwise from a
            // search toward the target on the known map that stops at the robot's cell, whose
            // optimal moves are exact there (they lead to cells settled before it).
            let toward;
            let label = if pure {
                &field
            } else {
                toward = CostField::until(nav.grid(), target, rule, at);
                &toward
            };
            let optimal = label.optimal_moves(nav.grid(), at);
            let best = label.best_move(nav.grid(), at);
            nav.step();
            // The encoding the policy saw at `at` (the visit there already counted).
            let Some(enc) = nav.last_encoding() else {
                break;
            };
            if step % stride == 0 && optimal.iter().any(|&o| o) {
                out.push(&enc.data, classes(&optimal, &enc.frame));
            }
            // The expert's own episodes end where it left its path (in unknown terrain it
            // bumps into walls it has not seen: its episodes go on).
            if !learner
                && !driving.unknown
                && Some(nav.agent()) != best.and_then(|d| grid.neighbour(at, d))
            {
                break;
            }
        }
    }
    out
}

/// Optimal moves (by direction index) as goal-frame classes, bit `k` for class `k`.
fn classes(optimal: &[bool; 8], frame: &goselo::encoder::Frame) -> u8 {
    goselo::grid::Dir::ALL
        .into_iter()
        .filter(|d| optimal[d.index()])
        .fold(0, |m, d| m | 1 << frame.class_of(d))
}

#[cfg(test)]
mod tests;

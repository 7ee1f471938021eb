//! From the policy's scores to the move the robot makes: the best legal move, forced avoidance
//! when the best is illegal (paper, released demo code) and loop escape (not in the paper).
//! With loop escape on, both count only the visits of the current leg ([`Legs`]); without
//! it (the paper's rollout, and the policies that do not escape loops) every visit counts.

use crate::grid::{Cell, CornerRule, Dir, Grid};

/// Loop escape (for policies whose [`crate::Policy::escapes_loops`] is true): when the best
/// move leads onto a cell stood on at least this many times, one of them since the robot's
/// target last changed, the robot takes instead, among the [`LOOP_TOP`] best-scored legal
/// moves, the one onto the least visited cell. A deterministic network in a state it has seen
/// before would otherwise repeat itself; with another target it is in another state. 1 (any cell already
/// stood on) was chosen over 2 and 3 by measurement on tuning worlds (docs/experiments/log.md, "Loop escape").
pub const LOOP_VISITS: u32 = 1;

/// How many of the best-scored moves loop escape chooses among: 5 over 2, 3, 4 and 8 by
/// measurement in unknown terrain, route-guided (docs/experiments/route-guided.md, try 8).
pub const LOOP_TOP: usize = 5;

/// Relative turns tried by forced avoidance, in steps of 45 degrees.
pub const AVOIDANCE_ORDER: [i32; 7] = [1, -1, 2, -2, 3, -3, 4];

/// The legs of an episode: a leg is the robot's way while its target (the route's waypoint,
/// or the goal in the pure mode) stays the same. A cell stood on during an earlier leg is no
/// loop: with another target the network sees another encoding and need not repeat itself,
/// and in unknown terrain the way to a new waypoint often lies back across the robot's trail
/// (docs/experiments/route-guided.md, try 8). In the pure mode an episode is one leg.
pub(super) struct Legs {
    /// Per cell, the leg it was last stood on (0: not this episode).
    stamp: Vec<u32>,
    /// The current leg, from 1.
    leg: u32,
    /// The current leg's target (`None` before the episode's first step).
    target: Option<Cell>,
}

impl Legs {
    /// The legs of a map of `cells` cells, none begun.
    pub fn new(cells: usize) -> Legs {
        Legs {
            stamp: vec![0; cells],
            leg: 1,
            target: None,
        }
    }

    /// Forgets every leg (a new episode).
    pub fn clear(&mut self) {
        self.stamp.fill(0);
        self.leg = 1;
        self.target = None;
    }

    /// The robot stands on cell `i` driving to `target`: a new leg when the target changed.
    pub fn stand(&mut self, i: usize, target: Cell) {
        if self.target != Some(target) {
            if self.target.is_some() {
                if self.leg == u32::MAX {
                    // Four billion legs: begin the numbering again rather than wrap onto
                    // old stamps.
                    self.stamp.fill(0);
                    self.leg = 0;
                }
                self.leg += 1;
            }
            self.target = Some(target);
        }
        self.stamp[i] = self.leg;
    }

    /// Whether cell `i` was stood on during the current leg.
    pub fn on_leg(&self, i: usize) -> bool {
        self.stamp[i] == self.leg
    }
}

/// Where the robot stands: the map it plans on, the corner rule and the visit counts.
pub(super) struct Surroundings<'a> {
    pub grid: &'a Grid,
    pub rule: CornerRule,
    pub agent: Cell,
    pub visits: &'a [u32],
    /// Which cells were stood on this leg (with loop escape on); `None`: count every visit.
    pub legs: Option<&'a Legs>,
}

impl Surroundings<'_> {
    /// The visits avoidance counts on the cell with index `i`: all of them when it was stood
    /// on this leg or legs are not counted, none otherwise.
    fn leg_visits(&self, i: usize) -> u32 {
        match self.legs {
            Some(legs) if !legs.on_leg(i) => 0,
            _ => self.visits[i],
        }
    }

    /// Of the legal moves among `candidates`, the one onto the least visited cell (the first
    /// on ties).
    fn least_visited(&self, candidates: impl IntoIterator<Item = Dir>) -> Option<Dir> {
        let mut pick: Option<(Dir, u32)> = None;
        for d in candidates {
            if let Some(n) = self.grid.step(self.agent, d, self.rule) {
                let v = self.leg_visits(self.grid.index(n));
                if pick.is_none_or(|(_, pv)| v < pv) {
                    pick = Some((d, v));
                }
            }
        }
        pick.map(|(d, _)| d)
    }
}

/// NaN scores count as the worst.
fn score(scores: &[f32; 8], d: Dir) -> f32 {
    let s = scores[d.index()];
    if s.is_nan() {
        f32::NEG_INFINITY
    } else {
        s
    }
}

/// The policy's best move (the first of the best on ties), replaced by forced avoidance when
/// it is illegal: relative turns [`AVOIDANCE_ORDER`] from it, the legal one whose cell has the
/// fewest visits (first in that order on ties); with `escape`, replaced by loop escape
/// ([`LOOP_VISITS`]) when it is legal but leads back onto a cell visited this leg. Returns the move
/// (`None` when no move is legal) and whether forced avoidance chose it.
pub(super) fn decide(at: &Surroundings, scores: &[f32; 8], escape: bool) -> (Option<Dir>, bool) {
    let mut best = Dir::ALL[0];
    let mut best_score = f32::NEG_INFINITY;
    for d in Dir::ALL {
        let s = score(scores, d);
        if s > best_score {
            best = d;
            best_score = s;
        }
    }
    let Some(n) = at.grid.step(at.agent, best, at.rule) else {
        return (
            at.least_visited(AVOIDANCE_ORDER.map(|k| best.rotate(k))),
            true,
        );
    };
    if escape && at.leg_visits(at.grid.index(n)) >= LOOP_VISITS {
        let mut ranked = Dir::ALL;
        ranked.sort_by(|a, b| score(scores, *b).total_cmp(&score(scores, *a)));
        return (
            Some(
                at.least_visited(ranked.into_iter().take(LOOP_TOP))
                    .unwrap_or(best),
            ),
            false,
        );
    }
    (Some(best), false)
}

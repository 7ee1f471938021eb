//! From the policy's scores to the move the robot makes: the best legal move, forced avoidance
//! when the best is illegal (paper, released demo code) and loop escape (not in the paper).

use crate::grid::{Cell, CornerRule, Dir, Grid};

/// Loop escape (for policies whose [`crate::Policy::escapes_loops`] is true): when the best
/// move leads onto a cell stood on at least this many times, the robot takes instead, among the
/// [`LOOP_TOP`] best-scored legal moves, the one onto the least visited cell. A deterministic
/// network in a state it has seen before would otherwise repeat itself. 1 (any cell already
/// stood on) was chosen over 2 and 3 by measurement on tuning worlds (docs/experiments/log.md, "Loop escape").
pub const LOOP_VISITS: u32 = 1;

/// How many of the best-scored moves loop escape chooses among.
pub const LOOP_TOP: usize = 4;

/// Relative turns tried by forced avoidance, in steps of 45 degrees.
pub const AVOIDANCE_ORDER: [i32; 7] = [1, -1, 2, -2, 3, -3, 4];

/// Where the robot stands: the map it plans on, the corner rule and the visit counts.
pub(super) struct Surroundings<'a> {
    pub grid: &'a Grid,
    pub rule: CornerRule,
    pub agent: Cell,
    pub visits: &'a [u32],
}

impl Surroundings<'_> {
    /// Of the legal moves among `candidates`, the one onto the least visited cell (the first
    /// on ties).
    fn least_visited(&self, candidates: impl IntoIterator<Item = Dir>) -> Option<Dir> {
        let mut pick: Option<(Dir, u32)> = None;
        for d in candidates {
            if let Some(n) = self.grid.step(self.agent, d, self.rule) {
                let v = self.visits[self.grid.index(n)];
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
/// ([`LOOP_VISITS`]) when it is legal but leads back onto a visited cell. Returns the move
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
    if escape && at.visits[at.grid.index(n)] >= LOOP_VISITS {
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

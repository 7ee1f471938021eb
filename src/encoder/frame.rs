//! The goal-aligned frame of an encoding: where the agent, the goal and the image centre lie,
//! how the image's axes lie on the map, and the eight move classes in that frame.

use super::REACTIVE_SIDES;
use crate::grid::{Cell, Dir};
use glam::DVec2;
use serde::{Deserialize, Serialize};

/// The goal-aligned frame of one encoding: where P, G and M are and how the image axes lie on
/// the map.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Frame {
    pub agent: Cell,
    pub goal: Cell,
    /// Midpoint of PG (map coordinates, cell centres at +0.5).
    pub centre: [f64; 2],
    /// `floor(|PG|)`.
    pub l: u32,
    /// Image-space angle of G - P in degrees (the heading's angle when P == G).
    pub theta_deg: f64,
    /// Unit vector of the image's +x (right) axis on the map.
    pub right: [f64; 2],
    /// Unit vector of the image's +y (down) axis on the map: from G towards P.
    pub down: [f64; 2],
    /// Crop sides in map cells: `L + 4`, `4·max(L, 1)`, `8·max(L, 1)`.
    pub sides: [f64; 3],
}

impl Frame {
    /// The frame for agent `agent`, goal `goal`; `heading` sets "up" only when P == G.
    pub fn new(agent: Cell, goal: Cell, heading: Dir) -> Frame {
        let p = agent.centre();
        let g = goal.centre();
        let d = g - p;
        let dx = goal.x as i64 - agent.x as i64;
        let dy = goal.y as i64 - agent.y as i64;
        let l = ((dx * dx + dy * dy) as u64).isqrt() as u32;
        let (u, theta_deg) = if dx == 0 && dy == 0 {
            let (hx, hy) = heading.offset();
            (
                DVec2::new(hx as f64, hy as f64).normalize(),
                heading.degrees(),
            )
        } else {
            (d.normalize(), (dy as f64).atan2(dx as f64).to_degrees())
        };
        let down = -u;
        let right = DVec2::new(-u.y, u.x);
        let lm = l.max(1) as f64;
        Frame {
            agent,
            goal,
            centre: ((p + g) * 0.5).to_array(),
            l,
            theta_deg,
            right: right.to_array(),
            down: down.to_array(),
            sides: [l as f64 + 4.0, 4.0 * lm, 8.0 * lm],
        }
    }

    /// This frame with `L` at most `max_l`: when the goal is farther, the crops are those of a
    /// goal `max_l` cells from the agent on the line to the real one (centre on that line,
    /// sides `max_l + 4`, `4 max_l`, `8 max_l`); orientation, `l` and the goal stay.
    pub fn nearer(self, max_l: f64) -> Frame {
        if self.l as f64 <= max_l {
            return self;
        }
        let p = self.agent.centre();
        let up = -DVec2::from(self.down);
        Frame {
            centre: (p + up * (max_l / 2.0)).to_array(),
            sides: [max_l + 4.0, 4.0 * max_l, 8.0 * max_l],
            ..self
        }
    }

    /// The un-rotated frame of the reactive baseline: centred on the agent, north up (so that
    /// class `k` is world direction `k`), crops of [`REACTIVE_SIDES`] cells.
    pub fn agent_centred(agent: Cell, goal: Cell) -> Frame {
        let dx = goal.x as i64 - agent.x as i64;
        let dy = goal.y as i64 - agent.y as i64;
        Frame {
            agent,
            goal,
            // The agent cell's lower-right corner, so that at one cell per pixel the pixels
            // are the cells (the agent on pixel (S/2 - 1, S/2 - 1)).
            centre: [agent.x as f64 + 1.0, agent.y as f64 + 1.0],
            l: ((dx * dx + dy * dy) as u64).isqrt() as u32,
            theta_deg: -90.0,
            right: [1.0, 0.0],
            down: [0.0, 1.0],
            sides: REACTIVE_SIDES,
        }
    }

    /// The map point under continuous pixel coordinates `(px, py)` of crop `crop` at input
    /// side `size` (pixel centres at +0.5).
    pub fn to_map(&self, crop: usize, size: usize, px: f64, py: f64) -> DVec2 {
        let s = self.sides[crop] / size as f64;
        let half = size as f64 / 2.0;
        DVec2::from(self.centre)
            + DVec2::from(self.right) * ((px - half) * s)
            + DVec2::from(self.down) * ((py - half) * s)
    }

    /// Continuous pixel coordinates of a map point in crop `crop` at input side `size`.
    pub fn to_pixel(&self, crop: usize, size: usize, p: DVec2) -> DVec2 {
        let s = self.sides[crop] / size as f64;
        let half = size as f64 / 2.0;
        let v = p - DVec2::from(self.centre);
        DVec2::new(
            v.dot(DVec2::from(self.right)) / s + half,
            v.dot(DVec2::from(self.down)) / s + half,
        )
    }

    /// The world move for network class `k` (classes use the direction table in the goal
    /// frame; class 6, "up", is straight towards the goal):
    /// `round((45k + θ + 90) / 45) mod 8`.
    pub fn world_dir(&self, class: usize) -> Dir {
        Dir::from_index(class + self.turn())
    }

    /// `round((θ + 90) / 45) mod 8`: how many 45° steps the class table is turned on the map.
    fn turn(&self) -> usize {
        (((self.theta_deg + 90.0) / 45.0).round() as i64).rem_euclid(8) as usize
    }

    /// The network class whose world move is `d` (the inverse of [`Frame::world_dir`]).
    pub fn class_of(&self, d: Dir) -> usize {
        (d.index() + 8 - self.turn()) % 8
    }
}

/// The class a move becomes when the encoding is mirrored left to right: E↔W, SE↔SW, NE↔NW.
pub fn mirror_class(k: usize) -> usize {
    (12 - k) % 8
}

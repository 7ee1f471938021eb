//! The GOSELO encoder (paper III.A, Fig. 4): obstacle map + visit-count map + agent + goal →
//! a `[6, S, S]` tensor, channel-planar.
//!
//! 1. `θ` is the direction from the agent P to the goal G; the maps are turned and moved so
//!    that G lies straight above P and the midpoint M of PG is the image centre.
//! 2. `L = floor(|PG|)` in cells (the released code's `int(distance)`).
//! 3. Three squares centred at M, of side `L + 4`, `4L` and `8L`, are resized to `S x S` by area
//!    averaging. Channels: obstacles at the three sides, then visits at the three sides.
//!
//! Area averaging: output pixel `(i, j)` of a crop of side `C` covers a turned square of side
//! `C / S` map cells around its sample point. Its value is the mean of the map over that
//! square's axis-aligned bounding box (side `C / S · (|cos θ| + |sin θ|)`): exactly the pixel's
//! footprint for `θ` a multiple of 90°, and otherwise a box that covers it, so that no cell
//! falls between the footprints of neighbouring pixels (boxes of the pixel's own area would
//! leave diamond-shaped gaps at 45°). The map is piecewise constant, so for boxes narrower
//! than 16 cells the integral is exact (a summed-area table, [`crate::sat`]); wider boxes read
//! a coarser level of a [`Pyramid`] of block sums (exact over whole blocks, proportional within
//! the blocks the box's edges cut). One encoding reads O(6·S²) table entries whatever `L` and
//! the map size are; changing a cell costs O(T² + W + H + WH/T²).
//!
//! Cells outside the map read as obstacles (and unvisited). The released code reads them as
//! free; on the bordered maps it was trained on this changes nothing inside the border, and on
//! maps without a border it keeps the network from planning a way round through the outside.
//!
//! Edge cases the released code leaves open:
//! * P == G: `L = 0` and the "up" direction is the agent's heading;
//! * crops never shrink below `L + 4 = 4`, `4·max(L, 1)` and `8·max(L, 1)` cells, so P next
//!   to G (`L = 1`) gives sides 5, 4 and 8.

use crate::grid::{Cell, CornerRule, Dir, Grid};
use crate::names;
use crate::pyramid::Pyramid;
use glam::DVec2;
use serde::{Deserialize, Serialize};

mod frame;
pub use frame::{mirror_class, Frame};

/// Channels of a GOSELO map.
pub const CHANNELS: usize = 6;

/// What the network is shown. The three the paper compares are `CHANNELS x S x S`, so that
/// the same network (and the same compute budget) runs on each; only the main model is GOSELO
/// proper. The local view, tried and not shipped, adds [`LOCAL_CHANNELS`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum InputKind {
    /// The GOSELO map: goal-aligned obstacle and visit crops.
    #[default]
    Goselo,
    /// The ablation: the GOSELO map with the three visit channels left at zero.
    NoVisits,
    /// The reactive-CNN baseline: agent-centred, un-rotated (north up) obstacle crops of
    /// [`REACTIVE_SIDES`] cells and, in the other three channels, the goal: its pixel when it
    /// lies inside the crop, else the border pixel on the way to it.
    Reactive,
    /// A departure from the paper: the GOSELO map plus two channels of a local view, obstacles
    /// and visits in a goal-aligned square of [`LOCAL_SIDE`] cells centred on the agent, so
    /// that one-cell doors and walls stay sharp however far away the goal is (the `L + 4` crop
    /// of a 300-cell task at 32 pixels averages ~10 cells into a pixel).
    #[serde(rename = "goselo-local")]
    GoseloLocal,
    /// A departure from the paper: the GOSELO map with each obstacle pixel's mean replaced by
    /// its square root, so that a one-cell wall averaged into a pixel of ~10 cells (0.1) still
    /// reads as a wall (0.32); pixels that are all free or all wall keep 0 and 1.
    #[serde(rename = "goselo-sqrt")]
    GoseloSqrt,
    /// A departure from the paper: the GOSELO map of a goal at most [`NEAR_L`] cells away on
    /// the straight line to the real one (the same frame orientation, so the same moves), so
    /// that the `L + 4` crop keeps about two cells a pixel however far away the goal is.
    #[serde(rename = "goselo-near")]
    GoseloNear,
    /// A departure from the paper: the GOSELO map plus one plane that tells the corner rule,
    /// all 1 where diagonal moves may cut corners and all 0 where they may not, so that the
    /// network need not guess from the map whether a diagonal gap between two walls is a way
    /// through (the training mix drives VIN-style worlds with corner cutting, the others without).
    #[serde(rename = "goselo-rule")]
    GoseloRule,
}

/// The longest `L` of [`InputKind::GoseloNear`]'s crops, in cells: sides of 68, 256 and 512.
pub const NEAR_L: f64 = 64.0;

impl InputKind {
    /// Channels of this input: [`CHANNELS`], plus [`LOCAL_CHANNELS`] for the local view and
    /// one for the corner rule's plane.
    pub fn channels(self) -> usize {
        match self {
            InputKind::GoseloLocal => CHANNELS + LOCAL_CHANNELS,
            InputKind::GoseloRule => CHANNELS + 1,
            _ => CHANNELS,
        }
    }
}

/// Whether channel `c` of an encoding holds obstacles (in `[0, 1]`) rather than visits (in
/// `[0, VISIT_CAP]`): the three GOSELO obstacle channels and the local view's first.
pub fn is_obstacle_channel(c: usize) -> bool {
    c < 3 || c == CHANNELS
}

/// Channels the local view adds: obstacles, then visits.
pub const LOCAL_CHANNELS: usize = 2;

/// Side, in cells, of the local view of [`InputKind::GoseloLocal`].
pub const LOCAL_SIDE: f64 = 32.0;

impl InputKind {
    pub const ALL: [InputKind; 7] = [
        InputKind::Goselo,
        InputKind::GoseloLocal,
        InputKind::GoseloSqrt,
        InputKind::GoseloNear,
        InputKind::GoseloRule,
        InputKind::NoVisits,
        InputKind::Reactive,
    ];

    /// The name `goselo train --input` and the cards use (as serde spells it).
    pub fn name(self) -> &'static str {
        match self {
            InputKind::Goselo => "goselo",
            InputKind::NoVisits => "novisits",
            InputKind::Reactive => "reactive",
            InputKind::GoseloLocal => "goselo-local",
            InputKind::GoseloSqrt => "goselo-sqrt",
            InputKind::GoseloNear => "goselo-near",
            InputKind::GoseloRule => "goselo-rule",
        }
    }
}

impl std::fmt::Display for InputKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for InputKind {
    type Err = crate::names::UnknownName;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        names::parse("input", s, &InputKind::ALL, InputKind::name)
    }
}

/// Crop sides (cells) of the reactive baseline's three scales.
pub const REACTIVE_SIDES: [f64; 3] = [32.0, 128.0, 512.0];

/// Default input side (pixels).
pub const DEFAULT_SIZE: usize = 32;

/// The largest input side the encoder accepts.
pub const MAX_SIZE: usize = 256;

/// The visit value of a visited cell is `max(1, count / 2)` as in the released code, capped at
/// this value so that the network sees bounded inputs.
pub const VISIT_CAP: f32 = 4.0;

/// Visit values are stored in half units: `count` visits → `clamp(count, 2, 8)` half units.
pub fn visit_units(count: u32) -> u8 {
    if count == 0 {
        0
    } else {
        count.clamp(2, (2.0 * VISIT_CAP) as u32) as u8
    }
}

/// One GOSELO map: `CHANNELS x size x size` values, channel-planar, and its frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Encoding {
    pub size: usize,
    pub frame: Frame,
    pub data: Vec<f32>,
}

impl Encoding {
    /// Value of channel `c` at row `i`, column `j`.
    pub fn at(&self, c: usize, i: usize, j: usize) -> f32 {
        self.data[(c * self.size + i) * self.size + j]
    }
}

/// Keeps the box-sum tables of the obstacle map (lane 0) and the visit map (lane 1) and
/// produces encodings.
#[derive(Clone, Debug)]
pub struct Encoder {
    size: usize,
    maps: Pyramid,
}

const OBSTACLE_LANE: usize = 0;
const VISIT_LANE: usize = 1;

/// An encoder could not be made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum EncoderError {
    /// The input side is not allowed.
    #[error("the encoding side must be between 4 and {MAX_SIZE}, got {0}")]
    Size(usize),
    /// The visit counts are not one per cell.
    #[error("one visit count per cell: the map has {cells} cells, {visits} counts were given")]
    Visits { cells: usize, visits: usize },
}

impl Encoder {
    /// An encoder of side `size` for `grid` with visit counts `visits` (row-major, one per cell).
    pub fn new(grid: &Grid, visits: &[u32], size: usize) -> Result<Encoder, EncoderError> {
        if !(4..=MAX_SIZE).contains(&size) {
            return Err(EncoderError::Size(size));
        }
        if visits.len() != grid.len() {
            return Err(EncoderError::Visits {
                cells: grid.len(),
                visits: visits.len(),
            });
        }
        let (w, h) = (grid.width() as usize, grid.height() as usize);
        let values = grid
            .cells()
            .iter()
            .zip(visits)
            .map(|(&b, &v)| [b as u32, visit_units(v) as u32])
            .collect();
        Ok(Encoder {
            size,
            maps: Pyramid::new(w, h, values),
        })
    }

    pub fn size(&self) -> usize {
        self.size
    }

    /// Tells the encoder that a cell changed.
    pub fn set_blocked(&mut self, c: Cell, blocked: bool) {
        self.maps
            .set(c.x as usize, c.y as usize, OBSTACLE_LANE, blocked as u32);
    }

    /// Tells the encoder a cell's visit count.
    pub fn set_visits(&mut self, c: Cell, count: u32) {
        self.maps.set(
            c.x as usize,
            c.y as usize,
            VISIT_LANE,
            visit_units(count) as u32,
        );
    }

    /// Encodes the state `agent`, `goal`, `heading`.
    pub fn encode(&self, agent: Cell, goal: Cell, heading: Dir) -> Encoding {
        self.encode_frame(Frame::new(agent, goal, heading))
    }

    /// The GOSELO channels of `frame`.
    fn encode_frame(&self, frame: Frame) -> Encoding {
        let mut data = vec![0.0; CHANNELS * self.size * self.size];
        self.encode_into(&frame, &mut data);
        Encoding {
            size: self.size,
            frame,
            data,
        }
    }

    /// Encodes the state for the network input `kind`, where diagonal moves follow `rule`
    /// (only [`InputKind::GoseloRule`] shows it).
    pub fn encode_as(
        &self,
        kind: InputKind,
        agent: Cell,
        goal: Cell,
        heading: Dir,
        rule: CornerRule,
    ) -> Encoding {
        let n = self.size;
        let plane = n * n;
        match kind {
            InputKind::Goselo => self.encode(agent, goal, heading),
            InputKind::GoseloRule => {
                let mut e = self.encode(agent, goal, heading);
                let cut = f32::from(u8::from(rule == CornerRule::Cut));
                e.data.resize(kind.channels() * plane, cut);
                e
            }
            InputKind::GoseloLocal => {
                let mut e = self.encode(agent, goal, heading);
                // Half a cell towards P's back along PG, so that (for PG along an axis) the
                // pixel rows are the map's rows, the agent's on row S/2 - 1.
                let centre = agent.centre() + DVec2::from(e.frame.down) * 0.5;
                let local = Frame {
                    centre: centre.to_array(),
                    sides: [LOCAL_SIDE; 3],
                    ..e.frame
                };
                e.data.resize(kind.channels() * plane, 0.0);
                let (obst, vis) = e.data[CHANNELS * plane..].split_at_mut(plane);
                self.encode_crop(&local, 0, obst, vis);
                e
            }
            InputKind::GoseloNear => {
                self.encode_frame(Frame::new(agent, goal, heading).nearer(NEAR_L))
            }
            InputKind::GoseloSqrt => {
                let mut e = self.encode(agent, goal, heading);
                e.data[..3 * plane].iter_mut().for_each(|v| *v = v.sqrt());
                e
            }
            InputKind::NoVisits => {
                let mut e = self.encode(agent, goal, heading);
                e.data[3 * plane..].fill(0.0);
                e
            }
            InputKind::Reactive => {
                let frame = Frame::agent_centred(agent, goal);
                let mut data = vec![0.0; CHANNELS * plane];
                self.encode_into(&frame, &mut data);
                data[3 * plane..].fill(0.0);
                let half = n as f64 / 2.0;
                for crop in 0..3 {
                    let p = frame.to_pixel(crop, n, goal.centre()) - DVec2::splat(half);
                    // Pulled back onto the crop's border along the ray from the agent.
                    let m = p.x.abs().max(p.y.abs());
                    let p = if m > half - 0.5 {
                        p * ((half - 0.5) / m)
                    } else {
                        p
                    };
                    let (j, i) = ((p.x + half).floor(), (p.y + half).floor());
                    let (i, j) = (i.clamp(0.0, n as f64 - 1.0), j.clamp(0.0, n as f64 - 1.0));
                    data[(3 + crop) * plane + i as usize * n + j as usize] = 1.0;
                }
                Encoding {
                    size: n,
                    frame,
                    data,
                }
            }
        }
    }

    /// Writes the encoding for `frame` into `out` (`CHANNELS * size * size` values).
    pub fn encode_into(&self, frame: &Frame, out: &mut [f32]) {
        let n = self.size;
        let plane = n * n;
        assert_eq!(out.len(), CHANNELS * plane);
        let (obstacles, visits) = out.split_at_mut(3 * plane);
        for (crop, (obst, vis)) in obstacles
            .chunks_mut(plane)
            .zip(visits.chunks_mut(plane))
            .enumerate()
        {
            self.encode_crop(frame, crop, obst, vis);
        }
    }

    /// Writes crop `crop` of `frame`: obstacles into `obst`, visits into `vis` (`size²` each).
    fn encode_crop(&self, frame: &Frame, crop: usize, obst: &mut [f32], vis: &mut [f32]) {
        let n = self.size;
        let right = DVec2::from(frame.right);
        let down = DVec2::from(frame.down);
        // The footprint: the axis-aligned bounding box of the turned pixel square, side
        // s (|cos θ| + |sin θ|), so that the footprints of neighbouring pixels leave no gaps.
        let spread = right.x.abs() + right.y.abs();
        let step = frame.sides[crop] / n as f64;
        let s = step * spread;
        let half = s / 2.0;
        let level = self.maps.level_for(s);
        let inv_area = 1.0 / (s * s);
        let (w, h) = (self.maps.width() as f64, self.maps.height() as f64);
        let origin = frame.to_map(crop, n, 0.5, 0.5);
        for i in 0..n {
            let row = origin + down * (i as f64 * step);
            for j in 0..n {
                let p = row + right * (j as f64 * step);
                let (x0, y0) = (p.x - half, p.y - half);
                let [o, v] = self.maps.box_integral(x0, y0, s, level);
                // Outside the map counts as obstacle: the robot cannot leave it.
                let outside = s * s - overlap(x0, s, w) * overlap(y0, s, h);
                // Clamped: float rounding of the box sums is ~1e-12 either way.
                obst[i * n + j] = ((o + outside) * inv_area).clamp(0.0, 1.0) as f32;
                vis[i * n + j] = (v * inv_area * 0.5).clamp(0.0, VISIT_CAP as f64) as f32;
            }
        }
    }
}

/// Length of `[a, a + len]` inside `[0, n]`.
#[inline]
fn overlap(a: f64, len: f64, n: f64) -> f64 {
    ((a + len).min(n) - a.max(0.0)).max(0.0)
}

#[cfg(test)]
mod tests;

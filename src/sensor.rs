//! Unknown terrain (SPEC §6, the authors' "invisible" demo): the robot starts knowing nothing
//! (unknown counts as free) and a simulated laser reveals the true map as it drives.
//!
//! [`Laser`] casts rays over ±50° around the heading, range 100 cells; each ray reveals the
//! cells it crosses up to and including the first obstacle. [`Unknown`] holds the true map and
//! which cells have been seen; the navigator plans on the known map and moves on the true one.

use crate::grid::{Cell, Grid};
use glam::DVec2;

/// A planar laser scanner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Laser {
    /// Half the field of view, degrees.
    pub half_fov_deg: f64,
    /// Range, cells.
    pub range: f64,
    /// Number of rays, spread evenly over the field of view.
    pub rays: usize,
}

impl Default for Laser {
    /// ±50°, 100 cells, 201 rays (0.5° apart: neighbouring rays are under one cell apart
    /// at full range).
    fn default() -> Self {
        Laser {
            half_fov_deg: 50.0,
            range: 100.0,
            rays: 201,
        }
    }
}

/// What the robot knows of a cell, as the wasm API (`Navigator.known`, `Navigator.resume`)
/// and the page exchange it: not seen yet (planned on as free).
pub const UNSEEN: u8 = 0;
/// Seen, free.
pub const SEEN_FREE: u8 = 1;
/// Seen, an obstacle.
pub const SEEN_OBSTACLE: u8 = 2;

/// Ray-marching step, cells.
const MARCH: f64 = 0.25;

impl Laser {
    /// The cells the rays from `from`, facing `heading_deg` (image-space degrees: 0 = east,
    /// 90 = south), reveal, each with whether it is blocked on `truth`. A cell may come more
    /// than once; `from` itself is not included.
    pub fn scan(&self, truth: &Grid, from: Cell, heading_deg: f64) -> Vec<(Cell, bool)> {
        let mut out = Vec::new();
        for a in self.angles(heading_deg) {
            self.cast(truth, from, a, |c, blocked| out.push((c, blocked)));
        }
        out
    }

    /// Where each ray of a scan from `from` ends, in map coordinates (cells; a cell's centre
    /// at + 0.5): in the first obstacle it meets, at the map's edge or at its range. The
    /// page draws the field of view with them.
    ///
    /// ```
    /// use goselo::{sensor::Laser, Cell, Grid};
    /// let mut g = Grid::new(60, 60).unwrap();
    /// g.set_blocked(Cell::new(30, 10), true);
    /// let ends = Laser::default().fan(&g, Cell::new(10, 10), 0.0);
    /// assert_eq!(ends.len(), 201);
    /// assert!((30.0..30.5).contains(&ends[100].x), "the middle ray stops in the wall");
    /// ```
    pub fn fan(&self, truth: &Grid, from: Cell, heading_deg: f64) -> Vec<DVec2> {
        self.angles(heading_deg)
            .map(|a| {
                let d = self.cast(truth, from, a, |_, _| {});
                from.centre() + DVec2::from_angle(a.to_radians()) * d
            })
            .collect()
    }

    /// The rays' directions, degrees, spread evenly over the field of view.
    fn angles(&self, heading_deg: f64) -> impl Iterator<Item = f64> + '_ {
        let n = self.rays.max(1);
        (0..n).map(move |k| {
            if n == 1 {
                heading_deg
            } else {
                heading_deg - self.half_fov_deg
                    + 2.0 * self.half_fov_deg * k as f64 / (n - 1) as f64
            }
        })
    }

    /// Marches one ray from the centre of `from` at `angle_deg`, calling `visit` with each
    /// cell it enters (and whether it is blocked) up to and including the first obstacle.
    /// Returns how far it went, cells.
    fn cast(
        &self,
        truth: &Grid,
        from: Cell,
        angle_deg: f64,
        mut visit: impl FnMut(Cell, bool),
    ) -> f64 {
        let o = from.centre();
        let (w, h) = (truth.width() as f64, truth.height() as f64);
        let d = DVec2::from_angle(angle_deg.to_radians());
        let mut last = from;
        let steps = (self.range / MARCH) as usize;
        for s in 1..=steps {
            let t = s as f64 * MARCH;
            let p = o + d * t;
            if p.x < 0.0 || p.y < 0.0 || p.x >= w || p.y >= h {
                return t - MARCH;
            }
            let c = Cell::new(p.x as u32, p.y as u32);
            if c == last {
                continue;
            }
            last = c;
            let blocked = truth.is_blocked(c);
            visit(c, blocked);
            if blocked {
                return t;
            }
        }
        steps as f64 * MARCH
    }
}

/// The true map behind the robot's known map, and what it has seen.
#[derive(Clone, Debug)]
pub struct Unknown {
    pub truth: Grid,
    /// One per cell: whether the robot has seen it (or bumped into it).
    pub seen: Vec<bool>,
    pub laser: Laser,
}

impl Unknown {
    /// Nothing seen yet.
    pub fn new(truth: Grid) -> Unknown {
        let seen = vec![false; truth.len()];
        Unknown {
            truth,
            seen,
            laser: Laser::default(),
        }
    }

    /// The map the robot starts with: all free.
    pub fn blank(&self) -> Grid {
        Grid::new(self.truth.width(), self.truth.height()).expect("same size as a valid grid")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rays_stop_at_the_first_obstacle() {
        let mut g = Grid::new(50, 50).unwrap();
        for y in 0..50 {
            g.set_blocked(Cell::new(30, y), true);
        }
        g.set_blocked(Cell::new(40, 25), true);
        let seen = Laser::default().scan(&g, Cell::new(10, 25), 0.0);
        assert!(
            seen.contains(&(Cell::new(30, 25), true)),
            "the wall is seen"
        );
        assert!(seen.contains(&(Cell::new(20, 25), false)));
        assert!(
            !seen.iter().any(|(c, _)| c.x > 30),
            "nothing behind the wall"
        );
        // Behind the robot (heading east) nothing is seen.
        assert!(!seen.iter().any(|(c, _)| c.x < 10));
    }

    #[test]
    fn the_field_of_view_is_fifty_degrees_each_side() {
        let g = Grid::new(300, 300).unwrap();
        let seen = Laser::default().scan(&g, Cell::new(150, 150), 0.0);
        let angle = |c: Cell| {
            let v = c.centre() - Cell::new(150, 150).centre();
            v.y.atan2(v.x).to_degrees()
        };
        let far = |c: &Cell| c.centre().distance(Cell::new(150, 150).centre()) > 30.0;
        assert!(seen.iter().all(|(c, _)| !far(c) || angle(*c).abs() <= 52.0));
        assert!(seen.iter().any(|(c, _)| far(c) && angle(*c) > 48.0));
        let reach = seen
            .iter()
            .map(|(c, _)| c.centre().distance(Cell::new(150, 150).centre()))
            .fold(0.0, f64::max);
        assert!((99.0..=101.0).contains(&reach), "range 100, got {reach}");
    }
}

//! A two-level summed-area table: exact box sums over a grid of small integer values in O(1)
//! reads, with O(T² + W + H + WH/T²) work to change one cell (T the tile side).
//!
//! The plain summed-area table answers a box sum in four reads but costs O(W·H) to update after
//! one cell changes, and the visit map changes every step. Splitting the prefix sum
//! `I(x, y) = Σ_{x'<x, y'<y} v(x', y')` at tile boundaries gives four parts, each kept in its
//! own table:
//!
//! * `coarse`: the sum over whole tiles above and left of `(x, y)`;
//! * `rows`: in the band of tile rows holding `y`, the rows above `y`, left of `x`'s tile;
//! * `cols`: in the band of tile columns holding `x`, the columns left of `x`, above `y`'s tile;
//! * `local`: inside `(x, y)`'s tile, the prefix sum of the tile itself.
//!
//! Changing one cell touches at most `(W/T)(H/T)`, `W`, `H` and `T²` entries of them.
//! Sums are `u32` (wrapping, exact: every true sum is at most [`MAX_TOTAL`]).

/// The largest total a table may hold: 2048² cells of value at most 255.
pub const MAX_TOTAL: u64 = 2048 * 2048 * 255;

/// Default tile side.
pub const TILE: usize = 32;

#[derive(Clone, Debug)]
pub struct BoxSum {
    width: usize,
    height: usize,
    shift: u32,
    /// Tiles across and down, plus one padding tile each way.
    tiles_x: usize,
    tiles_y: usize,
    values: Vec<u8>,
    coarse: Vec<u32>,
    rows: Vec<u32>,
    cols: Vec<u32>,
    local: Vec<u32>,
}

impl BoxSum {
    /// A table over `width` x `height` values (row-major), tile side [`TILE`].
    pub fn new(width: usize, height: usize, values: Vec<u8>) -> BoxSum {
        Self::with_tile(width, height, values, TILE)
    }

    /// As [`BoxSum::new`] with another tile side (a power of two).
    pub fn with_tile(width: usize, height: usize, values: Vec<u8>, tile: usize) -> BoxSum {
        assert!(tile.is_power_of_two(), "tile side must be a power of two");
        assert_eq!(values.len(), width * height, "one value per cell");
        let t = tile;
        let tiles_x = width.div_ceil(t) + 1;
        let tiles_y = height.div_ceil(t) + 1;
        let mut s = BoxSum {
            width,
            height,
            shift: t.trailing_zeros(),
            tiles_x,
            tiles_y,
            values,
            coarse: vec![0; tiles_x * tiles_y],
            rows: vec![0; tiles_y * t * tiles_x],
            cols: vec![0; tiles_x * t * tiles_y],
            local: vec![0; tiles_x * tiles_y * t * t],
        };
        s.rebuild();
        s
    }

    fn tile(&self) -> usize {
        1 << self.shift
    }

    fn value(&self, x: usize, y: usize) -> u32 {
        if x < self.width && y < self.height {
            self.values[y * self.width + x] as u32
        } else {
            0
        }
    }

    /// Recomputes every table from the values, O(W·H).
    fn rebuild(&mut self) {
        let t = self.tile();
        let (tx_n, ty_n) = (self.tiles_x, self.tiles_y);
        let mut tile_sum = vec![0u32; tx_n * ty_n];
        // Local prefix sums, and per-tile row and column partial sums for the bands.
        let mut row_part = vec![0u32; tx_n * ty_n * t]; // [tile][r] = Σ rows < r, all columns
        let mut col_part = vec![0u32; tx_n * ty_n * t]; // [tile][r] = Σ cols < r, all rows
        for ty in 0..ty_n {
            for tx in 0..tx_n {
                let ti = ty * tx_n + tx;
                let base = ti * t * t;
                // prev[lx] = Σ_{lx' < lx} v(lx', ly - 1): the row above, as a prefix.
                let mut prev = vec![0u32; t];
                let mut col_tot = vec![0u32; t];
                let mut total = 0u32;
                for ly in 0..t {
                    for lx in 0..t {
                        let up = if ly > 0 {
                            self.local[base + (ly - 1) * t + lx]
                        } else {
                            0
                        };
                        self.local[base + ly * t + lx] = up.wrapping_add(prev[lx]);
                    }
                    row_part[ti * t + ly] = total;
                    let mut acc = 0u32;
                    for lx in 0..t {
                        prev[lx] = acc;
                        let v = self.value(tx * t + lx, ty * t + ly);
                        acc = acc.wrapping_add(v);
                        col_tot[lx] = col_tot[lx].wrapping_add(v);
                    }
                    total = total.wrapping_add(acc);
                }
                let mut acc = 0u32;
                for lx in 0..t {
                    col_part[ti * t + lx] = acc;
                    acc = acc.wrapping_add(col_tot[lx]);
                }
                tile_sum[ti] = total;
            }
        }
        for j in 0..ty_n {
            for i in 0..tx_n {
                let mut v = 0u32;
                if i > 0 && j > 0 {
                    v = self.coarse[(j - 1) * tx_n + i]
                        .wrapping_add(self.coarse[j * tx_n + i - 1])
                        .wrapping_sub(self.coarse[(j - 1) * tx_n + i - 1])
                        .wrapping_add(tile_sum[(j - 1) * tx_n + i - 1]);
                }
                self.coarse[j * tx_n + i] = v;
            }
        }
        for ty in 0..ty_n {
            for r in 0..t {
                let base = (ty * t + r) * tx_n;
                let mut acc = 0u32;
                for i in 0..tx_n {
                    self.rows[base + i] = acc;
                    acc = acc.wrapping_add(row_part[(ty * tx_n + i) * t + r]);
                }
            }
        }
        for tx in 0..tx_n {
            for r in 0..t {
                let base = (tx * t + r) * ty_n;
                let mut acc = 0u32;
                for j in 0..ty_n {
                    self.cols[base + j] = acc;
                    acc = acc.wrapping_add(col_part[(j * tx_n + tx) * t + r]);
                }
            }
        }
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    /// The value of a cell (0 outside).
    pub fn get(&self, x: usize, y: usize) -> u8 {
        self.value(x, y) as u8
    }

    /// Sets one cell's value, updating the tables in O(T² + W + H + WH/T²).
    pub fn set(&mut self, x: usize, y: usize, v: u8) {
        if x >= self.width || y >= self.height {
            return;
        }
        let old = self.values[y * self.width + x];
        if old == v {
            return;
        }
        self.values[y * self.width + x] = v;
        let d = (v as u32).wrapping_sub(old as u32);
        let t = self.tile();
        let (tx, lx) = (x >> self.shift, x & (t - 1));
        let (ty, ly) = (y >> self.shift, y & (t - 1));
        let (tx_n, ty_n) = (self.tiles_x, self.tiles_y);
        let base = (ty * tx_n + tx) * t * t;
        for ry in ly + 1..t {
            for e in &mut self.local[base + ry * t + lx + 1..base + ry * t + t] {
                *e = e.wrapping_add(d);
            }
        }
        for r in ly + 1..t {
            let row = (ty * t + r) * tx_n;
            for e in &mut self.rows[row + tx + 1..row + tx_n] {
                *e = e.wrapping_add(d);
            }
        }
        for r in lx + 1..t {
            let col = (tx * t + r) * ty_n;
            for e in &mut self.cols[col + ty + 1..col + ty_n] {
                *e = e.wrapping_add(d);
            }
        }
        for j in ty + 1..ty_n {
            for e in &mut self.coarse[j * tx_n + tx + 1..j * tx_n + tx_n] {
                *e = e.wrapping_add(d);
            }
        }
    }

    /// `Σ v(x', y')` over `x' < x, y' < y`, for `x <= width`, `y <= height`.
    #[inline]
    pub fn prefix(&self, x: usize, y: usize) -> u32 {
        let t = self.tile();
        let (tx, lx) = (x >> self.shift, x & (t - 1));
        let (ty, ly) = (y >> self.shift, y & (t - 1));
        let (tx_n, ty_n) = (self.tiles_x, self.tiles_y);
        self.coarse[ty * tx_n + tx]
            .wrapping_add(self.rows[(ty * t + ly) * tx_n + tx])
            .wrapping_add(self.cols[(tx * t + lx) * ty_n + ty])
            .wrapping_add(self.local[(ty * tx_n + tx) * t * t + ly * t + lx])
    }

    /// The exact integral of the piecewise-constant map over `[0, x] x [0, y]` for real `x`,
    /// `y` (clamped to the map): bilinear in the cell containing `(x, y)`.
    #[inline]
    pub fn integral(&self, x: f64, y: f64) -> f64 {
        let w = self.width as f64;
        let h = self.height as f64;
        let x = x.clamp(0.0, w);
        let y = y.clamp(0.0, h);
        let xi = (x as usize).min(self.width - 1);
        let yi = (y as usize).min(self.height - 1);
        let fx = x - xi as f64;
        let fy = y - yi as f64;
        let i00 = self.prefix(xi, yi) as f64;
        let i10 = self.prefix(xi + 1, yi) as f64;
        let i01 = self.prefix(xi, yi + 1) as f64;
        let v = self.value(xi, yi) as f64;
        i00 + fx * (i10 - i00) + fy * (i01 - i00) + fx * fy * v
    }

    /// The exact integral over the axis-aligned box `[x0, x1] x [y0, y1]` (real coordinates;
    /// the part outside the map counts as 0).
    #[inline]
    pub fn box_integral(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> f64 {
        self.integral(x1, y1) - self.integral(x0, y1) - self.integral(x1, y0)
            + self.integral(x0, y0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn brute_prefix(w: usize, v: &[u8], x: usize, y: usize) -> u32 {
        let mut s = 0;
        for yy in 0..y {
            for xx in 0..x {
                s += v[yy * w + xx] as u32;
            }
        }
        s
    }

    #[test]
    fn prefix_sums_match_brute_force_through_updates() {
        let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        for (w, h, t) in [(1, 1, 4), (7, 5, 4), (13, 9, 4), (16, 16, 8), (40, 33, 32)] {
            let mut vals: Vec<u8> = (0..w * h).map(|_| r.random_range(0..4)).collect();
            let mut s = BoxSum::with_tile(w, h, vals.clone(), t);
            for round in 0..60 {
                if round > 0 {
                    let (x, y) = (r.random_range(0..w), r.random_range(0..h));
                    let v = r.random_range(0..9);
                    vals[y * w + x] = v;
                    s.set(x, y, v);
                }
                for _ in 0..20 {
                    let (x, y) = (r.random_range(0..=w), r.random_range(0..=h));
                    assert_eq!(
                        s.prefix(x, y),
                        brute_prefix(w, &vals, x, y),
                        "{w}x{h} t{t} at ({x},{y})"
                    );
                }
            }
            // After all updates, a fresh build agrees with the updated tables.
            let fresh = BoxSum::with_tile(w, h, vals.clone(), t);
            for y in 0..=h {
                for x in 0..=w {
                    assert_eq!(fresh.prefix(x, y), s.prefix(x, y));
                }
            }
        }
    }

    #[test]
    fn fractional_boxes_are_exact_area_integrals() {
        // One cell of value 4 at (2, 1).
        let mut vals = vec![0u8; 5 * 4];
        vals[5 + 2] = 4;
        let s = BoxSum::with_tile(5, 4, vals, 4);
        // The box [2.5, 3.5] x [1.25, 1.75] covers half the cell's width, half its height.
        let got = s.box_integral(2.5, 1.25, 3.5, 1.75);
        assert!((got - 4.0 * 0.5 * 0.5).abs() < 1e-12, "{got}");
        // A box partly outside the map counts the outside as 0.
        let got = s.box_integral(-3.0, -3.0, 10.0, 10.0);
        assert!((got - 4.0).abs() < 1e-12);
    }
}

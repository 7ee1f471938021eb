//! A two-level summed-area table over two maps at once: exact box sums of small integer
//! values in O(1) reads, with O(T² + W + H + WH/T²) work to change one cell (T the tile side).
//!
//! A plain summed-area table answers a box sum in four reads but costs O(W·H) to update after
//! one cell changes, and the visit map changes every step. Splitting the prefix sum
//! `I(x, y) = Σ_{x'<x, y'<y} v(x', y')` at tile boundaries gives four parts, all stored in the
//! block of the tile holding `(x, y)`:
//!
//! * `corner`: the sum over the whole tiles above and left of the tile;
//! * `rows[ly]`: in the tile's band of rows, the `ly` rows above `y`, left of the tile;
//! * `cols[lx]`: in the tile's band of columns, the `lx` columns left of `x`, above the tile;
//! * `local[ly][lx]`: the prefix sum inside the tile itself.
//!
//! Changing one cell touches at most `(W/T)(H/T)` corners, `W` row and `H` column entries and
//! `T²` local entries. The two maps (lanes) share every table: each entry is a `u64` holding
//! lane 0 in its low 32 bits and lane 1 in its high 32 bits. Prefix sums are linear, so wrapping
//! `u64` arithmetic keeps both lanes exact as long as each true lane sum fits in 32 bits, which
//! the callers keep (2048² cells of values up to 255, or the [`crate::pyramid`] levels).

/// Default tile side.
pub const TILE: usize = 32;

/// Number of maps kept together.
pub const LANES: usize = 2;

#[inline]
fn pack(v: [u32; LANES]) -> u64 {
    v[0] as u64 | (v[1] as u64) << 32
}

#[inline]
fn unpack(p: u64) -> [f64; LANES] {
    [(p & 0xffff_ffff) as f64, (p >> 32) as f64]
}

#[derive(Clone, Debug)]
pub struct BoxSum {
    width: usize,
    height: usize,
    shift: u32,
    /// Tiles across and down, plus one padding tile each way.
    tiles_x: usize,
    tiles_y: usize,
    values: Vec<[u32; LANES]>,
    /// Per tile: `[corner, rows[0..T], cols[0..T], local[0..T*T]]`.
    blocks: Vec<u64>,
}

impl BoxSum {
    /// A table over `width` x `height` cells (row-major values), tile side [`TILE`].
    pub fn new(width: usize, height: usize, values: Vec<[u32; LANES]>) -> BoxSum {
        Self::with_tile(width, height, values, TILE)
    }

    /// As [`BoxSum::new`] with another tile side (a power of two).
    pub fn with_tile(
        width: usize,
        height: usize,
        values: Vec<[u32; LANES]>,
        tile: usize,
    ) -> BoxSum {
        assert!(tile.is_power_of_two(), "tile side must be a power of two");
        assert_eq!(values.len(), width * height, "one value per cell");
        let tiles_x = width.div_ceil(tile) + 1;
        let tiles_y = height.div_ceil(tile) + 1;
        let mut s = BoxSum {
            width,
            height,
            shift: tile.trailing_zeros(),
            tiles_x,
            tiles_y,
            values,
            blocks: vec![0; tiles_x * tiles_y * Self::block_len(tile)],
        };
        s.rebuild();
        s
    }

    const fn block_len(t: usize) -> usize {
        1 + 2 * t + t * t
    }

    #[inline]
    fn tile(&self) -> usize {
        1 << self.shift
    }

    #[inline]
    fn block(&self, tx: usize, ty: usize) -> usize {
        (ty * self.tiles_x + tx) * Self::block_len(self.tile())
    }

    #[inline]
    fn packed(&self, x: usize, y: usize) -> u64 {
        if x < self.width && y < self.height {
            pack(self.values[y * self.width + x])
        } else {
            0
        }
    }

    /// Recomputes every table from the values, O(W·H).
    fn rebuild(&mut self) {
        let t = self.tile();
        let (tx_n, ty_n) = (self.tiles_x, self.tiles_y);
        let mut tile_sum = vec![0u64; tx_n * ty_n];
        let mut row_part = vec![0u64; tx_n * ty_n * t]; // Σ rows < r of the tile
        let mut col_part = vec![0u64; tx_n * ty_n * t]; // Σ cols < r of the tile
        for ty in 0..ty_n {
            for tx in 0..tx_n {
                let ti = ty * tx_n + tx;
                let local = self.block(tx, ty) + 1 + 2 * t;
                // prev[lx] = Σ_{lx' < lx} v(lx', ly - 1): the row above, as a prefix.
                let mut prev = vec![0u64; t];
                let mut col_tot = vec![0u64; t];
                let mut total = 0u64;
                for ly in 0..t {
                    for (lx, &p) in prev.iter().enumerate() {
                        let up = if ly > 0 {
                            self.blocks[local + (ly - 1) * t + lx]
                        } else {
                            0
                        };
                        self.blocks[local + ly * t + lx] = up.wrapping_add(p);
                    }
                    row_part[ti * t + ly] = total;
                    let mut acc = 0u64;
                    for lx in 0..t {
                        prev[lx] = acc;
                        let v = self.packed(tx * t + lx, ty * t + ly);
                        acc = acc.wrapping_add(v);
                        col_tot[lx] = col_tot[lx].wrapping_add(v);
                    }
                    total = total.wrapping_add(acc);
                }
                let mut acc = 0u64;
                for lx in 0..t {
                    col_part[ti * t + lx] = acc;
                    acc = acc.wrapping_add(col_tot[lx]);
                }
                tile_sum[ti] = total;
            }
        }
        // Corners: a summed-area table over the tile sums.
        let mut corner = vec![0u64; tx_n * ty_n];
        for j in 1..ty_n {
            for i in 1..tx_n {
                corner[j * tx_n + i] = corner[(j - 1) * tx_n + i]
                    .wrapping_add(corner[j * tx_n + i - 1])
                    .wrapping_sub(corner[(j - 1) * tx_n + i - 1])
                    .wrapping_add(tile_sum[(j - 1) * tx_n + i - 1]);
            }
        }
        for ty in 0..ty_n {
            for tx in 0..tx_n {
                let b = self.block(tx, ty);
                self.blocks[b] = corner[ty * tx_n + tx];
            }
        }
        // Row bands: running sums of the tiles' row parts along each band.
        for ty in 0..ty_n {
            for r in 0..t {
                let mut acc = 0u64;
                for tx in 0..tx_n {
                    let b = self.block(tx, ty);
                    self.blocks[b + 1 + r] = acc;
                    acc = acc.wrapping_add(row_part[(ty * tx_n + tx) * t + r]);
                }
            }
        }
        // Column bands likewise.
        for tx in 0..tx_n {
            for r in 0..t {
                let mut acc = 0u64;
                for ty in 0..ty_n {
                    let b = self.block(tx, ty);
                    self.blocks[b + 1 + t + r] = acc;
                    acc = acc.wrapping_add(col_part[(ty * tx_n + tx) * t + r]);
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

    /// The value of a cell in `lane` (0 outside).
    pub fn get(&self, x: usize, y: usize, lane: usize) -> u32 {
        if x < self.width && y < self.height {
            self.values[y * self.width + x][lane]
        } else {
            0
        }
    }

    /// Sets one cell's value in `lane`, updating the tables in O(T² + W + H + WH/T²).
    pub fn set(&mut self, x: usize, y: usize, lane: usize, v: u32) {
        if x >= self.width || y >= self.height {
            return;
        }
        let cell = &mut self.values[y * self.width + x];
        let old = pack(*cell);
        cell[lane] = v;
        let new = pack(*cell);
        if old == new {
            return;
        }
        let d = new.wrapping_sub(old);
        let t = self.tile();
        let (tx, lx) = (x >> self.shift, x & (t - 1));
        let (ty, ly) = (y >> self.shift, y & (t - 1));
        let (tx_n, ty_n) = (self.tiles_x, self.tiles_y);
        let local = self.block(tx, ty) + 1 + 2 * t;
        for ry in ly + 1..t {
            for e in &mut self.blocks[local + ry * t + lx + 1..local + ry * t + t] {
                *e = e.wrapping_add(d);
            }
        }
        // Row parts of the tiles right of this one in the band, for rows below y.
        for i in tx + 1..tx_n {
            let b = self.block(i, ty);
            for e in &mut self.blocks[b + 1 + ly + 1..b + 1 + t] {
                *e = e.wrapping_add(d);
            }
        }
        // Column parts of the tiles below this one in the band, for columns right of x.
        for j in ty + 1..ty_n {
            let b = self.block(tx, j);
            for e in &mut self.blocks[b + 1 + t + lx + 1..b + 1 + 2 * t] {
                *e = e.wrapping_add(d);
            }
        }
        for j in ty + 1..ty_n {
            for i in tx + 1..tx_n {
                let b = self.block(i, j);
                self.blocks[b] = self.blocks[b].wrapping_add(d);
            }
        }
    }

    /// `Σ v(x', y')` over `x' < x, y' < y` in both lanes, packed, for `x <= width`,
    /// `y <= height`.
    #[inline]
    fn prefix_packed(&self, x: usize, y: usize) -> u64 {
        let t = self.tile();
        let (tx, lx) = (x >> self.shift, x & (t - 1));
        let (ty, ly) = (y >> self.shift, y & (t - 1));
        let b = &self.blocks[self.block(tx, ty)..][..Self::block_len(t)];
        b[0].wrapping_add(b[1 + ly])
            .wrapping_add(b[1 + t + lx])
            .wrapping_add(b[1 + 2 * t + ly * t + lx])
    }

    /// `Σ v(x', y')` over `x' < x, y' < y` in `lane`.
    pub fn prefix(&self, x: usize, y: usize, lane: usize) -> u32 {
        (self.prefix_packed(x, y) >> (32 * lane)) as u32
    }

    /// The exact integral of both piecewise-constant maps over `[0, x] x [0, y]` for real `x`,
    /// `y` (clamped to the map): bilinear in the cell containing `(x, y)`.
    #[inline]
    pub fn integral(&self, x: f64, y: f64) -> [f64; LANES] {
        let x = x.clamp(0.0, self.width as f64);
        let y = y.clamp(0.0, self.height as f64);
        let xi = (x as usize).min(self.width - 1);
        let yi = (y as usize).min(self.height - 1);
        let fx = x - xi as f64;
        let fy = y - yi as f64;
        let p00 = self.prefix_packed(xi, yi);
        // Differences of prefix sums are non-negative in each lane, so they unpack cleanly.
        let dx = unpack(self.prefix_packed(xi + 1, yi).wrapping_sub(p00));
        let dy = unpack(self.prefix_packed(xi, yi + 1).wrapping_sub(p00));
        let i00 = unpack(p00);
        let v = unpack(pack(self.values[yi * self.width + xi]));
        let fxy = fx * fy;
        [
            i00[0] + fx * dx[0] + fy * dy[0] + fxy * v[0],
            i00[1] + fx * dx[1] + fy * dy[1] + fxy * v[1],
        ]
    }

    /// The exact integral of both maps over the axis-aligned box `[x0, x1] x [y0, y1]` (real
    /// coordinates; the part outside the map counts as 0).
    #[inline]
    pub fn box_integral(&self, x0: f64, y0: f64, x1: f64, y1: f64) -> [f64; LANES] {
        let a = self.integral(x1, y1);
        let b = self.integral(x0, y1);
        let c = self.integral(x1, y0);
        let d = self.integral(x0, y0);
        [a[0] - b[0] - c[0] + d[0], a[1] - b[1] - c[1] + d[1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn brute_prefix(w: usize, v: &[[u32; 2]], x: usize, y: usize, lane: usize) -> u32 {
        let mut s = 0;
        for yy in 0..y {
            for xx in 0..x {
                s += v[yy * w + xx][lane];
            }
        }
        s
    }

    #[test]
    fn prefix_sums_match_brute_force_through_updates() {
        let mut r = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        for (w, h, t) in [(1, 1, 4), (7, 5, 4), (13, 9, 4), (16, 16, 8), (40, 33, 32)] {
            let mut vals: Vec<[u32; 2]> = (0..w * h)
                .map(|_| [r.random_range(0..2), r.random_range(0..9)])
                .collect();
            let mut s = BoxSum::with_tile(w, h, vals.clone(), t);
            for round in 0..80 {
                if round > 0 {
                    let (x, y) = (r.random_range(0..w), r.random_range(0..h));
                    let lane = r.random_range(0..2);
                    let v = r.random_range(0..9);
                    vals[y * w + x][lane] = v;
                    s.set(x, y, lane, v);
                }
                for _ in 0..20 {
                    let (x, y) = (r.random_range(0..=w), r.random_range(0..=h));
                    for lane in 0..2 {
                        assert_eq!(
                            s.prefix(x, y, lane),
                            brute_prefix(w, &vals, x, y, lane),
                            "{w}x{h} t{t} at ({x},{y}) lane {lane}"
                        );
                    }
                }
            }
            let fresh = BoxSum::with_tile(w, h, vals.clone(), t);
            for y in 0..=h {
                for x in 0..=w {
                    assert_eq!(fresh.prefix_packed(x, y), s.prefix_packed(x, y));
                }
            }
        }
    }

    #[test]
    fn fractional_boxes_are_exact_area_integrals() {
        // One cell of value 4 (lane 1) and 1 (lane 0) at (2, 1).
        let mut vals = vec![[0u32; 2]; 5 * 4];
        vals[5 + 2] = [1, 4];
        let s = BoxSum::with_tile(5, 4, vals, 4);
        // The box [2.5, 3.5] x [1.25, 1.75] covers half the cell's width, half its height.
        let got = s.box_integral(2.5, 1.25, 3.5, 1.75);
        assert!((got[1] - 4.0 * 0.25).abs() < 1e-12, "{got:?}");
        assert!((got[0] - 0.25).abs() < 1e-12, "{got:?}");
        // A box partly outside the map counts the outside as 0.
        let got = s.box_integral(-3.0, -3.0, 10.0, 10.0);
        assert!((got[1] - 4.0).abs() < 1e-12 && (got[0] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn lanes_stay_separate_when_values_fall() {
        let mut s = BoxSum::with_tile(6, 6, vec![[1, 8]; 36], 4);
        for y in 0..6 {
            for x in 0..6 {
                s.set(x, y, 1, 0);
            }
        }
        assert_eq!(s.prefix(6, 6, 0), 36);
        assert_eq!(s.prefix(6, 6, 1), 0);
    }
}

//! A summed-area table over two maps at once: exact box sums of small integer values in O(1)
//! reads. Small maps keep it flat; larger ones split into bands of rows, with O((B + H/B) W)
//! work to change one cell (B the band height), and the largest into tiles, with
//! O(T² + W + H + WH/T²) (T the tile side).
//!
//! A plain summed-area table answers a box sum in four reads but costs O(W·H) to update after
//! one cell changes, and the visit map changes every step. Up to [`FLAT_MAX`] prefix sums that
//! is cheap, and one read per prefix sum made the wasm encoding 24-43 % faster on 32² and 128²
//! maps (docs/experiments/log.md, "Decision time").
//!
//! Banded, the prefix sum `I(x, y) = Σ_{x'<x, y'<y} v(x', y')` is two reads: the prefix sum at
//! the top row of `y`'s band, `tops[y / B][x]`, and the sum within the band above `y`,
//! `rows[y][x]`. One change costs at most `(B - 1 + H/B)(W + 1)` additions; [`BoxSum::new`]
//! bands a table when that is at most [`FLAT_MAX`], as a flat table's worst change is (a
//! 512² map and its 256² level).
//!
//! Tiled, splitting the prefix sum at tile boundaries gives four parts, all stored in the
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

/// [`BoxSum::new`] keeps a table flat when it has at most this many prefix sums
/// (`(W + 1)(H + 1)`, about 180² cells): one change then costs at most that many additions.
/// Larger tables are banded when one change costs at most this many additions there too.
pub const FLAT_MAX: usize = 1 << 15;

/// Number of maps kept together.
pub const LANES: usize = 2;

mod tiled;
use tiled::Tiles;

#[inline]
fn pack(v: [u32; LANES]) -> u64 {
    v[0] as u64 | (v[1] as u64) << 32
}

#[inline]
fn unpack(p: u64) -> [f64; LANES] {
    [(p & 0xffff_ffff) as f64, (p >> 32) as f64]
}

/// A coordinate clamped to `[0, n]`, as the cell it lies in (at most `n - 1`) and the fraction
/// of that cell before it.
#[inline]
fn split(v: f64, n: usize) -> (usize, f64) {
    let v = v.clamp(0.0, n as f64);
    let i = (v as usize).min(n - 1);
    (i, v - i as f64)
}

#[derive(Clone, Debug)]
pub struct BoxSum {
    width: usize,
    height: usize,
    values: Vec<[u32; LANES]>,
    layout: Layout,
    /// The packed prefix sums, laid out as `layout` says.
    table: Vec<u64>,
}

/// How a [`BoxSum`]'s table holds the prefix sums.
#[derive(Clone, Copy, Debug)]
enum Layout {
    /// `I(x, y)` itself at `y (W + 1) + x`.
    Flat,
    /// `rows[y][x]` at `y (W + 1) + x`, then `tops[y >> shift][x]` at
    /// `(H + 1 + (y >> shift)) (W + 1) + x`, bands of `2^shift` rows.
    Banded { shift: u32 },
    /// Per tile: `[corner, rows[0..T], cols[0..T], local[0..T*T]]`.
    Tiled(Tiles),
}

/// The band height (a power of two) whose worst change, `(B - 1 + H/B)(W + 1)` additions, is
/// least for a `width` x `height` table, if that is at most [`FLAT_MAX`].
fn band_for(width: usize, height: usize) -> Option<usize> {
    (0..usize::BITS)
        .map(|shift| 1usize << shift)
        .take_while(|&band| band <= height.max(1))
        .map(|band| (band, (band - 1 + height / band) * (width + 1)))
        .min_by_key(|&(_, cost)| cost)
        .filter(|&(_, cost)| cost <= FLAT_MAX)
        .map(|(band, _)| band)
}

impl BoxSum {
    /// A table over `width` x `height` cells (row-major values): flat up to [`FLAT_MAX`] prefix
    /// sums, else banded if a change costs at most [`FLAT_MAX`] additions there, else in tiles
    /// of side [`TILE`].
    pub fn new(width: usize, height: usize, values: Vec<[u32; LANES]>) -> BoxSum {
        if (width + 1) * (height + 1) <= FLAT_MAX {
            Self::flat(width, height, values)
        } else if let Some(band) = band_for(width, height) {
            Self::with_bands(width, height, values, band)
        } else {
            Self::with_tile(width, height, values, TILE)
        }
    }

    /// A banded table, bands of `band` rows (a power of two), whatever its size.
    pub fn with_bands(
        width: usize,
        height: usize,
        values: Vec<[u32; LANES]>,
        band: usize,
    ) -> BoxSum {
        assert!(band.is_power_of_two(), "band height must be a power of two");
        assert_eq!(values.len(), width * height, "one value per cell");
        let shift = band.trailing_zeros();
        let stride = width + 1;
        let mut table = vec![0u64; (height + 1 + (height >> shift) + 1) * stride];
        let (rows, tops) = table.split_at_mut((height + 1) * stride);
        // prefix = I(·, y), row by row.
        let mut prefix = vec![0u64; stride];
        for y in 0..=height {
            let top = &mut tops[(y >> shift) * stride..][..stride];
            if y & (band - 1) == 0 {
                top.copy_from_slice(&prefix);
            }
            for ((r, p), t) in rows[y * stride..][..stride]
                .iter_mut()
                .zip(&prefix)
                .zip(&*top)
            {
                *r = p.wrapping_sub(*t);
            }
            if y < height {
                let mut acc = 0u64;
                for (p, v) in prefix[1..].iter_mut().zip(&values[y * width..][..width]) {
                    acc = acc.wrapping_add(pack(*v));
                    *p = p.wrapping_add(acc);
                }
            }
        }
        BoxSum {
            width,
            height,
            values,
            layout: Layout::Banded { shift },
            table,
        }
    }

    /// A flat table, whatever its size.
    pub fn flat(width: usize, height: usize, values: Vec<[u32; LANES]>) -> BoxSum {
        assert_eq!(values.len(), width * height, "one value per cell");
        let mut s = BoxSum {
            width,
            height,
            values,
            layout: Layout::Flat,
            table: vec![0; (width + 1) * (height + 1)],
        };
        let stride = width + 1;
        for y in 0..height {
            let mut acc = 0u64;
            for x in 0..width {
                acc = acc.wrapping_add(s.packed(x, y));
                s.table[(y + 1) * stride + x + 1] = s.table[y * stride + x + 1].wrapping_add(acc);
            }
        }
        s
    }

    #[inline]
    fn packed(&self, x: usize, y: usize) -> u64 {
        if x < self.width && y < self.height {
            pack(self.values[y * self.width + x])
        } else {
            0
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

    /// Sets one cell's value in `lane`, updating the table in O(W·H) when flat, O((B + H/B) W)
    /// when banded, else in O(T² + W + H + WH/T²).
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
        match self.layout {
            Layout::Flat => {
                let stride = self.width + 1;
                for row in self.table.chunks_exact_mut(stride).skip(y + 1) {
                    row[x + 1..].iter_mut().for_each(|e| *e = e.wrapping_add(d));
                }
            }
            Layout::Banded { shift } => {
                let stride = self.width + 1;
                let (rows, tops) = self.table.split_at_mut((self.height + 1) * stride);
                // The rows below y in its band, and the tops of the bands below it.
                let band_end = (((y >> shift) + 1) << shift).min(self.height + 1);
                let rows = rows.chunks_exact_mut(stride).take(band_end).skip(y + 1);
                let tops = tops.chunks_exact_mut(stride).skip((y >> shift) + 1);
                for row in rows.chain(tops) {
                    row[x + 1..].iter_mut().for_each(|e| *e = e.wrapping_add(d));
                }
            }
            Layout::Tiled(tiles) => self.set_tiled(tiles, x, y, d),
        }
    }

    /// `Σ v(x', y')` over `x' < x, y' < y` in both lanes, packed, for `x <= width`,
    /// `y <= height`.
    #[inline]
    fn prefix_packed(&self, x: usize, y: usize) -> u64 {
        match self.layout {
            Layout::Flat => self.table[y * (self.width + 1) + x],
            Layout::Banded { shift } => {
                let stride = self.width + 1;
                let top = (self.height + 1 + (y >> shift)) * stride + x;
                self.table[y * stride + x].wrapping_add(self.table[top])
            }
            Layout::Tiled(tiles) => self.prefix_tiled(tiles, x, y),
        }
    }

    /// `Σ v(x', y')` over `x' < x, y' < y` in `lane`.
    pub fn prefix(&self, x: usize, y: usize, lane: usize) -> u32 {
        (self.prefix_packed(x, y) >> (32 * lane)) as u32
    }

    /// The exact integral of both piecewise-constant maps over `[0, x] x [0, y]` for real `x`,
    /// `y` (clamped to the map): bilinear in the cell containing `(x, y)`.
    #[inline]
    pub fn integral(&self, x: f64, y: f64) -> [f64; LANES] {
        self.integral_at(split(x, self.width), split(y, self.height))
    }

    /// [`BoxSum::integral`] at a point given as its cells and fractions ([`split`]).
    #[inline]
    fn integral_at(&self, (xi, fx): (usize, f64), (yi, fy): (usize, f64)) -> [f64; LANES] {
        let (p00, p10, p01) = match self.layout {
            Layout::Flat => {
                let (stride, i) = (self.width + 1, yi * (self.width + 1) + xi);
                (self.table[i], self.table[i + 1], self.table[i + stride])
            }
            Layout::Banded { shift } => {
                let stride = self.width + 1;
                let (i, tops) = (yi * stride + xi, (self.height + 1) * stride + xi);
                let (t0, t1) = (
                    tops + (yi >> shift) * stride,
                    tops + ((yi + 1) >> shift) * stride,
                );
                let t = &self.table;
                (
                    t[i].wrapping_add(t[t0]),
                    t[i + 1].wrapping_add(t[t0 + 1]),
                    t[i + stride].wrapping_add(t[t1]),
                )
            }
            Layout::Tiled(_) => (
                self.prefix_packed(xi, yi),
                self.prefix_packed(xi + 1, yi),
                self.prefix_packed(xi, yi + 1),
            ),
        };
        // Differences of prefix sums are non-negative in each lane, so they unpack cleanly.
        let dx = unpack(p10.wrapping_sub(p00));
        let dy = unpack(p01.wrapping_sub(p00));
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
        let (x0, x1) = (split(x0, self.width), split(x1, self.width));
        let (y0, y1) = (split(y0, self.height), split(y1, self.height));
        let a = self.integral_at(x1, y1);
        let b = self.integral_at(x0, y1);
        let c = self.integral_at(x1, y0);
        let d = self.integral_at(x0, y0);
        [a[0] - b[0] - c[0] + d[0], a[1] - b[1] - c[1] + d[1]]
    }
}

#[cfg(test)]
mod tests;

//! Box sums at every scale: the exact [`BoxSum`] of the map, and coarser levels for pixels that
//! cover many cells, so that one encoding reads a small table whatever the map size.
//!
//! Level `k >= 1` holds, for blocks of `b = 2^k` x `2^k` cells, the sum of each block. Blocks
//! are laid out from the map's centre (a block edge passes through `(W/2, H/2)`), so that
//! turning the map by 90 degrees turns the block grid with it. When `W` or `H` is odd, block
//! edges fall on half cells and a cell is shared by two or four blocks; values are stored ×4
//! so that every share stays a whole number.
//!
//! A box of side `s` is read from the coarsest level whose blocks still fit
//! [`MIN_BLOCKS_PER_PIXEL`] times across it: whole blocks inside the box count exactly, the
//! blocks its edges cut count by the fraction of their area inside (as if uniform). Boxes
//! narrower than `2 * MIN_BLOCKS_PER_PIXEL` cells are read from level 0, exactly.

use crate::sat::{BoxSum, LANES};

/// A box is read from level `k` only if it is at least this many level-`k` blocks wide.
pub const MIN_BLOCKS_PER_PIXEL: f64 = 8.0;

#[derive(Clone, Debug)]
struct Level {
    /// Block side in cells.
    block: usize,
    /// Map coordinates of the level's (0, 0) corner, both `<= 0`, multiples of 0.5.
    origin: [f64; 2],
    sums: BoxSum,
}

/// The exact table and its coarser levels, over two lanes.
#[derive(Clone, Debug)]
pub struct Pyramid {
    width: usize,
    height: usize,
    levels: Vec<Level>,
}

/// Overlap of the cell `[x, x + 1]` with the blocks of one axis, in doubled units: up to two
/// `(block index, weight)` pairs whose weights add up to 2.
fn shares(x: usize, origin2: i64, block2: i64) -> [(usize, i64); 2] {
    let a = 2 * x as i64 - origin2;
    let i0 = a / block2;
    let end = (i0 + 1) * block2;
    if a + 2 <= end {
        [(i0 as usize, 2), (0, 0)]
    } else {
        [(i0 as usize, end - a), (i0 as usize + 1, a + 2 - end)]
    }
}

impl Pyramid {
    /// Builds every level from the cell values (row-major, two lanes).
    pub fn new(width: usize, height: usize, values: Vec<[u32; LANES]>) -> Pyramid {
        let mut levels = Vec::new();
        let mut block = 2usize;
        while block <= width.max(height) / 2 {
            let origin = [0, 1].map(|axis| {
                let n = if axis == 0 { width } else { height } as f64;
                let c = n / 2.0;
                c - (c / block as f64).ceil() * block as f64
            });
            let lw = ((width as f64 - origin[0]) / block as f64).ceil() as usize;
            let lh = ((height as f64 - origin[1]) / block as f64).ceil() as usize;
            let mut v = vec![[0u32; LANES]; lw * lh];
            let (ox2, oy2, b2) = (
                (2.0 * origin[0]) as i64,
                (2.0 * origin[1]) as i64,
                2 * block as i64,
            );
            for y in 0..height {
                let sy = shares(y, oy2, b2);
                for x in 0..width {
                    let cell = values[y * width + x];
                    if cell == [0; LANES] {
                        continue;
                    }
                    for (bx, wx) in shares(x, ox2, b2) {
                        for (by, wy) in sy {
                            if wx * wy > 0 {
                                let e = &mut v[by * lw + bx];
                                for lane in 0..LANES {
                                    e[lane] += cell[lane] * (wx * wy) as u32;
                                }
                            }
                        }
                    }
                }
            }
            levels.push(Level {
                block,
                origin,
                sums: BoxSum::new(lw, lh, v),
            });
            block *= 2;
        }
        levels.insert(
            0,
            Level {
                block: 1,
                origin: [0.0, 0.0],
                sums: BoxSum::new(width, height, values),
            },
        );
        Pyramid {
            width,
            height,
            levels,
        }
    }

    pub fn width(&self) -> usize {
        self.width
    }

    pub fn height(&self) -> usize {
        self.height
    }

    /// Number of levels, level 0 included.
    pub fn levels(&self) -> usize {
        self.levels.len()
    }

    /// The value of a cell in `lane`.
    pub fn get(&self, x: usize, y: usize, lane: usize) -> u32 {
        self.levels[0].sums.get(x, y, lane)
    }

    /// Sets one cell's value in `lane`, on every level.
    pub fn set(&mut self, x: usize, y: usize, lane: usize, v: u32) {
        if x >= self.width || y >= self.height {
            return;
        }
        let old = self.levels[0].sums.get(x, y, lane);
        if old == v {
            return;
        }
        self.levels[0].sums.set(x, y, lane, v);
        let delta = v as i64 - old as i64;
        for level in &mut self.levels[1..] {
            let (ox2, oy2, b2) = (
                (2.0 * level.origin[0]) as i64,
                (2.0 * level.origin[1]) as i64,
                2 * level.block as i64,
            );
            for (bx, wx) in shares(x, ox2, b2) {
                for (by, wy) in shares(y, oy2, b2) {
                    if wx * wy > 0 {
                        let cur = level.sums.get(bx, by, lane) as i64;
                        level.sums.set(bx, by, lane, (cur + delta * wx * wy) as u32);
                    }
                }
            }
        }
    }

    /// The level a box of side `side` cells is read from.
    pub fn level_for(&self, side: f64) -> usize {
        let mut k = 0;
        while k + 1 < self.levels.len()
            && side >= MIN_BLOCKS_PER_PIXEL * self.levels[k + 1].block as f64
        {
            k += 1;
        }
        k
    }

    /// The integral of both lanes over the axis-aligned box `[x0, x0 + side] x [y0, y0 + side]`
    /// in map coordinates (outside the map counts 0), from the level chosen for `side`.
    #[inline]
    pub fn box_integral(&self, x0: f64, y0: f64, side: f64, level: usize) -> [f64; LANES] {
        let l = &self.levels[level];
        if level == 0 {
            return l.sums.box_integral(x0, y0, x0 + side, y0 + side);
        }
        // Times 1 / block, a power of two: exactly the quotient.
        let k = 1.0 / l.block as f64;
        let (ax, ay) = ((x0 - l.origin[0]) * k, (y0 - l.origin[1]) * k);
        let r = l.sums.box_integral(ax, ay, ax + side * k, ay + side * k);
        [r[0] / 4.0, r[1] / 4.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn brute(values: &[[u32; 2]], w: usize, x0: f64, y0: f64, side: f64, lane: usize) -> f64 {
        let h = values.len() / w;
        let mut s = 0.0;
        for y in 0..h {
            for x in 0..w {
                let ox = ((x0 + side).min(x as f64 + 1.0) - x0.max(x as f64)).max(0.0);
                let oy = ((y0 + side).min(y as f64 + 1.0) - y0.max(y as f64)).max(0.0);
                s += ox * oy * values[y * w + x][lane] as f64;
            }
        }
        s
    }

    #[test]
    fn whole_block_sums_are_exact_on_every_level_and_after_edits() {
        for (w, h) in [(64, 64), (61, 47)] {
            let mut values: Vec<[u32; 2]> = (0..w * h)
                .map(|i| [(i % 7 == 0) as u32, (i % 5) as u32])
                .collect();
            let mut p = Pyramid::new(w, h, values.clone());
            assert!(p.levels() >= 4);
            for k in 0..30usize {
                let (x, y) = ((k * 13) % w, (k * 7) % h);
                values[y * w + x][1] = (k % 9) as u32;
                p.set(x, y, 1, (k % 9) as u32);
            }
            // The whole map, from every level, equals the total.
            for level in 0..p.levels() {
                let got = p.box_integral(-100.0, -100.0, 400.0, level);
                for lane in 0..2 {
                    let want: u32 = values.iter().map(|v| v[lane]).sum();
                    assert!(
                        (got[lane] - want as f64).abs() < 1e-6,
                        "level {level} lane {lane}"
                    );
                }
            }
            // A wide box: the coarse level is close to the exact sum.
            let (x0, y0, side) = (3.3, 5.7, 40.0);
            let level = p.level_for(side);
            assert!(level >= 1);
            let got = p.box_integral(x0, y0, side, level);
            let exact = p.box_integral(x0, y0, side, 0);
            for lane in 0..2 {
                let want = brute(&values, w, x0, y0, side, lane);
                assert!((exact[lane] - want).abs() < 1e-6);
                let rel = (got[lane] - want).abs() / want.max(1.0);
                assert!(rel < 0.1, "lane {lane}: {} vs {want}", got[lane]);
            }
        }
    }

    #[test]
    fn narrow_boxes_read_the_exact_level() {
        let p = Pyramid::new(100, 100, vec![[0, 0]; 10_000]);
        assert_eq!(p.level_for(15.9), 0);
        assert_eq!(p.level_for(16.0), 1);
        assert_eq!(p.level_for(1e9), p.levels() - 1);
    }
}

//! The tiled layout of a [`BoxSum`]'s table ([`super`] says how the parts add up).

use super::{BoxSum, Layout, LANES};

/// The tiling of a [`Layout::Tiled`] table.
#[derive(Clone, Copy, Debug)]
pub(super) struct Tiles {
    pub(super) shift: u32,
    /// Tiles across and down, plus one padding tile each way.
    pub(super) across: usize,
    pub(super) down: usize,
}

impl Tiles {
    #[inline]
    pub(super) fn side(self) -> usize {
        1 << self.shift
    }

    #[inline]
    pub(super) fn block_len(self) -> usize {
        let t = self.side();
        1 + 2 * t + t * t
    }

    /// Where the block of tile `(tx, ty)` starts.
    #[inline]
    pub(super) fn block(self, tx: usize, ty: usize) -> usize {
        (ty * self.across + tx) * self.block_len()
    }
}

impl BoxSum {
    /// A tiled table, tile side `tile` (a power of two), whatever its size.
    pub fn with_tile(
        width: usize,
        height: usize,
        values: Vec<[u32; LANES]>,
        tile: usize,
    ) -> BoxSum {
        assert!(tile.is_power_of_two(), "tile side must be a power of two");
        assert_eq!(values.len(), width * height, "one value per cell");
        let tiles = Tiles {
            shift: tile.trailing_zeros(),
            across: width.div_ceil(tile) + 1,
            down: height.div_ceil(tile) + 1,
        };
        let mut s = BoxSum {
            width,
            height,
            values,
            layout: Layout::Tiled(tiles),
            table: vec![0; tiles.across * tiles.down * tiles.block_len()],
        };
        s.rebuild(tiles);
        s
    }

    /// Recomputes the tiled table from the values, O(W·H).
    fn rebuild(&mut self, tiles: Tiles) {
        let t = tiles.side();
        let (tx_n, ty_n) = (tiles.across, tiles.down);
        let mut tile_sum = vec![0u64; tx_n * ty_n];
        let mut row_part = vec![0u64; tx_n * ty_n * t]; // Σ rows < r of the tile
        let mut col_part = vec![0u64; tx_n * ty_n * t]; // Σ cols < r of the tile
        for ty in 0..ty_n {
            for tx in 0..tx_n {
                let ti = ty * tx_n + tx;
                let local = tiles.block(tx, ty) + 1 + 2 * t;
                // prev[lx] = Σ_{lx' < lx} v(lx', ly - 1): the row above, as a prefix.
                let mut prev = vec![0u64; t];
                let mut col_tot = vec![0u64; t];
                let mut total = 0u64;
                for ly in 0..t {
                    for (lx, &p) in prev.iter().enumerate() {
                        let up = if ly > 0 {
                            self.table[local + (ly - 1) * t + lx]
                        } else {
                            0
                        };
                        self.table[local + ly * t + lx] = up.wrapping_add(p);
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
                let b = tiles.block(tx, ty);
                self.table[b] = corner[ty * tx_n + tx];
            }
        }
        // Row bands: running sums of the tiles' row parts along each band.
        for ty in 0..ty_n {
            for r in 0..t {
                let mut acc = 0u64;
                for tx in 0..tx_n {
                    let b = tiles.block(tx, ty);
                    self.table[b + 1 + r] = acc;
                    acc = acc.wrapping_add(row_part[(ty * tx_n + tx) * t + r]);
                }
            }
        }
        // Column bands likewise.
        for tx in 0..tx_n {
            for r in 0..t {
                let mut acc = 0u64;
                for ty in 0..ty_n {
                    let b = tiles.block(tx, ty);
                    self.table[b + 1 + t + r] = acc;
                    acc = acc.wrapping_add(col_part[(ty * tx_n + tx) * t + r]);
                }
            }
        }
    }

    /// [`BoxSum::set`]'s update of a tiled table: cell `(x, y)` changed by `d` (packed).
    pub(super) fn set_tiled(&mut self, tiles: Tiles, x: usize, y: usize, d: u64) {
        let t = tiles.side();
        let (tx, lx) = (x >> tiles.shift, x & (t - 1));
        let (ty, ly) = (y >> tiles.shift, y & (t - 1));
        let (tx_n, ty_n) = (tiles.across, tiles.down);
        let local = tiles.block(tx, ty) + 1 + 2 * t;
        for ry in ly + 1..t {
            for e in &mut self.table[local + ry * t + lx + 1..local + ry * t + t] {
                *e = e.wrapping_add(d);
            }
        }
        // Row parts of the tiles right of this one in the band, for rows below y.
        for i in tx + 1..tx_n {
            let b = tiles.block(i, ty);
            for e in &mut self.table[b + 1 + ly + 1..b + 1 + t] {
                *e = e.wrapping_add(d);
            }
        }
        // Column parts of the tiles below this one in the band, for columns right of x.
        for j in ty + 1..ty_n {
            let b = tiles.block(tx, j);
            for e in &mut self.table[b + 1 + t + lx + 1..b + 1 + 2 * t] {
                *e = e.wrapping_add(d);
            }
        }
        for j in ty + 1..ty_n {
            for i in tx + 1..tx_n {
                let b = tiles.block(i, j);
                self.table[b] = self.table[b].wrapping_add(d);
            }
        }
    }

    /// [`BoxSum::prefix_packed`] in a tiled table.
    #[inline]
    pub(super) fn prefix_tiled(&self, tiles: Tiles, x: usize, y: usize) -> u64 {
        let t = tiles.side();
        let (tx, lx) = (x >> tiles.shift, x & (t - 1));
        let (ty, ly) = (y >> tiles.shift, y & (t - 1));
        let b = &self.table[tiles.block(tx, ty)..][..tiles.block_len()];
        b[0].wrapping_add(b[1 + ly])
            .wrapping_add(b[1 + t + lx])
            .wrapping_add(b[1 + 2 * t + ly * t + lx])
    }
}

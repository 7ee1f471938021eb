//! Seeded map generators: VIN-style worlds, rooms, office grids, mazes, random noise and caves.
//!
//! Every generator is a pure function of its size and seed: the same arguments give the same
//! grid natively and in WebAssembly (ChaCha8 is portable).

use crate::grid::{Cell, Grid, GridError};
use crate::names;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The kinds of generated maps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MapKind {
    /// A full border and random rectangles, as in the VIN paper's grid worlds.
    Vin,
    /// A grid of rooms joined by doors.
    Rooms,
    /// A perfect maze (one path between any two corridor cells) with corridors of a few cells.
    Maze,
    /// Independent random obstacle cells inside a border.
    Noise,
    /// Cellular-automaton caverns inside a border (blobs, narrow passages, open halls), like the
    /// game maps of the MovingAI benchmark.
    Caves,
    /// A grid of small square rooms (5–11 free cells a side), one-cell doors in most walls:
    /// the family of MovingAI's room maps.
    Offices,
    /// A perfect maze of one-cell corridors: the family of MovingAI's narrowest mazes.
    Corridors,
    /// Dense random clutter: independent obstacle cells at a density drawn per map from
    /// [`CLUTTER_DENSITY`], near where the free cells stop joining up without corner cutting.
    Clutter,
}

/// The obstacle densities [`MapKind::Clutter`] draws from.
pub const CLUTTER_DENSITY: std::ops::RangeInclusive<f64> = 0.3..=0.4;

impl MapKind {
    pub const ALL: [MapKind; 8] = [
        MapKind::Vin,
        MapKind::Rooms,
        MapKind::Maze,
        MapKind::Noise,
        MapKind::Caves,
        MapKind::Offices,
        MapKind::Corridors,
        MapKind::Clutter,
    ];

    pub fn name(self) -> &'static str {
        match self {
            MapKind::Vin => "vin",
            MapKind::Rooms => "rooms",
            MapKind::Maze => "maze",
            MapKind::Noise => "noise",
            MapKind::Caves => "caves",
            MapKind::Offices => "offices",
            MapKind::Corridors => "corridors",
            MapKind::Clutter => "clutter",
        }
    }
}

impl std::str::FromStr for MapKind {
    type Err = crate::names::UnknownName;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        names::parse("map kind", s, &MapKind::ALL, MapKind::name)
    }
}

/// A deterministic random number generator from a seed.
pub fn rng(seed: u64) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(seed)
}

/// Generates a `width` x `height` map of the given kind.
pub fn generate(kind: MapKind, width: u32, height: u32, seed: u64) -> Result<Grid, GridError> {
    let mut r = rng(seed);
    match kind {
        MapKind::Vin => vin_world(width, height, &mut r),
        MapKind::Rooms => rooms(width, height, &mut r),
        MapKind::Maze => maze(width, height, &mut r),
        MapKind::Noise => noise(width, height, 0.2, &mut r),
        MapKind::Caves => caves(width, height, &mut r),
        MapKind::Offices => offices(width, height, &mut r),
        MapKind::Corridors => maze_of(width, height, 1, &mut r),
        MapKind::Clutter => {
            let density = r.random_range(CLUTTER_DENSITY);
            noise(width, height, density, &mut r)
        }
    }
}

fn bordered(width: u32, height: u32) -> Result<Grid, GridError> {
    let mut g = Grid::new(width, height)?;
    for x in 0..width {
        g.set_blocked(Cell::new(x, 0), true);
        g.set_blocked(Cell::new(x, height - 1), true);
    }
    for y in 0..height {
        g.set_blocked(Cell::new(0, y), true);
        g.set_blocked(Cell::new(width - 1, y), true);
    }
    Ok(g)
}

fn fill_rect(g: &mut Grid, x0: u32, y0: u32, w: u32, h: u32, blocked: bool) {
    for y in y0..(y0 + h).min(g.height()) {
        for x in x0..(x0 + w).min(g.width()) {
            g.set_blocked(Cell::new(x, y), blocked);
        }
    }
}

/// VIN's obstacle budget for a world of side `n`: (max rectangle count, max extra side).
/// 8: (30, 0), 16: (40, 1), 28: (50, 2) as in the VIN code; larger worlds keep 28's sizes and
/// scale the count with the area, keeping the density near 28's.
pub fn vin_obstacle_budget(n: u32) -> (u32, u32) {
    match n {
        0..=8 => (30, 0),
        9..=16 => (40, 1),
        17..=28 => (50, 2),
        _ => {
            let s = n as f64 / 28.0;
            ((50.0 * s * s).round() as u32, 2)
        }
    }
}

fn vin_world(width: u32, height: u32, r: &mut ChaCha8Rng) -> Result<Grid, GridError> {
    let mut g = bordered(width, height)?;
    if width < 3 || height < 3 {
        return Ok(g);
    }
    let (max_count, max_extra) = vin_obstacle_budget(width.max(height));
    let count = r.random_range(1..=max_count.max(1));
    for _ in 0..count {
        let w = 1 + r.random_range(0..=max_extra);
        let h = 1 + r.random_range(0..=max_extra);
        let x = r.random_range(1..width - 1);
        let y = r.random_range(1..height - 1);
        fill_rect(
            &mut g,
            x,
            y,
            w.min(width - 1 - x),
            h.min(height - 1 - y),
            true,
        );
    }
    Ok(g)
}

fn noise(width: u32, height: u32, density: f64, r: &mut ChaCha8Rng) -> Result<Grid, GridError> {
    let mut g = bordered(width, height)?;
    for y in 1..height.saturating_sub(1) {
        for x in 1..width.saturating_sub(1) {
            if r.random_bool(density) {
                g.set_blocked(Cell::new(x, y), true);
            }
        }
    }
    Ok(g)
}

/// The walls [`wall_grid`] drew: their columns and rows, and the same with the map's first and
/// last cell added (the bounds of each run of rooms).
struct WallGrid {
    xs: Vec<u32>,
    ys: Vec<u32>,
    bounds_x: Vec<u32>,
    bounds_y: Vec<u32>,
}

/// Draws walls one cell thick across the whole map every `pitch` cells (none within two cells
/// of the far border), both ways; no randomness.
fn wall_grid(g: &mut Grid, pitch: u32) -> WallGrid {
    let (width, height) = (g.width(), g.height());
    let walls = |n: u32| -> Vec<u32> {
        (1..)
            .map(|i| i * pitch)
            .take_while(|&w| w < n - 2)
            .collect()
    };
    let (xs, ys) = (walls(width), walls(height));
    for &x in &xs {
        fill_rect(g, x, 0, 1, height, true);
    }
    for &y in &ys {
        fill_rect(g, 0, y, width, 1, true);
    }
    let bounds = |ws: &[u32], n: u32| -> Vec<u32> {
        let mut b = vec![0];
        b.extend(ws);
        b.push(n - 1);
        b
    };
    WallGrid {
        bounds_x: bounds(&xs, width),
        bounds_y: bounds(&ys, height),
        xs,
        ys,
    }
}

fn rooms(width: u32, height: u32, r: &mut ChaCha8Rng) -> Result<Grid, GridError> {
    let mut g = bordered(width, height)?;
    if width < 5 || height < 5 {
        return Ok(g);
    }
    let room = (width.min(height) / 4).clamp(4, 24);
    // Walls every `room` cells; a random door in every wall segment between two rooms.
    let WallGrid {
        xs,
        ys,
        bounds_x,
        bounds_y,
    } = wall_grid(&mut g, room);
    let door = |r: &mut ChaCha8Rng, lo: u32, hi: u32| -> (u32, u32) {
        // A door of 1..=3 cells inside (lo, hi).
        let span = hi - lo - 1;
        let w = r.random_range(1..=3u32).min(span.max(1));
        let start = lo + 1 + r.random_range(0..=span.saturating_sub(w));
        (start, w)
    };
    for wy in bounds_y.windows(2) {
        for &x in &xs {
            let (y0, h) = door(r, wy[0], wy[1]);
            fill_rect(&mut g, x, y0, 1, h, false);
        }
    }
    for wx in bounds_x.windows(2) {
        for &y in &ys {
            let (x0, w) = door(r, wx[0], wx[1]);
            fill_rect(&mut g, x0, y, w, 1, false);
        }
    }
    // A little clutter inside the rooms.
    let clutter = (width as u64 * height as u64 / 200) as u32;
    for _ in 0..clutter {
        let x = r.random_range(1..width - 1);
        let y = r.random_range(1..height - 1);
        if !xs.iter().any(|&w| w.abs_diff(x) <= 1) && !ys.iter().any(|&w| w.abs_diff(y) <= 1) {
            g.set_blocked(Cell::new(x, y), true);
        }
    }
    Ok(g)
}

/// The free side of an office-grid room, drawn once per map from this range.
pub const OFFICE_ROOM_SIDES: std::ops::RangeInclusive<u32> = 5..=11;

/// The chance that a wall segment between two office rooms has a door.
pub const OFFICE_DOOR_CHANCE: f64 = 0.8;

/// Walls one cell thick every `side + 1` cells both ways; each wall segment between two rooms
/// gets a one-cell door with [`OFFICE_DOOR_CHANCE`] at a random place (segments without a door
/// make the way round longer, as in MovingAI's `8room` maps).
fn offices(width: u32, height: u32, r: &mut ChaCha8Rng) -> Result<Grid, GridError> {
    let mut g = bordered(width, height)?;
    let side = r.random_range(OFFICE_ROOM_SIDES);
    let pitch = side + 1;
    if width <= 2 * pitch || height <= 2 * pitch {
        return Ok(g);
    }
    let WallGrid {
        xs,
        ys,
        bounds_x: bx,
        bounds_y: by,
    } = wall_grid(&mut g, pitch);
    for wy in by.windows(2) {
        for &x in &xs {
            if wy[1] - wy[0] > 1 && r.random_bool(OFFICE_DOOR_CHANCE) {
                g.set_blocked(Cell::new(x, r.random_range(wy[0] + 1..wy[1])), false);
            }
        }
    }
    for wx in bx.windows(2) {
        for &y in &ys {
            if wx[1] - wx[0] > 1 && r.random_bool(OFFICE_DOOR_CHANCE) {
                g.set_blocked(Cell::new(r.random_range(wx[0] + 1..wx[1]), y), false);
            }
        }
    }
    Ok(g)
}

/// Start from 45 % random walls, then four smoothing passes: a cell becomes a wall when at least
/// 5 of the 9 cells of its 3x3 block are walls (outside the map counts as wall).
fn caves(width: u32, height: u32, r: &mut ChaCha8Rng) -> Result<Grid, GridError> {
    const FILL: f64 = 0.45;
    const PASSES: usize = 4;
    let mut g = bordered(width, height)?;
    if width < 3 || height < 3 {
        return Ok(g);
    }
    for y in 1..height - 1 {
        for x in 1..width - 1 {
            g.set_blocked(Cell::new(x, y), r.random_bool(FILL));
        }
    }
    for _ in 0..PASSES {
        let prev = g.clone();
        for y in 1..height - 1 {
            for x in 1..width - 1 {
                let mut walls = 0;
                for dy in -1i64..=1 {
                    for dx in -1i64..=1 {
                        let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                        let inside = nx >= 0 && ny >= 0 && nx < width as i64 && ny < height as i64;
                        if !inside || prev.is_blocked(Cell::new(nx as u32, ny as u32)) {
                            walls += 1;
                        }
                    }
                }
                g.set_blocked(Cell::new(x, y), walls >= 5);
            }
        }
    }
    Ok(g)
}

fn maze(width: u32, height: u32, r: &mut ChaCha8Rng) -> Result<Grid, GridError> {
    maze_of(width, height, (width.min(height) / 16).clamp(1, 4), r)
}

/// A perfect maze of corridors `c` cells wide separated by walls one cell thick.
fn maze_of(width: u32, height: u32, c: u32, r: &mut ChaCha8Rng) -> Result<Grid, GridError> {
    let mut g = Grid::from_cells(width, height, vec![true; width as usize * height as usize])?;
    let pitch = c + 1;
    let cols = (width.saturating_sub(1)) / pitch;
    let rows = (height.saturating_sub(1)) / pitch;
    if cols == 0 || rows == 0 {
        fill_rect(&mut g, 0, 0, width, height, false);
        return Ok(g);
    }
    let open =
        |g: &mut Grid, i: u32, j: u32| fill_rect(g, 1 + i * pitch, 1 + j * pitch, c, c, false);
    let mut seen = vec![false; (cols * rows) as usize];
    let mut stack = vec![(0u32, 0u32)];
    seen[0] = true;
    open(&mut g, 0, 0);
    while let Some(&(i, j)) = stack.last() {
        let mut next = Vec::with_capacity(4);
        if i > 0 && !seen[(j * cols + i - 1) as usize] {
            next.push((i - 1, j));
        }
        if i + 1 < cols && !seen[(j * cols + i + 1) as usize] {
            next.push((i + 1, j));
        }
        if j > 0 && !seen[((j - 1) * cols + i) as usize] {
            next.push((i, j - 1));
        }
        if j + 1 < rows && !seen[((j + 1) * cols + i) as usize] {
            next.push((i, j + 1));
        }
        if next.is_empty() {
            stack.pop();
            continue;
        }
        let (ni, nj) = next[r.random_range(0..next.len())];
        seen[(nj * cols + ni) as usize] = true;
        open(&mut g, ni, nj);
        // Knock down the wall between the two cells.
        let (x0, y0) = (1 + i.min(ni) * pitch, 1 + j.min(nj) * pitch);
        if ni != i {
            fill_rect(&mut g, x0 + c, y0, 1, c, false);
        } else {
            fill_rect(&mut g, x0, y0 + c, c, 1, false);
        }
        stack.push((ni, nj));
    }
    Ok(g)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn density(g: &Grid) -> f64 {
        g.cells().iter().filter(|&&b| b).count() as f64 / g.len() as f64
    }

    #[test]
    fn generators_are_deterministic_and_different_per_seed() {
        for kind in MapKind::ALL {
            let a = generate(kind, 40, 30, 7).unwrap();
            let b = generate(kind, 40, 30, 7).unwrap();
            let c = generate(kind, 40, 30, 8).unwrap();
            assert_eq!(a, b, "{kind:?}");
            assert_ne!(a, c, "{kind:?}");
            let d = density(&a);
            assert!(d > 0.05 && d < 0.8, "{kind:?} density {d}");
        }
    }

    #[test]
    fn offices_are_small_rooms_with_one_cell_doors() {
        let g = generate(MapKind::Offices, 128, 128, 3).unwrap();
        // A wall column: blocked but for single-cell doors between two wall rows.
        let wall_x = (1..127)
            .find(|&x| (1..127).filter(|&y| g.is_blocked(Cell::new(x, y))).count() > 100)
            .expect("a wall column");
        let side = wall_x - 1;
        assert!(OFFICE_ROOM_SIDES.contains(&side), "room side {side}");
        let mut doors = 0;
        let mut segments = 0;
        for seg in (1..127).collect::<Vec<_>>().chunks(side as usize + 1) {
            let free: Vec<u32> = seg
                .iter()
                .copied()
                .filter(|&y| g.is_free(Cell::new(wall_x, y)))
                .collect();
            if seg.len() == side as usize + 1 {
                segments += 1;
                assert!(free.len() <= 1, "door of {} cells", free.len());
                doors += free.len();
            }
        }
        assert!(
            segments >= 8 && doors > segments / 2 && doors < segments,
            "{doors} of {segments}"
        );
    }

    #[test]
    fn caves_are_mostly_one_connected_cavern() {
        let g = generate(MapKind::Caves, 96, 96, 5).unwrap();
        let d = density(&g);
        assert!(d > 0.2 && d < 0.6, "density {d}");
        // The largest free region holds most of the free cells.
        let free: Vec<Cell> = g.free_cells().collect();
        let mut best = 0;
        let mut seen = vec![false; g.len()];
        for &c in &free {
            if seen[g.index(c)] {
                continue;
            }
            let reach = crate::planner::flood(&g, c, crate::grid::CornerRule::NoCut);
            let n = free.iter().filter(|&&f| reach[g.index(f)]).count();
            for &f in &free {
                seen[g.index(f)] |= reach[g.index(f)];
            }
            best = best.max(n);
        }
        assert!(best * 10 >= free.len() * 7, "{best} of {}", free.len());
    }

    #[test]
    fn vin_worlds_have_a_border() {
        let g = generate(MapKind::Vin, 16, 16, 1).unwrap();
        for i in 0..16 {
            assert!(g.is_blocked(Cell::new(i, 0)) && g.is_blocked(Cell::new(0, i)));
            assert!(g.is_blocked(Cell::new(i, 15)) && g.is_blocked(Cell::new(15, i)));
        }
    }

    #[test]
    fn tiny_and_odd_sizes_work() {
        for kind in MapKind::ALL {
            for (w, h) in [(1, 1), (2, 3), (5, 5), (9, 4)] {
                let g = generate(kind, w, h, 3).unwrap();
                assert_eq!((g.width(), g.height()), (w, h));
            }
        }
        assert!(generate(MapKind::Vin, 0, 4, 1).is_err());
    }
}

//! The route planners timed against each other (`goselo bench --routes` natively; in wasm the
//! ignored test `route_planners` of `tests/wasm`, `scripts/bench-routes-wasm.sh`): the
//! project's cost field ([`CostField`], a bucket-queue Dijkstra from the goal over the whole
//! map), `pathfinding`'s A* ([`goselo::planner::astar`]) and HPA* (`hierarchical_pathfinding`'s
//! `PathCache`, its `tiles_changed` after an edit). For each: a first route from the robot to
//! the goal, and a route again after one cell of that route is blocked (the cost field
//! repaired, [`CostField::repair`]); and the route's length against the optimum (HPA* is
//! approximate).
//!
//! HPA* runs with the crate's Moore neighbourhood, which lets diagonal moves cut corners and
//! prices them as straight ones, so every planner here plans with corner cutting
//! ([`CornerRule::Cut`]) on the same maps; the route layer itself plans under either rule.
//! The clock is passed in (milliseconds from any origin), as [`goselo::eval`] takes it.

use goselo::eval::median;
use goselo::generate::{generate, MapKind};
use goselo::grid::{Cell, CornerRule, Grid};
use goselo::planner::{astar, path_length, CostField};
use hierarchical_pathfinding::prelude::{MooreNeighborhood, PathCache, PathCacheConfig};

/// The HPA* chunk side: 16 cells, the route's spacing (the crate's default of 8 made its
/// graph four times as large on these maps).
pub const HPA_CHUNK: usize = 16;

/// The maps timed: office grids (rooms with one-cell doors) and caves.
pub const KINDS: [MapKind; 2] = [MapKind::Offices, MapKind::Caves];

/// One planner on one map: medians in milliseconds.
#[derive(Clone, Debug, serde::Serialize)]
pub struct PlannerRow {
    pub side: u32,
    pub map: &'static str,
    pub planner: &'static str,
    /// A first route from nothing (for HPA*, building its cache and the query).
    pub first_ms: f64,
    /// HPA* only: building its cache, part of `first_ms`.
    pub build_ms: Option<f64>,
    /// A route again after one cell of the first one was blocked.
    pub reroute_ms: f64,
    /// The first route's length over the optimal length.
    pub length_ratio: f64,
}

/// Times `f` by `now`.
fn timed<T>(now: &mut dyn FnMut() -> f64, f: impl FnOnce() -> T) -> (T, f64) {
    let t = now();
    let out = f();
    (out, now() - t)
}

/// HPA*'s cost of walking onto a tile: 1 on a free cell, -1 (no way) on a blocked one.
fn walk_cost(g: &Grid) -> impl Fn((usize, usize)) -> isize + Sync + '_ {
    let w = g.width() as usize;
    move |(x, y)| if g.cells()[y * w + x] { -1 } else { 1 }
}

/// The task of a map: two cells about as far apart as its largest way allows (the farthest
/// cell from the free cell nearest the centre, and the farthest from that), and the cell
/// halfway along the optimal route between them that the edit blocks.
fn task(grid: &Grid) -> Option<(Cell, Cell, Cell, f64)> {
    let rule = CornerRule::Cut;
    let centre = Cell::new(grid.width() / 2, grid.height() / 2);
    let mid = grid.free_cells().min_by_key(|c| c.chebyshev(centre))?;
    let farthest = |from: Cell| {
        let field = CostField::new(grid, from, rule);
        grid.free_cells()
            .filter(|&c| field.reachable(c))
            .max_by(|a, b| field.distance(*a).total_cmp(&field.distance(*b)))
    };
    let goal = farthest(mid)?;
    let start = farthest(goal)?;
    let field = CostField::new(grid, goal, rule);
    let path = field.path(grid, start)?;
    Some((start, goal, path[path.len() / 2], field.distance(start)))
}

/// The three planners on a map of each kind of [`KINDS`] and each side of `sides`, each
/// timed `reps` times (the median kept).
pub fn run(sides: &[u32], reps: usize, now: &mut dyn FnMut() -> f64) -> Vec<PlannerRow> {
    let rule = CornerRule::Cut;
    let reps = reps.max(1);
    let mut rows = Vec::new();
    for &side in sides {
        for kind in KINDS {
            let Ok(grid) = generate(kind, side, side, 11) else {
                continue;
            };
            let Some((start, goal, cut, optimal)) = task(&grid) else {
                continue;
            };
            let mut edited = grid.clone();
            edited.set_blocked(cut, true);
            let row = |planner, first: Vec<f64>, reroute, length: f64, build| PlannerRow {
                side,
                map: kind.name(),
                planner,
                first_ms: median(first),
                build_ms: build,
                reroute_ms: median(reroute),
                length_ratio: length / optimal,
            };

            // The cost field: the whole map searched from the goal, the route walked down it;
            // after the edit the field repaired where the edit changed it, as the route layer
            // does, and the route walked again.
            let (mut first, mut again, mut length) = (Vec::new(), Vec::new(), 0.0);
            for _ in 0..reps {
                let ((mut field, path), ms) = timed(now, || {
                    let field = CostField::new(&grid, goal, rule);
                    let path = field.path(&grid, start);
                    (field, path)
                });
                first.push(ms);
                length = path.map_or(f64::NAN, |p| path_length(&p));
                let (_, ms) = timed(now, || {
                    field.repair(&edited, &[cut]);
                    field.path(&edited, start)
                });
                again.push(ms);
            }
            rows.push(row("cost field", first, again, length, None));

            // A*, once per route.
            let (mut first, mut again) = (Vec::new(), Vec::new());
            for _ in 0..reps {
                let (route, ms) = timed(now, || astar(&grid, start, goal, rule));
                first.push(ms);
                length = route.map_or(f64::NAN, |(_, l)| l);
                let (_, ms) = timed(now, || astar(&edited, start, goal, rule));
                again.push(ms);
            }
            rows.push(row("A* (pathfinding)", first, again, length, None));

            // HPA*: the cache built once, queried, told of the edit, queried again.
            let (w, h) = (side as usize, side as usize);
            let cost = walk_cost;
            let point = |c: Cell| (c.x as usize, c.y as usize);
            let (mut first, mut build, mut again) = (Vec::new(), Vec::new(), Vec::new());
            for _ in 0..reps {
                let config = PathCacheConfig::with_chunk_size(HPA_CHUNK);
                let (mut cache, built) = timed(now, || {
                    PathCache::new((w, h), cost(&grid), MooreNeighborhood::new(w, h), config)
                });
                let (route, query) = timed(now, || {
                    cache
                        .find_path(point(start), point(goal), cost(&grid))
                        .map(|p| p.resolve(cost(&grid)))
                });
                build.push(built);
                first.push(built + query);
                length = route.map_or(f64::NAN, |p| {
                    let cells: Vec<Cell> = std::iter::once(start)
                        .chain(p.iter().map(|&(x, y)| Cell::new(x as u32, y as u32)))
                        .collect();
                    path_length(&cells)
                });
                let (_, ms) = timed(now, || {
                    cache.tiles_changed(&[point(cut)], cost(&edited));
                    cache
                        .find_path(point(start), point(goal), cost(&edited))
                        .map(|p| p.resolve(cost(&edited)))
                });
                again.push(ms);
            }
            rows.push(row(
                "HPA* (hierarchical_pathfinding)",
                first,
                again,
                length,
                Some(median(build)),
            ));
        }
    }
    rows
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_planner_finds_a_route_near_the_optimum() {
        let mut t = 0.0;
        let rows = run(&[64], 1, &mut || {
            t += 1.0;
            t
        });
        assert_eq!(rows.len(), 3 * KINDS.len());
        for r in &rows {
            // The fake clock ticks once a reading: every timing is a positive whole number.
            assert!(r.first_ms >= 1.0 && r.reroute_ms >= 1.0, "{r:?}");
            let exact = r.planner != "HPA* (hierarchical_pathfinding)";
            if exact {
                assert!((r.length_ratio - 1.0).abs() < 1e-9, "{r:?}");
            } else {
                assert!((1.0 - 1e-9..1.5).contains(&r.length_ratio), "{r:?}");
            }
        }
    }
}

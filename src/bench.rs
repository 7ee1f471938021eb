//! Benchmarks that print figures: the median time of one GOSELO encoding and of one expert
//! replan on generated maps of several sizes.

use crate::encoder::Encoder;
use crate::generate::{generate, rng, MapKind};
use crate::grid::{Cell, CornerRule, Dir};
use crate::planner::CostField;
use crate::scenarios::random_task;
use std::time::Instant;

/// One row of the benchmark table (times in microseconds).
#[derive(Debug, Clone, serde::Serialize)]
pub struct BenchRow {
    pub size: u32,
    pub encode_us: f64,
    pub visit_update_us: f64,
    pub replan_us: f64,
    pub replan_pathfinding_us: Option<f64>,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn time_us<F: FnMut()>(mut f: F) -> f64 {
    let t = Instant::now();
    f();
    t.elapsed().as_secs_f64() * 1e6
}

/// Medians over `reps` runs on a VIN-style map of each side in `sizes`, encoding side
/// `encoding_size`. `with_crate` also times `pathfinding::dijkstra_all` (slow on big maps).
pub fn run(sizes: &[u32], encoding_size: usize, reps: usize, with_crate: bool) -> Vec<BenchRow> {
    let mut rows = Vec::new();
    for &n in sizes {
        let grid = generate(MapKind::Vin, n, n, 42).expect("valid size");
        let mut r = rng(7);
        let tasks: Vec<_> = (0..reps.max(1))
            .filter_map(|_| random_task(&grid, CornerRule::NoCut, n as f64 / 2.0, &mut r))
            .collect();
        let visits = vec![0u32; grid.len()];
        let mut enc = Encoder::new(&grid, &visits, encoding_size).expect("valid size");
        let mut out = vec![0.0f32; crate::encoder::CHANNELS * encoding_size * encoding_size];
        let encode: Vec<f64> = tasks
            .iter()
            .map(|t| {
                let frame = crate::encoder::Frame::new(t.start, t.goal, Dir::E);
                time_us(|| enc.encode_into(&frame, &mut out))
            })
            .collect();
        let update: Vec<f64> = tasks
            .iter()
            .enumerate()
            .map(|(k, t)| time_us(|| enc.set_visits(t.start, 1 + k as u32 % 8)))
            .collect();
        let replan_reps = if n >= 512 { 5 } else { tasks.len().min(50) };
        let replan: Vec<f64> = tasks[..replan_reps.min(tasks.len())]
            .iter()
            .map(|t| {
                time_us(|| {
                    std::hint::black_box(CostField::new(&grid, t.goal, CornerRule::NoCut));
                })
            })
            .collect();
        let crate_time = with_crate.then(|| {
            let t = tasks[0];
            let reps = if n >= 512 { 2 } else { 5 };
            median(
                (0..reps)
                    .map(|_| {
                        time_us(|| {
                            std::hint::black_box(pathfinding::directed::dijkstra::dijkstra_all(
                                &t.goal,
                                |&c: &Cell| {
                                    grid.moves(c, CornerRule::NoCut)
                                        .map(|(d, m)| {
                                            (
                                                m,
                                                if d.is_diagonal() {
                                                    1_414_214u64
                                                } else {
                                                    1_000_000
                                                },
                                            )
                                        })
                                        .collect::<Vec<_>>()
                                },
                            ));
                        })
                    })
                    .collect(),
            )
        });
        rows.push(BenchRow {
            size: n,
            encode_us: median(encode),
            visit_update_us: median(update),
            replan_us: median(replan),
            replan_pathfinding_us: crate_time,
        });
    }
    rows
}

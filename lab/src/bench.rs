//! Benchmarks that print figures: the median time of one GOSELO encoding and of one expert
//! replan on generated maps of several sizes.

use goselo::encoder::Encoder;
use goselo::eval::median;
use goselo::generate::{generate, rng, MapKind};
use goselo::grid::{Cell, CornerRule, Dir};
use goselo::planner::CostField;
use goselo::scenarios::random_task;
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
        let mut out = vec![0.0f32; goselo::encoder::CHANNELS * encoding_size * encoding_size];
        let encode: Vec<f64> = tasks
            .iter()
            .map(|t| {
                let frame = goselo::encoder::Frame::new(t.start, t.goal, Dir::E);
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

/// One row of the scalability table: the median time of one decision (milliseconds).
#[derive(Debug, Clone, serde::Serialize)]
pub struct DecisionRow {
    pub size: u32,
    /// Encode + CNN + forced avoidance + move.
    pub goselo_ms: f64,
    /// The same in unknown terrain: a laser scan first, what it finds into the known map.
    pub goselo_unknown_ms: f64,
    /// After a map edit: value iteration over the whole map + the move.
    pub vin_ms: f64,
    pub vin_iterations: usize,
    /// After a map edit: Dijkstra over the whole map + the move.
    pub expert_ms: f64,
}

/// A free cell far from `a` and `b`, to toggle between decisions.
fn spare_cell(grid: &goselo::grid::Grid, a: Cell, b: Cell) -> Option<Cell> {
    grid.free_cells()
        .filter(|&c| c != a && c != b)
        .max_by(|x, y| {
            let d = |c: &Cell| c.octile(a).min(c.octile(b));
            d(x).total_cmp(&d(y))
        })
}

/// Why the decision benchmark could not run on a side.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum BenchError {
    #[error(transparent)]
    Grid(#[from] goselo::grid::GridError),
    #[error("the generated map of side {0} has no connected pair")]
    NoPair(u32),
    #[error("the generated map of side {0} has no free cell away from the task to edit")]
    NoSpareCell(u32),
    #[error(transparent)]
    Navigator(#[from] goselo::navigator::NavigatorError),
    #[error(transparent)]
    Edit(#[from] goselo::navigator::EditError),
    #[error(transparent)]
    Weights(#[from] goselo::weights::WeightsError),
}

/// Decision times on a VIN-style map of each side: GOSELO over `steps` steps; VIN and the
/// expert after an edit of a far cell (which forces them to plan again), fewer runs on big maps.
pub fn decisions(sizes: &[u32], steps: usize) -> Result<Vec<DecisionRow>, BenchError> {
    use goselo::navigator::{Navigator, Status};
    use goselo::policy::{ExpertPolicy, Policy};
    let mut rows = Vec::new();
    for &n in sizes {
        let grid = generate(MapKind::Vin, n, n, 42)?;
        let (start, goal) =
            goselo::scenarios::far_pair(&grid, CornerRule::Cut).ok_or(BenchError::NoPair(n))?;
        let spare = spare_cell(&grid, start, goal).ok_or(BenchError::NoSpareCell(n))?;
        let nav =
            |p: Box<dyn Policy>| Navigator::new(grid.clone(), start, goal, CornerRule::Cut, p, 32);
        // GOSELO over `steps` steps (after 10 to warm up), back to the start on arrival.
        let goselo_steps = |unknown: bool| -> Result<Vec<f64>, BenchError> {
            let mut g = nav(Box::new(goselo::model::CnnPolicy::shipped()?))?;
            g.set_unknown_terrain(unknown);
            let mut times = Vec::new();
            for i in 0..steps + 10 {
                let t = time_us(|| {
                    g.step();
                });
                if i >= 10 {
                    times.push(t / 1e3);
                }
                if matches!(g.status(), Status::Arrived | Status::Boxed) {
                    g.set_robot(start)?;
                }
            }
            Ok(times)
        };
        let goselo = goselo_steps(false)?;
        let goselo_unknown = goselo_steps(true)?;
        let after_edit = |nav: &mut Navigator, reps: usize| -> Vec<f64> {
            (0..reps)
                .map(|k| {
                    let _ = nav.set_cell(spare, k % 2 == 0);
                    time_us(|| {
                        nav.step();
                    }) / 1e3
                })
                .collect()
        };
        let (vin_reps, expert_reps) = match n {
            0..=128 => (5, 30),
            129..=512 => (2, 5),
            _ => (1, 3),
        };
        let mut v = nav(Box::new(goselo::vin::VinPolicy::shipped()?))?;
        let vin = after_edit(&mut v, vin_reps);
        let mut e = nav(Box::new(ExpertPolicy::new()))?;
        let expert = after_edit(&mut e, expert_reps);
        rows.push(DecisionRow {
            size: n,
            goselo_ms: median(goselo),
            goselo_unknown_ms: median(goselo_unknown),
            vin_ms: median(vin),
            vin_iterations: goselo::vin::iterations(n, n),
            expert_ms: median(expert),
        });
    }
    Ok(rows)
}

//! A fixed state shared by the native and the wasm golden-encoding tests.
#![allow(dead_code)]

use goselo::generate::{generate, MapKind};
use goselo::planner::CostField;
use goselo::{Cell, CornerRule, Grid};

/// Input side of the golden encoding.
pub const GOLDEN_SIZE: usize = 16;

/// The golden state: a generated rooms map, visits along the first part of the optimal path
/// (counts 1..=5 in turn), the agent partway and the goal far off.
pub fn golden_state() -> (Grid, Vec<u32>, Cell, Cell) {
    let grid = generate(MapKind::Rooms, 40, 30, 5).unwrap();
    let (start, goal) = goselo::scenarios::far_pair(&grid, CornerRule::NoCut).unwrap();
    let path = CostField::new(&grid, goal, CornerRule::NoCut)
        .path(&grid, start)
        .unwrap();
    let mut visits = vec![0u32; grid.len()];
    let agent = path[path.len() / 3];
    for (k, c) in path[..path.len() / 3].iter().enumerate() {
        visits[grid.index(*c)] += (k % 5) as u32 + 1;
    }
    (grid, visits, agent, goal)
}

/// The golden numbers as committed.
pub fn golden_numbers() -> Vec<f32> {
    serde_json::from_str(include_str!("../golden/encoding.json")).unwrap()
}

/// Largest absolute difference between two encodings of the same length.
pub fn max_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

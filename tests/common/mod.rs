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

/// The golden local view as committed: channels 6 and 7 of the golden state's
/// `goselo-local` encoding (its first six are [`golden_numbers`]).
pub fn golden_local_view() -> Vec<f32> {
    serde_json::from_str(include_str!("../golden/local-view.json")).unwrap()
}

/// Largest absolute difference between two encodings of the same length.
pub fn max_diff(a: &[f32], b: &[f32]) -> f32 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f32::max)
}

/// FNV-1a over a map's obstacle flags (row-major): the same generated map natively and in wasm.
pub fn map_fingerprint(blocked: impl IntoIterator<Item = bool>) -> u64 {
    blocked.into_iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Every generator at 40x30, seed 7, as fingerprinted natively (tests/encoder.rs checks them
/// natively, tests/wasm/ in wasm).
pub const GENERATED_40X30_SEED7: [(&str, u64); 8] = [
    ("vin", 0x10b7_3367_0d51_db03),
    ("rooms", 0xcff2_da58_c19f_c938),
    ("maze", 0x7b29_0f9e_4174_e908),
    ("noise", 0x0f51_b70a_6751_cd44),
    ("caves", 0x459b_2948_68a2_2fa2),
    ("offices", 0x264c_ffe0_bd36_4486),
    // At 40x30 a maze's corridors are one cell wide already: the same map.
    ("corridors", 0x7b29_0f9e_4174_e908),
    ("clutter", 0xe16e_2732_3dbb_78ad),
];

/// `Navigator::random_goal` with seeds 0 to 5 on the rooms map of `GENERATED_40X30_SEED7`, the
/// robot at `far_pair`'s start, no corner cutting, as drawn natively (tests/encoder.rs checks
/// them natively, tests/wasm/ in wasm).
pub const ROOMS_40X30_SEED7_RANDOM_GOALS: [(u32, u32); 6] =
    [(27, 19), (9, 17), (38, 6), (20, 4), (26, 28), (8, 8)];

/// A route-guided episode of the shipped CNN (route spacing 16, no corner cutting) on a
/// generated 64² office grid, on a random task at least 32 cells long (seed 3), at most 300
/// steps: its status, steps and the
/// fingerprint of its path (FNV-1a over the cells' coordinates). The same natively and in
/// wasm ([`ROUTE_EPISODE`], tests/model.rs and tests/wasm/).
pub fn route_episode() -> (goselo::Status, u64, u64) {
    let grid = generate(MapKind::Offices, 64, 64, 5).unwrap();
    let mut r = goselo::generate::rng(3);
    let task = goselo::scenarios::random_task(&grid, CornerRule::NoCut, 32.0, &mut r).unwrap();
    let (start, goal) = (task.start, task.goal);
    let policy = goselo::model::CnnPolicy::shipped().unwrap();
    let mut nav =
        goselo::Navigator::new(grid, start, goal, CornerRule::NoCut, Box::new(policy), 32).unwrap();
    nav.set_route(Some(16)).unwrap();
    let status = nav.run(300);
    let cells = nav.path().iter().flat_map(|c| [c.x, c.y]);
    let print = cells.fold(0xcbf2_9ce4_8422_2325u64, |h, v| {
        (h ^ v as u64).wrapping_mul(0x0100_0000_01b3)
    });
    (status, nav.steps(), print)
}

/// [`route_episode`] as run natively with the shipped weights.
pub const ROUTE_EPISODE: (goselo::Status, u64, u64) =
    (goselo::Status::Arrived, 50, 0xc9d8_1c17_f8d0_174d);

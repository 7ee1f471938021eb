//! The same numbers as the native build: the golden encoding, `encodeState` and its checks,
//! generated maps and random goals.

use super::*;

#[wasm_bindgen_test]
fn golden_encoding_matches_native() {
    let (grid, visits, agent, goal) = common::golden_state();
    let enc = goselo::Encoder::new(&grid, &visits, common::GOLDEN_SIZE)
        .unwrap()
        .encode(agent, goal, Dir::E);
    let d = common::max_diff(&enc.data, &common::golden_numbers());
    assert!(
        d <= 1e-6,
        "wasm encoding differs from the native golden numbers by {d}"
    );
    // The same through the exported function.
    let cells: Vec<u8> = grid.cells().iter().map(|&b| b as u8).collect();
    let out = encode_state(
        grid.width() as f64,
        grid.height() as f64,
        &cells,
        &visits,
        agent.x as f64,
        agent.y as f64,
        goal.x as f64,
        goal.y as f64,
        common::GOLDEN_SIZE as f64,
    )
    .unwrap();
    assert!(common::max_diff(&out, &common::golden_numbers()) <= 1e-6);
    // The local view of the `goselo-local` input.
    let local = goselo::Encoder::new(&grid, &visits, common::GOLDEN_SIZE)
        .unwrap()
        .encode_as(
            goselo::encoder::InputKind::GoseloLocal,
            agent,
            goal,
            Dir::E,
            goselo::grid::CornerRule::Cut,
        );
    let plane = common::GOLDEN_SIZE * common::GOLDEN_SIZE;
    let d = common::max_diff(&local.data[6 * plane..], &common::golden_local_view());
    assert!(
        d <= 1e-6,
        "wasm local view differs from the native golden numbers by {d}"
    );
}

#[wasm_bindgen_test]
fn encode_state_rejects_bad_input() {
    let cells = vec![0u8; 12];
    let visits = vec![0u32; 12];
    let ok = encode_state(4.0, 3.0, &cells, &visits, 0.0, 0.0, 3.0, 2.0, 8.0).unwrap();
    assert_eq!(ok.len(), 6 * 64);
    assert!(encode_state(4.0, 3.0, &cells[..5], &visits, 0.0, 0.0, 3.0, 2.0, 8.0).is_err());
    assert!(encode_state(4.0, 3.0, &cells, &visits[..2], 0.0, 0.0, 3.0, 2.0, 8.0).is_err());
    assert!(encode_state(4.0, 3.0, &cells, &visits, 9.0, 0.0, 3.0, 2.0, 8.0).is_err());
    assert!(encode_state(4.0, 3.0, &cells, &visits, 0.0, 0.0, 3.0, 2.0, 2.0).is_err());
    assert!(encode_state(4.0, 3.0, &cells, &visits, 0.0, 0.0, 3.0, 2.0, 1e6).is_err());
    assert!(encode_state(f64::NAN, 3.0, &cells, &visits, 0.0, 0.0, 3.0, 2.0, 8.0).is_err());
}

#[wasm_bindgen_test]
fn generated_maps_equal_the_native_ones() {
    for (name, want) in common::GENERATED_40X30_SEED7 {
        let n = WasmNavigator::generate_map(js(name), 40.0, 30.0, 7.0).unwrap();
        let got = common::map_fingerprint(n.cells().iter().map(|&c| c == 1));
        assert_eq!(got, want, "{name}");
    }
}

#[wasm_bindgen_test]
fn random_goals_equal_the_native_ones_and_a_walled_in_robot_gets_an_error() {
    let mut n = WasmNavigator::generate_map(js("rooms"), 40.0, 30.0, 7.0).unwrap();
    for (seed, (x, y)) in common::ROOMS_40X30_SEED7_RANDOM_GOALS
        .into_iter()
        .enumerate()
    {
        let goal = json(&n.random_goal(seed as f64).unwrap());
        assert_eq!(goal, serde_json::json!({ "x": x, "y": y }), "seed {seed}");
        let s = state(&n);
        assert_eq!((&s["goal"], &s["steps"]), (&goal, &0.into()));
    }
    assert!(message(n.random_goal(-1.0).err().unwrap()).starts_with("seed must be"));

    // (4, 2) is walled in: no goal, and the goal stays where it was.
    let map = "type octile\nheight 3\nwidth 5\nmap\n.....\n...@@\n...@.\n";
    let mut n = WasmNavigator::from_movingai(js(map)).unwrap();
    let goal = state(&n)["goal"].clone();
    n.set_robot(4.0, 2.0).unwrap();
    let m = message(n.random_goal(1.0).err().unwrap());
    assert_eq!(m, "no free cell is connected to the robot's cell (4, 2)");
    assert_eq!(state(&n)["goal"], goal);
}

#[wasm_bindgen_test]
fn a_route_guided_episode_is_the_native_one() {
    assert_eq!(common::route_episode(), common::ROUTE_EPISODE);
}

//! The wasm build, under `wasm-pack test --node --release`: the binding's entry points, their
//! errors, and the golden encoding.
#![cfg(target_arch = "wasm32")]

mod common;

use goselo::wasm::{encode_state, WasmNavigator};
use goselo::{CornerRule, Dir};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

fn message(e: wasm_bindgen::JsError) -> String {
    let v: JsValue = e.into();
    js_sys::Error::from(v).message().into()
}

/// A JS value as JSON (through `JSON.stringify`).
fn json(v: &JsValue) -> serde_json::Value {
    let s: String = js_sys::JSON::stringify(v).unwrap().into();
    serde_json::from_str(&s).unwrap()
}

fn state(n: &WasmNavigator) -> serde_json::Value {
    json(&n.state().unwrap())
}

const SMALL_MAP: &str = "type octile\nheight 4\nwidth 6\nmap\n......\n.@@@..\n......\n......\n";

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
        .encode_as(goselo::encoder::InputKind::GoseloLocal, agent, goal, Dir::E);
    let plane = common::GOLDEN_SIZE * common::GOLDEN_SIZE;
    let d = common::max_diff(&local.data[6 * plane..], &common::golden_local_view());
    assert!(
        d <= 1e-6,
        "wasm local view differs from the native golden numbers by {d}"
    );
}

#[wasm_bindgen_test]
fn builtin_default_map_is_driven_to_the_goal() {
    let mut n = WasmNavigator::from_builtin("default").unwrap();
    for _ in 0..2000 {
        n.step().unwrap();
        if state(&n)["status"] == "arrived" {
            break;
        }
    }
    let s = state(&n);
    assert_eq!(s["status"], "arrived", "{s}");
    assert_eq!(s["agent"], s["goal"]);
}

#[wasm_bindgen_test]
fn every_builtin_loads() {
    for name in WasmNavigator::builtin_names() {
        let n = WasmNavigator::from_builtin(&name).unwrap();
        assert!(n.width() > 0);
    }
    let e = WasmNavigator::from_builtin("nowhere").err().unwrap();
    assert!(message(e).contains("unknown built-in map"));
}

#[wasm_bindgen_test]
fn movingai_text_loads_and_bad_text_names_the_line() {
    let n = WasmNavigator::from_movingai(SMALL_MAP).unwrap();
    assert_eq!((n.width(), n.height()), (6, 4));
    let bad = "type octile\nheight 4\nwidth 6\nmap\n......\n.@x@..\n";
    let m = message(WasmNavigator::from_movingai(bad).err().unwrap());
    assert!(m.contains("line 6") && m.contains("unknown terrain"), "{m}");
    let m = message(WasmNavigator::from_movingai("").err().unwrap());
    assert!(m.contains("line 1"), "{m}");
    // A map with no two connected free cells.
    let m = message(
        WasmNavigator::from_movingai("type octile\nheight 1\nwidth 2\nmap\n@@\n")
            .err()
            .unwrap(),
    );
    assert!(m.contains("no two connected free cells"), "{m}");
}

#[wasm_bindgen_test]
fn rgba_bytes_load_and_bad_sizes_are_errors() {
    let mut px = vec![255u8; 8 * 8 * 4];
    for y in 2..6 {
        let i = (y * 8 + 4) * 4;
        px[i..i + 3].copy_from_slice(&[0, 0, 0]);
    }
    let n = WasmNavigator::from_rgba(8.0, 8.0, &px).unwrap();
    assert_eq!(n.cells().iter().filter(|&&c| c == 1).count(), 4);
    for (w, h, len) in [
        (8.0, 8.0, 10),
        (0.0, 8.0, 0),
        (f64::NAN, 8.0, 256),
        (1e9, 1.0, 4),
    ] {
        assert!(WasmNavigator::from_rgba(w, h, &px[..len.min(px.len())]).is_err());
    }
    let huge = WasmNavigator::from_rgba(5000.0, 5000.0, &[]).err().unwrap();
    assert!(message(huge).contains("width"));
}

#[wasm_bindgen_test]
fn generate_validates_its_arguments() {
    let n = WasmNavigator::generate_map("maze", 40.0, 30.0, 7.0).unwrap();
    assert_eq!((n.width(), n.height()), (40, 30));
    assert!(WasmNavigator::generate_map("swamp", 40.0, 30.0, 7.0).is_err());
    assert!(WasmNavigator::generate_map("vin", 40.5, 30.0, 7.0).is_err());
    assert!(WasmNavigator::generate_map("vin", 40.0, -1.0, 7.0).is_err());
    assert!(WasmNavigator::generate_map("vin", 40.0, 30.0, f64::INFINITY).is_err());
    assert!(WasmNavigator::generate_map("vin", 0.0, 30.0, 1.0).is_err());
}

#[wasm_bindgen_test]
fn edits_validate_cells() {
    let mut n = WasmNavigator::from_movingai(SMALL_MAP).unwrap();
    assert!(n.set_cell(5.0, 0.0, true).is_ok());
    for (x, y) in [
        (6.0, 0.0),
        (-1.0, 0.0),
        (f64::NAN, 1.0),
        (0.5, 1.0),
        (1.0, 1e12),
    ] {
        assert!(n.set_cell(x, y, true).is_err(), "({x}, {y})");
        assert!(n.paint(x, y, 1.0, true).is_err(), "({x}, {y})");
        assert!(n.set_goal(x, y).is_err(), "({x}, {y})");
        assert!(n.set_robot(x, y).is_err(), "({x}, {y})");
    }
    assert!(n.paint(2.0, 2.0, 100.0, true).is_err(), "radius too large");
    assert!(n.paint(2.0, 2.0, f64::NAN, true).is_err());
    let m = message(n.set_goal(2.0, 1.0).err().unwrap());
    assert!(m.contains("obstacle"), "{m}");
    assert!(n.set_robot(1.0, 1.0).is_err(), "robot onto an obstacle");
}

#[wasm_bindgen_test]
fn an_episode_is_resumed_from_its_path_and_what_was_seen() {
    let mut a = WasmNavigator::from_movingai(SMALL_MAP).unwrap();
    a.set_unknown_terrain(true);
    for _ in 0..3 {
        a.step().unwrap();
    }
    let mut b = WasmNavigator::from_movingai(SMALL_MAP).unwrap();
    b.set_unknown_terrain(true);
    b.resume(&a.path(), Some(a.known())).unwrap();
    assert_eq!(b.path(), a.path());
    assert_eq!(b.known(), a.known());
    assert_eq!(state(&b)["steps"], 3);
    assert_eq!(state(&b)["agent"], state(&a)["agent"]);
    // Bad memories are errors, and the navigator keeps its episode.
    for (path, known, why) in [
        (vec![0, 0, 1], None, "it needs x, y pairs"),
        (
            vec![0, 0, 2, 0],
            None,
            "is neither one move from the cell before it nor that cell",
        ),
        (vec![9, 0], None, "outside the 6x4 map"),
        (vec![0, 0], Some(vec![0; 5]), "has 5 cells, the map 24"),
    ] {
        let m = message(b.resume(&path, known).err().unwrap());
        assert!(m.contains(why), "{m}");
    }
    assert_eq!(b.path(), a.path());
}

#[wasm_bindgen_test]
fn a_scen_file_is_parsed_and_its_task_set_or_refused_whole() {
    let text = "version 1\n0\tmaps/x.map\t6\t4\t0\t0\t5\t3\t5.82842712\n\
                1\tmaps/x.map\t6\t4\t0\t3\t5\t0\t6.2\n";
    let list = json(&WasmNavigator::parse_scenarios(text).unwrap());
    assert_eq!(list.as_array().unwrap().len(), 2);
    assert_eq!(list[1]["bucket"], 1);
    assert_eq!(list[1]["map"], "maps/x.map");
    assert_eq!(
        (&list[1]["width"], &list[1]["height"]),
        (&6.into(), &4.into())
    );
    assert_eq!(list[1]["start"], serde_json::json!({ "x": 0, "y": 3 }));
    assert_eq!(list[1]["goal"], serde_json::json!({ "x": 5, "y": 0 }));
    assert_eq!(list[1]["optimal"], 6.2);
    let bad = "version 1\n0\tm\t6\t4\t0\t0\t5\t3\t5.8\n0\tm\t6\t4\t0\n";
    let m = message(WasmNavigator::parse_scenarios(bad).err().unwrap());
    assert_eq!(m, "line 3: expected 9 tab-separated fields, got 5");

    let mut n = WasmNavigator::from_movingai(SMALL_MAP).unwrap();
    n.step().unwrap();
    n.set_task(0.0, 3.0, 5.0, 0.0).unwrap();
    let s = state(&n);
    assert_eq!(
        (&s["agent"], &s["goal"]),
        (&list[1]["start"], &list[1]["goal"])
    );
    assert_eq!(s["steps"], 0);
    // (1, 1) is a wall: refused, and the task stays.
    for (args, why) in [
        (
            [1.0, 1.0, 5.0, 0.0],
            "the start: cell (1, 1) is an obstacle",
        ),
        ([0.0, 0.0, 1.0, 1.0], "the goal: cell (1, 1) is an obstacle"),
        (
            [0.0, 0.0, 6.0, 0.0],
            "the goal: cell (6, 0) is outside the 6x4 map",
        ),
        ([-1.0, 0.0, 5.0, 0.0], "start x must be a whole number"),
    ] {
        let m = message(
            n.set_task(args[0], args[1], args[2], args[3])
                .err()
                .unwrap(),
        );
        assert!(m.starts_with(why), "{m}");
        assert_eq!(state(&n)["agent"], list[1]["start"]);
        assert_eq!(state(&n)["goal"], list[1]["goal"]);
    }
}

#[wasm_bindgen_test]
fn policy_and_corner_rule_names_are_checked() {
    let mut n = WasmNavigator::from_movingai(SMALL_MAP).unwrap();
    assert!(n.set_policy("greedy").is_ok());
    assert!(n.set_policy("expert").is_ok());
    assert!(n.set_policy("telepathy").is_err());
    assert!(n.set_corner_rule("cut").is_ok());
    assert!(n.set_corner_rule("sideways").is_err());
    assert_eq!(state(&n)["cornerRule"], "cut");
    assert_eq!(state(&n)["policy"], "expert");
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
fn a_wall_painted_mid_run_is_driven_around() {
    let open = format!(
        "type octile\nheight 20\nwidth 20\nmap\n{}",
        "....................\n".repeat(20)
    );
    let mut n = WasmNavigator::from_movingai(&open).unwrap();
    // The edit mechanics, with the expert (the CNN's quality is tested on its own).
    n.set_policy("expert").unwrap();
    n.set_robot(2.0, 10.0).unwrap();
    n.set_goal(17.0, 10.0).unwrap();
    for _ in 0..3 {
        n.step().unwrap();
    }
    for y in 0..18 {
        n.set_cell(10.0, y as f64, true).unwrap();
    }
    for _ in 0..200 {
        n.step().unwrap();
    }
    assert_eq!(state(&n)["status"], "arrived");
    let path = n.path();
    assert!(path.chunks(2).any(|p| p[1] >= 18), "went round the wall");
}

#[wasm_bindgen_test]
fn walled_off_goal_reports_no_path() {
    let text = "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n";
    let mut n = WasmNavigator::from_movingai(text).unwrap();
    // far_pair picks a connected pair; move the goal behind the wall.
    n.set_goal(4.0, 1.0).unwrap();
    n.set_robot(0.0, 1.0).unwrap();
    n.step().unwrap();
    let s = state(&n);
    assert_eq!(s["status"], "no_path", "{s}");
    assert!(s["message"].as_str().unwrap().contains("no path"));
}

#[wasm_bindgen_test]
fn the_step_budget_is_the_comparisons_from_the_episodes_start() {
    let mut n = WasmNavigator::from_builtin("vin28").unwrap();
    let runs = json(&n.compare(vec!["expert".into()], 2.0).unwrap());
    let budget = n.budget_steps(2.0).unwrap().unwrap();
    assert_eq!(budget, runs[0]["budgetSteps"].as_f64().unwrap());
    assert_eq!(
        budget,
        2.0 * runs[0]["steps"].as_f64().unwrap(),
        "the expert's moves, twice"
    );
    n.step().unwrap();
    assert_eq!(
        n.budget_steps(2.0).unwrap(),
        Some(budget),
        "counted from the start"
    );
    assert_eq!(n.budget_steps(4.0).unwrap(), Some(2.0 * budget));
    assert!(message(n.budget_steps(0.0).unwrap_err()).contains("budget"));
    let text = "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n";
    let mut walled = WasmNavigator::from_movingai(text).unwrap();
    walled.set_task(0.0, 1.0, 4.0, 1.0).unwrap();
    assert_eq!(walled.budget_steps(2.0).unwrap(), None);
}

#[wasm_bindgen_test]
fn compare_runs_the_web_policies_on_this_task_and_checks_its_arguments() {
    let mut n = WasmNavigator::from_builtin("vin16").unwrap();
    n.step().unwrap();
    let before = state(&n);
    let runs = json(&n.compare(vec![], 2.0).unwrap());
    let runs = runs.as_array().unwrap();
    let names: Vec<&str> = runs.iter().map(|r| r["policy"].as_str().unwrap()).collect();
    assert_eq!(names, ["cnn", "vin", "expert", "greedy"]);
    for r in runs {
        let steps = r["steps"].as_u64().unwrap();
        assert!(
            steps >= 1 && steps <= r["budgetSteps"].as_u64().unwrap(),
            "{r}"
        );
        assert_eq!(r["pathRatio"].is_null(), r["reached"] == false, "{r}");
        let median = r["medianMsPerDecision"].as_f64().unwrap();
        assert!(
            median >= 0.0 && r["totalMs"].as_f64().unwrap() >= median,
            "{r}"
        );
    }
    let expert = &runs[2];
    assert_eq!(expert["reached"], true);
    assert!((expert["pathRatio"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    // The network's decisions are timed by performance.now(): a broken clock reads 0.
    assert!(
        runs[0]["medianMsPerDecision"].as_f64().unwrap() > 0.0,
        "{}",
        runs[0]
    );
    // This navigator stayed where it was.
    assert_eq!(state(&n), before);

    // In unknown terrain each robot explores with its laser; the optimal length is the true
    // map's (the known map starts empty, where it would be the straight line).
    let mut dark = WasmNavigator::from_builtin("vin16").unwrap();
    dark.set_unknown_terrain(true);
    let dark_runs = json(&dark.compare(vec!["expert".into()], 4.0).unwrap());
    let fresh_optimal = WasmNavigator::from_builtin("vin16")
        .unwrap()
        .optimal_length()
        .unwrap();
    assert_eq!(dark_runs[0]["optimal"].as_f64().unwrap(), fresh_optimal);
    assert!(dark_runs[0]["pathLength"].as_f64().unwrap() >= fresh_optimal - 1e-9);
    // A run that falls short has a null ratio (not a missing one), as the types declare.
    let short = n.compare(vec!["expert".into()], 0.5).unwrap();
    let run = js_sys::Reflect::get(&short, &JsValue::from(0)).unwrap();
    let ratio = js_sys::Reflect::get(&run, &JsValue::from_str("pathRatio")).unwrap();
    assert!(ratio.is_null(), "{ratio:?}");
    let bad = |p: &[&str], budget: f64| {
        let names = p.iter().map(|s| s.to_string()).collect();
        message(n.compare(names, budget).unwrap_err())
    };
    assert!(bad(&["astar"], 2.0).contains("astar"));
    assert!(bad(&["reactive"], 2.0).contains("goselo eval"));
    assert!(bad(&["expert"], f64::NAN).contains("budget"));
    assert!(bad(&["expert"], 0.0).contains("budget"));

    let text = "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n";
    let mut walled = WasmNavigator::from_movingai(text).unwrap();
    walled.set_goal(4.0, 1.0).unwrap();
    walled.set_robot(0.0, 1.0).unwrap();
    assert_eq!(walled.optimal_length(), None);
    let e = message(walled.compare(vec!["expert".into()], 2.0).unwrap_err());
    assert!(e.contains("cannot be reached"), "{e}");
}

#[wasm_bindgen_test]
fn state_exposes_path_visits_encoding_and_expert_path() {
    let mut n = WasmNavigator::from_builtin("vin16").unwrap();
    n.step().unwrap();
    n.step().unwrap();
    assert_eq!(n.path().len(), 6);
    assert_eq!(n.visits().iter().sum::<u32>(), 2);
    let s = n.encoding_size();
    assert_eq!(n.encoding().len(), 6 * s * s);
    let p = n.expert_path();
    assert!(p.len() >= 4 && p.len() % 2 == 0);
    // The optimal length is the episode's, from its start, not from where the robot is now.
    let (start, goal) = (n.path()[..2].to_vec(), state(&n)["goal"].clone());
    let mut fresh = WasmNavigator::from_builtin("vin16").unwrap();
    assert_eq!(fresh.path()[..2], start[..]);
    let before_steps = fresh.optimal_length().unwrap();
    assert_eq!(n.optimal_length(), Some(before_steps));
    // One move along the optimal path: nearer whatever the robot's own two steps did.
    let e = fresh.expert_path();
    fresh.set_robot(e[2] as f64, e[3] as f64).unwrap();
    assert_eq!(state(&fresh)["goal"], goal);
    assert!(
        fresh.optimal_length().unwrap() < before_steps,
        "one optimal move nearer"
    );
    let st = state(&n);
    assert_eq!(st["scores"].as_array().unwrap().len(), 8);
    assert!(n.to_movingai().starts_with("type octile"));
}

#[wasm_bindgen_test]
fn shipped_weights_load_in_wasm_and_drive_by_default() {
    let net = goselo::model::shipped().expect("weights load in wasm");
    assert!(!net.to_bytes().is_empty());
    let n = WasmNavigator::from_builtin("vin16").unwrap();
    assert_eq!(state(&n)["policy"], "cnn");
}

#[wasm_bindgen_test]
fn cnn_floor_in_wasm() {
    // The same fixed worlds as the native floor test, fewer of them (wasm is slower).
    let wins = wins_on_fixed_worlds(32, || {
        Box::new(goselo::model::CnnPolicy::shipped().unwrap())
    });
    assert!(wins >= 8, "CNN reached the goal in {wins}/10 worlds");
}

#[wasm_bindgen_test]
fn vin_is_a_web_policy_and_the_other_baselines_say_where_they_run() {
    let mut n = WasmNavigator::from_builtin("vin16").unwrap();
    n.set_policy("vin").unwrap();
    n.set_corner_rule("cut").unwrap(); // VIN's rule, as it was trained
    assert_eq!(state(&n)["policy"], "vin");
    n.step().unwrap();
    assert_eq!(state(&n)["steps"], 1);
    // The shipped VIN in wasm on fixed 16² worlds (validation measured 92 % natively).
    let wins = wins_on_fixed_worlds(8, || Box::new(goselo::vin::VinPolicy::shipped().unwrap()));
    assert!(wins >= 6, "VIN reached the goal in {wins}/10 worlds");
    let m = message(n.set_policy("reactive").err().unwrap());
    assert!(m.contains("goselo eval"), "{m}");
    assert_eq!(
        state(&n)["policy"],
        "vin",
        "a refused policy changes nothing"
    );
}

#[wasm_bindgen_test]
fn unknown_terrain_shows_the_known_map_against_the_true_one() {
    let mut n = WasmNavigator::from_builtin("default").unwrap();
    let truth = n.cells();
    assert!(n.known().is_empty(), "known terrain: nothing to show");
    n.set_unknown_terrain(true);
    assert_eq!(state(&n)["unknownTerrain"], true);
    assert_eq!(n.cells(), truth, "cells() is still the true map");
    let known = n.known();
    assert_eq!(known.len(), truth.len());
    assert!(
        known.contains(&0) && known.contains(&2),
        "some unseen, some seen walls"
    );
    for (k, t) in known.iter().zip(&truth) {
        if *k == 2 {
            assert_eq!(*t, 1, "a known wall is a true wall");
        }
    }
    n.set_policy("expert").unwrap();
    for _ in 0..2000 {
        n.step().unwrap();
        if state(&n)["status"] == "arrived" {
            break;
        }
    }
    assert_eq!(state(&n)["status"], "arrived");
    let seen_later = n.known().iter().filter(|&&k| k != 0).count();
    assert!(seen_later > known.iter().filter(|&&k| k != 0).count());
    n.set_unknown_terrain(false);
    assert!(n.known().is_empty());
}

/// Episodes won out of 10 fixed 16² VIN-style worlds (seed 777, corner cutting, budget 2x), a
/// fresh policy from `make` each, encoding side `size`.
fn wins_on_fixed_worlds(size: usize, make: impl Fn() -> Box<dyn goselo::Policy>) -> u32 {
    use goselo::generate::{generate, rng, MapKind};
    use goselo::navigator::{Navigator, Status};
    let mut r = rng(777);
    let (mut wins, mut runs) = (0, 0);
    while runs < 10 {
        let grid = generate(MapKind::Vin, 16, 16, rand::Rng::random(&mut r)).unwrap();
        let Some(task) = goselo::scenarios::random_task(&grid, CornerRule::Cut, 2.0, &mut r) else {
            continue;
        };
        let field = goselo::planner::CostField::new(&grid, task.goal, CornerRule::Cut);
        let Some(path) = field.path(&grid, task.start) else {
            continue;
        };
        runs += 1;
        let mut nav =
            Navigator::new(grid, task.start, task.goal, CornerRule::Cut, make(), size).unwrap();
        if nav.run(2 * (path.len() as u64 - 1)) == Status::Arrived {
            wins += 1;
        }
    }
    wins
}

#[wasm_bindgen_test]
fn generated_maps_equal_the_native_ones() {
    for (name, want) in common::GENERATED_40X30_SEED7 {
        let n = WasmNavigator::generate_map(name, 40.0, 30.0, 7.0).unwrap();
        let got = common::map_fingerprint(n.cells().iter().map(|&c| c == 1));
        assert_eq!(got, want, "{name}");
    }
}

#[wasm_bindgen_test]
fn random_goals_equal_the_native_ones_and_a_walled_in_robot_gets_an_error() {
    let mut n = WasmNavigator::generate_map("rooms", 40.0, 30.0, 7.0).unwrap();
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
    let mut n = WasmNavigator::from_movingai(map).unwrap();
    let goal = state(&n)["goal"].clone();
    n.set_robot(4.0, 2.0).unwrap();
    let m = message(n.random_goal(1.0).err().unwrap());
    assert_eq!(m, "no free cell is connected to the robot's cell (4, 2)");
    assert_eq!(state(&n)["goal"], goal);
}

#[wasm_bindgen_test]
fn the_laser_fan_comes_in_unknown_terrain_only() {
    let mut n = WasmNavigator::from_movingai(SMALL_MAP).unwrap();
    assert!(n.laser_fan().is_empty());
    n.set_unknown_terrain(true);
    let fan = n.laser_fan();
    assert_eq!(fan.len(), 2 * 201);
    assert!(fan
        .chunks(2)
        .all(|p| (0.0..=6.0).contains(&p[0]) && (0.0..=4.0).contains(&p[1])));
}

#[wasm_bindgen_test]
fn other_weights_drive_the_cnn_and_bad_ones_are_refused() {
    use goselo::model::{Cpu, GoseloNetConfig, SHIPPED_WEIGHTS};
    let mut n = WasmNavigator::from_builtin("vin16").unwrap();
    n.step().unwrap();
    for bad in [&b"not weights"[..], &[], &SHIPPED_WEIGHTS[..1000]] {
        let m = message(n.set_weights(bad, None).err().unwrap());
        assert!(m.starts_with("cannot read the weights: "), "{m}");
    }
    assert_eq!(state(&n)["customWeights"], false);
    // Damaged records (the header and the first layer's) are each read or refused: none
    // aborts the module, which goes on answering.
    let mut refused = 0;
    for i in 0..300 {
        let mut m = SHIPPED_WEIGHTS.to_vec();
        m[i] ^= 0xff;
        refused += n.set_weights(&m, None).is_err() as u32;
    }
    assert!(refused > 100, "{refused} of 300 refused");
    n.use_shipped_weights().unwrap();
    assert_eq!(state(&n)["customWeights"], false);

    // A network of another shape: refused without its card, driving with it.
    let narrow = GoseloNetConfig::new().with_hidden(64);
    let bytes = narrow.init::<Cpu>(&Default::default()).to_bytes();
    let m = message(n.set_weights(&bytes, None).err().unwrap());
    assert!(
        m.contains("fc1.weight is [768, 64], in this network [768, 192]"),
        "{m}"
    );
    let card =
        r#"{"network": {"in_channels": 6, "input": 32, "channels": [12, 24, 48], "hidden": 64}}"#;
    let parameters = narrow.parameters().unwrap() as u32;
    assert_eq!(
        n.set_weights(&bytes, Some(card.into())).unwrap(),
        parameters
    );
    let s = state(&n);
    assert_eq!(
        (&s["customWeights"], &s["steps"]),
        (&true.into(), &1.into())
    );
    n.step().unwrap();
    assert_eq!(state(&n)["steps"], 2, "the episode goes on");
    let runs = json(&n.compare(vec!["cnn".into()], 2.0).unwrap());
    assert_eq!(runs[0]["policy"], "cnn");
    // The shipped weights given back as a file drive as the shipped ones do.
    n.set_weights(SHIPPED_WEIGHTS, None).unwrap();
    n.use_shipped_weights().unwrap();
    assert_eq!(state(&n)["customWeights"], false);
}

//! Episodes driven through the binding: to the goal, around walls painted mid-run, walled-off
//! goals, the step budget, resume, the state the page reads, unknown terrain.

use super::*;

#[wasm_bindgen_test]
fn builtin_default_map_is_driven_to_the_goal() {
    let mut n = WasmNavigator::from_builtin(js("default")).unwrap();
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
fn an_episode_is_resumed_from_its_path_and_what_was_seen() {
    let mut a = WasmNavigator::from_movingai(js(SMALL_MAP)).unwrap();
    a.set_unknown_terrain(true);
    for _ in 0..3 {
        a.step().unwrap();
    }
    let mut b = WasmNavigator::from_movingai(js(SMALL_MAP)).unwrap();
    b.set_unknown_terrain(true);
    b.resume(u32s(&a.path()), bytes(&a.known())).unwrap();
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
        let known = known.map_or(JsValue::NULL, |k: Vec<u8>| bytes(&k));
        let m = message(b.resume(u32s(&path), known).err().unwrap());
        assert!(m.contains(why), "{m}");
    }
    assert_eq!(b.path(), a.path());
    // A path or memory that is no array of whole numbers is named, not a bare `TypeError`
    // or a number wrapped into range: plain arrays are read, and each value is checked.
    let plain: js_sys::Array = a.path().iter().map(|&c| JsValue::from(c)).collect();
    b.resume(plain.into(), JsValue::UNDEFINED).unwrap();
    assert_eq!(b.path(), a.path());
    let bad_memory: js_sys::Array = (0..24)
        .map(|i| JsValue::from(if i == 23 { 300 } else { 1 }))
        .collect();
    for (path, known, why) in [
        (
            JsValue::NULL,
            JsValue::NULL,
            "path must be a Uint32Array or an array of numbers, got null",
        ),
        (
            JsValue::UNDEFINED,
            JsValue::NULL,
            "path must be a Uint32Array or an array of numbers, got undefined",
        ),
        (
            js("0,0"),
            JsValue::NULL,
            "path must be a Uint32Array or an array of numbers, got string",
        ),
        (
            js_sys::Array::of2(&0.into(), &(-1).into()).into(),
            JsValue::NULL,
            "path[1] must be a whole number between 0 and 2047, got -1",
        ),
        (
            js_sys::Array::of2(&0.into(), &js("a")).into(),
            JsValue::NULL,
            "path[1] must be a number, got string",
        ),
        (
            u32s(&[0, 5000]),
            JsValue::NULL,
            "path[1] must be a whole number between 0 and 2047, got 5000",
        ),
        (
            u32s(&a.path()),
            JsValue::from(5),
            "known must be a Uint8Array or an array of numbers, got number",
        ),
        (
            u32s(&a.path()),
            bad_memory.into(),
            "known[23] must be a whole number between 0 and 255, got 300",
        ),
    ] {
        let m = message(b.resume(path, known).err().unwrap());
        assert_eq!(m, why);
    }
    assert_eq!(b.path(), a.path());
}

#[wasm_bindgen_test]
fn a_wall_painted_mid_run_is_driven_around() {
    let open = format!(
        "type octile\nheight 20\nwidth 20\nmap\n{}",
        "....................\n".repeat(20)
    );
    let mut n = WasmNavigator::from_movingai(js(&open)).unwrap();
    // The edit mechanics, with the expert (the CNN's quality is tested on its own).
    n.set_policy(js("expert")).unwrap();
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
    let mut n = WasmNavigator::from_movingai(js(text)).unwrap();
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
    let mut n = WasmNavigator::from_builtin(js("vin28")).unwrap();
    let runs = json(&n.compare(js_list(&["expert"]), 2.0).unwrap());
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
    let mut walled = WasmNavigator::from_movingai(js(text)).unwrap();
    walled.set_task(0.0, 1.0, 4.0, 1.0).unwrap();
    assert_eq!(walled.budget_steps(2.0).unwrap(), None);
}

/// The optimal length, the budget and the expert's path come from one goal field, kept while
/// the true map, the goal and the rule stay the same: after each change they are what a fresh
/// navigator on that map and task gives.
#[wasm_bindgen_test]
fn the_optimal_length_budget_and_expert_path_follow_each_change_of_map_goal_rule_and_terrain() {
    type Figures = (Option<f64>, Option<f64>, Vec<u32>);
    let figures = |n: &WasmNavigator| -> Figures {
        (
            n.optimal_length(),
            n.budget_steps(2.0).unwrap(),
            n.expert_path(),
        )
    };
    let fresh = |n: &WasmNavigator, rule: &str| -> Figures {
        let s = state(n);
        let at = |k: &str, c: &str| s[k][c].as_f64().unwrap();
        let mut f = WasmNavigator::from_movingai(js(&n.to_movingai())).unwrap();
        f.set_corner_rule(js(rule)).unwrap();
        f.set_task(
            at("agent", "x"),
            at("agent", "y"),
            at("goal", "x"),
            at("goal", "y"),
        )
        .unwrap();
        figures(&f)
    };
    let mut n = WasmNavigator::from_movingai(js(&format!(
        "type octile\nheight 20\nwidth 20\nmap\n{}",
        "....................\n".repeat(20)
    )))
    .unwrap();
    n.set_task(2.0, 10.0, 17.0, 10.0).unwrap();
    let mut seen = vec![figures(&n)];
    assert_eq!(seen[0], fresh(&n, "nocut"));
    // `moves`: the change moves the figures (another way, if not another length), so a field
    // kept too long would show.
    let mut check = |n: &WasmNavigator, rule: &str, what: &str, moves: bool| {
        let now = figures(n);
        assert_eq!(now, fresh(n, rule), "after {what}");
        let before = seen.last().unwrap();
        assert_eq!(moves, now != *before, "whether {what} moved the figures");
        seen.push(now);
    };
    n.paint(9.0, 10.0, 3.0, true).unwrap();
    check(&n, "nocut", "a wall painted across the way", true);
    n.set_goal(17.0, 3.0).unwrap();
    check(&n, "nocut", "another goal", true);
    n.set_corner_rule(js("cut")).unwrap();
    check(&n, "cut", "another corner rule", true);
    // The same true map, seen through the laser: the same figures.
    n.set_unknown_terrain(true);
    check(&n, "cut", "unknown terrain", false);
    n.step().unwrap();
    n.set_task(2.0, 10.0, 17.0, 3.0).unwrap();
    n.paint(14.0, 6.0, 2.0, true).unwrap();
    check(&n, "cut", "a wall painted in unknown terrain", true);
    n.set_unknown_terrain(false);
    n.paint(9.0, 10.0, 3.0, false).unwrap();
    check(&n, "cut", "the first wall erased in known terrain", true);
}

#[wasm_bindgen_test]
fn state_exposes_path_visits_encoding_and_expert_path() {
    let mut n = WasmNavigator::from_builtin(js("vin16")).unwrap();
    n.step().unwrap();
    n.step().unwrap();
    assert_eq!(n.path().len(), 6);
    assert_eq!(n.visits().iter().sum::<u32>(), 2);
    let s = n.encoding_size();
    // The shipped network's input.
    let c = goselo::model::SHIPPED_INPUT.channels();
    assert_eq!(n.encoding().len(), c * s * s);
    let p = n.expert_path();
    assert!(p.len() >= 4 && p.len() % 2 == 0);
    // The optimal length is the episode's, from its start, not from where the robot is now.
    let (start, goal) = (n.path()[..2].to_vec(), state(&n)["goal"].clone());
    let mut fresh = WasmNavigator::from_builtin(js("vin16")).unwrap();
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
fn the_path_is_fetched_in_parts_within_an_episode() {
    let mut n = WasmNavigator::from_builtin(js("vin16")).unwrap();
    let episode = state(&n)["episode"].clone();
    let mut held = n.path_from(0);
    assert_eq!(held, n.path());
    for _ in 0..5 {
        n.step().unwrap();
        held.extend(n.path_from(held.len() / 2));
        assert_eq!(held, n.path());
    }
    assert_eq!(state(&n)["episode"], episode, "steps keep the episode");
    assert!(n.path_from(100).is_empty(), "past the end");
    // A new episode replaces the path and says so.
    n.new_episode();
    assert_ne!(state(&n)["episode"], episode);
    assert_eq!(n.path().len(), 2);
}

#[wasm_bindgen_test]
fn unknown_terrain_shows_the_known_map_against_the_true_one() {
    let mut n = WasmNavigator::from_builtin(js("default")).unwrap();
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
    n.set_policy(js("expert")).unwrap();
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

#[wasm_bindgen_test]
fn the_laser_fan_comes_in_unknown_terrain_only() {
    let mut n = WasmNavigator::from_movingai(js(SMALL_MAP)).unwrap();
    assert!(n.laser_fan().is_empty());
    n.set_unknown_terrain(true);
    let fan = n.laser_fan();
    assert_eq!(fan.len(), 2 * 201);
    assert!(fan
        .chunks(2)
        .all(|p| (0.0..=6.0).contains(&p[0]) && (0.0..=4.0).contains(&p[1])));
}

#[wasm_bindgen_test]
fn route_guided_driving_is_the_default_and_the_pure_mode_one_call_away() {
    let mut n = WasmNavigator::from_builtin(js("maze64")).unwrap();
    let s = state(&n);
    assert_eq!(s["route"], 16, "{s}");
    let target = json(&n.update_route().unwrap());
    let s = state(&n);
    let waypoints = s["waypoints"].as_array().unwrap().clone();
    assert!(waypoints.len() >= 2, "{s}");
    assert_eq!(waypoints[0], target);
    assert_eq!(s["target"], target);
    assert_eq!(*waypoints.last().unwrap(), s["goal"]);
    // A wall on the next waypoint cuts the route: another one at once.
    let (x, y) = (target["x"].as_f64().unwrap(), target["y"].as_f64().unwrap());
    assert!(n.set_cell(x, y, true).unwrap());
    let again = json(&n.update_route().unwrap());
    assert_ne!(again, target);
    assert_eq!(state(&n)["waypoints"][0], again);
    // A spacing out of range is refused and changes nothing.
    for bad in [0.0, 2.5, f64::NAN, 5000.0] {
        let m = message(n.set_route(true, Some(bad)).err().unwrap());
        assert!(
            m.starts_with("the waypoint spacing must be a whole number of cells from 1 to 4096"),
            "{m}"
        );
        assert_eq!(state(&n)["route"], 16);
    }
    n.set_route(true, Some(4.0)).unwrap();
    assert_eq!(state(&n)["route"], 4);
    // The paper's pure mode: the policy drives for the goal itself.
    n.set_route(false, None).unwrap();
    n.step().unwrap();
    let s = state(&n);
    assert_eq!(s["route"], serde_json::Value::Null);
    assert_eq!(s["waypoints"], serde_json::json!([]));
    assert_eq!(s["target"], s["goal"]);
    n.set_route(true, None).unwrap();
    assert_eq!(state(&n)["route"], 16);
}

/// The step report carries the moves refused where the robot decided, as the native grid
/// gives them: the built-in default map's start, under the page's default rule (no cutting).
#[wasm_bindgen_test]
fn a_step_reports_the_moves_blocked_where_the_robot_decided() {
    let (grid, start, _) = goselo::builtin::builtin("default").unwrap();
    let want: Vec<bool> = Dir::ALL
        .iter()
        .map(|&d| grid.step(start, d, CornerRule::NoCut).is_none())
        .collect();
    let mut n = WasmNavigator::from_builtin(js("default")).unwrap();
    assert_eq!(state(&n)["cornerRule"], "nocut");
    let r = json(&n.step().unwrap());
    let got: Vec<bool> = r["blocked"]
        .as_array()
        .unwrap()
        .iter()
        .map(|b| b.as_bool().unwrap())
        .collect();
    assert_eq!(got, want);
}

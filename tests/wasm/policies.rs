//! Policies and weights in wasm: names, the shipped CNN and its floor, VIN, other weights,
//! and `compare`.

use super::*;

#[wasm_bindgen_test]
fn policy_and_corner_rule_names_are_checked() {
    let mut n = WasmNavigator::from_movingai(js(SMALL_MAP)).unwrap();
    assert!(n.set_policy(js("greedy")).is_ok());
    assert!(n.set_policy(js("expert")).is_ok());
    assert!(n.set_policy(js("telepathy")).is_err());
    assert!(n.set_corner_rule(js("cut")).is_ok());
    assert!(n.set_corner_rule(js("sideways")).is_err());
    assert_eq!(state(&n)["cornerRule"], "cut");
    assert_eq!(state(&n)["policy"], "expert");
}

#[wasm_bindgen_test]
fn compare_runs_the_web_policies_on_this_task_and_checks_its_arguments() {
    let mut n = WasmNavigator::from_builtin(js("vin16")).unwrap();
    n.step().unwrap();
    let before = state(&n);
    let runs = json(&n.compare(js_list(&[]), 2.0).unwrap());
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
    let mut dark = WasmNavigator::from_builtin(js("vin16")).unwrap();
    dark.set_unknown_terrain(true);
    let dark_runs = json(&dark.compare(js_list(&["expert"]), 4.0).unwrap());
    let fresh_optimal = WasmNavigator::from_builtin(js("vin16"))
        .unwrap()
        .optimal_length()
        .unwrap();
    assert_eq!(dark_runs[0]["optimal"].as_f64().unwrap(), fresh_optimal);
    assert!(dark_runs[0]["pathLength"].as_f64().unwrap() >= fresh_optimal - 1e-9);
    // A run that falls short has a null ratio (not a missing one), as the types declare.
    let short = n.compare(js_list(&["expert"]), 0.5).unwrap();
    let run = js_sys::Reflect::get(&short, &JsValue::from(0)).unwrap();
    let ratio = js_sys::Reflect::get(&run, &JsValue::from_str("pathRatio")).unwrap();
    assert!(ratio.is_null(), "{ratio:?}");
    let bad = |p: &[&str], budget: f64| message(n.compare(js_list(p), budget).unwrap_err());
    // The web build's policies, not `goselo eval`'s (before: "expected cnn, vin, reactive,
    // novisits, expert or greedy", two of which are then refused here).
    assert_eq!(
        bad(&["astar"], 2.0),
        "unknown policy 'astar' (expected cnn, vin, expert or greedy)"
    );
    assert!(bad(&["reactive"], 2.0).contains("goselo eval"));
    assert!(bad(&["expert"], f64::NAN).contains("budget"));
    assert!(bad(&["expert"], 0.0).contains("budget"));

    let text = "type octile\nheight 3\nwidth 5\nmap\n..@..\n..@..\n..@..\n";
    let mut walled = WasmNavigator::from_movingai(js(text)).unwrap();
    walled.set_goal(4.0, 1.0).unwrap();
    walled.set_robot(0.0, 1.0).unwrap();
    assert_eq!(walled.optimal_length(), None);
    let e = message(walled.compare(js_list(&["expert"]), 2.0).unwrap_err());
    assert!(e.contains("cannot be reached"), "{e}");
}

#[wasm_bindgen_test]
fn shipped_weights_load_in_wasm_and_drive_by_default() {
    let net = goselo::model::shipped().expect("weights load in wasm");
    assert!(!net.to_bytes().is_empty());
    let n = WasmNavigator::from_builtin(js("vin16")).unwrap();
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
    let mut n = WasmNavigator::from_builtin(js("vin16")).unwrap();
    n.set_policy(js("vin")).unwrap();
    n.set_corner_rule(js("cut")).unwrap(); // VIN's rule, as it was trained
    assert_eq!(state(&n)["policy"], "vin");
    n.step().unwrap();
    assert_eq!(state(&n)["steps"], 1);
    // The shipped VIN in wasm on fixed 16² worlds (validation measured 92 % natively).
    let wins = wins_on_fixed_worlds(8, || Box::new(goselo::vin::VinPolicy::shipped().unwrap()));
    assert!(wins >= 6, "VIN reached the goal in {wins}/10 worlds");
    let m = message(n.set_policy(js("astar")).err().unwrap());
    assert_eq!(
        m,
        "unknown policy 'astar' (expected cnn, vin, expert or greedy)"
    );
    let m = message(n.set_policy(js("reactive")).err().unwrap());
    assert!(m.contains("goselo eval"), "{m}");
    assert_eq!(
        state(&n)["policy"],
        "vin",
        "a refused policy changes nothing"
    );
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
fn other_weights_drive_the_cnn_and_bad_ones_are_refused() {
    use goselo::model::{shipped_weights, Cpu, GoseloNetConfig, SHIPPED_INPUT};
    let mut n = WasmNavigator::from_builtin(js("vin16")).unwrap();
    n.step().unwrap();
    for bad in [&b"not weights"[..], &[], &shipped_weights()[..1000]] {
        let m = message(n.set_weights(bytes(bad), JsValue::NULL).err().unwrap());
        assert!(m.starts_with("cannot read the weights: "), "{m}");
    }
    assert_eq!(state(&n)["customWeights"], false);
    // Damaged records (the header and the first layer's) are each read or refused: none
    // aborts the module, which goes on answering.
    let mut refused = 0;
    for i in 0..300 {
        let mut m = shipped_weights().to_vec();
        m[i] ^= 0xff;
        refused += n.set_weights(bytes(&m), JsValue::NULL).is_err() as u32;
    }
    assert!(refused > 100, "{refused} of 300 refused");
    n.use_shipped_weights().unwrap();
    assert_eq!(state(&n)["customWeights"], false);

    // A network of another shape: refused without its card, driving with it.
    let c = SHIPPED_INPUT.channels();
    let narrow = GoseloNetConfig::new().with_in_channels(c).with_hidden(64);
    let record = narrow.init::<Cpu>(&Default::default()).to_bytes();
    let m = message(n.set_weights(bytes(&record), JsValue::NULL).err().unwrap());
    assert!(
        m.contains("fc1.weight is [768, 64], in this network [768, 192]"),
        "{m}"
    );
    let card = format!(
        r#"{{"network": {{"in_channels": {c}, "input": 32, "channels": [12, 24, 48], "hidden": 64}}, "config": {{"input": "{SHIPPED_INPUT}"}}}}"#
    );
    // Weights trained on the GOSELO map alone (six channels) load with their card too.
    let plain = GoseloNetConfig::new().with_hidden(64);
    let plain_record = plain.init::<Cpu>(&Default::default()).to_bytes();
    let plain_card = r#"{"network": {"in_channels": 6, "input": 32, "channels": [12, 24, 48], "hidden": 64}, "config": {"input": "goselo"}}"#;
    assert!(n.set_weights(bytes(&plain_record), js(plain_card)).is_ok());
    let side = n.encoding_size();
    assert_eq!(
        n.encoding().len(),
        6 * side * side,
        "the plain network sees six channels"
    );
    let parameters = narrow.parameters().unwrap() as u32;
    assert_eq!(
        n.set_weights(bytes(&record), js(&card)).unwrap(),
        parameters
    );
    let s = state(&n);
    assert_eq!(
        (&s["customWeights"], &s["steps"]),
        (&true.into(), &1.into())
    );
    n.step().unwrap();
    assert_eq!(state(&n)["steps"], 2, "the episode goes on");
    let runs = json(&n.compare(js_list(&["cnn"]), 2.0).unwrap());
    assert_eq!(runs[0]["policy"], "cnn");
    // The shipped weights given back as a file drive as the shipped ones do.
    n.set_weights(bytes(shipped_weights()), JsValue::NULL)
        .unwrap();
    n.use_shipped_weights().unwrap();
    assert_eq!(state(&n)["customWeights"], false);
}

/// Where a string is due, any other value is an error that names the argument and what came
/// (wasm-bindgen's own `&str` glue wrote out of bounds on a number in a release build).
#[wasm_bindgen_test]
fn a_value_that_is_not_a_string_where_one_is_due_is_named() {
    let num = JsValue::from(3);
    let m = message(WasmNavigator::from_builtin(num.clone()).err().unwrap());
    assert_eq!(m, "name must be a string, got number");
    let m = message(WasmNavigator::from_movingai(JsValue::TRUE).err().unwrap());
    assert_eq!(m, "text must be a string, got boolean");
    let m = message(WasmNavigator::parse_scenarios(JsValue::NULL).err().unwrap());
    assert_eq!(m, "text must be a string, got object");
    let m = message(
        WasmNavigator::generate_map(num.clone(), 40.0, 30.0, 7.0)
            .err()
            .unwrap(),
    );
    assert_eq!(m, "kind must be a string, got number");
    let mut n = WasmNavigator::from_builtin(js("vin16")).unwrap();
    let before = state(&n);
    let m = message(n.set_policy(js_sys::Object::new().into()).unwrap_err());
    assert_eq!(m, "name must be a string, got object");
    let m = message(n.set_corner_rule(JsValue::UNDEFINED).unwrap_err());
    assert_eq!(m, "name must be a string, got undefined");
    let m = message(
        n.set_weights(bytes(goselo::model::shipped_weights()), num.clone())
            .unwrap_err(),
    );
    assert_eq!(m, "card must be a string, got number");
    let m = message(
        n.set_weights(JsValue::UNDEFINED, JsValue::NULL)
            .unwrap_err(),
    );
    assert_eq!(
        m,
        "bytes must be a Uint8Array or an array of numbers, got undefined"
    );
    let m = message(n.compare(js("cnn"), 2.0).unwrap_err());
    assert_eq!(m, "policies must be an array of strings, got string");
    let mixed: js_sys::Array = [js("expert"), num].into_iter().collect();
    let m = message(n.compare(mixed.into(), 2.0).unwrap_err());
    assert_eq!(m, "policies[1] must be a string, got number");
    assert_eq!(state(&n), before, "nothing changed");
    // An absent card is the shipped shape, as before.
    assert!(n
        .set_weights(bytes(goselo::model::shipped_weights()), JsValue::UNDEFINED)
        .is_ok());
}

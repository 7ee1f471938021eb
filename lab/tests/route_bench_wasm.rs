//! Not a test: the route planners' benchmark in wasm (`scripts/bench-routes-wasm.sh` runs
//! this ignored test and prints its figures; `goselo bench --routes` prints the native ones).
#![cfg(target_arch = "wasm32")]

use wasm_bindgen::JsValue;
use wasm_bindgen_test::*;

/// `performance.now()`, in milliseconds.
fn clock() -> impl FnMut() -> f64 {
    let global = js_sys::global();
    let performance = js_sys::Reflect::get(&global, &JsValue::from_str("performance")).unwrap();
    let now: js_sys::Function = js_sys::Reflect::get(&performance, &JsValue::from_str("now"))
        .unwrap()
        .into();
    move || now.call0(&performance).unwrap().as_f64().unwrap()
}

#[wasm_bindgen_test]
#[ignore]
fn route_planners() {
    let sides = [64, 128, 256, 512, 1024];
    for side in sides {
        let reps = if side >= 512 { 3 } else { 5 };
        for r in goselo_lab::route_bench::run(&[side], reps, &mut clock()) {
            console_log!("{}", serde_json::to_string(&r).unwrap());
        }
    }
}

//! Not a test: the route planners' benchmark in wasm (`scripts/bench-routes-wasm.sh`, which
//! runs this ignored test with the `route-bench` feature and prints its figures).

use super::*;

/// `performance.now()`, in milliseconds.
fn clock() -> impl FnMut() -> f64 {
    let performance = js_sys::Reflect::get(&js_sys::global(), &js("performance")).unwrap();
    let now: js_sys::Function = js_sys::Reflect::get(&performance, &js("now"))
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
        for r in goselo::route_bench::run(&[side], reps, &mut clock()) {
            console_log!("{}", serde_json::to_string(&r).unwrap());
        }
    }
}

//! The GOSELO lab: what trains and measures the runtime crate (`goselo`): samples and map mixes
//! (`dataset`), the CNN's and VIN's training (`train`, `vintrain`, `average`), figures
//! over many episodes (`summary`), `goselo eval`'s scenario sets (`evalcli`), the results
//! table and its plots (`results`, `plots`), the horizon curve (`horizon`) and the benchmarks (`bench`,
//! `route_bench`). The `goselo` command (`src/bin/goselo`) runs them.
//!
//! Only `route_bench` builds for wasm (the route planners' benchmark in wasm,
//! `scripts/bench-routes-wasm.sh`); the rest is native.

#[cfg(not(target_arch = "wasm32"))]
pub mod average;
#[cfg(not(target_arch = "wasm32"))]
pub mod bench;
#[cfg(not(target_arch = "wasm32"))]
pub mod dataset;
#[cfg(not(target_arch = "wasm32"))]
pub mod evalcli;
#[cfg(not(target_arch = "wasm32"))]
pub mod horizon;
#[cfg(not(target_arch = "wasm32"))]
pub mod plots;
#[cfg(not(target_arch = "wasm32"))]
pub mod results;
pub mod route_bench;
#[cfg(not(target_arch = "wasm32"))]
pub mod summary;
#[cfg(not(target_arch = "wasm32"))]
pub mod train;
#[cfg(not(target_arch = "wasm32"))]
pub mod vintrain;

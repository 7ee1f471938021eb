//! GOSELO: goal-directed obstacle and self-location maps for robot navigation with a reactive
//! network (Kanezaki et al., RA-L 2018), as a Rust library that runs natively and in
//! WebAssembly.
//!
//! Data flow (see ARCHITECTURE.md): [`grid`] / [`formats`] / [`generate`] make a map;
//! [`encoder`] turns map + visits + agent + goal into the 6-channel GOSELO tensor; a
//! [`policy::Policy`] scores the eight moves; the [`navigator::Navigator`] records visits,
//! decides, avoids and moves; `wasm` exposes it to the page.

#[cfg(not(target_arch = "wasm32"))]
pub mod average;
#[cfg(not(target_arch = "wasm32"))]
pub mod bench;
pub mod builtin;
pub mod card;
pub mod dataset;
pub mod encoder;
pub mod eval;
#[cfg(not(target_arch = "wasm32"))]
pub mod evalcli;
pub mod formats;
pub mod generate;
pub mod grid;
#[cfg(not(target_arch = "wasm32"))]
pub mod horizon;
pub mod model;
pub mod names;
pub mod navigator;
pub mod planner;
pub mod policy;
pub mod pyramid;
#[cfg(not(target_arch = "wasm32"))]
pub mod results;
pub mod route;
#[cfg(any(not(target_arch = "wasm32"), feature = "route-bench"))]
pub mod route_bench;
pub mod sat;
pub mod scenarios;
pub mod sensor;
#[cfg(not(target_arch = "wasm32"))]
pub mod train;
pub mod vin;
#[cfg(not(target_arch = "wasm32"))]
pub mod vintrain;
pub mod weights;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use encoder::{Encoder, Encoding, Frame};
pub use grid::{Cell, CornerRule, Dir, Grid};
pub use navigator::{Navigator, Status, StepReport};
pub use policy::{ExpertPolicy, GreedyPolicy, Observation, Policy, PolicyKind};

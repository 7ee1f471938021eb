//! GOSELO: goal-directed obstacle and self-location maps for robot navigation with a reactive
//! network (Kanezaki et al., RA-L 2018), as a Rust library that runs natively and in
//! WebAssembly.
//!
//! Data flow (see ARCHITECTURE.md): [`grid`] / [`formats`] / [`generate`] make a map;
//! [`encoder`] turns map + visits + agent + goal into the 6-channel GOSELO tensor; a
//! [`policy::Policy`] scores the eight moves; the [`navigator::Navigator`] records visits,
//! decides, avoids and moves; `wasm` exposes it to the page.
//!
//! This crate is what the page and the npm package run. What trains and measures (datasets,
//! training, the results table, benchmarks, the `goselo` command) is the `goselo-lab` crate in
//! `lab/`, which depends on this one.

pub mod builtin;
pub mod card;
pub mod encoder;
pub mod eval;
pub mod formats;
pub mod generate;
pub mod grid;
pub mod model;
pub mod names;
pub mod navigator;
pub mod planner;
pub mod policy;
pub mod pyramid;
pub mod route;
pub mod sat;
pub mod scenarios;
pub mod sensor;
pub mod vin;
pub mod weights;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

pub use encoder::{Encoder, Encoding, Frame};
pub use grid::{Cell, CornerRule, Dir, Grid};
pub use navigator::{Navigator, Status, StepReport};
pub use policy::{ExpertPolicy, GreedyPolicy, Observation, Policy, PolicyKind};

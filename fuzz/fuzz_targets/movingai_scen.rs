#![no_main]
//! Fuzz target `movingai_scen`: [`harness::movingai_scen`].

#[path = "../harness.rs"]
#[allow(dead_code)]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::movingai_scen(data));

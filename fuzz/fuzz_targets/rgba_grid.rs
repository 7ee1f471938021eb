#![no_main]
//! Fuzz target `rgba_grid`: [`harness::rgba_grid`].

#[path = "../harness.rs"]
#[allow(dead_code)]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::rgba_grid(data));

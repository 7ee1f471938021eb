#![no_main]
//! Fuzz target `movingai_map`: [`harness::movingai_map`].

#[path = "../harness.rs"]
#[allow(dead_code)]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::movingai_map(data));

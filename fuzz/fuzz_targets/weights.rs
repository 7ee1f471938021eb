#![no_main]
//! Fuzz target `weights`: [`harness::weights`].

#[path = "../harness.rs"]
#[allow(dead_code)]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::weights(data));

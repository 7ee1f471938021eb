#![no_main]
//! Fuzz target `navigator`: [`harness::navigator`].

#[path = "../harness.rs"]
#[allow(dead_code)]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::navigator(data));

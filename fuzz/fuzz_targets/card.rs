#![no_main]
//! Fuzz target `card`: [`harness::card_text`].

#[path = "../harness.rs"]
#[allow(dead_code)]
mod harness;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness::card_text(data));

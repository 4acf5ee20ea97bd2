//! libFuzzer target: the fuzzer's bytes drive random fmi2 call sequences through the same
//! harness as the bounded run of the test command (`tests/fuzz_harness/mod.rs`), which panics
//! at the first call whose status or effect breaks the FMI 2.0 state machine or the FMU's
//! documented behaviour; libFuzzer then saves the input under `fuzz/artifacts/c_api/`.
//!
//! `cargo +nightly fuzz run c_api -- -max_total_time=600` (from the repository root).

#![no_main]

use libfuzzer_sys::fuzz_target;

#[path = "../../tests/fuzz_harness/mod.rs"]
mod fuzz_harness;

fuzz_target!(|data: &[u8]| fuzz_harness::run_bytes(data));

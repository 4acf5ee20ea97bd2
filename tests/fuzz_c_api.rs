//! The bounded fuzz run of the FMI 2.0 C API (part of the test command), for every FMU of the
//! registry: seeded random call sequences against the exported fmi2 functions, checked call by
//! call against a reference model of the instance (see `tests/fuzz_harness/mod.rs` for what is
//! driven and checked).
//!
//! The track FMUs are fuzzed again with a track design's values as start values (the designs
//! their profiles name for `fuzz`), `FUZZ_DESIGN_SEQUENCES` sequences each (default 10 000).
//!
//! `FUZZ_SEQUENCES` (default 100 000 per FMU) sets the number of sequences and `FUZZ_SEED` the seed;
//! a longer run, e.g. `FUZZ_SEQUENCES=10000000 cargo test --release --test fuzz_c_api -- --nocapture`,
//! or the libFuzzer target in `fuzz/` (docs/robustness.md).

mod fuzz_harness;

use std::time::Instant;

fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name).ok().and_then(|v| v.replace('_', "").parse().ok()).unwrap_or(default)
}

#[test]
fn random_call_sequences_keep_the_fmu_to_the_standard() {
    for case in fuzz_harness::fmus::cases() {
        random_call_sequences_on(case, env_u64("FUZZ_SEQUENCES", 100_000));
    }
}

#[test]
fn random_call_sequences_keep_the_fmu_to_the_standard_on_track_designs() {
    let cases = fuzz_harness::fmus::design_cases(|d| d.fuzz);
    assert!(!cases.is_empty(), "no profile names a design for the fuzzer");
    for case in cases {
        random_call_sequences_on(case, env_u64("FUZZ_DESIGN_SEQUENCES", 10_000));
    }
}

fn random_call_sequences_on(case: fuzz_harness::fmus::Case, sequences: u64) {
    let seed = env_u64("FUZZ_SEED", 0x5eed_f1a7);
    let start = Instant::now();
    let (stats, failures) = fuzz_harness::run_seeded(case, seed, sequences, 1000);
    let elapsed = start.elapsed().as_secs_f64();
    println!("fuzz_c_api: {case:?}, seed {seed:#x}, {elapsed:.1} s\n{}", stats.summary());
    assert!(failures.is_empty(), "{} failure(s); the first ones:\n\n{}", failures.len(), failures.join("\n\n"));
    assert_eq!(stats.sequences, sequences, "every sequence ran");
    assert!(stats.calls >= 5 * sequences, "sequences are a few calls each: {} calls", stats.calls);
    // Every state of the model was reached, and every function called in quantity.
    assert!(stats.states_visited.iter().take(4).all(|&n| n > sequences / 100), "{:?}", stats.states_visited);
    assert!(stats.states_visited[4] > sequences / 2000, "Error state reached: {:?}", stats.states_visited);
    for (f, counts) in stats.outcomes.iter().enumerate() {
        assert!(counts.iter().sum::<u64>() > sequences / 1000, "function #{f} barely called: {counts:?}");
    }
    // The derivative functions the FMU declares were accepted in quantity (those it does not
    // declare never were: every call's status is checked against the declaration), and its
    // inputs ramped through accepted steps, and out of their range in refused ones.
    let capabilities = case.fmu.identity().capabilities;
    let directional = case.fmu.dependencies().iter().any(|d| !d.is_empty());
    for (name, provided) in [
        ("fmi2SetRealInputDerivatives", capabilities.interpolates_inputs),
        ("fmi2GetRealOutputDerivatives", capabilities.output_derivatives),
        ("fmi2GetDirectionalDerivative", directional),
    ] {
        let accepted = stats.outcome(name)[0];
        assert!(
            if provided { accepted > sequences / 100 } else { accepted == 0 },
            "{name} (provided: {provided}) accepted {accepted} times"
        );
    }
    if capabilities.interpolates_inputs {
        assert!(
            stats.ramped_steps > sequences / 100 && stats.ramps_refused > sequences / 1000,
            "{} ramped steps, {} ramps refused",
            stats.ramped_steps,
            stats.ramps_refused
        );
    }
}

#[test]
fn seeds_are_reproducible() {
    // The same seed must make the same calls with the same outcomes, whatever the heap looks
    // like: the harness's draws may not depend on hash order or on the addresses the allocator
    // hands out (both did once). The second run starts on a heap left in another shape.
    for case in fuzz_harness::fmus::cases().into_iter().chain(fuzz_harness::fmus::design_cases(|d| d.fuzz)) {
        let (a, fa) = fuzz_harness::run_seeded(case, 7, 1000, 100);
        let ballast: Vec<Vec<u8>> = (0..200).map(|k| vec![k as u8; 16 + 37 * k]).collect();
        let (b, fb) = fuzz_harness::run_seeded(case, 7, 1000, 100);
        drop(ballast);
        let (c, _) = fuzz_harness::run_seeded(case, 8, 1000, 100);
        assert!(fa.is_empty() && fb.is_empty(), "{case:?}: {fa:?}");
        assert_eq!((a.calls, a.outcomes, a.digest), (b.calls, b.outcomes, b.digest), "{case:?}");
        assert_ne!(a.digest, c.digest, "{case:?}: another seed makes another run");
    }
}

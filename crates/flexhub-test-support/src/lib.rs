//! # flexhub-test-support
//!
//! What the flexhub crates' `tests/bad_input.rs` and
//! `tests/robust_inputs.rs` share (a dev-dependency only, never
//! published): a seeded proptest configuration and the adversarial values
//! that have broken numerical code before, as numbers and as the TOML
//! literals a scene file may hold; and the counting global allocator of the
//! tests that a step allocates nothing ([`CountingAllocator`]).
//!
//! ```
//! use flexhub_test_support::{bad_positive, config, mixed};
//! use proptest::prelude::*;
//! use proptest::test_runner::TestRunner;
//!
//! // Inside `proptest! { #![proptest_config(config(64, 11))] ... }` in a
//! // test file; here with a runner of the same configuration.
//! let mut runner = TestRunner::new(config(64, 11));
//! runner
//!     .run(&(bad_positive(), mixed(1.0..2.0)), |(bad, x)| {
//!         prop_assert!(!(bad.is_finite() && bad > 0.0));
//!         prop_assert!((1.0..2.0).contains(&x) || !x.is_finite() || x <= 0.0 || x < 1e-200 || x > 1e30);
//!         Ok(())
//!     })
//!     .unwrap();
//! ```
#![deny(missing_docs)]

mod alloc;

pub use alloc::{allocations, live_bytes, CountingAllocator};
use proptest::prelude::*;
use proptest::test_runner::RngSeed;

/// A proptest configuration with `cases` cases from the fixed seed
/// `seed` and no failure persistence, so every run draws the same inputs.
#[must_use]
pub fn config(cases: u32, seed: u64) -> ProptestConfig {
    ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..ProptestConfig::default()
    }
}

/// The adversarial values, in the order [`adversarial`] draws them from:
/// non-finite, signed zeros, a negative, subnormal and smallest normal,
/// extremes of magnitude, and `1e39` (finite in `f64`, infinite in `f32`).
pub const ADVERSARIAL: [f64; 13] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    0.0,
    -0.0,
    -1.0,
    5e-324,
    f64::MIN_POSITIVE,
    1e-300,
    1e300,
    -1e300,
    1e39,
    f64::MAX,
];

/// One of [`ADVERSARIAL`], uniformly.
pub fn adversarial() -> impl Strategy<Value = f64> {
    proptest::sample::select(&ADVERSARIAL[..])
}

/// An adversarial value half the time, else a value from `sane`.
pub fn mixed(sane: std::ops::Range<f64>) -> impl Strategy<Value = f64> {
    prop_oneof![adversarial(), sane]
}

/// Any `f64` that is not a valid non-negative finite parameter: NaN,
/// an infinity, or a negative number from `-1e300` to `-1e-300`.
pub fn bad_non_negative() -> impl Strategy<Value = f64> {
    prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), -1e300..-1e-300f64]
}

/// Any `f64` that is not a valid positive finite parameter: as
/// [`bad_non_negative`], or a zero of either sign.
pub fn bad_positive() -> impl Strategy<Value = f64> {
    prop_oneof![bad_non_negative(), Just(0.0), Just(-0.0)]
}

/// A number as a scene file may spell it: TOML's `nan` and `+-inf`,
/// signed zeros, literals that overflow or underflow `f64`, the largest
/// `f64`, wrong types (a string, a boolean), or a value from `sane`
/// (twice as likely as each of the others).
pub fn toml_literal(sane: std::ops::Range<f64>) -> impl Strategy<Value = String> {
    const LITERALS: [&str; 13] = [
        "nan",
        "+inf",
        "-inf",
        "-0.0",
        "0",
        "-2.5",
        "1e309",
        "-1e309",
        "1e300",
        "1e-300",
        "1e-330",
        "1.7976931348623157e308",
        "\"7\"",
    ];
    prop_oneof![
        13 => proptest::sample::select(&LITERALS[..]).prop_map(str::to_string),
        1 => Just("true".to_string()),
        2 => sane.prop_map(|x| format!("{x:e}")),
    ]
}

/// Runs `f` on its own thread and waits at most `secs` seconds for it:
/// `None` if it takes longer (the thread is left to finish on its own).
/// For tests that a refused input returns at once instead of hanging.
pub fn within<T: Send + 'static>(secs: u64, f: impl FnOnce() -> T + Send + 'static) -> Option<T> {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(std::time::Duration::from_secs(secs)).ok()
}

//! libFuzzer target: the fuzzer's bytes decode into GL, GLU, GLUT and OSMesa calls
//! (tests/common/fuzz.rs, the decoder the test suite runs with seeds). A crash, a panic
//! (libfuzzer-sys's panic hook aborts at once, before litgl's boundary could catch it), an
//! error code the GL does not define, or an erroring GL command that changes queried
//! state fails the run; built with AddressSanitizer by cargo-fuzz, an out-of-bounds
//! access does too.
//!
//! cargo +nightly fuzz run gl_calls fuzz/corpus/gl_calls -- -max_total_time=60

#![no_main]

use libfuzzer_sys::fuzz_target;

// The seeded entry points are the test suite's.
#[allow(dead_code)]
#[path = "../../tests/common/fuzz.rs"]
mod fuzz;
#[path = "../../tests/common/snapshot.rs"]
mod snapshot;

/// The most calls one input makes (an input of a few kilobytes runs out before this).
const MAX_CALLS: usize = 3000;

fuzz_target!(|data: &[u8]| {
    let mut f = fuzz::Fuzz::from_bytes(data);
    f.run(MAX_CALLS);
    let _ = f.finish();
});

//! A seeded, bounded run of the fuzz decoder (tests/common/fuzz.rs) inside the test
//! suite, on stable: 16 seeds of 4000 calls each, one thread per seed. After every call
//! the error must be one the GL defines, no panic may have been caught at the C boundary,
//! and a single GL command that errs must leave every queried state as it was. The same
//! seed run twice gives the same bytes. The cargo-fuzz target in fuzz/ runs the same
//! decoder on a fuzzer's bytes.

#[path = "common/fuzz.rs"]
mod fuzz;
#[path = "common/snapshot.rs"]
mod snapshot;

use fuzz::Fuzz;

fn fuzz(seed: u64, calls: usize) -> (Vec<u8>, Vec<u8>, u64) {
    let mut f = Fuzz::new(seed);
    f.run(calls);
    // An erroring single command is common in these runs (about one call in five):
    // the state check must have had work to do.
    assert!(
        f.unchanged_checks() > calls / 20,
        "seed {seed}: only {} erroring calls checked",
        f.unchanged_checks()
    );
    f.finish()
}

#[test]
fn random_call_sequences_keep_valid_errors_and_never_panic() {
    // LITGL_FUZZ_SEED=n or a..b (exclusive) and LITGL_FUZZ_CALLS=n widen the search.
    let seeds: Vec<u64> = match std::env::var("LITGL_FUZZ_SEED") {
        Ok(s) => match s.split_once("..") {
            Some((a, b)) => (a.parse().unwrap()..b.parse().unwrap()).collect(),
            None => vec![s.parse().expect("LITGL_FUZZ_SEED is a number")],
        },
        Err(_) => (1..=16).collect(),
    };
    let calls = std::env::var("LITGL_FUZZ_CALLS").map_or(4000, |s| s.parse().unwrap());
    let handles: Vec<_> = seeds
        .into_iter()
        .map(|seed| std::thread::spawn(move || fuzz(seed, calls)))
        .collect();
    for h in handles {
        h.join().expect("a fuzz thread failed");
    }
    assert_eq!(litgl::ffi::caught_panics(), 0);
}

#[test]
fn the_same_seed_gives_the_same_bytes() {
    let a = fuzz(0xC0FFEE, 1500);
    let b = fuzz(0xC0FFEE, 1500);
    assert!(a.0 == b.0, "colour buffers differ");
    assert!(a.1 == b.1, "glReadPixels buffers differ");
    assert_eq!(a.2, b.2, "error sequences differ");
}

#[test]
fn the_fuzz_corpus_replays_cleanly() {
    // The committed seed corpus of the cargo-fuzz target, decoded from bytes as the
    // fuzzer decodes it (the seeds are random bytes; libFuzzer grows its own corpus from
    // them in CI).
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz/corpus/gl_calls");
    let mut inputs: Vec<_> = std::fs::read_dir(&dir)
        .expect("fuzz/corpus/gl_calls")
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .unwrap()
                .to_string_lossy()
                .starts_with("seed-")
        })
        .collect();
    inputs.sort();
    assert!(inputs.len() >= 16, "only {} seed inputs", inputs.len());
    let mut checked = 0;
    for path in inputs {
        let data = std::fs::read(&path).unwrap();
        let mut f = Fuzz::from_bytes(&data);
        f.run(3000);
        checked += f.unchanged_checks();
        f.finish();
    }
    assert!(checked > 100, "only {checked} erroring calls checked");
}

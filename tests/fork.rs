//! fork() after drawing: the child has none of the parent's drawing threads, and must
//! still draw, destroy its context and draw again (before the pool remembered its
//! process, the child hung in its first large draw, or panicked joining threads it did
//! not have when destroying its last context); the parent's pool keeps working.

mod common;

use common::{Build, compile_c, out_dir, root, run_env};

#[test]
fn a_forked_child_draws_with_threads_of_its_own() {
    let dir = out_dir("fork");
    let exe = dir.join("fork_child");
    compile_c(
        &root().join("tests/fork/fork_child.c"),
        &exe,
        Build::Litgl,
        &[],
    );
    // Two threads whatever the machine has, so that the pool is used.
    let stderr = run_env(&exe, &[], &[("LITGL_THREADS", "2")]);
    assert!(!stderr.contains("internal error"), "{stderr}");
}

//! Whole C programs under memory checkers: every C example, a set of test scenes chosen to
//! reach each part of the pipeline, and GLUT programs.
//!
//! - valgrind memcheck: no invalid read or write, no use of uninitialised memory, and no
//!   leak (definite, indirect or possible) after OSMesaDestroyContext and exit. One
//!   suppression, for the Rust standard library's handle of the C main thread, is in
//!   tests/valgrind.supp with its reason.
//! - AddressSanitizer: the programs built with gcc's -fsanitize=address. The C side is
//!   instrumented; litgl's allocations go through ASan's malloc (double and invalid frees,
//!   and LeakSanitizer's leak check at exit, cover them). litgl's own code is instrumented
//!   by the cargo-fuzz target (fuzz/, built with ASan by cargo fuzz), not here.
//!
//! Without valgrind the valgrind half is skipped with a note, unless
//! LITGL_REQUIRE_OSMESA=1 (CI), which makes a missing checker a failure.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::*;

/// Test scenes run under the checkers besides the C examples: clipping at huge
/// coordinates, every light, pixels and bitmaps, evaluators, fog, stencil, vertex arrays,
/// display lists, blending, the 16-bit depth buffer and the flipped client buffer.
const SCENES: [&str; 12] = [
    "core_clip_huge",
    "light_eight_lights",
    "draw_pixels",
    "eval_surface_lit",
    "fog_modes",
    "stencil_ops",
    "array_draws",
    "list_basic",
    "blend_funcs",
    "core_depth_16bit",
    "core_format_y_up",
    "clip_planes",
];

/// GLUT programs (litgl's GLUT, headless): shapes, text, lists, quadrics.
const GLUT: [&str; 4] = [
    "glut_teapot_lit",
    "glut_text",
    "glut_display_lists",
    "glu_quadrics",
];

struct Program {
    name: String,
    src: PathBuf,
    glut: bool,
}

fn programs() -> Vec<Program> {
    let mut v = Vec::new();
    let mut examples: Vec<PathBuf> = std::fs::read_dir(root().join("c_examples"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    examples.sort();
    for src in examples {
        let name = format!("example_{}", src.file_stem().unwrap().to_string_lossy());
        v.push(Program {
            name,
            src,
            glut: false,
        });
    }
    for s in SCENES {
        let src = root().join(format!("tests/scenes/{s}.c"));
        assert!(src.exists(), "no scene {s}");
        v.push(Program {
            name: s.to_string(),
            src,
            glut: false,
        });
    }
    for g in GLUT {
        let src = root().join(format!("c_examples/glut/{g}.c"));
        assert!(src.exists(), "no GLUT program {g}");
        v.push(Program {
            name: g.to_string(),
            src,
            glut: true,
        });
    }
    v
}

/// Builds `p` with `flags` into `dir` and returns the executable.
fn build(p: &Program, dir: &Path, flags: &[&str]) -> PathBuf {
    let exe = dir.join(&p.name);
    let include = p.src.parent().unwrap().to_path_buf();
    compile_c_with(&p.src, &exe, Build::Litgl, &[include], flags);
    exe
}

/// Runs `exe` (through `wrapper`, if any, with the environment variables `env`) writing
/// its image into `dir`; returns the failure, if any, with the program's stderr.
fn run_checked(
    p: &Program,
    exe: &Path,
    dir: &Path,
    wrapper: &[&str],
    env: &[(&str, &str)],
) -> Option<String> {
    // The scenes write PAM (tests/scenes/scene.h), the examples PNG.
    let ext = if p.src.starts_with(root().join("tests")) {
        "pam"
    } else {
        "png"
    };
    let image = dir.join(format!("{}.{ext}", p.name));
    let mut cmd = match wrapper.split_first() {
        Some((first, rest)) => {
            let mut c = Command::new(first);
            c.args(rest).arg(exe);
            c
        }
        None => Command::new(exe),
    };
    cmd.envs(env.iter().copied());
    if p.glut {
        cmd.env("LITGL_OUTPUT", &image);
    } else {
        cmd.arg(&image);
    }
    let out = cmd.output().expect("run program");
    (!out.status.success()).then(|| {
        format!(
            "{} exited with {:?}:\n{}",
            p.name,
            out.status,
            String::from_utf8_lossy(&out.stderr)
        )
    })
}

/// Runs `check` over the programs on two threads; returns the failures.
fn over_programs(check: impl Fn(&Program) -> Option<String> + Sync) -> Vec<String> {
    let progs = programs();
    assert!(progs.len() >= 25, "only {} programs", progs.len());
    let next = std::sync::atomic::AtomicUsize::new(0);
    let failures = std::sync::Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..2 {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    let Some(p) = progs.get(i) else { break };
                    if let Some(f) = check(p) {
                        failures.lock().unwrap().push(f);
                    }
                }
            });
        }
    });
    failures.into_inner().unwrap()
}

fn have_valgrind() -> bool {
    Command::new("valgrind")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

#[test]
fn programs_run_clean_under_valgrind_memcheck() {
    if !have_valgrind() {
        assert!(
            !require_osmesa(),
            "LITGL_REQUIRE_OSMESA=1 but valgrind is missing"
        );
        eprintln!("note: no valgrind; memcheck runs skipped");
        return;
    }
    let dir = out_dir("memcheck");
    let supp = format!(
        "--suppressions={}",
        root().join("tests/valgrind.supp").display()
    );
    let wrapper = [
        "valgrind",
        "--quiet",
        "--error-exitcode=99",
        "--leak-check=full",
        "--show-leak-kinds=definite,indirect,possible",
        "--errors-for-leak-kinds=definite,indirect,possible",
        "--track-origins=yes",
        &supp,
    ];
    // The portable code paths: Debian 12's valgrind (3.19) does not decode every AVX
    // encoding LLVM emits (it stopped the programs with SIGILL on a vmovq between
    // registers in its 0xD6 form, in the AVX2 copy of the vertex stage). Those copies are
    // the same safe Rust compiled for more CPU features; AddressSanitizer below runs them.
    let portable = [("LITGL_NO_AVX2", "1")];
    let failures = over_programs(|p| {
        let exe = build(p, &dir, &["-g"]);
        run_checked(p, &exe, &dir, &wrapper, &portable)
    });
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn programs_run_clean_under_address_sanitizer() {
    let dir = out_dir("asan");
    let failures = over_programs(|p| {
        let exe = build(
            p,
            &dir,
            &["-g", "-fsanitize=address", "-fno-omit-frame-pointer"],
        );
        run_checked(p, &exe, &dir, &[], &[])
    });
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

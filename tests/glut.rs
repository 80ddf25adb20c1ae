//! GLUT programs, headless: every program in c_examples/glut/ is built unchanged against
//! litgl (`-I include -llitgl`) and run with no display; its first frame is compared with
//! what the same program draws with freeglut 3.4 and Mesa 22.3.6 in a real window under
//! Xvfb, committed as tests/mesa/glut_<name>.png. The reference frame is captured by
//! tests/glut_capture/capture.c (preloaded), by the rule litgl's GLUT uses: the frame is
//! complete at glutSwapBuffers (double-buffered) or when display returns, and no idle or
//! timer callback runs before it.
//!
//! Where Xvfb, freeglut and Mesa are installed the references are rendered again and the
//! test fails when the committed ones are stale (LITGL_UPDATE_MESA=1 rewrites them); with
//! LITGL_REQUIRE_OSMESA=1 (CI) their absence is a failure.
//!
//! Tolerance: the Mesa comparisons' (at most 0.1% of pixels, off by at most 1), for the
//! same reason: a value within about 1e-5 of a rounding boundary.
//!
//! Scripted frames and events (LITGL_FRAMES, LITGL_EVENTS) must give the same images on
//! every run, and change them as the program's callbacks say.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::xvfb::{Xvfb, have_freeglut};
use common::*;

fn programs() -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join("c_examples/glut"))
        .expect("c_examples/glut")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    v.sort();
    v
}

fn stem(p: &Path) -> String {
    p.file_stem().unwrap().to_string_lossy().to_string()
}

fn build_litgl(src: &Path, exe: &Path) {
    let lib = lib_dir();
    let out = Command::new("gcc")
        .args(["-O1", "-Wall", "-Wextra", "-Werror"])
        .arg("-I")
        .arg(root().join("include"))
        .arg(src)
        .arg("-o")
        .arg(exe)
        .arg("-L")
        .arg(&lib)
        .arg("-llitgl")
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-lm")
        .output()
        .expect("gcc");
    assert!(
        out.status.success(),
        "{}: {}",
        src.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

fn render_litgl(exe: &Path, png: &Path, env: &[(&str, &str)]) -> Image {
    let _ = std::fs::remove_file(png);
    let mut all = vec![("LITGL_OUTPUT", png.to_str().unwrap())];
    all.extend_from_slice(env);
    run_env(exe, &[], &all);
    read_png(png).unwrap_or_else(|| panic!("{} wrote no {}", exe.display(), png.display()))
}

fn render_freeglut(src: &Path, out: &Path, x: &Xvfb) -> Image {
    let capture = out.join("capture.so");
    if !capture.exists() {
        let status = Command::new("gcc")
            .args(["-shared", "-fPIC"])
            .arg(root().join("tests/glut_capture/capture.c"))
            .arg("-o")
            .arg(&capture)
            .args(["-ldl", "-lGL", "-lglut"])
            .status()
            .expect("gcc");
        assert!(status.success(), "building the capture shim failed");
    }
    let name = stem(src);
    let exe = out.join(format!("{name}.freeglut"));
    let o = Command::new("gcc")
        .arg(src)
        .arg("-o")
        .arg(&exe)
        .args(["-lglut", "-lGLU", "-lGL", "-lm"])
        .output()
        .expect("gcc");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let pam = out.join(format!("{name}.freeglut.pam"));
    let _ = std::fs::remove_file(&pam);
    let status = Command::new(&exe)
        .env("DISPLAY", &x.display)
        .env("LD_PRELOAD", &capture)
        .env("LITGL_CAPTURE", &pam)
        .env("LIBGL_ALWAYS_SOFTWARE", "1")
        .env("GALLIUM_DRIVER", "llvmpipe")
        .status()
        .expect("run under Xvfb");
    assert!(
        status.success(),
        "{name} under freeglut exited with {status}"
    );
    read_pam(&pam)
}

#[test]
fn glut_programs_match_freeglut_and_mesa() {
    let programs = programs();
    assert!(!programs.is_empty());
    let available = have_freeglut();
    if !available {
        assert!(
            !require_osmesa(),
            "LITGL_REQUIRE_OSMESA=1 but Xvfb/freeglut/Mesa GL are missing"
        );
        eprintln!("note: no Xvfb/freeglut; comparing with the committed references only");
    }
    let xvfb = available.then(Xvfb::start);
    let out = out_dir("glut");
    let update = std::env::var("LITGL_UPDATE_MESA").is_ok_and(|v| v == "1");
    let mut failures = Vec::new();
    for src in &programs {
        let name = stem(src);
        let reference_path = root().join("tests/mesa").join(format!("glut_{name}.png"));
        let mut reference = read_png(&reference_path);
        if let Some(x) = &xvfb {
            let fresh = render_freeglut(src, &out, x);
            if update {
                write_png(&reference_path, &fresh);
                reference = Some(fresh);
            } else if reference.as_ref() != Some(&fresh) {
                failures.push(format!("{name}: committed reference is missing or stale"));
            }
        }
        let exe = out.join(format!("{name}.litgl"));
        build_litgl(src, &exe);
        let ours = render_litgl(&exe, &out.join(format!("{name}.png")), &[]);
        let Some(reference) = reference else {
            failures.push(format!("{name}: no reference"));
            continue;
        };
        match compare(&ours, &reference) {
            Some(d) => {
                println!(
                    "{name:30} {:6} px  differing {:5}  >1: {:5}  max {:3}",
                    d.pixels, d.differing, d.off_by_more_than_one, d.max
                );
                if d.differing > d.pixels / 1000 || d.max > 1 {
                    write_png(
                        &out.join(format!("{name}.diff.png")),
                        &diff_image(&ours, &reference),
                    );
                    write_png(&out.join(format!("{name}.freeglut.png")), &reference);
                    failures.push(format!(
                        "{name}: outside tolerance; images in {}",
                        out.display()
                    ));
                }
            }
            None => failures.push(format!("{name}: size differs")),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn scripted_frames_and_events_are_deterministic() {
    let out = out_dir("glut-frames");
    let src = root().join("c_examples/glut/glut_rgb_cube.c");
    let exe = out.join("cube");
    build_litgl(&src, &exe);
    // With three frames only numbered files are written: NAME-0001.png ...
    let run3 = |tag: &str, env: &[(&str, &str)]| {
        for n in 1..=3 {
            let _ = std::fs::remove_file(out.join(format!("{tag}-{n:04}.png")));
        }
        let base = out.join(format!("{tag}.png"));
        let mut all = vec![("LITGL_OUTPUT", base.to_str().unwrap())];
        all.extend_from_slice(env);
        run_env(&exe, &[], &all);
    };
    let read3 = |tag: &str| -> Vec<Image> {
        (1..=3)
            .map(|n| {
                let p = out.join(format!("{tag}-{n:04}.png"));
                read_png(&p).unwrap_or_else(|| panic!("missing {}", p.display()))
            })
            .collect()
    };
    run3("idle-a", &[("LITGL_FRAMES", "3")]);
    run3("idle-b", &[("LITGL_FRAMES", "3")]);
    let (a, b) = (read3("idle-a"), read3("idle-b"));
    assert_eq!(a, b, "LITGL_FRAMES gives different images on two runs");
    // The idle callback turns the cube between frames.
    assert_ne!(a[0], a[1]);
    assert_ne!(a[1], a[2]);
    let events = "special:LEFT;frame;special:RIGHT;special:RIGHT;frame";
    run3("ev-a", &[("LITGL_EVENTS", events)]);
    run3("ev-b", &[("LITGL_EVENTS", events)]);
    let (c, d) = (read3("ev-a"), read3("ev-b"));
    assert_eq!(c, d, "LITGL_EVENTS gives different images on two runs");
    assert_ne!(c[0], c[1]);
    // LITGL_SIZE overrides the window size.
    let small = out.join("small.png");
    let img = render_litgl(&exe, &small, &[("LITGL_SIZE", "64x48")]);
    assert_eq!((img.width, img.height), (64, 48));
}

/// `litgl render` (the README's main command) builds and runs a GLUT program headless and
/// names every frame it wrote; `litgl compare` reports identical frames as identical and
/// different ones as different, with a diff image.
#[test]
fn render_and_compare_commands() {
    let out = out_dir("glut-cli");
    let litgl = env!("CARGO_BIN_EXE_litgl");
    // The command links against the liblitgl.so beside itself (target/debug), which
    // lib_dir() brings up to date.
    assert_eq!(lib_dir(), Path::new(litgl).parent().unwrap());
    let src = root().join("c_examples/glut/glut_rgb_cube.c");
    let run_cli = |args: &[&str]| -> (bool, String) {
        let o = Command::new(litgl).args(args).output().expect("run litgl");
        let text = String::from_utf8_lossy(&o.stdout).to_string();
        (o.status.success(), text)
    };
    let one = out.join("one.png");
    let (ok, text) = run_cli(&["render", src.to_str().unwrap(), "-o", one.to_str().unwrap()]);
    assert!(ok, "litgl render failed: {text}");
    assert_eq!(text.trim(), one.to_str().unwrap());
    let direct_exe = out.join("cube");
    build_litgl(&src, &direct_exe);
    let direct = render_litgl(&direct_exe, &out.join("direct.png"), &[]);
    assert_eq!(
        read_png(&one),
        Some(direct),
        "litgl render draws another image"
    );

    let many = out.join("many.png");
    let (ok, text) = run_cli(&[
        "render",
        src.to_str().unwrap(),
        "-o",
        many.to_str().unwrap(),
        "--frames",
        "2",
        "--size",
        "80x60",
    ]);
    assert!(ok, "litgl render --frames failed: {text}");
    let frames: Vec<&str> = text.lines().collect();
    assert_eq!(frames.len(), 2, "{text}");
    let f1 = read_png(Path::new(frames[0])).expect("frame 1");
    let f2 = read_png(Path::new(frames[1])).expect("frame 2");
    assert_eq!((f1.width, f1.height), (80, 60));
    assert_ne!(f1, f2, "the idle callback turns the cube between frames");

    let (same, text) = run_cli(&["compare", frames[0], frames[0]]);
    assert!(same && text.contains("differing 0 "), "{text}");
    let diff = out.join("diff.png");
    let (same, text) = run_cli(&[
        "compare",
        frames[0],
        frames[1],
        "-o",
        diff.to_str().unwrap(),
    ]);
    assert!(!same && !text.contains("differing 0 "), "{text}");
    assert!(read_png(&diff).is_some(), "no diff image written");
}

//! The performance benchmark: bench/bench.c built against litgl and against Mesa's
//! libOSMesa, run in turn (litgl, Mesa, litgl, Mesa, ...) on the same machine, with the
//! ratio Mesa/litgl per scene and its spread over the rounds. Each scene's last image is
//! also compared between the two, so a fast wrong image cannot win. A third build, against
//! bench/null_gl.c (a GL that draws nothing), runs in each round too: the program's own
//! time, part of both others. Before each litgl run, bench/round_trip.c measures a cache
//! line's round trip between the two CPUs: the `far` column counts the runs that came in
//! a spell when the host ran them far apart, which slows every thread that shares data.
//!
//! Run with `cargo bench --bench mesa_ratio` (LITGL_BENCH_ROUNDS sets the number of
//! rounds, default 5). Mesa is run twice per round: with llvmpipe's default thread
//! count and with LP_NUM_THREADS=2.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

#[path = "../tests/common/xvfb.rs"]
mod xvfb;

/// The GLUT program of the start-up scene.
const GLUT_PROGRAM: &str = "c_examples/glut/glut_teapot_lit.c";
/// Process runs per round of the start-up scene (the round's time is their median).
const STARTUP_RUNS: usize = 7;

const SCENES: [&str; 11] = [
    "sphere_tris_1",
    "sphere_strip_1",
    "sphere_tris_8",
    "sphere_strip_8",
    "elements_1",
    "elements_8",
    "fill_front_to_back",
    "fill_back_to_front",
    "lecture",
    "api_offscreen",
    "api_degenerate",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// What bench.c is linked against.
#[derive(Clone, Copy)]
enum Gl {
    Litgl,
    Mesa,
    /// bench/null_gl.c, built into `dir`: a GL that draws nothing.
    Null,
}

fn build(exe: &Path, gl: Gl, dir: &Path) -> bool {
    let include = format!("-I{}", root().join("include").display());
    let mut after = match gl {
        Gl::Litgl => linked(&root().join("target/release"), "litgl"),
        Gl::Mesa => vec!["-lOSMesa".to_string()],
        Gl::Null => {
            let lib = dir.join("libnull_gl.so");
            let flags = ["-O2", "-shared", "-fPIC", include.as_str()];
            if !gcc(&flags, "bench/null_gl.c", &lib, &[]) {
                return false;
            }
            linked(dir, "null_gl")
        }
    };
    after.extend([include.clone(), "-lm".to_string()]);
    let flags = ["-std=c99", "-O2", "-D_POSIX_C_SOURCE=199309L"];
    gcc(&flags, "bench/bench.c", exe, &after)
}

/// The arguments that link against `lib{name}.so` in `lib`, found there at run time.
fn linked(lib: &Path, name: &str) -> Vec<String> {
    vec![
        format!("-L{}", lib.display()),
        format!("-l{name}"),
        format!("-Wl,-rpath,{}", lib.display()),
    ]
}

/// Compiles `source` (from the project root) with gcc into `out`: `flags` before it,
/// `after` (libraries) after it.
fn gcc(flags: &[&str], source: &str, out: &Path, after: &[String]) -> bool {
    Command::new("gcc")
        .args(flags)
        .arg(root().join(source))
        .arg("-o")
        .arg(out)
        .args(after)
        .status()
        .is_ok_and(|s| s.success())
}

/// Builds bench/call_floor.c against its library half: the API scenes' floor.
fn build_floor(dir: &Path) -> Option<PathBuf> {
    let (lib, exe) = (dir.join("libcallfloor.so"), dir.join("call_floor"));
    let libs = linked(dir, "callfloor");
    let ok = gcc(
        &["-O2", "-shared", "-fPIC"],
        "bench/call_floor_lib.c",
        &lib,
        &[],
    ) && gcc(
        &["-std=c99", "-O2", "-D_POSIX_C_SOURCE=199309L"],
        "bench/call_floor.c",
        &exe,
        &libs,
    );
    ok.then_some(exe)
}

/// Builds bench/round_trip.c: a cache line's round trip between CPUs 0 and 1.
fn build_round_trip(dir: &Path) -> Option<PathBuf> {
    let exe = dir.join("round_trip");
    gcc(
        &["-std=c11", "-O2", "-pthread"],
        "bench/round_trip.c",
        &exe,
        &[],
    )
    .then_some(exe)
}

/// A round trip above this many ns came in a spell when the host ran the two vCPUs far
/// apart (~500 ns then against ~135 ns on the project's VM): the `far` column counts the
/// litgl runs that followed one.
const FAR_ROUND_TRIP: f64 = 300.0;

/// Runs one scene, writing its last image to `image` if given; returns its time (ms per
/// frame, or ns per call).
fn run(exe: &Path, scene: &str, image: Option<&Path>, env: &[(&str, &str)]) -> f64 {
    let out = Command::new(exe)
        .arg(scene)
        .args(image)
        .envs(env.iter().copied())
        .output()
        .expect("run benchmark");
    let text = String::from_utf8_lossy(&out.stdout);
    text.split_whitespace()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(f64::NAN)
}

/// Builds the start-up scene's program against litgl and, with freeglut and Mesa, with
/// the capture shim that writes its first frame and exits; None without freeglut.
fn build_glut(dir: &Path) -> (PathBuf, Option<(PathBuf, PathBuf)>) {
    let litgl = dir.join("glut_litgl");
    let include = format!("-I{}", root().join("include").display());
    let mut after = linked(&root().join("target/release"), "litgl");
    after.push("-lm".to_string());
    let ok = gcc(&["-O2", include.as_str()], GLUT_PROGRAM, &litgl, &after);
    assert!(ok, "building {GLUT_PROGRAM} against litgl failed");
    if !xvfb::have_freeglut() {
        return (litgl, None);
    }
    let (mesa, shim) = (dir.join("glut_mesa"), dir.join("capture.so"));
    let libs = |l: &[&str]| l.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let ok = gcc(
        &["-O2"],
        GLUT_PROGRAM,
        &mesa,
        &libs(&["-lglut", "-lGLU", "-lGL", "-lm"]),
    ) && gcc(
        &["-shared", "-fPIC"],
        "tests/glut_capture/capture.c",
        &shim,
        &libs(&["-ldl", "-lGL", "-lglut"]),
    );
    (litgl, ok.then_some((mesa, shim)))
}

/// Runs `cmd` STARTUP_RUNS times; the median wall time from spawn to exit, in ms.
fn time_process(mut cmd: impl FnMut() -> Command) -> f64 {
    let mut t: Vec<f64> = (0..STARTUP_RUNS)
        .map(|_| {
            let start = Instant::now();
            let ok = cmd().status().is_ok_and(|s| s.success());
            assert!(ok, "the GLUT program failed");
            start.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    median(&mut t)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn pam_pixels(path: &Path) -> Vec<u8> {
    let data = std::fs::read(path).unwrap_or_default();
    let end = data
        .windows(7)
        .position(|w| w == b"ENDHDR\n")
        .map_or(0, |p| p + 7);
    data[end..].to_vec()
}

/// How many RGBA pixels of two images differ, and by how much at most in a channel:
/// "n/max" (a different size counts as every pixel differing; a missing image is said).
fn difference(a: &[u8], b: &[u8]) -> String {
    if a.is_empty() || b.is_empty() {
        return "no image".into();
    }
    if a.len() != b.len() {
        return format!("{}/size", a.len().max(b.len()) / 4);
    }
    let (mut n, mut max) = (0, 0);
    for (p, q) in a.chunks(4).zip(b.chunks(4)) {
        if p != q {
            n += 1;
            max = p
                .iter()
                .zip(q)
                .map(|(x, y)| x.abs_diff(*y))
                .fold(max, u8::max);
        }
    }
    format!("{n}/{max}")
}

fn main() {
    // `cargo bench` builds the crate but not necessarily the cdylib the C program
    // links against.
    let ok = Command::new(env!("CARGO"))
        .args(["build", "--release", "--lib", "--quiet"])
        .current_dir(root())
        .status()
        .is_ok_and(|s| s.success());
    assert!(ok, "cargo build --release --lib failed");
    let dir = root().join("target/bench");
    std::fs::create_dir_all(&dir).expect("target/bench");
    let (litgl, mesa, null) = (
        dir.join("bench_litgl"),
        dir.join("bench_mesa"),
        dir.join("bench_null"),
    );
    assert!(
        build(&litgl, Gl::Litgl, &dir),
        "building bench.c against litgl failed"
    );
    let have_mesa = build(&mesa, Gl::Mesa, &dir);
    assert!(
        build(&null, Gl::Null, &dir),
        "building bench.c against bench/null_gl.c failed"
    );
    let rounds: usize = std::env::var("LITGL_BENCH_ROUNDS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5)
        .max(1);
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_default();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("machine: {cpu}, {cores} cores; {rounds} interleaved rounds per scene");
    println!("times: ms per frame (api_*: ns per call); ratio = Mesa / litgl, median [min..max]");
    println!("pixels: how many pixels of the two last images differ / by how much at most");
    println!(
        "program: the same program against bench/null_gl.c, a GL that draws nothing (its own \
         loops, sin and cos, and calls: part of both other times)"
    );
    println!(
        "far: of the litgl runs, how many came in a spell when a cache line's round trip \
         between the CPUs took over {FAR_ROUND_TRIP} ns (bench/round_trip.c, run before each)"
    );
    println!(
        "{:20} {:>9} {:>9} {:>20} {:>9} {:>20} {:>8} {:>8} {:>4}",
        "scene", "litgl", "mesa", "ratio", "mesa lp2", "ratio lp2", "program", "pixels", "far"
    );
    let round_trip = build_round_trip(&dir);
    let mut trips = Vec::new();
    for scene in SCENES {
        let (mut l, mut m, mut m2, mut p) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let (li, mi) = (
            dir.join(format!("{scene}.litgl.pam")),
            dir.join(format!("{scene}.mesa.pam")),
        );
        // (None until a round trip is measured: with one CPU it prints none.)
        let mut far: Option<usize> = None;
        for _ in 0..rounds {
            if let Some(exe) = &round_trip {
                let t = run(exe, "", None, &[]);
                if t.is_finite() {
                    *far.get_or_insert(0) += usize::from(t > FAR_ROUND_TRIP);
                    trips.push(t);
                }
            }
            l.push(run(&litgl, scene, Some(&li), &[]));
            if have_mesa {
                m.push(run(&mesa, scene, Some(&mi), &[]));
                m2.push(run(&mesa, scene, Some(&mi), &[("LP_NUM_THREADS", "2")]));
            }
            // (No image: it draws none.)
            p.push(run(&null, scene, None, &[]));
        }
        let differing = if have_mesa {
            difference(&pam_pixels(&li), &pam_pixels(&mi))
        } else {
            "-".into()
        };
        let far = far.map_or("-".into(), |n| n.to_string());
        print_row(scene, (&l, &m, &m2), &p, (&differing, &far));
    }
    if trips.is_empty() {
        println!("round_trip: not measured");
    } else {
        let (lo, hi) = trips
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        println!(
            "round_trip: {:.0} ns [{lo:.0}..{hi:.0}] for a cache line between CPUs 0 and 1, \
             median of {} (bench/round_trip.c)",
            median(&mut trips),
            trips.len()
        );
    }
    // The API scenes' floor on this machine, now: a call through the PLT that stores a
    // vertex (the 3.5 ns target was set where it took about 2.2 ns).
    match build_floor(&dir) {
        Some(exe) => {
            let mut f: Vec<f64> = (0..rounds).map(|_| run(&exe, "", None, &[])).collect();
            println!(
                "api_floor: {:.3} ns per call of a shared-library function that stores a vertex \
                 (bench/call_floor.c; 2.2 ns where the 3.5 ns target was set)",
                median(&mut f)
            );
        }
        None => println!("api_floor: not built"),
    }
    // Scene 6: process start to image written for a GLUT lecture program, litgl headless
    // against freeglut and Mesa in an Xvfb window (the server started once, outside the
    // clock). litgl writes a PNG; the Mesa run's capture shim writes a PAM, which is less
    // work.
    let (glut_litgl, glut_mesa) = build_glut(&dir);
    let server = glut_mesa.as_ref().map(|_| xvfb::Xvfb::start());
    let (png, pam) = (dir.join("glut.litgl.png"), dir.join("glut.mesa.pam"));
    let (mut l, mut m, mut m2) = (Vec::new(), Vec::new(), Vec::new());
    for _ in 0..rounds {
        l.push(time_process(|| {
            let mut c = Command::new(&glut_litgl);
            c.env("LITGL_OUTPUT", &png);
            c
        }));
        if let (Some((exe, shim)), Some(x)) = (&glut_mesa, &server) {
            for (times, threads) in [(&mut m, None), (&mut m2, Some("2"))] {
                times.push(time_process(|| {
                    let mut c = Command::new(exe);
                    c.env("DISPLAY", &x.display)
                        .env("LD_PRELOAD", shim)
                        .env("LITGL_CAPTURE", &pam)
                        .env("LIBGL_ALWAYS_SOFTWARE", "1")
                        .env("GALLIUM_DRIVER", "llvmpipe");
                    if let Some(n) = threads {
                        c.env("LP_NUM_THREADS", n);
                    }
                    c
                }));
            }
        }
    }
    let differing = match (image::open(&png), glut_mesa.is_some()) {
        (Ok(a), true) => difference(&a.to_rgba8().into_raw(), &pam_pixels(&pam)),
        _ => "-".into(),
    };
    println!("glut_startup: ms from process start to image written ({GLUT_PROGRAM})");
    print_row("glut_startup", (&l, &m, &m2), &[], (&differing, "-"));
}

/// One line of the table: the medians, the ratios Mesa / litgl with their spread, the
/// program's own time (`p`, none for the start-up scene), and how the last images differ
/// (`difference`).
fn print_row(
    scene: &str,
    (l, m, m2): (&[f64], &[f64], &[f64]),
    p: &[f64],
    (differing, far): (&str, &str),
) {
    let ratios = |m: &[f64]| {
        let mut r: Vec<f64> = m.iter().zip(l).map(|(a, b)| a / b).collect();
        if r.is_empty() {
            return "-".to_string();
        }
        let (lo, hi) = r
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x)));
        format!("{:.2} [{:.2}..{:.2}]", median(&mut r), lo, hi)
    };
    let med = |v: &[f64]| {
        if v.is_empty() {
            f64::NAN
        } else {
            median(&mut v.to_vec())
        }
    };
    println!(
        "{:20} {:9.3} {:9.3} {:>20} {:9.3} {:>20} {:>8} {:>8} {:>4}",
        scene,
        med(l),
        med(m),
        ratios(m),
        med(m2),
        ratios(m2),
        if p.is_empty() {
            "-".to_string()
        } else {
            format!("{:.3}", med(p))
        },
        differing,
        far
    );
}

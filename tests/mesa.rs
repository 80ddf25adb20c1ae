//! The comparison against Mesa: every C scene in tests/scenes/ and every example in
//! c_examples/ is built against litgl and its image compared pixel by pixel with Mesa
//! 22.3.6 llvmpipe's, committed as tests/mesa/<scene>.png and
//! tests/mesa/example_<name>.png (see tests/mesa/README.md for how they were made). The
//! examples' litgl images are also kept in docs/gallery/ for the README, and checked to
//! be current.
//!
//! Where Mesa's libOSMesa is installed, each scene is also built against Mesa and run, and
//! the test fails when a committed reference is stale (LITGL_UPDATE_MESA=1 rewrites them);
//! and it is built with Mesa's own headers but linked against litgl, which must give the
//! same image as litgl's headers (ABI compatibility). With LITGL_REQUIRE_OSMESA=1 (CI) a
//! missing OSMesa is a failure, never a skip.
//!
//! Every litgl image is also drawn again with LITGL_THREADS=1, LITGL_NO_FMA=1 and
//! LITGL_NO_AVX2=1 and must be identical to the one drawn with the default thread count
//! and, where the CPU has them, the rasterizer compiled for fused multiply-add and the
//! vertex shading compiled for AVX2 (one thread and the portable code at once: any of
//! the differences fails the scene); and with LITGL_NO_AVX512=1, which keeps the AVX2
//! kernels on a CPU with AVX-512.
//!
//! Tolerance (the core issue's target): a scene passes when at most 0.1% of its pixels
//! differ and none by more than 1 in any channel. One level of difference is the
//! rounding of a value that lands within about 1e-5 of a half-way point, where Mesa's
//! float arithmetic and litgl's double-precision evaluation may round apart
//! (mesa-behavior.md §6). Scenes with a known, explained difference are listed in
//! tests/mesa/known_differences.txt with their own bounds and the reason.

mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use common::*;

/// Allowed differences of a scene.
#[derive(Clone, Copy, Debug)]
struct Tolerance {
    /// Pixels that may differ at all.
    differing: usize,
    /// The largest channel difference allowed.
    max: u8,
}

fn default_tolerance(pixels: usize) -> Tolerance {
    Tolerance {
        differing: pixels / 1000,
        max: 1,
    }
}

/// Parses known_differences.txt: `scene differing max  reason...` per line.
fn known_differences() -> BTreeMap<String, (Tolerance, String)> {
    let path = root().join("tests/mesa/known_differences.txt");
    let text = std::fs::read_to_string(path).unwrap_or_default();
    let mut out = BTreeMap::new();
    for line in text.lines() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let mut parts = line.splitn(4, char::is_whitespace);
        let name = parts.next().expect("scene name").to_string();
        let differing = parts
            .next()
            .and_then(|v| v.parse().ok())
            .expect("pixel count");
        let max = parts
            .next()
            .and_then(|v| v.parse().ok())
            .expect("max difference");
        let reason = parts.next().unwrap_or("").trim().to_string();
        assert!(!reason.is_empty(), "known difference {name} needs a reason");
        out.insert(name, (Tolerance { differing, max }, reason));
    }
    out
}

/// A C program compared with Mesa: its source and the name of its reference image.
struct Scene {
    src: PathBuf,
    name: String,
    /// An example of c_examples/, whose litgl image also goes into the gallery.
    example: bool,
}

fn c_files(dir: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
        .unwrap_or_else(|e| panic!("{dir}: {e}"))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    v.sort();
    v
}

fn scenes() -> Vec<Scene> {
    let stem = |p: &Path| p.file_stem().unwrap().to_string_lossy().to_string();
    let mut v: Vec<Scene> = c_files("tests/scenes")
        .into_iter()
        .map(|src| Scene {
            name: stem(&src),
            src,
            example: false,
        })
        .collect();
    v.extend(c_files("c_examples").into_iter().map(|src| Scene {
        name: format!("example_{}", stem(&src)),
        src,
        example: true,
    }));
    v
}

/// Builds and runs `scene` with `build`, returning its image.
fn render(scene: &Scene, build: Build, out: &Path) -> Image {
    let tag = format!("{build:?}").to_lowercase();
    let exe = out.join(format!("{}.{tag}", scene.name));
    let pam = out.join(format!("{}.{tag}.pam", scene.name));
    let include = scene.src.parent().expect("source directory").to_path_buf();
    compile_c(&scene.src, &exe, build, &[include]);
    run(&exe, &[&pam]);
    read_pam(&pam)
}

/// Runs the litgl build of `scene` (made by `render`) again on one thread, with the
/// portable rasterizer and vertex shading.
fn rerun_single_threaded(scene: &Scene, out: &Path) -> Image {
    let exe = out.join(format!("{}.litgl", scene.name));
    let pam = out.join(format!("{}.litgl1.pam", scene.name));
    run_env(
        &exe,
        &[&pam],
        &[
            ("LITGL_THREADS", "1"),
            ("LITGL_NO_FMA", "1"),
            ("LITGL_NO_AVX2", "1"),
        ],
    );
    read_pam(&pam)
}

/// Runs the litgl build of `scene` again with the AVX2 kernels on a CPU with AVX-512
/// (which adds registers to them: `ffi::use_cpu_features`).
fn rerun_without_avx512(scene: &Scene, out: &Path) -> Image {
    let exe = out.join(format!("{}.litgl", scene.name));
    let pam = out.join(format!("{}.litgl-avx2.pam", scene.name));
    run_env(&exe, &[&pam], &[("LITGL_NO_AVX512", "1")]);
    read_pam(&pam)
}

struct Outcome {
    name: String,
    line: String,
    failure: Option<String>,
}

fn check_scene(
    scene: &Scene,
    known: &BTreeMap<String, (Tolerance, String)>,
    osmesa: bool,
) -> Outcome {
    let name = scene.name.clone();
    let out = out_dir("mesa");
    let reference_path = root().join("tests/mesa").join(format!("{name}.png"));
    let update = std::env::var("LITGL_UPDATE_MESA").is_ok_and(|v| v == "1");
    let mut failures = Vec::new();

    let mut reference = read_png(&reference_path);
    if osmesa {
        let fresh = render(scene, Build::Mesa, &out);
        if update {
            write_png(&reference_path, &fresh);
            reference = Some(fresh);
        } else if reference.as_ref() != Some(&fresh) {
            failures.push(format!(
                "committed Mesa image {} is missing or stale: re-run with LITGL_UPDATE_MESA=1",
                reference_path.display()
            ));
        }
    }
    let Some(reference) = reference else {
        return Outcome {
            name: name.clone(),
            line: format!("{name:32} no Mesa reference"),
            failure: Some(format!("{name}: no Mesa reference image")),
        };
    };

    let ours = render(scene, Build::Litgl, &out);
    if rerun_single_threaded(scene, &out) != ours {
        failures.push(
            "one thread with the portable rasterizer draws a different image than the \
             default thread count and rasterizer"
                .into(),
        );
    }
    #[cfg(target_arch = "x86_64")]
    let avx512 =
        std::is_x86_feature_detected!("avx512f") && std::is_x86_feature_detected!("avx512vl");
    #[cfg(not(target_arch = "x86_64"))]
    let avx512 = false;
    // (Elsewhere the run would be the default one again.)
    if avx512 && rerun_without_avx512(scene, &out) != ours {
        failures.push("the AVX2 kernels draw a different image than the AVX-512 ones".into());
    }
    if osmesa {
        let abi = render(scene, Build::MesaHeadersLitgl, &out);
        if abi != ours {
            failures.push("built with Mesa's headers, litgl draws a different image".into());
        }
    }
    if scene.example {
        let stem = scene.src.file_stem().unwrap().to_string_lossy().to_string();
        let gallery = root().join("docs/gallery").join(format!("{stem}.png"));
        if update {
            std::fs::create_dir_all(gallery.parent().unwrap()).expect("docs/gallery");
            write_png(&gallery, &ours);
        } else if read_png(&gallery).as_ref() != Some(&ours) {
            failures.push(format!(
                "gallery image {} is missing or stale: re-run with LITGL_UPDATE_MESA=1",
                gallery.display()
            ));
        }
    }
    let diff = compare(&ours, &reference);
    let (tol, known_reason) = match known.get(&name) {
        Some((t, r)) => (*t, Some(r.as_str())),
        None => (
            default_tolerance((reference.width * reference.height) as usize),
            None,
        ),
    };
    let line = match diff {
        Some(d) => format!(
            "{name:32} {:6} px  differing {:5} ({:6.3}%)  >1: {:5}  max {:3}{}",
            d.pixels,
            d.differing,
            100.0 * d.differing as f64 / d.pixels as f64,
            d.off_by_more_than_one,
            d.max,
            known_reason.map_or(String::new(), |r| format!("  [known: {r}]"))
        ),
        None => format!("{name:32} size differs"),
    };
    match diff {
        Some(d) if d.differing <= tol.differing && d.max <= tol.max => {}
        _ => {
            write_png(&out.join(format!("{name}.litgl.png")), &ours);
            write_png(&out.join(format!("{name}.mesa.png")), &reference);
            if diff.is_some() {
                write_png(
                    &out.join(format!("{name}.diff.png")),
                    &diff_image(&ours, &reference),
                );
            }
            failures.push(format!(
                "outside tolerance ({} px, max {}); images in {}",
                tol.differing,
                tol.max,
                out.display()
            ));
        }
    }
    Outcome {
        name: name.clone(),
        line,
        failure: (!failures.is_empty()).then(|| format!("{name}: {}", failures.join("; "))),
    }
}

#[test]
fn every_scene_matches_mesa() {
    let osmesa = have_osmesa();
    if !osmesa {
        assert!(
            !require_osmesa(),
            "LITGL_REQUIRE_OSMESA=1 but Mesa's OSMesa (libosmesa6-dev) is not installed"
        );
        eprintln!("note: OSMesa not installed; comparing with the committed Mesa images only");
    }
    let known = known_differences();
    let scenes = scenes();
    assert!(!scenes.is_empty(), "no scenes found");
    for name in known.keys() {
        assert!(
            scenes.iter().any(|s| &s.name == name),
            "known_differences.txt names {name}, which is not a scene"
        );
    }
    let outcomes: Vec<Outcome> = std::thread::scope(|s| {
        let workers = 2;
        let handles: Vec<_> = (0..workers)
            .map(|w| {
                let scenes = &scenes;
                let known = &known;
                s.spawn(move || {
                    scenes
                        .iter()
                        .skip(w)
                        .step_by(workers)
                        .map(|src| check_scene(src, known, osmesa))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("worker"))
            .collect()
    });
    let mut outcomes = outcomes;
    outcomes.sort_by(|a, b| a.name.cmp(&b.name));
    println!("scene                                pixels  differing            >1       max");
    for o in &outcomes {
        println!("{}", o.line);
    }
    let failures: Vec<&String> = outcomes.iter().filter_map(|o| o.failure.as_ref()).collect();
    assert!(
        failures.is_empty(),
        "{} scene(s) failed:\n{}",
        failures.len(),
        failures
            .iter()
            .map(|s| s.as_str())
            .collect::<Vec<_>>()
            .join("\n")
    );
}

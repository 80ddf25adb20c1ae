//! Shared helpers of the integration tests: building C programs against litgl and Mesa,
//! reading and writing images, and comparing them.

#![allow(dead_code)]

pub mod context;
pub mod snapshot;
pub mod xvfb;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The directory holding liblitgl.so for this build (target/<profile>), after making
/// sure the library there is current: `cargo test` builds the crate as an rlib for the
/// tests but does not refresh the cdylib that the C programs link against, so the first
/// call runs `cargo build --lib` for the same profile.
pub fn lib_dir() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let exe = std::env::current_exe().expect("test executable path");
            // target/<profile>/deps/<test>-<hash>
            let dir = exe
                .parent()
                .and_then(Path::parent)
                .expect("target profile dir");
            let mut cmd = Command::new(env!("CARGO"));
            cmd.args(["build", "--lib", "--quiet"]).current_dir(root());
            if dir.file_name().is_some_and(|n| n == "release") {
                cmd.arg("--release");
            }
            let status = cmd.status().expect("run cargo build");
            assert!(status.success(), "cargo build --lib failed");
            assert!(
                dir.join("liblitgl.so").exists(),
                "no liblitgl.so in {}",
                dir.display()
            );
            dir.to_path_buf()
        })
        .clone()
}

/// A scratch directory under target/ for this test binary's outputs.
pub fn out_dir(name: &str) -> PathBuf {
    let d = lib_dir().join("litgl-tests").join(name);
    std::fs::create_dir_all(&d).expect("create output dir");
    d
}

/// Whether Mesa's OSMesa (headers and library) is installed.
pub fn have_osmesa() -> bool {
    Path::new("/usr/include/GL/osmesa.h").exists()
        && [
            "/usr/lib/x86_64-linux-gnu/libOSMesa.so",
            "/usr/lib/libOSMesa.so",
            "/usr/lib64/libOSMesa.so",
        ]
        .iter()
        .any(|p| Path::new(p).exists())
}

/// Whether the environment demands OSMesa (CI sets LITGL_REQUIRE_OSMESA=1).
pub fn require_osmesa() -> bool {
    std::env::var("LITGL_REQUIRE_OSMESA").is_ok_and(|v| v == "1")
}

/// Which headers and library a C program is built with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Build {
    /// litgl's headers, linked against liblitgl.
    Litgl,
    /// Mesa's system headers, linked against libOSMesa.
    Mesa,
    /// Mesa's system headers, linked against liblitgl (ABI compatibility).
    MesaHeadersLitgl,
}

/// Compiles `src` (with `include_dirs` added) to `exe`; panics with the compiler's output
/// on failure.
pub fn compile_c(src: &Path, exe: &Path, build: Build, include_dirs: &[PathBuf]) {
    compile_c_with(src, exe, build, include_dirs, &[]);
}

/// `compile_c` with extra compiler flags (a sanitizer, say).
pub fn compile_c_with(
    src: &Path,
    exe: &Path,
    build: Build,
    include_dirs: &[PathBuf],
    flags: &[&str],
) {
    let mut cmd = Command::new("gcc");
    cmd.args(flags);
    cmd.args([
        "-std=c99",
        "-O1",
        "-Wall",
        "-Wextra",
        "-pedantic",
        "-Werror",
    ]);
    if build == Build::Litgl {
        cmd.arg("-I").arg(root().join("include"));
    }
    for d in include_dirs {
        cmd.arg("-I").arg(d);
    }
    cmd.arg(src).arg("-o").arg(exe);
    match build {
        Build::Litgl | Build::MesaHeadersLitgl => {
            let lib = lib_dir();
            cmd.arg("-L").arg(&lib).arg("-llitgl");
            cmd.arg(format!("-Wl,-rpath,{}", lib.display()));
        }
        Build::Mesa => {
            cmd.arg("-lOSMesa");
        }
    }
    cmd.arg("-lm");
    let out = cmd.output().expect("run gcc");
    assert!(
        out.status.success(),
        "gcc failed for {} ({build:?}):\n{}",
        src.display(),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Runs `exe` with `args`, asserting exit status 0; returns stderr.
pub fn run(exe: &Path, args: &[&Path]) -> String {
    run_env(exe, args, &[])
}

/// Runs `exe` with `args` and extra environment variables, asserting exit status 0;
/// returns stderr.
pub fn run_env(exe: &Path, args: &[&Path], env: &[(&str, &str)]) -> String {
    let out = Command::new(exe)
        .args(args)
        .envs(env.iter().copied())
        .output()
        .expect("run program");
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert!(
        out.status.success(),
        "{} exited with {:?}:\n{}",
        exe.display(),
        out.status,
        stderr
    );
    stderr
}

#[allow(unused_imports)]
pub use litgl::compare::{Diff, Image, compare, diff_image};

/// Reads the P7 RGB_ALPHA PAM file scene.h writes.
pub fn read_pam(path: &Path) -> Image {
    let data = std::fs::read(path).unwrap_or_else(|e| panic!("read {}: {e}", path.display()));
    let end = data
        .windows(7)
        .position(|w| w == b"ENDHDR\n")
        .expect("PAM header end")
        + 7;
    let header = std::str::from_utf8(&data[..end]).expect("PAM header text");
    let field = |name: &str| -> u32 {
        header
            .lines()
            .find_map(|l| {
                l.strip_prefix(name)
                    .map(|v| v.trim().parse().expect("PAM number"))
            })
            .expect("PAM field")
    };
    let (width, height) = (field("WIDTH "), field("HEIGHT "));
    let rgba = data[end..].to_vec();
    assert_eq!(rgba.len(), (width * height * 4) as usize, "PAM size");
    Image {
        width,
        height,
        rgba,
    }
}

/// Reads a PNG as RGBA, or None if it is missing.
pub fn read_png(path: &Path) -> Option<Image> {
    Image::read(path).ok()
}

/// Writes an image as PNG.
pub fn write_png(path: &Path, img: &Image) {
    img.write_png(path).unwrap_or_else(|e| panic!("{e}"));
}

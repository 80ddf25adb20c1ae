//! The `litgl` command: render a C or C++ GL program headless, and compare two images.
//!
//! ```text
//! litgl render PROGRAM.c [-o OUT.png] [--size WxH] [--frames N] [--events SCRIPT] [-- ARGS...]
//! litgl compare A.png B.png [-o DIFF.png]
//! ```
//!
//! `render` compiles PROGRAM against litgl's headers (include/) and library (the
//! liblitgl.so next to this executable), runs it with LITGL_OUTPUT set to the output path
//! (and LITGL_SIZE, LITGL_FRAMES, LITGL_EVENTS when given), and checks that the image was
//! written. OSMesa programs write it with litglWritePNG(getenv("LITGL_OUTPUT")).
//! `compare` prints the comparison statistics of the Mesa tests and exits 0 when the
//! images are identical, 1 when they differ, 2 on error.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use litgl::compare::{Image, compare, diff_image};

const USAGE: &str = "usage:
  litgl render PROGRAM.c [-o OUT.png] [--size WxH] [--frames N] [--events SCRIPT] [-- ARGS...]
  litgl compare A.png B.png [-o DIFF.png]";

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("render") => render(&args[1..]),
        Some("compare") => compare_cmd(&args[1..]),
        _ => Err(USAGE.to_string()),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("litgl: {e}");
            ExitCode::from(2)
        }
    }
}

/// The directory of liblitgl.so: beside this executable (target/<profile>/).
fn lib_dir() -> Result<PathBuf, String> {
    let exe = std::env::current_exe().map_err(|e| e.to_string())?;
    let dir = exe.parent().ok_or("no executable directory")?.to_path_buf();
    if !dir.join("liblitgl.so").exists() {
        return Err(format!("liblitgl.so not found in {}", dir.display()));
    }
    Ok(dir)
}

fn include_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("include")
}

fn render(args: &[String]) -> Result<ExitCode, String> {
    let mut program = None;
    let mut output = None;
    let mut env: Vec<(&str, String)> = Vec::new();
    let mut passthrough = Vec::new();
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = |name: &str| it.next().cloned().ok_or(format!("{name} needs a value"));
        match a.as_str() {
            "-o" => output = Some(PathBuf::from(value("-o")?)),
            "--size" => env.push(("LITGL_SIZE", value("--size")?)),
            "--frames" => env.push(("LITGL_FRAMES", value("--frames")?)),
            "--events" => env.push(("LITGL_EVENTS", value("--events")?)),
            "--" => {
                passthrough.extend(it.by_ref().cloned());
            }
            _ if program.is_none() => program = Some(PathBuf::from(a)),
            _ => return Err(format!("unexpected argument {a}\n{USAGE}")),
        }
    }
    let program = program.ok_or(USAGE)?;
    let stem = program
        .file_stem()
        .ok_or("the program has no file name")?
        .to_string_lossy()
        .to_string();
    let output = output.unwrap_or_else(|| PathBuf::from(format!("{stem}.png")));
    let lib = lib_dir()?;
    let cpp = matches!(
        program.extension().and_then(|e| e.to_str()),
        Some("cc" | "cpp" | "cxx" | "C")
    );
    let build_dir = std::env::temp_dir().join(format!("litgl-render-{}", std::process::id()));
    std::fs::create_dir_all(&build_dir).map_err(|e| e.to_string())?;
    let exe = build_dir.join(&stem);
    let status = Command::new(if cpp { "g++" } else { "gcc" })
        .arg("-O1")
        .arg("-I")
        .arg(include_dir())
        .arg(&program)
        .arg("-o")
        .arg(&exe)
        .arg("-L")
        .arg(&lib)
        .arg("-llitgl")
        .arg(format!("-Wl,-rpath,{}", lib.display()))
        .arg("-lm")
        .status()
        .map_err(|e| format!("cannot run the compiler: {e}"))?;
    if !status.success() {
        return Err(format!("compiling {} failed", program.display()));
    }
    // The frames a run writes: OUT, or OUT-0001, OUT-0002, ... when it draws several.
    let numbered = |n: u32| {
        PathBuf::from(litgl::glut::Glut::frame_path(
            &output.to_string_lossy(),
            n,
            2,
        ))
    };
    let _ = std::fs::remove_file(&output);
    (1..)
        .map(numbered)
        .take_while(|p| std::fs::remove_file(p).is_ok())
        .for_each(drop);
    let status = Command::new(&exe)
        .args(&passthrough)
        .env("LITGL_OUTPUT", &output)
        .envs(env.iter().map(|(k, v)| (*k, v)))
        .status()
        .map_err(|e| format!("cannot run {}: {e}", exe.display()))?;
    let _ = std::fs::remove_dir_all(&build_dir);
    if !status.success() {
        return Err(format!("{} exited with {status}", program.display()));
    }
    let frames: Vec<PathBuf> = if output.exists() {
        vec![output.clone()]
    } else {
        (1..).map(numbered).take_while(|p| p.exists()).collect()
    };
    if frames.is_empty() {
        return Err(format!(
            "{} wrote no image to {}",
            program.display(),
            output.display()
        ));
    }
    for f in &frames {
        println!("{}", f.display());
    }
    Ok(ExitCode::SUCCESS)
}

fn compare_cmd(args: &[String]) -> Result<ExitCode, String> {
    let (mut files, mut diff_out) = (Vec::new(), None);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        if a == "-o" {
            diff_out = Some(PathBuf::from(it.next().ok_or("-o needs a value")?));
        } else {
            files.push(PathBuf::from(a));
        }
    }
    let [a, b] = files.as_slice() else {
        return Err(USAGE.to_string());
    };
    let (ia, ib) = (Image::read(a)?, Image::read(b)?);
    let Some(d) = compare(&ia, &ib) else {
        println!(
            "sizes differ: {}x{} and {}x{}",
            ia.width, ia.height, ib.width, ib.height
        );
        return Ok(ExitCode::from(1));
    };
    println!(
        "pixels {}  differing {} ({:.3}%)  off by more than 1: {}  max difference {}",
        d.pixels,
        d.differing,
        100.0 * d.differing as f64 / d.pixels.max(1) as f64,
        d.off_by_more_than_one,
        d.max
    );
    if let Some(path) = diff_out {
        diff_image(&ia, &ib).write_png(&path)?;
    }
    Ok(if d.differing == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

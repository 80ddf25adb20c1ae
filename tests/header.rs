//! The committed C headers are exactly what build.rs generates from the Rust sources, and
//! they compile warning-free as C99 (pedantic) and as C++.

mod common;

use std::process::Command;

use common::*;

#[test]
fn committed_headers_match_the_generated_ones() {
    let generated = std::path::Path::new(env!("OUT_DIR")).join("include/GL");
    for name in ["gl.h", "osmesa.h"] {
        let want = std::fs::read_to_string(generated.join(name)).expect("generated header");
        let have = std::fs::read_to_string(root().join("include/GL").join(name))
            .expect("committed header");
        assert!(
            want == have,
            "include/GL/{name} is stale: build without CI set to regenerate it, then commit"
        );
    }
}

#[test]
fn headers_compile_cleanly_in_c_and_cpp() {
    let dir = out_dir("header");
    let src = dir.join("all.c");
    std::fs::write(
        &src,
        "#include <GL/gl.h>\n#include <GL/osmesa.h>\nint main(void) { return GL_TRIANGLES == 4 && OSMESA_RGBA == GL_RGBA ? 0 : 1; }\n",
    )
    .unwrap();
    let include = root().join("include");
    for (compiler, flags) in [
        (
            "gcc",
            &["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"][..],
        ),
        ("g++", &["-x", "c++", "-Wall", "-Wextra", "-Werror"][..]),
    ] {
        let out = Command::new(compiler)
            .args(flags)
            .arg("-I")
            .arg(&include)
            .arg("-fsyntax-only")
            .arg(&src)
            .output()
            .expect("run compiler");
        assert!(
            out.status.success(),
            "{compiler}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
}

#[test]
fn every_export_is_found_by_osmesa_get_proc_address() {
    let header = std::fs::read_to_string(root().join("include/GL/gl.h")).unwrap();
    let names: Vec<&str> = litgl::ffi::procs::names().collect();
    let mut declared = 0;
    for line in header.lines() {
        if let Some(pos) = line.find(" gl").or_else(|| line.find("*gl")) {
            let rest = &line[pos + 1..];
            if let Some(paren) = rest.find('(') {
                let name = &rest[..paren];
                if name.starts_with("gl") && name.chars().all(|c| c.is_alphanumeric()) {
                    declared += 1;
                    assert!(names.contains(&name), "{name} is not in the proc table");
                }
            }
        }
    }
    assert!(declared > 100, "found only {declared} declarations");
}

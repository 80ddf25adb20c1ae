//! The committed C headers are exactly what build.rs generates from the Rust sources, and
//! they compile warning-free as C99 (pedantic) and as C++. (Only with the default
//! `header` feature: without it build.rs generates none.)
#![cfg(feature = "header")]

mod common;

use std::process::Command;

use common::*;

#[test]
fn committed_headers_match_the_generated_ones() {
    let generated = std::path::Path::new(env!("OUT_DIR")).join("include/GL");
    let mut names: Vec<String> = std::fs::read_dir(&generated)
        .expect("generated headers")
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().to_string()))
        .collect();
    names.sort();
    assert!(
        names.len() >= 2,
        "no generated headers in {}",
        generated.display()
    );
    for name in &names {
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
        "#include <GL/gl.h>\n#include <GL/glu.h>\n#include <GL/osmesa.h>\n#include <GL/glut.h>\n#include <GL/freeglut.h>\n\
         static void on_error(GLenum e) { (void)e; }\n\
         int main(void) {\n\
           GLUquadricObj *q = gluNewQuadric();\n\
           gluQuadricCallback(q, GLU_ERROR, (_GLUfuncptr)on_error);\n\
           gluDeleteQuadric(q);\n\
           return GL_TRIANGLES == 4 && OSMESA_RGBA == GL_RGBA && GLU_FILL == 100012\n\
             && GLUT_BITMAP_HELVETICA_18 != GLUT_STROKE_ROMAN ? 0 : 1;\n\
         }\n",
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

#[test]
fn the_library_loads_with_dlopen() {
    let dir = out_dir("dlopen");
    let src = dir.join("dl.c");
    std::fs::write(
        &src,
        r#"#include <dlfcn.h>
#include <stdio.h>
typedef void *(*create_fn)(unsigned, void *);
typedef unsigned char (*make_fn)(void *, void *, unsigned, int, int);
typedef void (*clear_color_fn)(float, float, float, float);
typedef void (*clear_fn)(unsigned);
typedef void (*void_fn)(void);
int main(int argc, char **argv) {
    unsigned char buf[4 * 4 * 4] = {0};
    void *lib = dlopen(argc > 1 ? argv[1] : "liblitgl.so", RTLD_NOW);
    if (!lib) { fputs(dlerror(), stderr); return 1; }
    create_fn create = (create_fn)dlsym(lib, "OSMesaCreateContext");
    make_fn make = (make_fn)dlsym(lib, "OSMesaMakeCurrent");
    clear_color_fn cc = (clear_color_fn)dlsym(lib, "glClearColor");
    clear_fn clear = (clear_fn)dlsym(lib, "glClear");
    void_fn finish = (void_fn)dlsym(lib, "glFinish");
    if (!create || !make || !cc || !clear || !finish) return 2;
    void *ctx = create(0x1908, 0);
    if (!ctx || !make(ctx, buf, 0x1401, 4, 4)) return 3;
    cc(0.0f, 1.0f, 0.0f, 1.0f);
    clear(0x4000);
    finish();
    return buf[1] == 255 && buf[0] == 0 ? 0 : 4;
}
"#,
    )
    .unwrap();
    let exe = dir.join("dl");
    let out = Command::new("gcc")
        .arg(&src)
        .arg("-o")
        .arg(&exe)
        .arg("-ldl")
        .output()
        .expect("gcc");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lib = lib_dir().join("liblitgl.so");
    let status = Command::new(&exe).arg(&lib).status().expect("run");
    assert!(status.success(), "dlopen test exited with {status}");
    // The soname lets -llitgl programs find the library by name at run time.
    let readelf = Command::new("readelf").arg("-d").arg(&lib).output();
    if let Ok(o) = readelf {
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(
            text.contains("SONAME") && text.contains("liblitgl.so"),
            "no soname:\n{text}"
        );
    }
}

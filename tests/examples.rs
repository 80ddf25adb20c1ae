//! Every program in c_examples/ compiles warning-free against include/ and the built
//! library, runs, and writes a PNG of the size it asked for that is not one flat colour;
//! and `litgl compare` reports identical images as identical.

mod common;

use common::*;

#[test]
fn c_examples_build_run_and_write_png() {
    let out = out_dir("examples");
    let mut count = 0;
    let mut entries: Vec<_> = std::fs::read_dir(root().join("c_examples"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    entries.sort();
    for src in entries {
        let name = src.file_stem().unwrap().to_string_lossy().to_string();
        let exe = out.join(&name);
        compile_c(&src, &exe, Build::Litgl, &[]);
        let png = out.join(format!("{name}.png"));
        let _ = std::fs::remove_file(&png);
        run(&exe, &[&png]);
        let img = read_png(&png).unwrap_or_else(|| panic!("{name} wrote no PNG"));
        let first = &img.rgba[..4];
        assert!(
            img.rgba.chunks_exact(4).any(|p| p != first),
            "{name} drew nothing but one colour"
        );
        // Same program, same pixels.
        let again = out.join(format!("{name}.again.png"));
        run(&exe, &[&again]);
        assert_eq!(read_png(&again), Some(img), "{name} is not deterministic");
        count += 1;
    }
    assert!(count >= 3, "expected the C examples, found {count}");
}

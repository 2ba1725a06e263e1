//! Scratch folders and small helpers shared by the test files.
#![allow(dead_code)]

/// A fresh folder for one test's files, removed when the test is done.
pub fn scratch(test: &str) -> lucent_file::Scratch {
    lucent_file::Scratch::new("lucent-texture", test).expect("create scratch dir")
}

/// Fixed precision with negative zero folded, so that snapshots are stable.
pub fn num(v: f32) -> String {
    let v = if v.abs() < 5e-7 { 0.0 } else { v };
    format!("{v:.4}")
}

pub fn assert_close(a: lucent_texture::glam::Vec4, b: lucent_texture::glam::Vec4, tol: f32, what: &str) {
    assert!((a - b).abs().max_element() <= tol, "{what}: {a} != {b} (tolerance {tol})");
}

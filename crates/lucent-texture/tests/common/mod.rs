//! Scratch folders and small helpers shared by the test files.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// A fresh folder for one test's files, under the system temp dir so that
/// parallel tests and parallel runs never share one; removed when dropped.
pub struct Scratch(PathBuf);

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        &self.0
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

pub fn scratch(test: &str) -> Scratch {
    let dir = std::env::temp_dir().join(format!("lucent-texture-{}-{test}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch dir");
    Scratch(dir)
}

/// Fixed precision with negative zero folded, so that snapshots are stable.
pub fn num(v: f32) -> String {
    let v = if v.abs() < 5e-7 { 0.0 } else { v };
    format!("{v:.4}")
}

pub fn assert_close(a: lucent_texture::glam::Vec4, b: lucent_texture::glam::Vec4, tol: f32, what: &str) {
    assert!((a - b).abs().max_element() <= tol, "{what}: {a} != {b} (tolerance {tol})");
}

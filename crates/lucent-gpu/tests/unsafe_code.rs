//! lucent-gpu denies `unsafe_code` instead of forbidding it, for one module
//! (`src/gl_seamless.rs`, see ARCHITECTURE.md). This keeps it at one: no
//! other source file of the crate may say `unsafe` or allow the lint.

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The lines of `text` that use `unsafe` or allow it, ignoring comments.
fn unsafe_lines(text: &str) -> Vec<(usize, String)> {
    text.lines()
        .enumerate()
        .filter(|(_, line)| {
            let code = line.split("//").next().unwrap_or("");
            code.split(|c: char| !(c.is_alphanumeric() || c == '_')).any(|w| w == "unsafe" || w == "unsafe_code")
        })
        .map(|(i, line)| (i + 1, line.trim().to_string()))
        .collect()
}

#[test]
fn only_the_gl_seamless_module_uses_unsafe() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    rust_files(&root.join("src"), &mut files);
    rust_files(&root.join("tests"), &mut files);
    assert!(files.len() > 10, "{files:?}");
    let mut found = Vec::new();
    for file in &files {
        let lines = unsafe_lines(&std::fs::read_to_string(file).unwrap());
        if file.ends_with("src/gl_seamless.rs") {
            assert!(!lines.is_empty(), "the module the exception is for says no `unsafe`: move the exception");
        } else if !file.ends_with("tests/unsafe_code.rs") {
            found.extend(lines.into_iter().map(|(n, l)| format!("{}:{n}: {l}", file.display())));
        }
    }
    assert!(found.is_empty(), "`unsafe` outside src/gl_seamless.rs:\n{}", found.join("\n"));
}

#[test]
fn the_scan_sees_unsafe_code_and_not_comments() {
    assert_eq!(unsafe_lines("fn f() { unsafe { g() } }").len(), 1);
    assert_eq!(unsafe_lines("#[allow(unsafe_code)]\nmod m;").len(), 1);
    assert!(unsafe_lines("// unsafe in a comment\nlet not_unsafe_x = 1;").is_empty());
}

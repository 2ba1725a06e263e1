//! Every committed fuzz input under `fuzz/regressions/TARGET/` and every
//! seed under `fuzz/seeds/TARGET/` runs through its target here, in the
//! normal test suite: an input that once crashed a target stays a test.
//! (A target panics on a crash, which fails this test and names the file.)

use std::path::Path;

fn inputs(folder: &str, target: &str) -> Vec<std::path::PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(folder).join(target);
    let Ok(entries) = std::fs::read_dir(&dir) else { return Vec::new() };
    let mut files: Vec<_> = entries.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.is_file()).collect();
    files.sort();
    files
}

#[test]
fn every_seed_and_regression_input_runs_through_its_target() {
    let mut ran = 0;
    for (target, run) in lucent_fuzz::TARGETS {
        let seeds = inputs("seeds", target);
        assert!(!seeds.is_empty(), "fuzz/seeds/{target} has no seed inputs; AFL++ needs at least one");
        for path in seeds.iter().chain(&inputs("regressions", target)) {
            let bytes = std::fs::read(path).unwrap();
            let outcome = std::panic::catch_unwind(|| run(&bytes));
            assert!(outcome.is_ok(), "{target} crashed on {}", path.display());
            ran += 1;
        }
    }
    eprintln!("{ran} fuzz inputs ran");
}

/// The seeds are what the fuzzer starts from: each must load (not only
/// fail to load cleanly), or the fuzzer starts from nothing valid.
#[test]
fn the_seeds_load() {
    use lucent_scene::{GltfOptions, MeshLimits, parse_gltf, parse_obj};
    for path in inputs("seeds", "obj") {
        parse_obj(&std::fs::read(&path).unwrap(), &path, &MeshLimits::default()).unwrap();
    }
    for path in inputs("seeds", "gltf") {
        parse_gltf(&std::fs::read(&path).unwrap(), &path, GltfOptions::default()).unwrap();
    }
    for target in ["png", "jpeg", "hdr", "cube_cross"] {
        for path in inputs("seeds", target) {
            let bytes = std::fs::read(&path).unwrap();
            lucent_texture::decode(&bytes, &path.display().to_string(), lucent_texture::Role::Color).unwrap();
        }
    }
}

/// Every target has its AFL++ harness, so `cargo xtask fuzz` can run it.
#[test]
fn every_target_has_an_afl_harness() {
    for (target, _) in lucent_fuzz::TARGETS {
        let bin = Path::new(env!("CARGO_MANIFEST_DIR")).join("afl/src/bin").join(format!("{target}.rs"));
        let text = std::fs::read_to_string(&bin).unwrap_or_else(|e| panic!("{}: {e}", bin.display()));
        assert!(text.contains(&format!("lucent_fuzz::{target}(data)")), "{}", bin.display());
    }
}

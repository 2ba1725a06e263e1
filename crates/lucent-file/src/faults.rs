//! Drives a writer into the faults where files are lost: a full device, a
//! file-size limit part-way, and a kill part-way. Every writer of lucent
//! (demo images, charts, goldens, caches, meshes, reports) has a test made
//! of one call to [`assert_writer_keeps_files`]; a project writing through
//! lucent-file can test its own writers the same way.
//!
//! The limit and the kill need a process of their own, so the test runs its
//! own test binary again, filtered to the one test, with an environment
//! variable that makes [`assert_writer_keeps_files`] act as the child: it
//! writes and exits instead of checking.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const ROLE: &str = "LUCENT_FAULT_ROLE";
const TARGET: &str = "LUCENT_FAULT_TARGET";
/// How many kills must land while a file is being written: one proves the
/// old file outlived a write cut short.
const CUT_SHORT: usize = 2;
const ROUNDS: usize = 120;

/// Asserts that `write` loses no file under faults.
///
/// `write(path, version)` writes version 0 or 1 of the writer's file to
/// `path` (a writer that names its files itself writes them in `path`'s
/// folder); the two must differ, so that a limit of half of version 1's
/// size cuts it part-way. `test` is this test's
/// name as the test binary knows it (`module::name` in a unit test, `name`
/// in an integration test).
///
/// Checked: a link to `/dev/full` is an error naming the link; under a
/// file-size limit (SIGXFSZ ignored) writing version 1 over version 0 is an
/// error and version 0 stays, with no temporary file left; killed at
/// varying moments while it rewrites the file over and over, the file is
/// always one of the two versions whole, never a mix or a truncation.
///
/// # Panics
///
/// On any of those, with what was found: it is a test.
pub fn assert_writer_keeps_files<T, E: std::fmt::Display>(
    test: &str,
    file_name: &str,
    write: impl Fn(&Path, u8) -> Result<T, E>,
) {
    if let Some(role) = std::env::var_os(ROLE) {
        child(&role.to_string_lossy(), write)
    }
    let dir = crate::Scratch::new("lucent-faults", &test.replace("::", "-")).expect("a scratch folder");
    let target = dir.join(file_name);
    let versions = [0, 1].map(|v| {
        write(&target, v).unwrap_or_else(|e| panic!("{test}: version {v} could not be written: {e}"));
        std::fs::read(&target).expect("the file just written")
    });
    assert_ne!(versions[0], versions[1], "{test}: the two versions must differ");
    assert!(versions[1].len() >= 64, "{test}: version 1 is {} bytes; make it at least 64", versions[1].len());

    // A full device behind a link: the error names the file asked for. In
    // a folder of its own, for writers that name their files themselves.
    let full = dir.join("full").join(file_name);
    std::fs::create_dir(dir.join("full")).expect("a folder");
    std::os::unix::fs::symlink("/dev/full", &full).expect("a link");
    match write(&full, 1) {
        Ok(_) => panic!("{test}: writing to /dev/full was reported as success"),
        Err(e) => assert!(e.to_string().contains(&*full.to_string_lossy()), "{test}: the error names no file: {e}"),
    }
    std::fs::remove_dir_all(dir.join("full")).expect("the link's folder");

    // A file-size limit of half of version 1, over version 0.
    write(&target, 0).unwrap_or_else(|e| panic!("{test}: {e}"));
    let limit = versions[1].len() / 2;
    let out = rerun(test, "limit", &target, &format!("prlimit --fsize={limit}:{limit}"))
        .output()
        .expect("run the test binary again");
    let said = format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr));
    assert!(
        said.contains("fault child: failed"),
        "{test}: the child did not fail as it should ({:?}): {said}",
        out.status
    );
    assert_eq!(std::fs::read(&target).expect("the old file"), versions[0], "{test}: the old file changed");
    assert_eq!(strays(&dir), Vec::<PathBuf>::new(), "{test}: a temporary file is left after the error");

    // Killed part-way, again and again.
    let mut cut_short = 0;
    for round in 0..ROUNDS {
        let mut running = rerun(test, "loop", &target, "").stdout(Stdio::null()).spawn().expect("spawn");
        let start = Instant::now();
        let before = stamp(&target);
        while strays(&dir).is_empty() && stamp(&target) == before {
            assert!(start.elapsed() < Duration::from_secs(60), "{test}: the child never started writing");
            std::thread::sleep(Duration::from_micros(200));
        }
        // Varying moments into the loop's writes, 0 to 9 ms.
        std::thread::sleep(Duration::from_micros((round as u64 * 1_237) % 9_000));
        running.kill().expect("kill");
        running.wait().expect("wait");
        let now = std::fs::read(&target).expect("the file");
        assert!(
            now == versions[0] || now == versions[1],
            "{test}: killed in round {round}, the file is neither version whole ({} bytes)",
            now.len()
        );
        let left = strays(&dir);
        if !left.is_empty() {
            cut_short += 1;
            for path in left {
                let _ = std::fs::remove_file(path);
            }
        }
        if cut_short >= CUT_SHORT {
            eprintln!("{test}: {} kills, {cut_short} of them during a write; the file was whole after each", round + 1);
            return;
        }
    }
    panic!("{test}: in {ROUNDS} kills only {cut_short} landed during a write; the check proved nothing");
}

/// A well-mixed hash of `k` (a known integer mix): noise-like bytes for a
/// test's file, so that a compressed format (PNG) stays large.
pub fn noise(k: u32) -> u32 {
    let mut h = k;
    h ^= h >> 16;
    h = h.wrapping_mul(0x7feb_352d);
    h ^= h >> 15;
    h = h.wrapping_mul(0x846c_a68b);
    h ^ (h >> 16)
}

/// The child's half: `limit` writes version 1 once and says how it went;
/// `loop` rewrites the file with the two versions in turn until killed.
fn child<T, E: std::fmt::Display>(role: &str, write: impl Fn(&Path, u8) -> Result<T, E>) -> ! {
    let target = PathBuf::from(std::env::var_os(TARGET).expect("the parent names the file"));
    match role {
        "limit" => match write(&target, 1) {
            Ok(_) => println!("fault child: wrote"),
            Err(e) => println!("fault child: failed: {e}"),
        },
        _ => {
            // Version 1 first: the file holds version 0, so the parent sees
            // the loop start.
            for k in 1.. {
                if let Err(e) = write(&target, (k % 2) as u8) {
                    println!("fault child: failed: {e}");
                    break;
                }
            }
        }
    }
    std::process::exit(0)
}

/// This test binary again, filtered to `test`, as the child in `role`,
/// under `prefix` (a command such as `prlimit`) with SIGXFSZ ignored.
fn rerun(test: &str, role: &str, target: &Path, prefix: &str) -> Command {
    let exe = std::env::current_exe().expect("the test binary");
    let mut c = Command::new("sh");
    c.arg("-c")
        .arg(format!(
            "trap '' XFSZ; exec {prefix} \"$0\" --exact \"$1\" --nocapture --test-threads=1 --include-ignored"
        ))
        .arg(exe)
        .arg(test)
        .env(ROLE, role)
        .env(TARGET, target);
    c
}

/// lucent-file's temporary files in the folder and below it (a writer may
/// write other files beside the target: a chart's SVG and CSV, a report's
/// copies), as paths.
fn strays(dir: &Path) -> Vec<PathBuf> {
    let mut found = Vec::new();
    for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
        let path = entry.path();
        if path.is_dir() {
            found.extend(strays(&path));
        } else if entry.file_name().to_string_lossy().ends_with(crate::write::TEMPORARY) {
            found.push(path);
        }
    }
    found
}

/// What changes when a file is written in place or replaced.
fn stamp(path: &Path) -> Option<(u64, u64, std::time::SystemTime)> {
    use std::os::unix::fs::MetadataExt;
    let m = std::fs::metadata(path).ok()?;
    Some((m.ino(), m.len(), m.modified().ok()?))
}

//! The writer and the reader driven where files go wrong: a full device, a
//! file-size limit, a signal part-way, links, folders, pipes and endless
//! devices.

use lucent_file::{FileError, read_bounded, write_atomically};

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

/// A fresh folder for one test's files, removed when the test is done.
fn folder(test: &str) -> lucent_file::Scratch {
    lucent_file::Scratch::new("lucent-file", test).expect("create scratch dir")
}

/// The folder's entries other than `keep`: stray temporary files.
fn others(dir: &Path, keep: &[&str]) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !keep.contains(&n.as_str()))
        .collect()
}

#[test]
fn a_file_is_written_and_replaced_whole() {
    let dir = folder("replace");
    let path = dir.join("a.csv");
    write_atomically(&path, |w| w.write_all(b"first")).unwrap();
    write_atomically(&path, |w| w.write_all(b"second")).unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"second");
    assert!(others(&dir, &["a.csv"]).is_empty(), "no temporary file is left");
}

#[test]
fn a_failed_write_leaves_the_old_file_and_no_temporary_one() {
    let dir = folder("fail");
    let path = dir.join("a.png");
    std::fs::write(&path, b"the good image").unwrap();
    let e = write_atomically(&path, |w| {
        w.write_all(&[7; 100_000])?;
        Err(std::io::Error::other("the encoder gave up"))
    })
    .unwrap_err();
    assert!(matches!(&e, FileError::Write { path: p, .. } if p == &path), "{e}");
    assert_eq!(std::fs::read(&path).unwrap(), b"the good image");
    assert!(others(&dir, &["a.png"]).is_empty(), "the temporary file is removed: {:?}", others(&dir, &["a.png"]));
}

/// `/dev/full` answers every write with ENOSPC, as a full disk does; the
/// bytes wait in the buffered writer until its flush, the error most
/// programs drop.
#[test]
fn a_full_device_behind_a_link_is_an_error() {
    let dir = folder("full");
    let path = dir.join("x.png");
    std::os::unix::fs::symlink("/dev/full", &path).unwrap();
    let e = write_atomically(&path, |w| w.write_all(b"small")).unwrap_err();
    let FileError::Write { source, .. } = &e else { panic!("{e}") };
    assert_eq!(source.raw_os_error(), Some(28), "ENOSPC: {e}");
    assert!(std::fs::symlink_metadata(&path).unwrap().file_type().is_symlink(), "the link stays");
}

#[test]
fn a_link_to_a_file_replaces_the_file_and_keeps_the_link() {
    let dir = folder("link");
    let real = dir.join("real.png");
    std::fs::write(&real, b"old").unwrap();
    let link = dir.join("link.png");
    std::os::unix::fs::symlink("real.png", &link).unwrap();
    write_atomically(&link, |w| w.write_all(b"new")).unwrap();
    assert_eq!(std::fs::read(&real).unwrap(), b"new");
    assert!(std::fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
}

#[test]
fn a_folder_or_a_missing_folder_is_an_error_naming_it() {
    let dir = folder("dirs");
    let e = write_atomically(&dir, |w| w.write_all(b"x")).unwrap_err();
    assert!(matches!(e, FileError::Folder { .. }), "{e}");
    let missing = dir.join("no/such/folder/a.png");
    let e = write_atomically(&missing, |w| w.write_all(b"x")).unwrap_err();
    assert!(e.to_string().contains("no/such/folder/a.png"), "{e}");
}

/// The child half of the two tests below (run by them, with a limit or a
/// signal): writes 8 MB in 64 KB pieces to the file `LUCENT_FILE_CHILD` names,
/// resting `LUCENT_FILE_REST_MS` between pieces.
#[test]
#[ignore = "run by the file-size and signal tests in a child process"]
fn child_writes_eight_megabytes() {
    let path = PathBuf::from(std::env::var_os("LUCENT_FILE_CHILD").expect("the parent names the file"));
    let rest: u64 = std::env::var("LUCENT_FILE_REST_MS").ok().and_then(|v| v.parse().ok()).unwrap_or(0);
    let result = write_atomically(&path, |w| {
        for _ in 0..128 {
            w.write_all(&[1; 65536])?;
            std::thread::sleep(Duration::from_millis(rest));
        }
        Ok(())
    });
    match result {
        Ok(()) => println!("child: wrote"),
        Err(e) => {
            println!("child: {e}");
            std::process::exit(2)
        }
    }
}

fn child(path: &Path, rest_ms: u64, shell_prefix: &str) -> Command {
    let exe = std::env::current_exe().unwrap();
    let mut c = Command::new("sh");
    c.arg("-c")
        .arg(format!("{shell_prefix} exec \"$0\" --exact child_writes_eight_megabytes --ignored --nocapture"))
        .arg(exe)
        .env("LUCENT_FILE_CHILD", path)
        .env("LUCENT_FILE_REST_MS", rest_ms.to_string());
    c
}

/// `ulimit -f` with SIGXFSZ ignored: `write` fails with EFBIG part-way.
#[test]
fn a_file_size_limit_is_an_error_and_the_old_file_stays() {
    let dir = folder("fsize");
    let path = dir.join("big.png");
    std::fs::write(&path, b"the good image").unwrap();
    // 1024-byte blocks: 1 MB of the 8 the child writes.
    let out = child(&path, 0, "ulimit -f 1024; trap '' XFSZ;").output().unwrap();
    let said = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(2), "the child reports the error: {said}");
    assert!(said.contains("File too large") && said.contains("big.png"), "{said}");
    assert_eq!(std::fs::read(&path).unwrap(), b"the good image");
    assert!(others(&dir, &["big.png"]).is_empty(), "{:?}", others(&dir, &["big.png"]));
}

/// Killed part-way (SIGKILL: no chance to clean up), the writer leaves the
/// old file whole; only its hidden temporary file remains.
#[test]
fn a_signal_during_the_write_leaves_the_old_file() {
    let dir = folder("signal");
    let path = dir.join("shot.png");
    std::fs::write(&path, b"the good image").unwrap();
    let mut running = child(&path, 5, "").spawn().unwrap();
    // Until the temporary file holds some of the 8 MB (about 0.6 s of writing).
    let start = std::time::Instant::now();
    while others(&dir, &["shot.png"]).is_empty() || temp_len(&dir) < 1 << 20 {
        assert!(start.elapsed() < Duration::from_secs(60), "the child never started writing");
        std::thread::sleep(Duration::from_millis(10));
    }
    running.kill().unwrap();
    running.wait().unwrap();
    assert_eq!(std::fs::read(&path).unwrap(), b"the good image");
    let left = others(&dir, &["shot.png"]);
    assert!(left.len() == 1 && left[0].starts_with(".shot.png.") && left[0].ends_with(".lucent-tmp"), "{left:?}");
}

fn temp_len(dir: &Path) -> u64 {
    others(dir, &["shot.png"]).iter().map(|n| std::fs::metadata(dir.join(n)).map(|m| m.len()).unwrap_or(0)).sum()
}

#[test]
fn a_file_over_the_bound_is_refused_before_it_is_read() {
    let dir = folder("large");
    let path = dir.join("huge.png");
    // Sparse: a 4 GB size without 4 GB on disk; reading it would take seconds.
    std::fs::File::create(&path).unwrap().set_len(4 << 30).unwrap();
    let start = std::time::Instant::now();
    let e = read_bounded(&path, 64 << 20).unwrap_err();
    assert!(start.elapsed() < Duration::from_millis(200), "refused from its size, not read");
    assert!(matches!(e, FileError::TooLarge { size, .. } if size == 4 << 30), "{e}");
}

#[test]
fn an_endless_device_is_cut_at_the_bound_and_a_pipe_is_read_once() {
    let e = read_bounded(Path::new("/dev/zero"), 1000).unwrap_err();
    assert!(matches!(e, FileError::TooLarge { size: 1001, limit: 1000, .. }), "{e}");

    let dir = folder("fifo");
    let fifo = dir.join("pipe");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::write(fifo, b"P6 through a pipe").unwrap())
    };
    assert_eq!(read_bounded(&fifo, 1000).unwrap(), b"P6 through a pipe");
    writer.join().unwrap();
}

#[test]
fn reading_a_folder_or_a_missing_file_is_an_error() {
    let dir = folder("read");
    assert!(matches!(read_bounded(&dir, 10), Err(FileError::Folder { .. })));
    let e = read_bounded(&dir.join("missing.obj"), 10).unwrap_err();
    assert!(matches!(&e, FileError::Read { source, .. } if source.kind() == std::io::ErrorKind::NotFound), "{e}");
}

/// What a user reads, for each error.
#[test]
fn the_messages_name_the_file_and_what_to_do() {
    let messages = [
        FileError::Write { path: "out/x.png".into(), source: std::io::Error::from_raw_os_error(28) },
        FileError::Read { path: "sky.hdr".into(), source: std::io::Error::from_raw_os_error(2) },
        FileError::TooLarge { path: "sky.hdr".into(), size: 1 << 30, limit: 256 << 20 },
        FileError::Folder { path: "out".into() },
    ]
    .map(|e| e.to_string())
    .join("\n");
    insta::assert_snapshot!(messages);
}

/// The temporary name is longer than the target's: a target named at the
/// 255-byte limit must still be written.
#[test]
fn a_name_at_the_length_limit_is_written() {
    let dir = folder("long");
    let name = format!("{}.png", "é".repeat(125));
    assert_eq!(name.len(), 254);
    write_atomically(&dir.join(&name), |w| w.write_all(b"x")).unwrap();
    assert_eq!(std::fs::read(dir.join(&name)).unwrap(), b"x");
}

/// Version `v` of a 20 KB file: different bytes for each version.
fn version(v: u8) -> Vec<u8> {
    (0..20_000u32).map(|i| (i % 251) as u8 ^ (v * 0x5a)).collect()
}

/// The fault check on lucent-file's own writer.
#[test]
fn the_writer_keeps_files_under_every_fault() {
    lucent_file::faults::assert_writer_keeps_files("the_writer_keeps_files_under_every_fault", "x.bin", |path, v| {
        write_atomically(path, |w| w.write_all(&version(v)))
    });
}

/// The check itself, on a writer that writes in place: the limit leaves
/// half a file, which it must catch.
#[test]
#[should_panic(expected = "the old file changed")]
fn the_fault_check_catches_a_writer_that_writes_in_place() {
    lucent_file::faults::assert_writer_keeps_files(
        "the_fault_check_catches_a_writer_that_writes_in_place",
        "x.bin",
        |path, v| std::fs::write(path, version(v)).map_err(|e| format!("{}: {e}", path.display())),
    );
}

/// The check on a writer that is atomic except while it is killed: a kill
/// part-way leaves half a file, which it must catch.
#[test]
#[should_panic(expected = "neither version whole")]
fn the_fault_check_catches_a_writer_killed_part_way() {
    lucent_file::faults::assert_writer_keeps_files(
        "the_fault_check_catches_a_writer_killed_part_way",
        "x.bin",
        |path, v| {
            if std::env::var("LUCENT_FAULT_ROLE").as_deref() == Ok("loop") {
                std::fs::write(path, version(v)).map_err(|e| format!("{}: {e}", path.display()))
            } else {
                write_atomically(path, |w| w.write_all(&version(v))).map_err(|e| e.to_string())
            }
        },
    );
}

//! What the demo binaries write, where writing goes wrong: a full device, a
//! file-size limit, a closed pipe, a failing standard output or error, a
//! read-only file and an over-long name. Every failure is a message and exit
//! status 2 (a gone reader is a quiet exit), never a panic, never "wrote".

use std::path::Path;
use std::process::{Command, Output, Stdio};

const DIFFUSE: &str = env!("CARGO_BIN_EXE_diffuse");

/// A fresh folder for one test's files, removed when the test is done.
fn folder(test: &str) -> lucent_file::Scratch {
    lucent_file::Scratch::new("lucent-output", test).expect("create scratch dir")
}

fn said(out: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr))
}

fn no_panic(out: &Output) {
    assert!(!said(out).contains("panicked") && out.status.code() != Some(101), "{}", said(out));
}

fn dev_full() -> std::fs::File {
    std::fs::OpenOptions::new().write(true).open("/dev/full").expect("Linux's /dev/full")
}

/// A headless render of 64x64 to `out`, with `shell` run before it.
fn render(out: &Path, shell: &str) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!("{shell} exec \"$0\" --size 64x64 --out \"$1\""))
        .arg(DIFFUSE)
        .arg(out)
        .env_remove("DISPLAY")
        .output()
        .unwrap()
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_full_disk_is_an_error_not_wrote() {
    let dir = folder("full");
    let out = dir.join("x.png");
    std::os::unix::fs::symlink("/dev/full", &out).unwrap();
    let o = render(&out, "");
    no_panic(&o);
    assert_eq!(o.status.code(), Some(2), "{}", said(&o));
    let text = said(&o);
    assert!(text.contains("x.png") && text.contains("No space left on device") && !text.contains("wrote"), "{text}");
}

#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_file_size_limit_leaves_the_old_image() {
    let dir = folder("fsize");
    let out = dir.join("x.png");
    // A good image first, then the same render under a 1-block limit
    // (a 64x64 PNG is several blocks), SIGXFSZ ignored so write says EFBIG.
    let o = render(&out, "");
    assert!(o.status.success(), "{}", said(&o));
    let good = std::fs::read(&out).unwrap();
    assert!(good.len() > 1024, "the image is larger than the limit below: {} bytes", good.len());
    let o = render(&out, "ulimit -f 1; trap '' XFSZ;");
    no_panic(&o);
    assert_eq!(o.status.code(), Some(2), "{}", said(&o));
    assert!(said(&o).contains("File too large") && said(&o).contains("x.png"), "{}", said(&o));
    assert_eq!(std::fs::read(&out).unwrap(), good, "the old image is intact");
    let left: Vec<_> = std::fs::read_dir(&*dir).unwrap().map(|e| e.unwrap().file_name()).collect();
    assert_eq!(left, ["x.png"], "no temporary file is left");
}

/// `--knobs | head -1` and `--help | true`: the reader is gone before a
/// byte is written (a pipe whose read end is closed), and the demo ends
/// quietly with status 0, as `rg` and `git` do.
#[test]
fn a_closed_pipe_ends_quietly() {
    for arg in ["--knobs", "--help"] {
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let o = Command::new(DIFFUSE).arg(arg).stdout(writer).stderr(Stdio::piped()).output().unwrap();
        no_panic(&o);
        assert!(o.status.success() && o.stderr.is_empty(), "{arg}: {:?} {}", o.status, said(&o));
    }
}

/// `--knobs > /dev/full`: status 2 and a message naming standard output.
#[test]
fn a_full_standard_output_is_status_2() {
    let o = Command::new(DIFFUSE).arg("--knobs").stdout(dev_full()).stderr(Stdio::piped()).output().unwrap();
    no_panic(&o);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("cannot write to standard output") && err.contains("No space left"), "{err}");
}

/// An error with standard error on `/dev/full` still exits 2, unsaid.
#[test]
fn a_full_standard_error_does_not_panic() {
    let o =
        Command::new(DIFFUSE).args(["--set", "bogus=1"]).stdout(Stdio::piped()).stderr(dev_full()).output().unwrap();
    assert_eq!(o.status.code(), Some(2), "{:?}", o.status);
    assert!(o.stdout.is_empty());
}

/// Found before rendering: the binary asks for a GPU backend that does not
/// exist here, so it would fail on the adapter if it got that far.
#[test]
fn a_read_only_file_and_a_long_name_are_refused_before_rendering() {
    let dir = folder("before");
    let locked = dir.join("locked.png");
    std::fs::write(&locked, b"keep me").unwrap();
    let mut perms = std::fs::metadata(&locked).unwrap().permissions();
    perms.set_readonly(true);
    std::fs::set_permissions(&locked, perms).unwrap();
    let long = dir.join(format!("{}.png", "x".repeat(300)));
    for (out, says) in [(&locked, "read-only"), (&long, "longer than the 255 bytes")] {
        let o = Command::new(DIFFUSE).arg("--out").arg(out).env("WGPU_BACKEND", "metal").output().unwrap();
        no_panic(&o);
        assert_eq!(o.status.code(), Some(2));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(says) && !err.contains("adapter") && !err.contains("backend"), "{err}");
    }
    assert_eq!(std::fs::read(&locked).unwrap(), b"keep me");
}

/// The projector's `image_file` is read once (it was read twice: a FIFO hung
/// and `/dev/stdin` failed as "not a PNG"), and a file named like a pattern
/// is that file, not the pattern.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn a_slide_from_standard_input_and_a_file_named_like_a_pattern() {
    let dir = folder("slide");
    // A plain red slide, written by lucent-eval's writer.
    let red = image::RgbaImage::from_pixel(16, 16, image::Rgba([255, 0, 0, 255]));
    lucent_eval::write_png(&dir.join("checker"), &red).unwrap();
    let projector = env!("CARGO_BIN_EXE_projector");
    let run = |set: &str, stdin: Stdio, out: &str| {
        Command::new(projector)
            .args(["--size", "64x64", "--set", set, "--out", out])
            .current_dir(&*dir)
            .stdin(stdin)
            .env_remove("DISPLAY")
            .output()
            .unwrap()
    };
    let piped = run("image_file=/dev/stdin", std::fs::File::open(dir.join("checker")).unwrap().into(), "stdin.png");
    assert!(piped.status.success(), "{}", said(&piped));
    let file = run("image_file=checker", Stdio::null(), "file.png");
    assert!(file.status.success(), "{}", said(&file));
    let pattern = run("image=checker", Stdio::null(), "pattern.png");
    assert!(pattern.status.success(), "{}", said(&pattern));
    let read = |name: &str| image::open(dir.join(name)).unwrap().to_rgba8();
    assert_eq!(read("stdin.png"), read("file.png"), "the slide through standard input is the file's");
    let differ = read("file.png").pixels().zip(read("pattern.png").pixels()).filter(|(a, b)| a != b).count();
    assert!(differ > 64 * 64 / 20, "the red file is not the checker pattern: {differ} pixels differ");
}

/// Out of memory under an address-space limit: wherever it runs out (opening
/// the device, the device's memory, the staging buffer, the readback's
/// allocation, where it aborted), an error with status 2 that says so and
/// what to do, and no image; a limit that is enough renders. Where each
/// limit runs out moves from run to run, so the limits span the range.
#[test]
#[cfg_attr(lucent_skip_gpu, ignore = "LUCENT_SKIP_GPU=1")]
fn out_of_memory_is_an_error() {
    let dir = folder("memory");
    let out = dir.join("big.png");
    let mut ran_out = 0;
    for limit in ["1000000000", "1500000000", "1800000000", "2000000000"] {
        let _ = std::fs::remove_file(&out);
        let o = Command::new("prlimit")
            .arg(format!("--as={limit}"))
            .arg(DIFFUSE)
            .args(["--size", "8192x8192", "--out"])
            .arg(&out)
            .env_remove("DISPLAY")
            .output()
            .expect("prlimit (util-linux) runs");
        no_panic(&o);
        if o.status.success() {
            assert_eq!(image::image_dimensions(&out).unwrap(), (8192, 8192), "under {limit} bytes it rendered");
            continue;
        }
        assert_eq!(o.status.code(), Some(2), "under {limit} bytes: {:?} {}", o.status, said(&o));
        let err = String::from_utf8_lossy(&o.stderr);
        let oom = err.contains("out of memory") && err.contains("smaller --size");
        assert!(oom || err.contains("device was lost"), "under {limit} bytes: {err}");
        ran_out += usize::from(oom);
        assert!(!out.exists(), "nothing is written");
    }
    assert!(ran_out > 0, "at least one limit is said as out of memory");
}

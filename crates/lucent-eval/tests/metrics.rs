//! The metrics on images with known differences.

use image::{Rgba, RgbaImage};
use lucent_eval::{EvalError, Tolerance, check_golden, flip, psnr, rmse};

fn gradient(w: u32, h: u32, shift: u32) -> RgbaImage {
    RgbaImage::from_fn(w, h, |x, y| {
        let v = if (x + shift) / 8 % 2 == (y / 8) % 2 { 220 } else { 30 };
        Rgba([v, (x * 255 / w) as u8, (y * 255 / h) as u8, 255])
    })
}

#[test]
fn identical_images_have_zero_error() {
    let a = gradient(64, 64, 0);
    let r = flip(&a, &a).unwrap();
    assert_eq!(r.stats.mean, 0.0);
    assert_eq!(rmse(&a, &a).unwrap(), 0.0);
    assert!(psnr(&a, &a).unwrap().is_infinite());
}

#[test]
fn a_shifted_pattern_is_caught_by_the_percentile() {
    let a = gradient(64, 64, 0);
    let b = gradient(64, 64, 1);
    let s = flip(&a, &b).unwrap().stats;
    assert!(s.p99 > 0.5, "{s:?}");
    assert!(s.mean > 0.05, "{s:?}");
    assert!(s.mean <= s.p99 && s.p99 <= s.max);
}

#[test]
fn one_lsb_noise_is_small() {
    let a = gradient(64, 64, 0);
    let mut b = a.clone();
    for (i, p) in b.pixels_mut().enumerate() {
        let d: i16 = if i % 2 == 0 { 1 } else { -1 };
        for c in 0..3 {
            p[c] = (i16::from(p[c]) + d).clamp(0, 255) as u8;
        }
    }
    let s = flip(&a, &b).unwrap().stats;
    assert!(s.mean < Tolerance::default().mean, "{s:?}");
    let e = rmse(&a, &b).unwrap();
    assert!((e - 1.0 / 255.0).abs() < 1e-3, "{e}");
}

#[test]
fn sizes_must_match() {
    let err = flip(&gradient(8, 8, 0), &gradient(8, 9, 0)).err().unwrap();
    assert!(matches!(err, EvalError::SizeMismatch { expected: (8, 8), actual: (8, 9) }));
}

#[test]
fn a_mismatch_writes_the_actual_and_difference_images() {
    let dir = std::env::temp_dir().join(format!("lucent-eval-golden-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let reference = dir.join("pattern.png");
    gradient(32, 32, 0).save(&reference).unwrap();
    assert!(check_golden(&reference, &gradient(32, 32, 0), Tolerance::default()).is_ok());
    let err = check_golden(&reference, &gradient(32, 32, 3), Tolerance::default()).unwrap_err();
    assert!(matches!(err, EvalError::Mismatch { .. }), "{err}");
    assert!(dir.join("pattern-actual.png").exists());
    assert!(dir.join("pattern-difference.png").exists());
    let missing = check_golden(dir.join("none.png"), &gradient(32, 32, 0), Tolerance::default()).unwrap_err();
    assert!(matches!(missing, EvalError::MissingReference(_)));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn calibration_of_the_metrics() {
    // What typical differences score, so that tolerances can be read.
    let a = gradient(128, 128, 0);
    let noisy = |lsb: i16| {
        let mut b = a.clone();
        for (i, p) in b.pixels_mut().enumerate() {
            let d = if (i * 7919) % 3 == 0 { lsb } else { -lsb };
            for c in 0..3 {
                p[c] = (i16::from(p[c]) + d).clamp(0, 255) as u8;
            }
        }
        b
    };
    let mut s = String::new();
    for (name, b) in
        [("+-1 LSB", noisy(1)), ("+-2 LSB", noisy(2)), ("+-8 LSB", noisy(8)), ("shift 1 px", gradient(128, 128, 1))]
    {
        let f = flip(&a, &b).unwrap().stats;
        s += &format!(
            "{name:>10}: FLIP mean {:.4} p99 {:.4} | RMSE {:.5} | PSNR {:.1} dB\n",
            f.mean,
            f.p99,
            rmse(&a, &b).unwrap(),
            psnr(&a, &b).unwrap()
        );
    }
    insta::assert_snapshot!(s);
}

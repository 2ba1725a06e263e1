//! lucent-eval's writers (charts with their SVG and CSV, PNG images such as
//! goldens and their difference maps) under a full device, a file-size
//! limit and a kill part-way: no file lost, no failure passing for success.

use lucent_eval::{Sweep, write_chart, write_png};
use lucent_file::faults::assert_writer_keeps_files;

/// Version `v` of a chart named by the file's stem, in the file's folder.
fn chart(path: &std::path::Path, v: u8) -> Result<(), lucent_eval::EvalError> {
    let name = path.file_stem().unwrap().to_string_lossy();
    let mut sweep = Sweep::new(&name, "a chart written under faults", "error", "time");
    for k in 0..(3 + 3 * v as usize) {
        sweep.push(format!("q={k}"), &[], 1.0 + k as f64, 0.5 / (1.0 + k as f64));
    }
    write_chart(&sweep, path.parent().unwrap()).map(drop)
}

#[test]
fn a_chart_is_never_lost() {
    assert_writer_keeps_files("a_chart_is_never_lost", "speed.png", chart);
}

#[test]
fn a_png_is_never_lost() {
    assert_writer_keeps_files("a_png_is_never_lost", "golden.png", |path, v| {
        // Noise-like pixels: the PNG stays large, and the limit cuts its image data.
        let image = image::RgbImage::from_fn(96, 96, |x, y| {
            let h = lucent_file::faults::noise(x + 96 * y + 9216 * v as u32);
            image::Rgb([(h >> 8) as u8, (h >> 16) as u8, (h >> 24) as u8])
        });
        write_png(path, &image)
    });
}

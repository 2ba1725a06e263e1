//! The `reflection` demo's live cube map against lucent-reference's
//! ray-traced mirror in the same room: face sizes 32 to 1024, with and
//! without parallax correction against the room's box, for the mirror at
//! the room's centre and off-centre (near two walls, where parallax shows).
//!
//! The GPU renders the demo itself (six face passes, then the mirror);
//! the reference traces the same scene with the sphere as
//! `Surface::Mirror`, without shadows (the forward pass has none). The
//! error is the FLIP mean over the sphere's pixels, as in the `mirror`
//! sweep; the cost is the sum of the demo's passes' median GPU times (the
//! six faces and the main pass), timed in interleaved rounds.

use super::interleaved_times;
use super::mirror::{SIZE, sphere_flip};
use glam::Vec3;
use lucent_eval::Sweep;
use lucent_gpu::GpuContext;
use lucent_lecture::{Reflection, knobs_for, render_image};

/// Face sizes swept.
pub const FACE_SIZES: [u32; 6] = [32, 64, 128, 256, 512, 1024];
/// The off-centre placement: 2 from the +x wall and 2.5 from the -z wall,
/// with the orbit camera (3.4 behind it) still inside the room.
pub const OFF_CENTRE: Vec3 = Vec3::new(2.0, 0.0, -1.5);

/// The ray-traced view of the mirror at `at` and which pixels are the sphere.
fn reference(at: Vec3) -> Result<(image::RgbaImage, Vec<bool>), String> {
    let sets = [format!("mirror_x={}", at.x), format!("mirror_z={}", at.z)];
    let knobs = knobs_for::<Reflection>(&sets).map_err(|e| e.to_string())?;
    lucent_lecture::traced_reflection(&knobs, SIZE).map_err(|e| e.to_string())
}

/// One chart: the mirror at `at`, every face size, parallax off and on.
pub fn run(ctx: &GpuContext, name: &str, at: Vec3) -> Result<Sweep, String> {
    run_sizes(ctx, name, at, &FACE_SIZES)
}

/// [`run`] over the face sizes `sizes`. Each setting's error comes from
/// one frame; its cost is the sum of the demo's passes' median GPU times
/// over 5 frames, in [`INTERVAL_ROUNDS`](super::INTERVAL_ROUNDS) rounds
/// interleaved with the other settings.
pub fn run_sizes(ctx: &GpuContext, name: &str, at: Vec3, sizes: &[u32]) -> Result<Sweep, String> {
    let title = format!("reflection: live cube map vs ray-traced mirror at ({}, {}, {})", at.x, at.y, at.z);
    let mut sweep = Sweep::new(name, &title, "FLIP mean over the mirror", "6 face passes + main pass, 256x256");
    let (traced, mask) = reference(at)?;
    let settings: Vec<(&str, u32)> =
        ["off", "box"].into_iter().flat_map(|p| sizes.iter().map(move |&s| (p, s))).collect();
    let sets = |(parallax, size): (&str, u32)| {
        vec![
            format!("face_size={size}"),
            format!("parallax={parallax}"),
            format!("mirror_x={}", at.x),
            format!("mirror_z={}", at.z),
            "animate=false".into(),
            "update=every-frame".into(),
        ]
    };
    let render = |setting: (&str, u32), frames: u32| {
        let knobs = knobs_for::<Reflection>(&sets(setting)).map_err(|e| e.to_string())?;
        render_image::<Reflection>(ctx, &knobs, (SIZE, SIZE), frames).map_err(|e| e.to_string())
    };
    let times = interleaved_times(settings.len(), |i| {
        let (_, times, passes) = render(settings[i], 5)?;
        let ms: f64 = passes.iter().filter_map(|p| times.pass_median_ms(p)).sum();
        if ms > 0.0 { Ok(ms) } else { times.median_ms().ok_or_else(|| "no frame time".to_string()) }
    })?;
    let counting = super::counting_context()?;
    for (&(parallax, size), ms) in settings.iter().zip(times) {
        let (gpu, _, _) = render((parallax, size), 1)?;
        let error = sphere_flip(&traced, &gpu, &mask)?;
        let label = if parallax == "box" { format!("{size} box") } else { format!("{size}") };
        sweep.push(label, &[("face_size", size.to_string()), ("parallax", parallax.to_string())], ms, error);
        sweep.set_last_ops(super::frame_ops::<Reflection>(&counting, &sets((parallax, size)), SIZE, 2)?);
    }
    Ok(sweep)
}

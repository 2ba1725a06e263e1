//! The `reflection` demo's live cube map against its ground truth:
//! lucent-reference traces the same room with the sphere as a true mirror
//! (`Surface::Mirror`, no shadows, as the forward pass has none), and the
//! error is the FLIP mean over the mirror's pixels. The reflection and
//! mirror charts and automatic quality all measure with these.

use crate::{Demo, DemoError, Knobs, Quality, QualitySpace, Reflection, ReflectionKnobs, render_image};
use glam::{DVec2, Vec3};
use image::RgbaImage;
use lucent_gpu::GpuContext;
use lucent_reference::{CameraRays, RenderSettings, Uniform, glam::DVec3, render};
use lucent_scene::Camera;
use std::cell::RefCell;

/// Which of `size` x `size` pixels seen by `camera` look at the sphere
/// of `radius` at `centre`, well inside its silhouette (95% of the radius,
/// so that edge pixels, which mix the mirror and what is behind it, do not
/// count).
pub fn sphere_mask(camera: &Camera, size: u32, centre: Vec3, radius: f32) -> Result<Vec<bool>, DemoError> {
    let rays = CameraRays::new(camera, size, size, None)?;
    let (c, r) = (centre.as_dvec3(), f64::from(radius));
    Ok((0..size * size)
        .map(|i| {
            let (o, d) = rays.world_ray(f64::from(i % size) + 0.5, f64::from(i / size) + 0.5, DVec2::ZERO);
            let along = (c - o).dot(d);
            along > 0.0 && ((c - o) - d * along).length() < 0.95 * r
        })
        .collect())
}

/// FLIP mean of `gpu` against `reference` over the `mask` pixels: the GPU's
/// pixels pasted into the reference where the mask is set, the image's
/// FLIP mean divided by the masked fraction.
pub fn masked_flip(reference: &RgbaImage, gpu: &RgbaImage, mask: &[bool]) -> Result<f64, DemoError> {
    let width = reference.width();
    let mut pasted = reference.clone();
    for (i, (p, &m)) in pasted.pixels_mut().zip(mask).enumerate() {
        if m {
            *p = *gpu.get_pixel(i as u32 % width, i as u32 / width);
        }
    }
    let covered = mask.iter().filter(|&&m| m).count() as f64 / mask.len().max(1) as f64;
    let stats = lucent_eval::flip(reference, &pasted)?.stats;
    Ok(f64::from(stats.mean) / covered.max(1e-9))
}

/// The demo's first-frame camera for the mirror at `at` (the orbit circles
/// the mirror).
pub fn reflection_camera(at: Vec3) -> Camera {
    let mut camera = Reflection::initial_view().camera(1.0);
    camera.frame.origin += at;
    camera
}

/// The traced first frame of the room of `knobs` at `size`, and which
/// pixels are the mirror.
pub fn traced_reflection(knobs: &Knobs, size: u32) -> Result<(RgbaImage, Vec<bool>), DemoError> {
    traced_reflection_at(knobs, size, 0)
}

/// Frames over which an animated room's reflection is judged: a whole
/// cycle of the slowest update rate automatic quality sweeps (every 8th).
pub const REFLECTION_FRAMES: u32 = 8;

/// [`traced_reflection`] at the demo's frame `frame`, the room's contents
/// where the demo has moved them by then (`Reflection::time_of_frame`).
pub fn traced_reflection_at(knobs: &Knobs, size: u32, frame: u64) -> Result<(RgbaImage, Vec<bool>), DemoError> {
    let knobs: ReflectionKnobs = knobs.typed();
    let at = Reflection::mirror_at(&knobs);
    let t = if knobs.animate { Reflection::time_of_frame(frame) } else { 0.0 };
    let mut scene = Reflection::scene(t, at, false);
    let mirror = scene.objects[scene.objects.len() - 1].mesh;
    crate::user_files::put_model(&mut scene, &knobs.model, &[mirror])?;
    scene.camera = reflection_camera(at);
    let settings = RenderSettings { shadows: false, max_depth: 2, ..RenderSettings::new(size, size) };
    let image = render(&scene, &settings, &Uniform(DVec3::ZERO))?.to_srgb8();
    Ok((image, sphere_mask(&scene.camera, size, at, crate::MIRROR_RADIUS)?))
}

/// The error of the demo's first frame for `knobs` against `traced`.
pub fn reflection_error(ctx: &GpuContext, knobs: &Knobs, traced: &(RgbaImage, Vec<bool>)) -> Result<f64, DemoError> {
    let size = (traced.0.width(), traced.0.height());
    let (gpu, _, _) = render_image::<Reflection>(ctx, knobs, size, 1)?;
    masked_flip(&traced.0, &gpu, &traced.1)
}

/// The error of each of the demo's frames 0 to `traced.len() - 1` against
/// the traced room at that frame (`traced[k]` from
/// [`traced_reflection_at`]): with the faces redrawn every Nth frame, the
/// frames between see a cube some frames old while the room moves on.
/// Their mean is an update rate's error.
pub fn reflection_frame_errors(
    ctx: &GpuContext,
    knobs: &Knobs,
    traced: &[(RgbaImage, Vec<bool>)],
) -> Result<Vec<f64>, DemoError> {
    let Some(first) = traced.first() else { return Ok(Vec::new()) };
    let size = (first.0.width(), first.0.height());
    let errors = RefCell::new(Vec::with_capacity(traced.len()));
    crate::headless::render_frames::<Reflection>(ctx, knobs, size, traced.len() as u32, |k, target| {
        let gpu = lucent_gpu::read_texture_rgba8(ctx, &target.color)?;
        let (image, mask) = &traced[k as usize];
        errors.borrow_mut().push(masked_flip(image, &gpu, mask)?);
        Ok(())
    })?;
    Ok(errors.into_inner())
}

/// Whether the room of `knobs` moves: what decides how automatic quality
/// judges the reflection.
fn animated(knobs: &Knobs) -> bool {
    knobs.typed::<ReflectionKnobs>().animate
}

/// Automatic quality's errors for the reflection: in a still room each
/// candidate's FLIP over the mirror against one traced frame; in a moving
/// room the mean over [`crate::REFLECTION_FRAMES`] frames against the room
/// traced at each (a stale cube is judged by the frames it serves).
pub fn reflection_quality_errors(ctx: &GpuContext, base: &Knobs, candidates: &[Knobs]) -> Result<Vec<f64>, DemoError> {
    if !animated(base) {
        let traced = traced_reflection(base, crate::QUALITY_SIZE)?;
        return candidates.iter().map(|k| reflection_error(ctx, k, &traced)).collect();
    }
    let traced: Vec<_> = (0..u64::from(crate::REFLECTION_FRAMES))
        .map(|k| traced_reflection_at(base, crate::QUALITY_SIZE, k))
        .collect::<Result<_, _>>()?;
    candidates
        .iter()
        .map(|k| {
            let errors = reflection_frame_errors(ctx, k, &traced)?;
            Ok(errors.iter().sum::<f64>() / errors.len().max(1) as f64)
        })
        .collect()
}

/// Automatic quality's cost for the reflection: in a moving room the mean
/// per frame over a whole update cycle after the first frame (which always
/// captures), so a capture every Nth frame costs a frame an Nth of it; in a
/// still room a frame's.
pub fn reflection_quality_cost(ctx: &GpuContext, knobs: &Knobs, size: (u32, u32)) -> Result<f64, DemoError> {
    if !animated(knobs) {
        return crate::auto::frame_ms::<Reflection>(ctx, knobs, size);
    }
    let (_, times, passes) = render_image::<Reflection>(ctx, knobs, size, crate::REFLECTION_FRAMES + 1)?;
    let gpu: Option<f64> = passes.iter().map(|p| times.pass_mean_per_frame_ms(p)).sum();
    gpu.or_else(|| times.median_ms()).ok_or(DemoError::Internal("a frame's render measured no time"))
}

/// `reflection`'s automatic quality: face size and parallax correction (the
/// reflection chart's settings), and in a moving room the update rate too,
/// whose error is temporal: each setting is judged over
/// [`REFLECTION_FRAMES`] frames against the room traced at each, and costed
/// per frame on average (a skipped capture costs nothing).
pub const REFLECTION_QUALITY: Quality =
    Quality { space: reflection_space, errors: reflection_quality_errors, cost: reflection_quality_cost };

fn reflection_space(knobs: &Knobs) -> QualitySpace {
    let parallax: &[&str] = &["parallax=off", "parallax=box"];
    let sizes = ["face_size=32", "face_size=64", "face_size=128", "face_size=256", "face_size=512", "face_size=1024"];
    let every = ["update=every-frame", "update=every-n update_every=2", "update=every-n update_every=4"];
    let updates = [every.as_slice(), &["update=every-n update_every=8"]].concat();
    match animated(knobs) {
        true => QualitySpace::grid(
            &[parallax, &sizes[1..5], &updates],
            "FLIP mean over the mirror against the traced room, over 8 frames of its motion",
        ),
        false => QualitySpace::grid(&[parallax, &sizes], "FLIP mean over the mirror against the traced room"),
    }
}

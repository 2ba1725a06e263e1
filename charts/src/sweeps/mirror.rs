//! The mirror cube map (the lecture's e-map shader and its "reflection
//! mapping" demo) against a ray-traced reflection of the same surroundings:
//! the cube map stores the surroundings as seen from one point, so a mirror
//! away from that point reflects them from the wrong place.
//!
//! The surroundings are coloured boxes and spheres about [`RADIUS`] from the
//! origin (none along +z, the way the mirror moves), lit by one directional
//! light and ambient, under a sky (the ray tracer's environment for rays
//! that leave). lucent-reference captures them into a cube map at the
//! origin: six 90-degree renders, one per face, by the face table of
//! `lucent_texture::CubeMap` (checked against `CubeMap::texel_direction` by
//! a test). Then for each offset `d` of the mirror sphere (radius
//! [`MIRROR_RADIUS`]) along +z, with the camera following it, the GPU draws
//! the scene with the sphere as `Model::MIRROR` reading the captured cube,
//! and lucent-reference ray-traces the same view with the sphere as
//! `Surface::Mirror` among the real geometry.
//!
//! The error is the FLIP mean over the sphere's pixels: the GPU's sphere
//! pasted into the reference image (so that only the sphere differs), the
//! whole-image FLIP mean divided by the fraction of pixels the sphere
//! covers (FLIP's filters reach a pixel or two past the silhouette, which
//! this counts as the sphere's). One line per cube face size: resolution
//! matters only where the mirror sits at the capture point; away from it
//! the parallax error, about `asin((d / R) sin(theta))` for a reflected ray
//! at angle `theta` from the offset, takes over whatever the face size. It
//! is a series chart rather than cost against error: the GPU cost of the
//! mirror does not depend on `d` or on the face size (the chart's title
//! gives the forward pass's median GPU time).

use crate::SeriesChart;
use glam::{DVec3, Mat3, Mat4, Quat, Vec3};
use image::RgbaImage;
use lucent_eval::FrameTimes;
use lucent_gpu::{ForwardRenderer, GpuContext, GpuTexture, PassTimer, RenderTarget};
use lucent_light::{EnvironmentFrame, Material, Model};
use lucent_reference::{Background, Environment, RenderSettings, render};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, WorldLight};
use lucent_texture::{CubeFace, CubeMap, Role, SamplerPreset, TexelFormat};

/// The surroundings' distance from the capture point.
pub const RADIUS: f32 = 10.0;
/// The mirror sphere's radius.
pub const MIRROR_RADIUS: f32 = 0.4;
/// The mirror's offsets from the capture point, in units of [`RADIUS`].
pub const OFFSETS: [f32; 6] = [0.0, 0.1, 0.25, 0.5, 1.0, 1.5];
/// Cube face sizes, one line each.
pub const FACE_SIZES: [u32; 3] = [32, 128, 512];
/// The rendered views' size.
pub const SIZE: u32 = 256;

/// The sky around everything: blue zenith, pale horizon, brown ground.
pub struct Sky;

impl Environment for Sky {
    fn radiance(&self, dir: DVec3) -> DVec3 {
        let e = dir.y;
        if e >= 0.0 {
            DVec3::new(0.85, 0.88, 0.9).lerp(DVec3::new(0.2, 0.4, 0.85), e.sqrt())
        } else {
            DVec3::new(0.45, 0.4, 0.35).lerp(DVec3::new(0.15, 0.12, 0.1), (-e).sqrt())
        }
    }
}

/// The surroundings, seen by `camera`: boxes and spheres about [`RADIUS`]
/// away in every direction but +z.
pub fn surroundings(camera: Camera) -> Scene {
    let r = RADIUS;
    let mut scene = Scene::new(camera);
    let cube = scene.add_mesh(Mesh::cube(0.4 * r));
    let ball = scene.add_mesh(Mesh::sphere(0.22 * r, 48, 24));
    let things = [
        (cube, Vec3::new(1.0, 0.0, 0.0), DVec3::new(0.9, 0.15, 0.1)),
        (cube, Vec3::new(-1.0, 0.15, 0.0), DVec3::new(0.15, 0.8, 0.2)),
        (cube, Vec3::new(0.0, -0.08, -1.0), DVec3::new(0.15, 0.3, 0.9)),
        (ball, Vec3::new(0.7, 0.33, -0.7), DVec3::new(0.95, 0.85, 0.1)),
        (ball, Vec3::new(-0.7, -0.28, -0.7), DVec3::new(0.85, 0.2, 0.8)),
        (cube, Vec3::new(0.75, -0.25, 0.6), DVec3::new(0.1, 0.8, 0.85)),
        (ball, Vec3::new(-0.75, 0.25, 0.6), DVec3::new(0.95, 0.5, 0.1)),
        (cube, Vec3::new(0.12, 1.0, -0.12), DVec3::new(0.9, 0.9, 0.9)),
        (cube, Vec3::new(-0.12, -1.0, 0.12), DVec3::new(0.3, 0.3, 0.3)),
    ]
    .map(|(mesh, at, colour)| (mesh, at * r, colour));
    for (i, (mesh, at, colour)) in things.into_iter().enumerate() {
        scene.objects.push(Object {
            mesh,
            transform: Mat4::from_rotation_translation(Quat::from_rotation_y(0.4 * i as f32), at),
            model: Model::DIFFUSE,
            material: Material::matte(colour),
            surface: Surface::Lit,
        });
    }
    scene.lights.push(WorldLight::directional(Vec3::new(0.4, 1.0, 0.3), Vec3::splat(0.8)));
    scene.ambient = Vec3::splat(0.3);
    scene
}

/// The 90-degree camera at the origin that sees `face` of a cube map: it
/// looks along the face's axis with +s to the *left* (the face table is
/// left-handed, a camera right-handed), so image column `i` is texel
/// column `size - 1 - i`.
pub fn face_camera(face: CubeFace) -> Camera {
    let (axis, right, down) = face.basis();
    let rotation = Quat::from_mat3(&Mat3::from_cols(-right, -down, -axis));
    let mut camera = Camera::looking_at(Vec3::ZERO, Vec3::NEG_Z, 1.0);
    camera.frame.rotation = rotation;
    camera.lens.fov_y = 90f32.to_radians();
    camera.lens.near = 0.05;
    camera
}

/// The surroundings captured by lucent-reference into a cube map at the
/// origin, `size` texels a face, linear half floats.
pub fn capture(size: u32) -> Result<CubeMap, String> {
    let settings =
        RenderSettings { background: Background::Environment, max_depth: 0, ..RenderSettings::new(size, size) };
    let faces = CubeFace::ALL
        .iter()
        .map(|&f| render(&surroundings(face_camera(f)), &settings, &Sky).map_err(|e| e.to_string()))
        .collect::<Result<Vec<_>, _>>()?;
    CubeMap::from_fn(format!("capture {size}"), size, TexelFormat::Rgba16Float, Role::Data, |f, x, y| {
        Vec3::from_array(faces[f.index() as usize].pixel(size - 1 - x, y)).extend(1.0)
    })
    .map_err(|e| e.to_string())
}

/// Where the mirror is at offset `d` (units of [`RADIUS`]).
pub fn mirror_centre(d: f32) -> Vec3 {
    Vec3::new(0.0, 0.0, d * RADIUS)
}

/// The camera that follows the mirror: a little above it and 1.6 behind.
pub fn view_camera(d: f32) -> Camera {
    let c = mirror_centre(d);
    let mut camera = Camera::looking_at(c + Vec3::new(0.3, 0.5, 1.6), c, 1.0);
    camera.lens.near = 0.05;
    camera
}

/// The surroundings with the mirror sphere at offset `d`.
pub fn mirror_scene(d: f32) -> Scene {
    let mut scene = surroundings(view_camera(d));
    let sphere = scene.add_mesh(Mesh::sphere(MIRROR_RADIUS, 128, 64));
    scene.objects.push(Object {
        mesh: sphere,
        transform: Mat4::from_translation(mirror_centre(d)),
        model: Model::MIRROR,
        material: Material::mirror(DVec3::ONE, EnvironmentFrame::World).expect("white"),
        surface: Surface::Mirror,
    });
    scene
}

/// Which pixels see the mirror sphere well inside its silhouette
/// (`lucent_lecture::sphere_mask` at [`SIZE`]).
pub fn sphere_mask(camera: &Camera, centre: Vec3, radius: f32) -> Result<Vec<bool>, String> {
    lucent_lecture::sphere_mask(camera, SIZE, centre, radius).map_err(|e| e.to_string())
}

/// Draws `scene` with `cube` as the environment `frames` times; the last
/// image and the frame times.
pub fn gpu_view(
    ctx: &GpuContext,
    scene: &Scene,
    cube: &CubeMap,
    frames: u32,
) -> Result<(RgbaImage, FrameTimes), String> {
    let err = |e: lucent_gpu::GpuError| e.to_string();
    let target = RenderTarget::new(ctx, SIZE, SIZE).map_err(err)?;
    let mut renderer = ForwardRenderer::new(ctx, target.format());
    renderer.prepare(ctx, scene).map_err(err)?;
    let texture = GpuTexture::from_cube(ctx, cube, &SamplerPreset::LINEAR_CLAMP).map_err(err)?;
    renderer.set_environment(ctx, &texture).map_err(err)?;
    let mut timer = PassTimer::new(ctx, 4);
    let mut times = FrameTimes::default();
    for _ in 0..frames.max(1) {
        let view = renderer.prepare(ctx, scene).map_err(err)?;
        let timed = timer
            .time_frame(ctx, |encoder, timer| {
                renderer.encode(&view, encoder, &target.color_view, &target.depth_view, timer.pass("forward"))
            })
            .map_err(err)?;
        times.push(timed.wall, &timed.passes);
    }
    Ok((lucent_gpu::read_texture_rgba8(ctx, &target.color).map_err(err)?, times))
}

/// The ray-traced view of the mirror at offset `d` among the real geometry.
pub fn traced_view(d: f32) -> Result<RgbaImage, String> {
    let settings =
        RenderSettings { background: Background::Environment, max_depth: 4, ..RenderSettings::new(SIZE, SIZE) };
    Ok(render(&mirror_scene(d), &settings, &Sky).map_err(|e| e.to_string())?.to_srgb8())
}

/// The FLIP mean over the sphere (see the module documentation).
pub fn sphere_flip(reference: &RgbaImage, gpu: &RgbaImage, mask: &[bool]) -> Result<f64, String> {
    lucent_lecture::masked_flip(reference, gpu, mask).map_err(|e| e.to_string())
}

/// `mirror`: the FLIP mean over the sphere against the mirror's offset,
/// one line per face size.
pub fn run(ctx: &GpuContext) -> Result<SeriesChart, String> {
    let mut series = Vec::new();
    let mut times = Vec::new();
    let references = OFFSETS.iter().map(|&d| traced_view(d)).collect::<Result<Vec<_>, _>>()?;
    for size in FACE_SIZES {
        let cube = capture(size)?;
        let mut points = Vec::new();
        for (&d, reference) in OFFSETS.iter().zip(&references) {
            let scene = mirror_scene(d);
            let (gpu, t) = gpu_view(ctx, &scene, &cube, 11)?;
            times.extend(t.pass_median_ms("forward").or(t.median_ms()));
            let mask = sphere_mask(&scene.camera, mirror_centre(d), MIRROR_RADIUS)?;
            if std::env::var_os("LUCENT_CHART_IMAGES").is_some() {
                let dir = std::path::Path::new("target/charts/mirror-views");
                let _ = std::fs::create_dir_all(dir);
                for (image, name) in [(&gpu, format!("gpu-{size}-d{d}.png")), (reference, format!("traced-d{d}.png"))] {
                    lucent_eval::write_png(&dir.join(name), image).map_err(|e| e.to_string())?;
                }
            }
            // d as written (0.1, not its f32 value 0.10000000149).
            points.push(((f64::from(d) * 1e4).round() / 1e4, sphere_flip(reference, &gpu, &mask)?));
        }
        series.push((format!("{size} px faces"), points));
    }
    let ms = lucent_eval::median_after_warmup(&times, 0).unwrap_or(f64::NAN);
    Ok(SeriesChart {
        name: "mirror".into(),
        title: format!("mirror: cube map captured at the origin vs ray-traced reflection (forward pass {ms:.2} ms)"),
        x_label: "mirror offset from the capture point / surroundings radius".into(),
        y_label: "FLIP mean over the mirror sphere".into(),
        series,
        log_y: true,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec2;
    use lucent_reference::CameraRays;

    /// Image pixel (size - 1 - x, y) of a face camera looks along the
    /// direction `CubeMap::texel_direction` gives texel (x, y).
    #[test]
    fn face_cameras_follow_the_documented_face_table() {
        let n = 8;
        let cube = CubeMap::from_fn("probe", n, TexelFormat::Rgba8, Role::Data, |_, _, _| glam::Vec4::ONE).unwrap();
        for face in CubeFace::ALL {
            let rays = CameraRays::new(&face_camera(face), n, n, None).unwrap();
            for y in 0..n {
                for x in 0..n {
                    let (_, dir) = rays.world_ray(f64::from(n - 1 - x) + 0.5, f64::from(y) + 0.5, DVec2::ZERO);
                    let want = cube.texel_direction(face, x, y).as_dvec3();
                    assert!((dir - want).length() < 1e-5, "{} texel ({x}, {y}): {dir} vs {want}", face.label());
                }
            }
        }
    }

    #[test]
    fn nothing_stands_in_the_mirror_s_way() {
        // The mirror moves along +z up to 1.5 R; every object keeps clear of it.
        let scene = surroundings(view_camera(0.0));
        for o in &scene.objects {
            let at = o.transform.w_axis.truncate();
            let off_axis = Vec3::new(at.x, at.y, 0.0).length();
            assert!(at.z < 0.0 || off_axis > MIRROR_RADIUS + 0.4 * RADIUS, "{at}");
        }
    }
}

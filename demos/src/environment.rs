//! What the environment-mapping demos (`envmap`, `fresnel`,
//! `glsldispersion`) share: the cube maps a `cubemap` knob chooses, the
//! skybox they are drawn on, and binding a cube to the forward pass once.
//!
//! The skybox is an inward-facing sphere centred on the eye, shaded by
//! `Model::Skybox` (the cube map looked up along the view ray, turned to the
//! world frame): since the lookup depends only on the direction, the sphere
//! can be any size between the near and far planes and behind the scene.

use crate::DemoError;
use crate::view::ForwardView;
use glam::{DVec3, Mat4, Vec3, Vec4};
use lucent_gpu::{GpuContext, GpuTexture};
use lucent_light::{ENV_FRAME_WORLD, Material, Model};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface};
use lucent_texture::{CubeFace, CubeMap, Role, SamplerPreset, TexelFormat, sky_cube};

/// Texels per face of the demos' cube maps.
pub const CUBE_SIZE: u32 = 256;

/// The cube maps a `cubemap` knob offers.
pub const CUBE_MAPS: &[&str] = &["sky", "faces", "checker"];

/// The cube map called `name`: `sky` (lucent-texture's labelled sky, one
/// hue per face over a sky gradient), `faces` (one solid colour per face,
/// the colours of lucent-reference's `FaceColors`), or `checker` (grey and
/// white squares, 8 a face edge, with no colour of its own, so that every
/// colour a material shows is its own).
pub fn environment_cube(name: &str) -> Result<CubeMap, DemoError> {
    let bad = |e: lucent_texture::TextureError| DemoError::Usage(e.to_string());
    match name {
        "faces" => {
            const FACES: [Vec3; 6] = [
                Vec3::new(0.9, 0.2, 0.2),
                Vec3::new(0.2, 0.9, 0.9),
                Vec3::new(0.2, 0.9, 0.2),
                Vec3::new(0.9, 0.2, 0.9),
                Vec3::new(0.2, 0.3, 0.9),
                Vec3::new(0.9, 0.8, 0.2),
            ];
            CubeMap::from_fn("faces", CUBE_SIZE, TexelFormat::Rgba8, Role::Color, |f: CubeFace, _, _| {
                FACES[f.index() as usize].extend(1.0)
            })
            .map_err(bad)
        }
        "checker" => {
            let cell = CUBE_SIZE / 8;
            CubeMap::from_fn("checker", CUBE_SIZE, TexelFormat::Rgba8, Role::Color, |_, x, y| {
                if (x / cell + y / cell).is_multiple_of(2) {
                    Vec4::new(0.9, 0.9, 0.9, 1.0)
                } else {
                    Vec4::new(0.05, 0.05, 0.05, 1.0)
                }
            })
            .map_err(bad)
        }
        _ => sky_cube(CUBE_SIZE).map_err(bad),
    }
}

/// How the demos read their cube maps: bilinear, level 0 (the models read
/// level 0; cube maps wrap seamlessly whatever the preset says).
pub const CUBE_PRESET: SamplerPreset = SamplerPreset::LINEAR_CLAMP;

/// A unit sphere whose triangles face inwards (each winding reversed, each
/// normal negated), so that the forward pass's back-face culling keeps the
/// inside.
pub fn inward_sphere() -> Mesh {
    let mut mesh = Mesh::sphere(1.0, 48, 24);
    for tri in mesh.indices.chunks_exact_mut(3) {
        tri.swap(1, 2);
    }
    for v in &mut mesh.vertices {
        v.normal = v.normal.map(|c| -c);
    }
    mesh.name = "inward sphere".into();
    mesh
}

/// Adds the skybox to `scene` and returns its object index.
pub fn add_skybox(scene: &mut Scene) -> usize {
    let mesh = scene.add_mesh(inward_sphere());
    scene.objects.push(Object {
        mesh,
        transform: Mat4::IDENTITY,
        model: Model::Skybox,
        material: Material::mirror(DVec3::ONE, ENV_FRAME_WORLD).expect("white is a valid tint"),
        surface: Surface::Lit,
    });
    scene.objects.len() - 1
}

/// The skybox's transform for `camera`: centred on the eye, with a radius
/// half way to the far plane (past every object of the demos, whose orbit
/// keeps far at 4 times the distance plus 10).
pub fn skybox_transform(camera: &Camera) -> Mat4 {
    let radius = 0.5 * (camera.lens.near + camera.lens.far);
    Mat4::from_scale_rotation_translation(Vec3::splat(radius), glam::Quat::IDENTITY, camera.frame.origin)
}

/// The cube map bound to a forward view, rebuilt only when the knob asking
/// for it changes.
#[derive(Default)]
pub(crate) struct BoundCube {
    bound: Option<(&'static str, GpuTexture)>,
}

impl BoundCube {
    /// Uploads and binds the cube map `name` (one of [`CUBE_MAPS`]) as the
    /// environment of every object of `view`, unless it already is. Call
    /// after [`ForwardView::prepare`].
    pub(crate) fn bind(
        &mut self,
        ctx: &GpuContext,
        view: &mut ForwardView,
        name: &'static str,
    ) -> Result<(), DemoError> {
        if self.bound.as_ref().is_some_and(|(n, _)| *n == name) {
            return Ok(());
        }
        let texture = GpuTexture::from_cube(ctx, &environment_cube(name)?, &CUBE_PRESET)?;
        view.renderer.set_environment(ctx, &texture)?;
        self.bound = Some((name, texture));
        Ok(())
    }
}

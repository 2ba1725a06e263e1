//! The `normalmap` demo (the lecture's Normal Mapping): a brick normal map
//! in tangent space, its rgb read as the normal and remapped from [0, 1] to
//! [-1, 1], on a sphere whose tangents come from MikkTSpace as glTF expects;
//! beside it the same sphere lit by its geometric normals.
//!
//! Only tangent-space maps are shown. An object-space map stores normals in
//! the object's own frame and would need the object-to-eye normal matrix in
//! the model, which lucent's models do not take (they see only eye-space
//! inputs); a tangent-space map needs only the interpolated tangent frame,
//! and it is what glTF and every baker produce.

use crate::user_files::ModelFile;
use crate::view::ForwardView;
use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4, Quat, Vec2, Vec3};
use lucent_gpu::{GpuContext, GpuTexture, TextureSlot, wgpu};
use lucent_light::{Material, Model, NormalMapGreen, NormalMapParams};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};
use lucent_texture::{SamplerPreset, Texture2d, brick};

/// A normal-mapped brick sphere (left) and the same sphere with the map at
/// strength 0, its geometric normals (right).
pub struct NormalMap {
    view: ForwardView,
    /// The albedo and normal map, uploaded once and bound to every object
    /// the renderer has seen.
    textures: Option<(GpuTexture, GpuTexture)>,
}

/// How both textures are read: trilinear and tiling, so the bricks stay
/// crisp up close and do not shimmer at the silhouette.
pub(crate) const PRESET: SamplerPreset = SamplerPreset::TRILINEAR_REPEAT;

impl NormalMap {
    /// The brick albedo (sRGB) and its tangent-space normal map (linear,
    /// OpenGL convention), 256x256 with their mip chains; the normal map's
    /// chain is renormalised.
    pub fn textures() -> Result<(Texture2d, Texture2d), DemoError> {
        let (albedo, normals) = brick(256)?;
        Ok((albedo.with_mips(), normals.with_mips()))
    }

    /// The sphere: the texture repeated 4 times around and twice from pole
    /// to pole (bricks about as tall as they are wide for their size), and
    /// tangents computed by MikkTSpace from those coordinates.
    pub fn mesh() -> Mesh {
        let mut sphere = Mesh::sphere(1.0, 96, 48);
        for v in &mut sphere.vertices {
            v.uv = (Vec2::from(v.uv) * Vec2::new(4.0, 2.0)).to_array();
        }
        sphere.compute_tangents();
        sphere
    }

    /// The material the knobs describe, at the given map strength.
    fn material(knobs: &NormalMapKnobs, strength: f64) -> Result<Material, DemoError> {
        let green = match knobs.green {
            GreenConvention::Directx => NormalMapGreen::DirectX,
            GreenConvention::Opengl => NormalMapGreen::OpenGl,
        };
        Material::normal_mapped(DVec3::ONE, DVec3::splat(0.35), knobs.exponent, NormalMapParams { strength, green })
            .map_err(DemoError::from)
    }

    /// The directional light the azimuth and elevation knobs point at.
    fn light(knobs: &NormalMapKnobs) -> WorldLight {
        let (az, el) = (knobs.light_azimuth.to_radians() as f32, knobs.light_elevation.to_radians() as f32);
        WorldLight::directional(Vec3::new(az.sin() * el.cos(), el.sin(), az.cos() * el.cos()), Vec3::ONE)
    }

    /// The scene for the given knobs: the mapped sphere, and with `compare`
    /// on `side` the geometric one to its right.
    pub fn scene(knobs: &NormalMapKnobs) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 6.0), Vec3::ZERO, 1.0));
        let sphere = scene.add_mesh(Self::mesh());
        let side = knobs.compare == Compare::Side;
        let spin = Quat::from_rotation_y(-0.5) * Quat::from_rotation_x(0.25);
        let at = |x: f32| Mat4::from_rotation_translation(spin, Vec3::new(x, 0.0, 0.0));
        let mapped = Self::material(knobs, knobs.strength)?;
        let x = if side { -1.15 } else { 0.0 };
        let object = |transform, material| Object::lit(sphere, transform, Model::NORMAL_MAPPED, material);
        scene.objects.push(object(at(x), mapped));
        if side {
            scene.objects.push(object(at(1.15), Self::material(knobs, 0.0)?));
        }
        scene.lights.push(Self::light(knobs));
        scene.ambient = Vec3::splat(0.08);
        crate::user_files::put_model(&mut scene, &knobs.model, &[sphere])?;
        Ok(scene)
    }
}

crate::knob_choice! {
    /// The `compare` knob: the geometric sphere beside the mapped one, or not.
    pub enum Compare { Side = "side", Off = "off" }
    /// The `green` knob: which way the map's green channel points.
    pub enum GreenConvention { Opengl = "opengl", Directx = "directx" }
}

crate::knob_table! {
    /// The `normalmap` demo's knobs.
    pub struct NormalMapKnobs {
        float strength(0.0, 1.0, 0.1, 1.0) "the map's strength: 0 is the geometric normal, 1 the map's";
        float light_azimuth(-180.0, 180.0, 15.0, 60.0) "light angle about +y, degrees";
        float light_elevation(-90.0, 90.0, 10.0, 25.0) "light angle above the horizon, degrees (low light shows the bumps)";
        float exponent(1.0, 512.0, 8.0, 32.0) "Phong exponent of the highlight";
        choice compare: Compare(Side) "beside the geometric normals, or the mapped sphere alone";
        choice green: GreenConvention(Opengl) "the map's green convention: opengl (right for this map, as glTF), or directx (bumps become dents)";
        knobs model: ModelFile "a user's model in place of the spheres";
    }
}

impl Demo for NormalMap {
    const NAME: &'static str = "normalmap";

    type Knobs = NormalMapKnobs;

    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::normal_map);

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.1, distance: 6.2, ..Orbit::default() }
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        Ok(Self { view: ForwardView::new(ctx, format, Self::scene(&knobs.typed())?), textures: None })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let fresh = Self::scene(&knobs.typed())?;
        let scene = &mut self.view.scene;
        scene.objects = fresh.objects.iter().map(|o| scene.adopt(&fresh, o.clone())).collect::<Result<_, _>>()?;
        scene.lights = fresh.lights;
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let ctx = frame.ctx;
        self.view.prepare(ctx, camera, frame.target)?;
        if self.textures.is_none() {
            // Uploaded and bound once; objects added later (compare turned
            // back on) get them too.
            let (albedo, normals) = Self::textures()?;
            let albedo = GpuTexture::from_texture2d(ctx, &albedo, &PRESET)?;
            let normals = GpuTexture::from_texture2d(ctx, &normals, &PRESET)?;
            self.view.set_texture_everywhere(ctx, TextureSlot::Albedo, &albedo)?;
            self.view.set_texture_everywhere(ctx, TextureSlot::Normal, &normals)?;
            self.textures = Some((albedo, normals));
        }
        self.view.encode(frame)?;
        Ok(())
    }
}

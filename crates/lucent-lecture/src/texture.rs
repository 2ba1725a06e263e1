//! The `texture` demo (the lecture's Texture Mapping): a texture glued on
//! by per-vertex texture coordinates, sent straight to the framebuffer
//! (`unlit`) or used as the diffuse colour (`textured` with no highlight),
//! on a plane that recedes to the horizon, where too few pixels cover too
//! many texels and the sampler's filtering, mipmaps and wrapping show.

use crate::projector::Pattern;
use crate::view::{ForwardView, KnobTexture};
use crate::{Demo, DemoError, Frame, Knobs, OnOff, Orbit};
use glam::{DVec3, Mat4, Vec2, Vec3, Vec4};
use lucent_gpu::{GpuContext, GpuTexture, TextureSlot, wgpu};
use lucent_light::{Material, Model};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};
use lucent_texture::{Filter, Role, SamplerPreset, Texture2d, Wrap, brick, checker, grid};

/// The receding plane (and a small sphere near the eye) with the texture
/// the knobs pick, read through the sampler they describe.
pub struct TextureDemo {
    view: ForwardView,
    /// The pattern's texture, uploaded again only when the pattern changes
    /// (filter, mipmaps and wrap change only the sampler).
    texture: KnobTexture<Pattern>,
    /// What the knobs ask for.
    wanted: (Pattern, SamplerPreset),
}

/// Side of the ground plane: far past the far plane of the initial view, so
/// the plane meets the horizon.
pub(crate) const PLANE_SIZE: f32 = 260.0;

/// Where the plane's centre is along z: it reaches from just behind the eye
/// of the initial view (at z = 30) to past the far plane.
const PLANE_Z: f32 = 40.0 - PLANE_SIZE / 2.0;

/// Where the middle copy of the texture lies along z: 16 units in front of
/// the eye, under the sphere.
const TEXTURE_Z: f32 = 14.0;

impl TextureDemo {
    /// The sampler the `filter`, `mipmaps` and `wrap` knobs describe.
    pub fn preset(knobs: &TextureKnobs) -> SamplerPreset {
        let filter = match knobs.filter {
            TexelFilter::Nearest => Filter::Nearest,
            TexelFilter::Linear => Filter::Linear,
        };
        let wrap = match knobs.wrap {
            TexelWrap::Repeat => Wrap::Repeat,
            TexelWrap::Clamp => Wrap::Clamp,
            TexelWrap::Mirror => Wrap::Mirror,
        };
        SamplerPreset::new(filter, knobs.mipmaps == OnOff::On, wrap)
    }

    /// The 256x256 sRGB texture of `pattern`, with its full mip chain
    /// (averaged in linear light); whether the chain is read is the
    /// sampler's business.
    pub fn texture(pattern: Pattern) -> Result<Texture2d, DemoError> {
        let (light, dark) = (Vec4::new(0.9, 0.88, 0.8, 1.0), Vec4::new(0.05, 0.07, 0.12, 1.0));
        let texture = match pattern {
            Pattern::Grid => grid(256, 8, 6.0, dark, light, Role::Color),
            Pattern::Brick => brick(256).map(|(albedo, _)| albedo),
            Pattern::Checker => checker(256, 8, light, dark, Role::Color),
        };
        Ok(texture?.with_mips())
    }

    /// The ground plane with the texture repeated `tiling` times across it,
    /// centred in front of the eye (under the sphere): there the texture
    /// coordinates are (0.5, 0.5), so one copy sits in the middle of the view
    /// and the wrap mode decides what surrounds it.
    pub fn plane(tiling: f64) -> Mesh {
        // The plane's own uv at (0, 0, TEXTURE_Z).
        let origin = Vec2::new(0.5, 0.5 + (TEXTURE_Z - PLANE_Z) / PLANE_SIZE);
        let plane = Mesh::plane(PLANE_SIZE, PLANE_SIZE, 1).tiled(tiling as f32, origin);
        Mesh { name: format!("plane x{tiling}"), ..plane }
    }

    /// The model and material the `mode` knob picks: the texel itself, or
    /// the texel as the diffuse colour with no highlight.
    pub fn material(knobs: &TextureKnobs) -> (Model, Material) {
        let model = match knobs.mode {
            TexelMode::Diffuse => Model::TEXTURED,
            TexelMode::Unlit => Model::UNLIT,
        };
        (model, Material::matte(DVec3::ONE))
    }

    /// The scene for the given knobs: the plane (mesh 0) and the sphere
    /// (mesh 1), lit from above and behind the eye.
    pub fn scene(knobs: &TextureKnobs) -> Scene {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 3.0, 30.0), Vec3::ZERO, 1.0));
        let plane = scene.add_mesh(Self::plane(knobs.tiling));
        let sphere = scene.add_mesh(Mesh::sphere(1.5, 48, 24));
        let (model, material) = Self::material(knobs);
        let place = |mesh, transform| Object::lit(mesh, transform, model, material);
        scene.objects.push(place(plane, Mat4::from_translation(Vec3::new(0.0, 0.0, PLANE_Z))));
        scene.objects.push(place(sphere, Mat4::from_translation(Vec3::new(3.5, 1.5, 16.0))));
        scene.lights.push(WorldLight::directional(Vec3::new(-0.4, 1.0, 0.6), Vec3::ONE));
        scene.ambient = Vec3::splat(0.15);
        scene
    }
}

crate::knob_choice! {
    /// The `mode` knob: what the texel is.
    pub enum TexelMode { Unlit = "unlit", Diffuse = "diffuse" }
    /// The `filter` knob: how texels are filtered.
    pub enum TexelFilter { Nearest = "nearest", Linear = "linear" }
    /// The `wrap` knob: what lies outside [0, 1].
    pub enum TexelWrap { Repeat = "repeat", Clamp = "clamp", Mirror = "mirror" }
}

crate::knob_table! {
    /// The `texture` demo's knobs.
    pub struct TextureKnobs {
        choice mode: TexelMode(Unlit) "the texel sent straight to the framebuffer, or used as the diffuse colour";
        choice filter: TexelFilter(Linear) "texel filtering: nearest, or bilinear (trilinear with mipmaps)";
        choice mipmaps: OnOff(On) "read the mip chain (on) or level 0 only, which aliases far away (off)";
        choice wrap: TexelWrap(Repeat) "what lies outside [0, 1]: tiles, the edge texels, mirrored tiles";
        float tiling(0.5, 64.0, 2.0, 32.0) "how many times the texture repeats across the plane";
        choice pattern: Pattern(Checker) "the texture: a checker, a grid of lines, or bricks";
    }
}

impl Demo for TextureDemo {
    const NAME: &'static str = "texture";

    type Knobs = TextureKnobs;

    fn initial_view() -> Orbit {
        // Low over the plane, looking a little down: the horizon in the upper third.
        Orbit { target: Vec3::new(0.0, 0.0, 0.0), pitch: 0.2, distance: 30.0, ..Orbit::default() }
    }

    #[cfg(feature = "truth")]
    const QUALITY: Option<crate::Quality> = Some(crate::TEXTURE_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: TextureKnobs = knobs.typed();
        let view = ForwardView::new(ctx, format, Self::scene(&knobs));
        let wanted = (knobs.pattern, Self::preset(&knobs));
        Ok(Self { view, texture: KnobTexture::new(TextureSlot::Albedo), wanted })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: TextureKnobs = knobs.typed();
        let (model, material) = Self::material(&knobs);
        // Each tiling's plane is made once: going back to one uploads nothing.
        let plane = Self::plane(knobs.tiling);
        let scene = &mut self.view.scene;
        scene.objects[0].mesh = scene.find_mesh(&plane.name).unwrap_or_else(|| scene.add_mesh(plane));
        for o in &mut self.view.scene.objects {
            (o.model, o.material) = (model, material);
        }
        self.wanted = (knobs.pattern, Self::preset(&knobs));
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let ctx = frame.ctx;
        self.view.prepare(ctx, camera, frame.target)?;
        let (pattern, preset) = self.wanted;
        self.texture.bind_sampled(ctx, &mut self.view.renderer, &pattern, preset, |&pattern| {
            Ok(GpuTexture::from_texture2d(ctx, &Self::texture(pattern)?, &preset)?)
        })?;
        self.view.encode(frame)
    }
}

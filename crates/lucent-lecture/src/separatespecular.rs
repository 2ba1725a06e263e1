//! The `separatespecular` demo (9.ogl.separatespecular): the same textured
//! spheres lit with the highlight added before the texture (left, old
//! fixed-function GL) and after it (right, GL 1.2's separate specular).

use crate::user_files::ModelFile;
use crate::view::{ForwardView, KnobTexture};
use crate::{Demo, DemoError, Frame, Knobs, OnOff, Orbit};
use glam::{DVec3, Mat4, Vec3, Vec4};
use lucent_gpu::{GpuContext, GpuTexture, TextureSlot, wgpu};
use lucent_light::{Material, Model, SpecularSum};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};
use lucent_texture::{Filter, Role, SamplerPreset, Texture2d, Wrap, checker};

/// Single sum on the left, separate specular on the right.
pub struct SeparateSpecular {
    view: ForwardView,
    /// The texture and the knob value it was made for.
    texture: KnobTexture<OnOff>,
    wanted: OnOff,
}

impl SeparateSpecular {
    /// How the albedo is sampled: bilinear, repeating, level 0 (the model
    /// reads level 0, as the lecture's shaders do).
    pub const SAMPLER: SamplerPreset = SamplerPreset::new(Filter::Linear, false, Wrap::Repeat);

    /// The albedo the `texture` knob's value asks for: a dark-and-bright
    /// checker, so that highlights cross both kinds of texel, or plain white.
    pub fn albedo(texture: OnOff) -> Result<Texture2d, DemoError> {
        let (a, b) = match texture {
            OnOff::Off => (Vec4::ONE, Vec4::ONE),
            OnOff::On => (Vec4::new(0.45, 0.04, 0.03, 1.0), Vec4::new(0.95, 0.8, 0.2, 1.0)),
        };
        checker(256, 8, a, b, Role::Color).map_err(DemoError::from)
    }

    /// Which of the two versions are drawn, left to right.
    fn versions(knobs: &SeparateSpecularKnobs) -> Vec<SpecularSum> {
        match knobs.separate {
            SeparateShown::Off => vec![SpecularSum::Single],
            SeparateShown::On => vec![SpecularSum::Separate],
            SeparateShown::Both => vec![SpecularSum::Single, SpecularSum::Separate],
        }
    }

    /// The scene for the given knobs.
    pub fn scene(knobs: &SeparateSpecularKnobs) -> Result<Scene, DemoError> {
        let spec = DVec3::from_array(knobs.specular);
        let base = Material::new(DVec3::ONE, spec, knobs.exponent)?;
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 0.0, 6.0), Vec3::ZERO, 1.0));
        let sphere = scene.add_mesh(Mesh::sphere(1.0, 64, 32));
        let versions = Self::versions(knobs);
        let step = 2.3;
        let first = -(versions.len() as f32 - 1.0) * 0.5 * step;
        for (i, option) in versions.into_iter().enumerate() {
            scene.objects.push(Object::lit(
                sphere,
                Mat4::from_translation(Vec3::new(first + i as f32 * step, 0.0, 0.0)) * Mat4::from_rotation_y(0.6),
                Model::TEXTURED,
                base.with(option)?,
            ));
        }
        crate::user_files::put_model(&mut scene, &knobs.model, &[sphere])?;
        scene.lights.push(WorldLight::point(Vec3::new(2.0, 3.0, 6.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.1);
        Ok(scene)
    }
}

crate::knob_choice! {
    /// The `separate` knob: which of the two versions are drawn.
    pub enum SeparateShown { Both = "both", Off = "off", On = "on" }
}

crate::knob_table! {
    /// The `separatespecular` demo's knobs.
    pub struct SeparateSpecularKnobs {
        choice separate: SeparateShown(Both) "both side by side (single sum left), or only off or on";
        choice texture: OnOff(On) "the checker albedo, or plain white (the two versions then agree)";
        float exponent(1.0, 512.0, 8.0, 40.0) "Phong exponent";
        color specular(1.0, [0.9, 0.9, 0.9]) "highlight colour";
        knobs model: ModelFile "a user's model in place of the spheres";
    }
}

impl Demo for SeparateSpecular {
    const NAME: &'static str = "separatespecular";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::separate_specular);

    type Knobs = SeparateSpecularKnobs;

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.15, distance: 6.2, ..Orbit::default() }
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: SeparateSpecularKnobs = knobs.typed();
        let texture = KnobTexture::new(TextureSlot::Albedo);
        Ok(Self { view: ForwardView::new(ctx, format, Self::scene(&knobs)?), texture, wanted: knobs.texture })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: SeparateSpecularKnobs = knobs.typed();
        // Objects added by another layout get the bound texture too.
        let (fresh, scene) = (Self::scene(&knobs)?, &mut self.view.scene);
        scene.objects = fresh.objects.iter().map(|o| scene.adopt(&fresh, o.clone())).collect::<Result<_, _>>()?;
        self.wanted = knobs.texture;
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let ctx = frame.ctx;
        self.view.prepare(ctx, camera, frame.target)?;
        self.texture.bind(ctx, &mut self.view.renderer, &self.wanted, |&texture| {
            Ok(GpuTexture::from_texture2d(ctx, &Self::albedo(texture)?, &Self::SAMPLER)?)
        })?;
        self.view.encode(frame)
    }
}

//! The `hlslanis` demo (9.d3d.hlslanis): brushed metal whose highlight turns
//! with the brushing, by analytic Kajiya-Kay or by the original sample's
//! lookup table.

use crate::user_files::ModelFile;
use crate::view::{ForwardView, KnobTexture};
use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_gpu::{GpuContext, GpuTexture, TextureSlot, wgpu};
use lucent_light::{BrushParams, Lut2d, Material, Model, aniso_lut_table};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

/// Brushed metal: a square plate that spins about its normal, and a sphere
/// brushed along its parallels.
pub struct HlslAnis {
    view: ForwardView,
    /// The table and the (size, exponent) it was built for, so that it is
    /// rebuilt only when one of them changes.
    lut: KnobTexture<TableKey>,
    /// The (size, exponent) the knobs ask for.
    wanted: TableKey,
}

/// What a lookup table depends on: its size and the exponent baked in.
#[derive(Clone, Copy, Debug, PartialEq)]
struct TableKey {
    size: usize,
    exponent: f64,
}

impl TableKey {
    fn of(knobs: &HlslAnisKnobs) -> Self {
        Self { size: knobs.lut_size, exponent: knobs.exponent }
    }
}

impl HlslAnis {
    /// The model the `method` knob picks.
    pub fn model(knobs: &HlslAnisKnobs) -> Model {
        match knobs.method {
            AnisoMethod::Lut => Model::ANISO_LUT,
            AnisoMethod::Analytic => Model::KAJIYA_KAY,
        }
    }

    /// The table the lookup method reads, for the knobs' size and exponent.
    pub fn table(knobs: &HlslAnisKnobs) -> Lut2d {
        aniso_lut_table(knobs.lut_size, knobs.exponent)
    }

    /// The scene for the given knobs.
    pub fn scene(knobs: &HlslAnisKnobs) -> Result<Scene, DemoError> {
        let (color, specular) = (DVec3::from_array(knobs.color), DVec3::from_array(knobs.specular));
        let material = Material::new(color, specular, knobs.exponent)
            .and_then(|m| m.with(BrushParams { angle: knobs.brush_angle.to_radians() }))?;
        let model = Self::model(knobs);
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 3.0, 5.0), Vec3::ZERO, 1.0));
        let plate = scene.add_mesh(Mesh::plane(2.4, 2.4, 16));
        let ball = scene.add_mesh(Mesh::sphere(0.8, 64, 32));
        let spin = Quat::from_rotation_y(knobs.spin.to_radians() as f32);
        scene.objects.push(Object::lit(
            plate,
            Mat4::from_rotation_translation(spin, Vec3::new(-1.35, -0.2, 0.0)),
            model,
            material,
        ));
        scene.objects.push(Object::lit(
            ball,
            Mat4::from_rotation_translation(Quat::from_rotation_x(0.9), Vec3::new(1.5, 0.3, 0.0)),
            model,
            material,
        ));
        scene.lights.push(WorldLight::point(Vec3::new(-2.0, 3.0, 1.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.05);
        crate::user_files::put_model(&mut scene, &knobs.model, &[ball])?;
        Ok(scene)
    }
}

crate::knob_choice! {
    /// The `method` knob: the highlight computed, or looked up.
    pub enum AnisoMethod { Analytic = "analytic", Lut = "lut" }
}

crate::knob_table! {
    /// The `hlslanis` demo's knobs.
    pub struct HlslAnisKnobs {
        choice method: AnisoMethod(Analytic) "analytic Kajiya-Kay, or the original's lookup table of (t.l, t.v)";
        float exponent(1.0, 512.0, 8.0, 48.0) "specular exponent along the brushing cone";
        float brush_angle(-180.0, 180.0, 15.0, 0.0) "brushing direction about the normal, degrees from the mesh tangent";
        float spin(-180.0, 180.0, 15.0, 0.0) "turns the plate about its normal, degrees";
        int lut_size: usize(2, 1024, 64) "texels per side of the lookup table";
        color color(1.0, [0.25, 0.25, 0.28]) "diffuse colour";
        color specular(1.0, [0.8, 0.75, 0.65]) "highlight colour";
        knobs model: ModelFile "a user's model in place of the sphere";
    }
}

impl Demo for HlslAnis {
    const NAME: &'static str = "hlslanis";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::hlslanis);

    type Knobs = HlslAnisKnobs;

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.6, distance: 6.5, ..Orbit::default() }
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: HlslAnisKnobs = knobs.typed();
        let lut = KnobTexture::new(TextureSlot::Albedo);
        Ok(Self { view: ForwardView::new(ctx, format, Self::scene(&knobs)?), lut, wanted: TableKey::of(&knobs) })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: HlslAnisKnobs = knobs.typed();
        let fresh = Self::scene(&knobs)?;
        for (o, f) in self.view.scene.objects.iter_mut().zip(fresh.objects) {
            o.model = f.model;
            o.material = f.material;
            o.transform = f.transform;
        }
        // The next frame rebuilds the table if its size or exponent changed.
        self.wanted = TableKey::of(&knobs);
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let ctx = frame.ctx;
        self.view.prepare(ctx, camera, frame.target)?;
        self.lut.bind(ctx, &mut self.view.renderer, &self.wanted, |&TableKey { size, exponent }| {
            Ok(GpuTexture::from_lut(ctx, "aniso lookup table", &aniso_lut_table(size, exponent))?)
        })?;
        self.view.encode(frame)
    }
}

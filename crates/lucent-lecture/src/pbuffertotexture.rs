//! The `pbuffertotexture` demo (9.ogl.pbuffertotexture): a scene rendered
//! into an offscreen target, then used as the texture of a spinning cube in
//! the next pass, both passes planned by lucent-graph.
//!
//! The offscreen image is a persistent graph resource keyed by what it
//! shows: with `animate=false` it is drawn once and every later frame only
//! draws the cube.

use crate::pbuffertotexture_frame::{OFFSCREEN_PASSES, OffscreenFrame, OffscreenImage};
use crate::user_files::ModelFile;
use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_gpu::{ForwardRenderer, GpuContext, wgpu};
use lucent_light::{Material, Model, SpecularSum};
use lucent_scene::{Camera, Mesh, Object, Scene, WorldLight};

/// The offscreen scene and the textured cube.
pub struct PbufferToTexture {
    inner_scene: Scene,
    outer: ForwardRenderer,
    outer_scene: Scene,
    /// The offscreen pass, the cube's pass and the image they share.
    pub frame: OffscreenFrame,
    size: u32,
    filter: wgpu::FilterMode,
    animate: bool,
    frames: u64,
}

const INNER_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

impl PbufferToTexture {
    fn inner_scene() -> Scene {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, 1.0));
        let torus = scene.add_mesh(Mesh::torus(0.9, 0.35, 48, 24));
        let ball = scene.add_mesh(Mesh::sphere(0.45, 32, 16));
        let plastic = |c: [f64; 3]| Material::lecture_plastic(DVec3::from_array(c));
        scene.objects.push(Object::lit(torus, Mat4::IDENTITY, Model::SHINY, plastic([0.2, 0.5, 0.9])));
        scene.objects.push(Object::lit(ball, Mat4::IDENTITY, Model::SHINY, plastic([0.95, 0.6, 0.15])));
        scene.lights.push(WorldLight::point(Vec3::new(2.0, 3.0, 3.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.2);
        scene
    }

    fn outer_scene() -> Scene {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.5, 4.5), Vec3::ZERO, 1.0));
        let cube = scene.add_mesh(Mesh::cube(2.0));
        let material = Material::new(DVec3::ONE, DVec3::splat(0.3), 32.0).expect("valid");
        let material = material.with(SpecularSum::Separate).expect("an enum, nothing to check");
        scene.objects.push(Object::lit(cube, Mat4::IDENTITY, Model::TEXTURED, material));
        scene.lights.push(WorldLight::point(Vec3::new(-2.0, 4.0, 4.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.35);
        scene
    }

    /// Where the animation is at frame `frame`: the torus tumbles inside the
    /// offscreen image and the cube turns.
    fn pose(&mut self) {
        let t = if self.animate { self.frames as f32 * 0.04 } else { 0.0 };
        self.inner_scene.objects[0].transform =
            Mat4::from_quat(Quat::from_rotation_x(0.9 + t) * Quat::from_rotation_y(0.5 * t));
        self.inner_scene.objects[1].transform =
            Mat4::from_translation(Vec3::new(1.3 * (2.0 * t).cos(), 0.0, 1.3 * (2.0 * t).sin()));
        self.outer_scene.objects[0].transform =
            Mat4::from_quat(Quat::from_rotation_y(0.6 + 0.7 * t) * Quat::from_rotation_x(0.35));
    }

    /// The graph key of the offscreen image: what it shows.
    fn offscreen_key(&self) -> u64 {
        let pose = if self.animate { self.frames } else { u64::MAX };
        pose ^ (u64::from(self.size) << 40)
    }
}

crate::knob_choice! {
    /// The `filter` knob: how the cube samples the offscreen image.
    pub enum OffscreenFilter { Linear = "linear", Nearest = "nearest" }
}

crate::knob_table! {
    /// The `pbuffertotexture` demo's knobs.
    pub struct PbufferKnobs {
        int size: u32(8, 2048, 256) "offscreen target size in pixels (square)";
        choice filter: OffscreenFilter(Linear) "how the cube samples the offscreen image";
        boolean animate(true) "move the offscreen scene and the cube each frame";
        knobs model: ModelFile "a user's model in place of the offscreen torus and ball";
    }
}

impl Demo for PbufferToTexture {
    const NAME: &'static str = "pbuffertotexture";

    type Knobs = PbufferKnobs;

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.3, distance: 5.0, ..Orbit::default() }
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let mut frame = OffscreenFrame::new(ctx, INNER_FORMAT);
        // A light backdrop, so the offscreen image reads as a picture on the cube.
        frame.renderer.background = wgpu::Color { r: 0.55, g: 0.65, b: 0.8, a: 1.0 };
        let (mut inner_scene, outer, outer_scene) =
            (Self::inner_scene(), ForwardRenderer::new(ctx, format), Self::outer_scene());
        let meshes: Vec<_> = inner_scene.objects.iter().map(|o| o.mesh).collect();
        crate::user_files::put_model(&mut inner_scene, &knobs.typed::<PbufferKnobs>().model, &meshes)?;
        let (size, filter) = (0, wgpu::FilterMode::Linear);
        let mut demo = Self { inner_scene, outer, outer_scene, frame, size, filter, animate: false, frames: 0 };
        demo.knobs_changed(&mut knobs.clone())?;
        Ok(demo)
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: PbufferKnobs = knobs.typed();
        self.size = knobs.size;
        self.filter = match knobs.filter {
            OffscreenFilter::Nearest => wgpu::FilterMode::Nearest,
            OffscreenFilter::Linear => wgpu::FilterMode::Linear,
        };
        self.animate = knobs.animate;
        Ok(())
    }

    fn submitted(&mut self) {
        self.frame.submitted();
    }

    fn pass_states(&self) -> Option<Vec<crate::PlannedPass>> {
        self.frame.last_plan.as_ref().map(|plan| plan.passes.clone())
    }

    fn passes(&self) -> Vec<&'static str> {
        OFFSCREEN_PASSES.to_vec()
    }

    fn animating(&self) -> bool {
        self.animate
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        self.pose();
        self.inner_scene.camera = Camera::looking_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, 1.0);
        self.outer_scene.camera = *camera;
        let image = OffscreenImage { size: self.size, key: self.offscreen_key(), filter: self.filter };
        let (inner, outer, outer_scene) = (&self.inner_scene, &mut self.outer, &self.outer_scene);
        self.frame.encode(ctx, inner, outer, outer_scene, image, target, encoder, timer)?;
        self.frames += 1;
        Ok(())
    }
}

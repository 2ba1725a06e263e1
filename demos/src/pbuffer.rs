//! The `pbuffertotexture` demo (9.ogl.pbuffertotexture): a scene rendered
//! into an offscreen target, then used as the texture of a spinning cube in
//! the next pass, both passes planned by lucent-graph.
//!
//! The offscreen image is a persistent graph resource keyed by what it
//! shows: with `animate=false` it is drawn once and every later frame only
//! draws the cube.

use crate::{Demo, DemoError, Frame, KnobSpec, Knobs, Orbit};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_gpu::{ForwardRenderer, GpuContext, GpuTexture, TextureSlot, wgpu};
use lucent_graph::{Access, Executor, FrameGraph, PassStatus, Plan, Sub, TextureDesc};
use lucent_light::{Material, Model, SEPARATE_SPECULAR};
use lucent_scene::{Camera, Mesh, Object, Scene, Surface, WorldLight};
use std::cell::RefCell;

/// The offscreen scene and the textured cube.
pub struct PbufferToTexture {
    inner: ForwardRenderer,
    inner_scene: Scene,
    outer: ForwardRenderer,
    outer_scene: Scene,
    executor: Executor,
    size: u32,
    filter: wgpu::FilterMode,
    /// The sampler for `filter`, remade only when the knob changes.
    sampler: Option<(wgpu::FilterMode, wgpu::Sampler)>,
    animate: bool,
    frame: u64,
    /// How many times the offscreen pass ran (the plan skips it when its
    /// content is up to date).
    pub offscreen_draws: u64,
    /// The plan of the last frame (what ran, what was skipped or culled).
    pub last_plan: Option<Plan>,
}

const INNER_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

impl PbufferToTexture {
    fn inner_scene() -> Scene {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, 1.0));
        let torus = scene.add_mesh(Mesh::torus(0.9, 0.35, 48, 24));
        let ball = scene.add_mesh(Mesh::sphere(0.45, 32, 16));
        let plastic = |c: [f64; 3]| Material::lecture_plastic(DVec3::from_array(c));
        scene.objects.push(Object {
            mesh: torus,
            transform: Mat4::IDENTITY,
            model: Model::Shiny,
            material: plastic([0.2, 0.5, 0.9]),
            surface: Surface::Lit,
        });
        scene.objects.push(Object {
            mesh: ball,
            transform: Mat4::IDENTITY,
            model: Model::Shiny,
            material: plastic([0.95, 0.6, 0.15]),
            surface: Surface::Lit,
        });
        scene.lights.push(WorldLight::point(Vec3::new(2.0, 3.0, 3.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.2);
        scene
    }

    fn outer_scene() -> Scene {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.5, 4.5), Vec3::ZERO, 1.0));
        let cube = scene.add_mesh(Mesh::cube(2.0));
        let material = Material::new(DVec3::ONE, DVec3::splat(0.3), 32.0).expect("valid").with_options([
            SEPARATE_SPECULAR,
            0,
            0,
            0,
        ]);
        scene.objects.push(Object {
            mesh: cube,
            transform: Mat4::IDENTITY,
            model: Model::Textured,
            material,
            surface: Surface::Lit,
        });
        scene.lights.push(WorldLight::point(Vec3::new(-2.0, 4.0, 4.0), Vec3::ONE));
        scene.ambient = Vec3::splat(0.35);
        scene
    }

    /// Where the animation is at frame `frame`: the torus tumbles inside the
    /// offscreen image and the cube turns.
    fn pose(&mut self) {
        let t = if self.animate { self.frame as f32 * 0.04 } else { 0.0 };
        self.inner_scene.objects[0].transform =
            Mat4::from_quat(Quat::from_rotation_x(0.9 + t) * Quat::from_rotation_y(0.5 * t));
        self.inner_scene.objects[1].transform =
            Mat4::from_translation(Vec3::new(1.3 * (2.0 * t).cos(), 0.0, 1.3 * (2.0 * t).sin()));
        self.outer_scene.objects[0].transform =
            Mat4::from_quat(Quat::from_rotation_y(0.6 + 0.7 * t) * Quat::from_rotation_x(0.35));
    }

    /// The graph key of the offscreen image: what it shows.
    fn offscreen_key(&self) -> u64 {
        let pose = if self.animate { self.frame } else { u64::MAX };
        pose ^ (u64::from(self.size) << 40)
    }
}

impl Demo for PbufferToTexture {
    const NAME: &'static str = "pbuffertotexture";

    fn knob_specs() -> Vec<KnobSpec> {
        crate::knob_table! {
            int size(8, 2048, 256) "offscreen target size in pixels (square)";
            choice filter(&["linear", "nearest"], 0) "how the cube samples the offscreen image";
            boolean animate(true) "move the offscreen scene and the cube each frame";
        }
    }

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.3, distance: 5.0, ..Orbit::default() }
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let mut inner = ForwardRenderer::new(ctx, INNER_FORMAT);
        // A light backdrop, so the offscreen image reads as a picture on the cube.
        inner.background = wgpu::Color { r: 0.55, g: 0.65, b: 0.8, a: 1.0 };
        let mut demo = Self {
            inner,
            inner_scene: Self::inner_scene(),
            outer: ForwardRenderer::new(ctx, format),
            outer_scene: Self::outer_scene(),
            executor: Executor::new(),
            size: 0,
            filter: wgpu::FilterMode::Linear,
            sampler: None,
            animate: false,
            frame: 0,
            offscreen_draws: 0,
            last_plan: None,
        };
        demo.knobs_changed(&mut knobs.clone())?;
        Ok(demo)
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        self.size = knobs.int("size") as u32;
        self.filter =
            if knobs.choice("filter") == "nearest" { wgpu::FilterMode::Nearest } else { wgpu::FilterMode::Linear };
        self.animate = knobs.boolean("animate");
        Ok(())
    }

    fn submitted(&mut self) {
        self.executor.submitted();
    }

    fn passes(&self) -> Vec<&'static str> {
        vec!["offscreen", "textured cube"]
    }

    fn animating(&self) -> bool {
        self.animate
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        self.pose();
        self.inner_scene.camera = Camera::looking_at(Vec3::new(0.0, 1.0, 4.0), Vec3::ZERO, 1.0);
        self.outer_scene.camera = *camera;
        if self.sampler.as_ref().is_none_or(|(f, _)| *f != self.filter) {
            let sampler = ctx.device.create_sampler(&wgpu::SamplerDescriptor {
                mag_filter: self.filter,
                min_filter: self.filter,
                ..Default::default()
            });
            self.sampler = Some((self.filter, sampler));
        }
        let sampler = self.sampler.as_ref().map(|(_, s)| s.clone()).expect("made above");
        let timer = RefCell::new(timer);
        let (size, key) = (self.size, self.offscreen_key());
        let (inner, inner_scene, outer, outer_scene) =
            (&mut self.inner, &self.inner_scene, &mut self.outer, &self.outer_scene);
        let mut g = FrameGraph::new();
        let offscreen = g.persistent("offscreen scene", TextureDesc::d2(size, size, INNER_FORMAT), key);
        let offscreen_depth = g.transient("offscreen depth", TextureDesc::d2(size, size, lucent_gpu::DEPTH_FORMAT));
        let screen =
            g.external("screen", TextureDesc::d2(target.size.0, target.size.1, target.format), target.color.clone());
        g.pass("offscreen")
            .write(offscreen, Sub::All, Access::Color)
            .write(offscreen_depth, Sub::All, Access::Depth)
            .record(|pc| {
                let view = inner.prepare(ctx, inner_scene)?;
                let (color, depth) =
                    (pc.view(offscreen, Sub::All)?.clone(), pc.view(offscreen_depth, Sub::All)?.clone());
                let mut t = timer.borrow_mut();
                inner.encode(&view, pc.encoder, &color, &depth, t.pass("offscreen"))?;
                Ok(())
            });
        g.pass("textured cube")
            .read(offscreen, Sub::All, Access::Sampled)
            .write(screen, Sub::All, Access::Color)
            .record(|pc| {
                let texture = GpuTexture {
                    texture: pc.texture(offscreen)?.clone(),
                    view: pc.view(offscreen, Sub::All)?.clone(),
                    sampler,
                };
                let view = outer.prepare(ctx, outer_scene)?;
                outer.set_texture(ctx, 0, TextureSlot::Albedo, &texture)?;
                let mut t = timer.borrow_mut();
                outer.encode(&view, pc.encoder, target.color, target.depth, t.pass("textured cube"))?;
                Ok(())
            });
        let plan = self.executor.run(g, &ctx.device, &ctx.queue, encoder)?;
        if plan.passes[0].status == PassStatus::Run {
            self.offscreen_draws += 1;
        }
        self.frame += 1;
        self.last_plan = Some(plan);
        Ok(())
    }
}

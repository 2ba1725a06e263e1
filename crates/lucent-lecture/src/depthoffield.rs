//! The `depthoffield` demo (9.d3d.depthoffield): a thin lens's blur around
//! the plane in focus, three ways after the same scene pass.
//!
//! - `original`: as HLSL_DepthOfField, the blurriness is written next to
//!   the colour (alpha), a blurred copy is made, and each pixel mixes sharp
//!   and blurred by its blurriness (halos at every depth edge);
//! - `gather`: each pixel gathers the samples whose circle of confusion
//!   covers it, a sample behind it spreading no farther than the pixel's own
//!   circle (sharp foregrounds keep their edges), at full or half resolution;
//! - `accumulation`: N pinhole frames through points of the aperture, each
//!   sheared to keep the focal plane fixed, averaged (the brute force answer,
//!   and what the ray-traced reference computes with hundreds of samples).
//!
//! The circle of confusion is lucent-scene's `ThinLens::circle_of_confusion`,
//! twinned in lucent-multipass's `dof/dof.wgsl`.

use crate::user_files::ModelFile;
use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4, Quat, Vec3};
use lucent_gpu::{GpuContext, wgpu};
use lucent_light::{Material, Model};
use lucent_multipass::dof::{DofFrame, DofMethod, DofUniforms, DofView};
use lucent_scene::{Camera, Mesh, Object, Scene, ThinLens, WorldLight};

/// The depth-of-field scene, its lens and its passes.
pub struct DepthOfFieldDemo {
    scene: Scene,
    frame: DofFrame,
    lens: ThinLens,
    knobs: DepthOfFieldKnobs,
}

impl DepthOfFieldDemo {
    /// The lens the knobs describe (`pinhole=true` is an infinite f-stop); a
    /// focus distance inside the focal length is a usage error naming the knobs.
    pub fn lens(knobs: &DepthOfFieldKnobs) -> Result<ThinLens, DemoError> {
        let f_stop = if knobs.pinhole { f64::INFINITY } else { knobs.f_stop };
        ThinLens::new(knobs.focal_length, knobs.focus_distance, f_stop)
            .map_err(|e| DemoError::Usage(format!("{e} (knobs focal_length, focus_distance, f_stop)")))
    }

    /// A tabletop: a row of spheres and boxes 5 to 9 cm across, from 0.7 to
    /// 2.5 m in front of the camera, on a plain floor, lit by one key light
    /// and ambient. Real lenses blur visibly at this scale (a 50 mm f/1.4
    /// focused at 1.2 m draws circles of 10 pixels at 512).
    pub fn scene() -> Scene {
        const S: f32 = 0.15;
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 0.8, -5.0), 1.0));
        let floor = scene.add_mesh(Mesh::plane(40.0, 40.0, 1));
        let sphere = scene.add_mesh(Mesh::sphere(0.35, 32, 16));
        let cube = scene.add_mesh(Mesh::cube(0.6));
        let mut push = |mesh, at: Vec3, color: [f64; 3]| {
            let placed = Mat4::from_scale_rotation_translation(Vec3::splat(S), Quat::IDENTITY, at * S);
            let plastic = Material::lecture_plastic(DVec3::from_array(color));
            scene.objects.push(Object::lit(mesh, placed, Model::SHINY, plastic));
        };
        push(floor, Vec3::ZERO, [0.55, 0.55, 0.5]);
        push(sphere, Vec3::new(-0.45, 0.75, -1.2), [0.9, 0.3, 0.2]);
        push(cube, Vec3::new(0.5, 0.3, -2.2), [0.95, 0.8, 0.25]);
        push(sphere, Vec3::new(-0.6, 0.35, -3.5), [0.3, 0.8, 0.35]);
        push(cube, Vec3::new(0.7, 0.3, -5.0), [0.25, 0.5, 0.95]);
        push(sphere, Vec3::new(-1.2, 0.35, -8.0), [0.85, 0.45, 0.9]);
        push(cube, Vec3::new(1.6, 0.3, -13.0), [0.9, 0.9, 0.9]);
        scene.lights.push(WorldLight::point(Vec3::new(2.0, 4.0, 1.0) * S, Vec3::splat(0.9)));
        scene.ambient = Vec3::splat(0.25);
        scene
    }

    /// [`Self::scene`] with the `model` knob's model in place of the spheres and boxes.
    pub fn scene_for(knobs: &DepthOfFieldKnobs) -> Result<Scene, DemoError> {
        let mut scene = Self::scene();
        let meshes = [scene.objects[1].mesh, scene.objects[2].mesh];
        crate::user_files::put_model(&mut scene, &knobs.model, &meshes)?;
        Ok(scene)
    }

    /// The method the knobs ask for; a debug view shows the colour and
    /// circle of confusion before any blur.
    fn method(&self) -> DofMethod {
        let (lens, samples) = (&self.lens, self.knobs.samples);
        match (self.knobs.view, self.knobs.method) {
            (DofShown::Image, DofTechnique::Original) => DofMethod::Original,
            (DofShown::Image, DofTechnique::Accumulation) => {
                DofMethod::Accumulation { aperture: lens.aperture_spiral(samples), focus: lens.focus_distance as f32 }
            }
            (DofShown::Image, DofTechnique::Gather) => {
                DofMethod::Gather { half: self.knobs.resolution == GatherResolution::Half }
            }
            (DofShown::Distance | DofShown::Blurriness, _) => DofMethod::CocOnly,
        }
    }

    fn uniforms(&self, camera: &Camera, height: u32) -> DofUniforms {
        let view = match self.knobs.view {
            DofShown::Image => DofView::Image,
            DofShown::Distance => DofView::Distance,
            DofShown::Blurriness => DofView::Blurriness,
        };
        let (max_radius, samples) = (self.knobs.max_radius as f32, self.knobs.samples);
        DofUniforms::for_lens(&self.lens, camera, height, (max_radius, samples), view)
    }
}

crate::knob_choice! {
    /// The `method` knob: how the blur is made.
    pub enum DofTechnique { Gather = "gather", Original = "original", Accumulation = "accumulation" }
    /// The `resolution` knob: where the gather runs.
    pub enum GatherResolution { Full = "full", Half = "half" }
    /// The `view` knob: the image or what its blur is made from.
    pub enum DofShown { Image = "image", Distance = "distance", Blurriness = "blurriness" }
}

crate::knob_table! {
    /// The `depthoffield` demo's knobs.
    pub struct DepthOfFieldKnobs {
        float focal_length(18.0, 200.0, 5.0, 50.0) "focal length, millimetres (full-frame sensor)";
        float focus_distance(0.1, 100.0, 0.05, 1.2) "distance of the plane in focus, metres";
        float f_stop(1.0, 64.0, 0.5, 1.4) "the f-number: larger is a smaller aperture, less blur";
        boolean pinhole(false) "an infinite f-stop: every method gives the sharp image";
        choice method: DofTechnique(Gather) "original (blur mixed by blurriness), gather (depth-aware), accumulation (N pinhole frames)";
        int samples: u32(1, 256, 48) "gather taps, or accumulation frames";
        float max_radius(1.0, 32.0, 1.0, 16.0) "the largest circle of confusion drawn, pixels";
        choice resolution: GatherResolution(Full) "gather at full or half resolution";
        choice view: DofShown(Image) "the image, the distance, or the blurriness (circle over the largest radius)";
        knobs model: ModelFile "a user's model in place of the spheres and boxes";
    }
}

impl Demo for DepthOfFieldDemo {
    const NAME: &'static str = "depthoffield";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::depth_of_field);

    type Knobs = DepthOfFieldKnobs;

    fn initial_view() -> Orbit {
        Orbit { target: Vec3::new(0.0, 0.075, -0.75), yaw: 0.12, pitch: 0.09, distance: 1.3, ..Orbit::default() }
    }

    #[cfg(feature = "truth")]
    const QUALITY: Option<crate::Quality> = Some(crate::DOF_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let mut frame = DofFrame::new(ctx, format)?;
        frame.renderer.background = wgpu::Color { r: 0.55, g: 0.65, b: 0.8, a: 1.0 };
        let knobs: DepthOfFieldKnobs = knobs.typed();
        Ok(Self { scene: Self::scene_for(&knobs)?, frame, lens: Self::lens(&knobs)?, knobs })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: DepthOfFieldKnobs = knobs.typed();
        self.lens = Self::lens(&knobs)?;
        self.knobs = knobs;
        Ok(())
    }

    fn passes(&self) -> Vec<&'static str> {
        self.method().passes_at(self.frame.samples())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        // The scene pass multisamples at the `msaa` knob's count; the blur
        // reads the pixel centres' depth (`DofFrame::set_samples`).
        self.frame.set_samples(target.samples);
        let camera = self.lens.camera(camera);
        let (uniforms, method) = (self.uniforms(&camera, target.size.1), self.method());
        let into = (target.color, target.size);
        self.frame.encode(ctx, encoder, &mut self.scene, camera, &method, &uniforms, into, timer)?;
        Ok(())
    }
}

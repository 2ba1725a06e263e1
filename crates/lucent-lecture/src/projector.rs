//! The `projector` demo (the lecture's Projector Texture Mapping): a slide
//! thrown onto a floor, a box and a sphere from positions alone, with no
//! texture coordinates on the meshes, and a pillar behind the projector that
//! shows the back-projection when points behind it are not rejected.

use crate::user_files::ModelFile;
use crate::view::{ForwardView, KnobTexture};
use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::{DVec3, Mat4, Vec3, Vec4};
use lucent_gpu::{GpuContext, GpuTexture, TextureSlot, wgpu};
use lucent_light::{Material, Model, ProjectedParams};
use lucent_projector::Projector;
use lucent_scene::{Camera, Mesh, Object, Scene, Slide, WorldLight};
use lucent_texture::{Role, SamplerPreset, Texture2d, brick, checker, grid};
use std::path::PathBuf;

/// The slide projector's scene and the slide it throws.
pub struct ProjectorDemo {
    view: ForwardView,
    /// The uploaded slide and what it holds (a pattern's name or a file's
    /// path): re-uploaded only when that changes.
    slide: KnobTexture<SlideSource>,
    wanted: SlideSource,
    /// The slide `new` read to check it, uploaded by the first frame: a
    /// file is read once (a pipe can be read only once).
    preloaded: Option<Texture2d>,
}

/// What the slide shows. A file and a pattern are different things even
/// when a file is named `checker`: `image_file=checker` reads that file.
#[derive(Clone, Debug, PartialEq)]
pub enum SlideSource {
    /// One of the `image` knob's patterns.
    Pattern(Pattern),
    /// The `image_file` knob's file.
    File(PathBuf),
}

impl ProjectorDemo {
    /// The projector the knobs describe; a degenerate one (at its target,
    /// looking straight along the up vector, a bad lens) is a usage error
    /// naming the knobs to change.
    pub fn projector(knobs: &ProjectorKnobs) -> Result<Projector, DemoError> {
        let v = |x: f64, y: f64, z: f64| Vec3::new(x as f32, y as f32, z as f32);
        let position = v(knobs.projector_x, knobs.projector_y, knobs.projector_z);
        let target = v(knobs.target_x, knobs.target_y, knobs.target_z);
        let fov = (knobs.fov as f32).to_radians();
        Projector::perspective(position, target, Vec3::Y, fov, knobs.aspect as f32, 0.1, 50.0)
            .map_err(|e| DemoError::Usage(format!("{e} (knobs projector_x/y/z, target_x/y/z, fov, aspect)")))
    }

    /// What the slide shows: the `image_file` knob's file if set, else the
    /// `image` knob's pattern.
    pub fn slide_source(knobs: &ProjectorKnobs) -> SlideSource {
        match &knobs.image_file {
            Some(file) => SlideSource::File(file.clone()),
            None => SlideSource::Pattern(knobs.image),
        }
    }

    /// The slide from `source`: a file (PNG, JPEG or HDR, within lucent's
    /// texture limits, read once) or one of the patterns. It is read at
    /// level 0, so no mips.
    pub fn slide(source: &SlideSource) -> Result<Texture2d, DemoError> {
        match source {
            SlideSource::File(file) => {
                lucent_texture::load(file, Role::Color).map_err(|e| DemoError::Usage(format!("knob image_file: {e}")))
            }
            SlideSource::Pattern(pattern) => Self::pattern(*pattern),
        }
    }

    /// One of the patterns (`checker`, `grid`, `brick`) at 256x256 sRGB.
    pub fn pattern(pattern: Pattern) -> Result<Texture2d, DemoError> {
        let warm = Vec4::new(1.0, 0.85, 0.3, 1.0);
        let cool = Vec4::new(0.1, 0.3, 0.9, 1.0);
        let texture = match pattern {
            Pattern::Grid => grid(256, 8, 6.0, Vec4::new(0.05, 0.05, 0.05, 1.0), warm, Role::Color),
            Pattern::Brick => brick(256).map(|(albedo, _)| albedo),
            Pattern::Checker => checker(256, 4, warm, cool, Role::Color),
        };
        texture.map_err(DemoError::from)
    }

    fn material(knobs: &ProjectorKnobs, color: DVec3) -> Result<Material, DemoError> {
        Material::matte(color).with(ProjectedParams { blend: knobs.blend }).map_err(DemoError::from)
    }

    /// Floor, box, sphere and the pillar behind the projector, every one
    /// `Projected`, lit dimly so the slide reads as the main light.
    pub fn scene(knobs: &ProjectorKnobs) -> Result<Scene, DemoError> {
        let mut scene = Scene::new(Camera::looking_at(Vec3::new(6.0, 4.5, 7.0), Vec3::new(0.0, 0.5, 1.0), 1.0));
        let floor = scene.add_mesh(Mesh::plane(10.0, 10.0, 1));
        let cube = scene.add_mesh(Mesh::cube(1.0));
        let sphere = scene.add_mesh(Mesh::sphere(0.6, 48, 24));
        let objects = [
            (floor, Mat4::IDENTITY, DVec3::splat(0.8)),
            (cube, Mat4::from_translation(Vec3::new(0.7, 0.5, 0.3)), DVec3::new(0.8, 0.75, 0.7)),
            (sphere, Mat4::from_translation(Vec3::new(-1.1, 0.6, -0.5)), DVec3::splat(0.9)),
            // A slab behind the projector (which stands at z = 3.5 facing -z
            // and down), where the mirrored frustum of w < 0 meets it.
            (
                cube,
                Mat4::from_translation(Vec3::new(0.0, 2.5, 5.5)) * Mat4::from_scale(Vec3::new(2.0, 5.0, 0.4)),
                DVec3::new(0.7, 0.75, 0.8),
            ),
        ];
        for (mesh, transform, color) in objects {
            let material = Self::material(knobs, color)?;
            scene.objects.push(Object::lit(mesh, transform, Model::PROJECTED, material));
        }
        crate::user_files::put_model(&mut scene, &knobs.model, &[sphere])?;
        scene.lights.push(WorldLight::directional(Vec3::new(0.3, 1.0, 0.5), Vec3::splat(0.5)));
        scene.ambient = Vec3::splat(0.15);
        scene.slide = Some(Slide { projector: Self::projector(knobs)?, reject_behind: knobs.reject_behind });
        Ok(scene)
    }
}

crate::knob_choice! {
    /// A generated picture: the projector's slide, the texture demo's texture.
    pub enum Pattern { Checker = "checker", Grid = "grid", Brick = "brick" }
}

crate::knob_table! {
    /// The `projector` demo's knobs.
    pub struct ProjectorKnobs {
        float projector_x(-8.0, 8.0, 0.25, 0.0) "where the projector stands, x";
        float projector_y(-2.0, 8.0, 0.25, 2.5) "where the projector stands, y";
        float projector_z(-8.0, 8.0, 0.25, 3.5) "where the projector stands, z";
        float target_x(-8.0, 8.0, 0.25, 0.0) "the point it aims at, x";
        float target_y(-2.0, 8.0, 0.25, 0.3) "the point it aims at, y";
        float target_z(-8.0, 8.0, 0.25, 0.0) "the point it aims at, z";
        float fov(5.0, 170.0, 5.0, 40.0) "the slide's vertical field of view, degrees";
        float aspect(0.25, 4.0, 0.25, 1.25) "the slide's width over its height";
        choice image: Pattern(Checker) "the slide: a checker, a grid of lines, or bricks";
        file image_file() "a PNG, JPEG or HDR file to project instead of the pattern";
        boolean reject_behind(true) "points behind the projector (w <= 0) get no slide; off shows the lecture's back-projection";
        float blend(0.0, 1.0, 0.1, 0.7) "0 the surface's own shading, 1 the slide alone (the lecture's shader)";
        knobs model: ModelFile "a user's model in place of the sphere";
    }
}

impl Demo for ProjectorDemo {
    const NAME: &'static str = "projector";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::projector);

    type Knobs = ProjectorKnobs;

    fn initial_view() -> Orbit {
        Orbit { target: Vec3::new(0.0, 1.5, 2.0), yaw: 0.9, pitch: 0.35, distance: 13.0, ..Orbit::default() }
    }

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let knobs: ProjectorKnobs = knobs.typed();
        // A bad file is reported before any frame is drawn.
        let wanted = Self::slide_source(&knobs);
        let preloaded = Some(Self::slide(&wanted)?);
        let slide = KnobTexture::new(TextureSlot::Albedo);
        Ok(Self { view: ForwardView::new(ctx, format, Self::scene(&knobs)?), slide, wanted, preloaded })
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        let knobs: ProjectorKnobs = knobs.typed();
        let projector = Self::projector(&knobs)?;
        self.view.scene.slide = Some(Slide { projector, reject_behind: knobs.reject_behind });
        for o in &mut self.view.scene.objects {
            o.material = Self::material(&knobs, o.material.color)?;
        }
        let wanted = Self::slide_source(&knobs);
        if wanted != self.wanted {
            // The preloaded slide is of the old source.
            self.preloaded = None;
        }
        self.wanted = wanted;
        Ok(())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let ctx = frame.ctx;
        self.view.prepare(ctx, camera, frame.target)?;
        let preloaded = &mut self.preloaded;
        self.slide.bind(ctx, &mut self.view.renderer, &self.wanted, |source| {
            let texture = match preloaded.take() {
                Some(t) => t,
                None => Self::slide(source)?,
            };
            Ok(GpuTexture::from_texture2d(ctx, &texture, &SamplerPreset::LINEAR_CLAMP)?)
        })?;
        self.view.encode(frame)
    }
}

//! The `reflection` demo (the lecture's reflection mapping): a mirror
//! reflecting a moving room through a cube map rendered each frame from
//! the mirror's centre, six 90-degree faces, then looked up through the
//! envmap model.
//!
//! The cube map is kept between frames (lucent-gpu's `ReflectionFrame`) and
//! redrawn by the update policy: every frame, every Nth frame, or only when
//! something moved. A box proxy (the room's walls) can correct the lookup
//! for parallax.

use crate::reflection_scene::{MOVING, ROOM};
use crate::user_files::ModelFile;
use crate::{Demo, DemoError, Frame, Knobs, Orbit};
use glam::Vec3;
use lucent_gpu::{ForwardRenderer, GpuContext, wgpu};
use lucent_multipass::reflection::{CubeCapture, CubeFaces, CubeUpdate, ReflectionFrame};
use lucent_scene::{Camera, Scene};

const CUBE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// The mirror in the moving room.
pub struct Reflection {
    /// Draws the six faces (views 0 to 5) and the main pass (view 6) in
    /// one submission, with one set of meshes and pipelines.
    renderer: ForwardRenderer,
    /// The room the faces see (made once; poses are updated in place).
    room: Scene,
    scene: Scene,
    /// The face passes, the main pass and the cube they keep.
    pub frame: ReflectionFrame,
    knobs: ReflectionKnobs,
}

impl Reflection {
    /// The room's time for the frame about to be drawn.
    fn time(&self) -> f32 {
        let frames = self.frame.face_passes.len() as u64;
        if self.knobs.animate { Self::time_of_frame(frames) } else { 0.0 }
    }
}

crate::knob_choice! {
    /// The `update` knob: when the six faces are redrawn.
    pub enum UpdatePolicy { EveryFrame = "every-frame", EveryN = "every-n", OnChange = "on-change" }
    /// The `parallax` knob: whether the lookup is corrected against the room's box.
    pub enum Parallax { Off = "off", Box = "box" }
    /// The `mirror` knob: the mirror sphere, or nothing reading the cube.
    pub enum MirrorShown { Sphere = "sphere", None = "none" }
}

crate::knob_table! {
    /// The `reflection` demo's knobs.
    pub struct ReflectionKnobs {
        int face_size: u32(8, 1024, 128) "cube-map face size in pixels";
        choice update: UpdatePolicy(EveryFrame) "when the six faces are redrawn";
        int update_every: u64(1, 120, 4) "N of update=every-n";
        boolean animate(true) "move the room's contents";
        choice parallax: Parallax(Off) "correct the lookup against the room's box (Lagarde 2012), or not";
        float mirror_x(-2.5, 2.5, 0.25, 0.0) "the mirror's offset from the room's centre along x";
        float mirror_z(-2.5, 2.5, 0.25, 0.0) "the mirror's offset along z";
        choice mirror: MirrorShown(Sphere) "the mirror sphere, or none (nothing reads the cube map: its six passes are culled)";
        knobs model: ModelFile "a user's model in place of the mirror sphere";
    }
}

impl Demo for Reflection {
    const NAME: &'static str = "reflection";
    #[cfg(feature = "truth")]
    const TRUTH: Option<crate::view_truths::TruthFn> = Some(crate::view_truths::reflection);

    type Knobs = ReflectionKnobs;

    fn initial_view() -> Orbit {
        Orbit { pitch: 0.25, distance: 3.4, ..Orbit::default() }
    }

    #[cfg(feature = "truth")]
    const QUALITY: Option<crate::Quality> = Some(crate::REFLECTION_QUALITY);

    fn new(ctx: &GpuContext, format: wgpu::TextureFormat, knobs: &Knobs) -> Result<Self, DemoError> {
        let (renderer, room, frame) =
            (ForwardRenderer::new(ctx, format), Self::room(0.0), ReflectionFrame::new(ctx, CUBE_FORMAT));
        let scene = Self::scene(0.0, Vec3::ZERO, false);
        let mut demo = Self { renderer, room, scene, frame, knobs: knobs.typed() };
        demo.knobs_changed(&mut knobs.clone())?;
        Ok(demo)
    }

    fn knobs_changed(&mut self, knobs: &mut Knobs) -> Result<(), DemoError> {
        self.knobs = knobs.typed();
        let knobs = &self.knobs;
        // The mirror is the scene's last object; its mesh stays either way,
        // so the renderer's mesh indices do not change with the knob.
        self.scene = Self::scene(self.time(), Self::mirror_at(knobs), knobs.parallax == Parallax::Box);
        let mirror = self.scene.objects[self.scene.objects.len() - 1].mesh;
        crate::user_files::put_model(&mut self.scene, &knobs.model, &[mirror])?;
        if knobs.mirror == MirrorShown::None {
            self.scene.objects.pop();
        }
        Ok(())
    }

    fn submitted(&mut self) {
        self.frame.submitted();
    }

    fn pass_states(&self) -> Option<Vec<crate::PlannedPass>> {
        self.frame.last_plan.as_ref().map(|plan| plan.passes.clone())
    }

    fn passes(&self) -> Vec<&'static str> {
        ReflectionFrame::passes()
    }

    fn animating(&self) -> bool {
        self.knobs.animate
    }

    fn report(&self) -> Option<String> {
        Some(self.frame.report())
    }

    fn render(&mut self, camera: &Camera, frame: Frame<'_>) -> Result<(), DemoError> {
        let Frame { ctx, target, encoder, timer } = frame;
        // Only the poses change from frame to frame; meshes stay uploaded.
        let poses = Self::moving(self.time());
        for scene in [&mut self.room, &mut self.scene] {
            for (object, pose) in scene.objects[MOVING..].iter_mut().zip(poses) {
                object.transform = pose;
            }
        }
        // The orbit circles the mirror, wherever it stands (the knobs placed it).
        let at = Self::mirror_at(&self.knobs);
        self.scene.camera = *camera;
        self.scene.camera.frame.origin += at;
        let update = match self.knobs.update {
            UpdatePolicy::EveryN => CubeUpdate::EveryNth(self.knobs.update_every),
            UpdatePolicy::OnChange => CubeUpdate::OnChange,
            UpdatePolicy::EveryFrame => CubeUpdate::EveryFrame,
        };
        let capture = CubeCapture { at, near: 0.05, far: 4.0 * ROOM, first_view: 0 };
        let faces = CubeFaces { capture, size: self.knobs.face_size, update };
        let (renderer, room, scene) = (&mut self.renderer, &mut self.room, &self.scene);
        self.frame.encode(ctx, renderer, room, scene, faces, target, encoder, timer)?;
        Ok(())
    }
}

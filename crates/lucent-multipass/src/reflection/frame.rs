//! A whole frame of live reflection mapping: the scene around a point drawn
//! into the six faces of a cube map kept between frames, then the screen,
//! whose environment-mapped objects read that cube, planned by lucent-graph.
//!
//! The cube is a persistent graph resource keyed by what its faces would
//! show under the update policy, so a frame whose key did not change draws
//! no face; a screen on which nothing reads the environment declares no
//! read, so the six face passes are culled and no cube is made.

use super::{CUBE_FACE_COPIES, CUBE_FACE_PASSES, CUBE_FACE_RESOLVES, CubeCapture};
use crate::MultipassError;
use crate::cpu::{Apart, run_graph};
use crate::msaa::{Multisampled, RESOLVE_PASS};
use lucent_gpu::{DEPTH_FORMAT, ForwardRenderer, FrameTarget, GpuContext, GpuTexture, PassTimer, TextureSlot, wgpu};
use lucent_graph::{Access, Executor, FrameGraph, PassStatus, Plan, Sub, TextureDesc};
use lucent_scene::Scene;
use std::cell::RefCell;

/// When the cube's faces are drawn again.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CubeUpdate {
    /// Every frame.
    EveryFrame,
    /// Every Nth frame (the first frame always draws); N of 0 is 1.
    EveryNth(u64),
    /// Only when what the faces see moved (an object's pose or mesh).
    OnChange,
}

/// What the faces of one frame are drawn as.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubeFaces {
    /// Where the faces are captured from, and the renderer's view indices
    /// they take (`first_view..first_view + 6`; the screen takes the next).
    pub capture: CubeCapture,
    /// Texels per side of a face.
    pub size: u32,
    /// When they are drawn again (a change of `capture` or `size` always
    /// draws them).
    pub update: CubeUpdate,
}

impl CubeFaces {
    /// The cube's graph key at frame `frame` (counted from 0) of `room`:
    /// what the faces would show under the update policy.
    pub fn key(&self, frame: u64, room: &Scene) -> u64 {
        let pose = match self.update {
            CubeUpdate::EveryFrame => frame,
            CubeUpdate::EveryNth(n) => frame / n.max(1),
            CubeUpdate::OnChange => lucent_gpu::geometry_key(room),
        };
        let at = self.capture.at.to_array().map(f32::to_bits);
        let (near, far) = (self.capture.near.to_bits(), self.capture.far.to_bits());
        let place = u64::from(at[0] ^ at[1].rotate_left(11) ^ at[2].rotate_left(22) ^ near.rotate_left(5) ^ far);
        pose ^ (u64::from(self.size) << 32) ^ place.rotate_left(17)
    }
}

/// The face passes, the main pass and the cube they share between frames.
pub struct ReflectionFrame {
    executor: Executor,
    /// How the main pass samples the cube.
    sampler: wgpu::Sampler,
    format: wgpu::TextureFormat,
    /// Face passes run in each frame recorded so far (its length is the
    /// frame count the update policy counts by).
    pub face_passes: Vec<usize>,
    /// The plan of the last frame (what ran, what was skipped or culled).
    pub last_plan: Option<Plan>,
}

/// The timer's name of the pass that draws the screen.
pub const REFLECTION_MAIN_PASS: &str = "main";

impl ReflectionFrame {
    /// A frame whose cube has faces of `format` (a colour format the
    /// renderer can draw and the environment models can filter).
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Self {
        let sampler = ctx.device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("reflection cube"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Self { executor: Executor::new(), sampler, format, face_passes: Vec::new(), last_plan: None }
    }

    /// The passes a frame may record, in order.
    pub fn passes() -> Vec<&'static str> {
        let mut passes = CUBE_FACE_PASSES.to_vec();
        passes.push(REFLECTION_MAIN_PASS);
        passes
    }

    /// Records one frame: `room` (what the faces see; its camera becomes
    /// each face's) into the cube when [`CubeFaces::key`] changed and
    /// something in `scene` reads the environment, then `scene` (seen by its own camera)
    /// into `target`, its environment-mapped objects bound to the cube.
    /// Call [`ReflectionFrame::submitted`] once the encoder is submitted.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &mut self,
        ctx: &GpuContext,
        renderer: &mut ForwardRenderer,
        room: &mut Scene,
        scene: &Scene,
        faces: CubeFaces,
        target: &FrameTarget<'_>,
        encoder: &mut wgpu::CommandEncoder,
        timer: &mut PassTimer,
    ) -> Result<&Plan, MultipassError> {
        let prepared = std::time::Instant::now();
        let readers: Vec<usize> =
            (0..scene.objects.len()).filter(|&i| scene.objects[i].model.uses_environment()).collect();
        let (format, capture, size, samples) = (self.format, faces.capture, faces.size, target.samples);
        // Faces and screen are drawn at the frame's samples a pixel; each
        // face is resolved into its layer of the cube, the screen into the
        // target.
        renderer.set_samples(samples);
        // The passes run one after another; each borrows the renderer in turn.
        let key = faces.key(self.face_passes.len() as u64, room);
        let timer = RefCell::new(timer);
        let shared = RefCell::new((renderer, room));
        let mut g = FrameGraph::new();
        let cube = g.persistent("reflection cube", TextureDesc::cube(size, format), key);
        let face_msaa = Multisampled::declare(&mut g, "face", (size, size), format, samples);
        let face_depth = match face_msaa {
            Some(m) => m.depth,
            None => g.transient("face depth", TextureDesc::d2(size, size, DEPTH_FORMAT)),
        };
        let screen =
            g.external("screen", TextureDesc::d2(target.size.0, target.size.1, target.format), target.color.clone());
        for (face, name) in CUBE_FACE_PASSES.into_iter().enumerate() {
            let (shared, timer) = (&shared, &timer);
            let (into, sub) = face_msaa.map_or((cube, Sub::Face(face as u32)), |m| (m.color, Sub::All));
            g.pass(name).write(into, sub, Access::Color).write(face_depth, Sub::All, Access::Depth).record(move |pc| {
                let (renderer, room) = &mut *shared.borrow_mut();
                let view = capture.prepare_face(ctx, renderer, room, face, format, size)?;
                let color = pc.view(into, sub)?.clone();
                let depth = pc.view(face_depth, Sub::All)?.clone();
                renderer.encode(&view, pc.encoder, &color, &depth, timer.borrow_mut().pass(name))?;
                Ok(())
            });
            if let Some(m) = face_msaa {
                let names = (CUBE_FACE_RESOLVES[face], CUBE_FACE_COPIES[face]);
                m.resolve_into_layer(&mut g, names, cube, face as u32, (size, format), timer);
            }
        }
        let sampler = &self.sampler;
        let screen_msaa = Multisampled::declare(&mut g, "screen", target.size, target.format, samples);
        let mut main_pass = g.pass(REFLECTION_MAIN_PASS);
        if !readers.is_empty() {
            main_pass = main_pass.read(cube, Sub::All, Access::Sampled);
        }
        let main_pass = match screen_msaa {
            Some(m) => main_pass.write(m.color, Sub::All, Access::Color).write(m.depth, Sub::All, Access::Depth),
            None => main_pass.write(screen, Sub::All, Access::Color),
        };
        let timer_ref = &timer;
        let shared_ref = &shared;
        main_pass.record(move |pc| {
            let (renderer, _) = &mut *shared_ref.borrow_mut();
            let view =
                renderer.prepare_view_at(ctx, scene, capture.first_view + 6, target.format, Some(target.size.1))?;
            if !readers.is_empty() {
                // Only the screen's readers have the cube bound: the faces
                // that draw into it must not.
                let (texture, view) = (pc.texture(cube)?.clone(), pc.cube_view(cube)?.clone());
                let env = GpuTexture { texture, view, sampler: sampler.clone() };
                for &i in &readers {
                    renderer.set_texture(ctx, i, TextureSlot::Environment, &env)?;
                }
            }
            let mut timestamps = timer_ref.borrow_mut();
            match screen_msaa {
                Some(m) => {
                    let (color, depth) = (pc.view(m.color, Sub::All)?.clone(), pc.view(m.depth, Sub::All)?.clone());
                    renderer.encode(&view, pc.encoder, &color, &depth, timestamps.pass(REFLECTION_MAIN_PASS))?;
                }
                None => renderer.encode(
                    &view,
                    pc.encoder,
                    target.color,
                    target.depth,
                    timestamps.pass(REFLECTION_MAIN_PASS),
                )?,
            }
            Ok(())
        });
        if let Some(m) = screen_msaa {
            m.resolve(&mut g, RESOLVE_PASS, screen, Sub::All, &timer);
        }
        let plan = run_graph(&mut self.executor, g, ctx, encoder, (&timer, &Apart::default()), prepared)?;
        let faces_run = plan
            .passes
            .iter()
            .filter(|p| CUBE_FACE_PASSES.contains(&p.name.as_str()) && p.status == PassStatus::Run)
            .count();
        self.face_passes.push(faces_run);
        Ok(self.last_plan.insert(plan))
    }

    /// How many face passes ran: on the first frame, and on all after it.
    pub fn report(&self) -> String {
        let (first, later) = self.face_passes.split_first().map_or((0, &[][..]), |(f, l)| (*f, l));
        let (runs, frames) = (later.iter().sum::<usize>(), later.len());
        format!("cube-face passes run: {first} on the first frame, {runs} on the {frames} frames after it")
    }

    /// Tells the graph that the last recorded frame was submitted: only then
    /// does the kept cube count as holding what its key says.
    pub fn submitted(&mut self) {
        self.executor.submitted();
    }
}

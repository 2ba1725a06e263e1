//! A whole depth-of-field frame: the scene drawn into the images the
//! passes hand on, then one of the methods, then the present pass. What a
//! renderer with a thin lens records each frame, so a caller chooses the
//! method and the lens and this picks the passes.
//!
//! The frame is planned by lucent-graph: the screen is an external target,
//! every image between the passes (the scene, its depth, the colour with
//! its circle of confusion, the blurred and gathered images, each pinhole
//! frame of the accumulation and the accumulation's f32 sum) is a transient
//! of the graph, named by what it holds. The executor's pool keeps their
//! textures from frame to frame and lets two images whose lifetimes do not
//! overlap share one (the scene, once the coc pass has read it, holds the
//! gather's result), so the frame owns no image of its own.
//!
//! At more than one sample a pixel ([`DofFrame::set_samples`], the `msaa`
//! knob) the scene pass draws into multisampled transients
//! ([`Multisampled`], attachments only) and a resolve pass averages its
//! colour into the scene image; an accumulation resolves every pinhole
//! frame before adding it. The passes that read depth read a single-sample
//! depth drawn by a pass of its own ("scene depth": the scene again at one
//! sample a pixel, its colour unused), not the multisampled one:
//!
//! - which depth: each pixel's depth at its centre, the depth the frame has
//!   without multisampling. A pixel on a silhouette then has the circle of
//!   confusion of the one surface its centre sees, as at one sample; an
//!   average of its samples' depths would be a depth no surface has (a
//!   circle between the foreground's and the background's), and their
//!   minimum would widen every near object by a pixel's worth of blur.
//!   Multisampling smooths the colour the blur spreads and leaves each
//!   circle of confusion as it was (`demos/tests/depthoffield.rs` holds the
//!   blurriness and distance views the same bytes at msaa=4 as at 1).
//! - why a second draw, not a copy of each pixel's first sample from the
//!   multisampled depth: reading it means making the multisampled depth
//!   texture sampleable (`TEXTURE_BINDING`), and on wgpu's GL backend
//!   (wgpu-hal 30, llvmpipe) a pass whose depth attachment is a sampleable
//!   multisampled Depth32Float draws nothing at all: its colour resolves to
//!   (0, 0, 0, 0), the black frame a first attempt saw on GL, right on
//!   Vulkan. The same texture as an attachment alone (a GL renderbuffer)
//!   draws, and so does a sampleable multisampled colour texture; wgpu
//!   issue 6084 is that failure for colour on other drivers. The cost of
//!   the second draw is the scene's geometry once more a frame (once per
//!   accumulation, not per pinhole frame).

use super::{DOF_FORMAT, DepthOfField, DofAccumulator, DofInputs, DofPass, DofUniforms};
use crate::MultipassError;
use crate::cpu::{Apart, run_graph};
use crate::msaa::{Multisampled, RESOLVE_PASS};
use glam::Vec2;
use lucent_gpu::{DEPTH_FORMAT, ForwardRenderer, GpuContext, PassTimer, PreparedView, wgpu};
use lucent_graph::{Access, BufferAccess, BufferDesc, Executor, FrameGraph, Plan, Sub, TextureDesc, TextureId};
use lucent_scene::{Camera, Scene};
use std::cell::RefCell;

/// How a frame's blur is made.
#[derive(Clone, Debug, PartialEq)]
pub enum DofMethod {
    /// The original's: blurriness next to the colour, a blurred copy, and
    /// each pixel mixing sharp and blurred by its blurriness.
    Original,
    /// The depth-aware gather, at full or half resolution.
    Gather {
        /// Gather at half resolution and upsample.
        half: bool,
    },
    /// Pinhole frames through `aperture` (lens offsets, scene units) with
    /// the plane at `focus` (eye depth) kept still, averaged in f32.
    Accumulation {
        /// The aperture points, one frame each.
        aperture: Vec<Vec2>,
        /// The focus distance.
        focus: f32,
    },
    /// No blur: the colour-and-coc image as the present pass's debug
    /// views read it (`DofUniforms::options[3]` picks the view).
    CocOnly,
}

impl DofMethod {
    /// The timer's names of the passes [`DofFrame::encode`] records.
    pub fn passes(&self) -> Vec<&'static str> {
        match self {
            DofMethod::Accumulation { .. } => vec!["scene", "accumulate", "present"],
            DofMethod::CocOnly => vec!["scene", "coc", "present"],
            DofMethod::Original => vec!["scene", "coc", "blur x", "blur y", "composite", "present"],
            DofMethod::Gather { half: true } => vec!["scene", "coc", "gather", "upsample", "present"],
            DofMethod::Gather { half: false } => vec!["scene", "coc", "gather", "present"],
        }
    }

    /// [`Self::passes`] of a frame whose scene is drawn at `samples`
    /// samples a pixel: above one, the single-sample depth pass ("scene
    /// depth") comes first and the resolve ("resolve") follows the scene.
    pub fn passes_at(&self, samples: u32) -> Vec<&'static str> {
        let mut passes = self.passes();
        if samples > 1 {
            passes.splice(0..1, ["scene depth", "scene", RESOLVE_PASS]);
        }
        passes
    }
}

/// The depth-of-field passes, their accumulator and the executor whose
/// pool holds their images.
pub struct DofFrame {
    /// Draws the scene into the frame's images ([`DOF_FORMAT`], its depth
    /// kept for the passes that read it); its background is the frame's.
    pub renderer: ForwardRenderer,
    dof: DepthOfField,
    accumulator: DofAccumulator,
    screen_format: wgpu::TextureFormat,
    /// Samples a pixel of the scene pass ([`Self::set_samples`]).
    samples: u32,
    executor: Executor,
    /// The plan of the last frame (its passes, images and the textures
    /// the pool gave them).
    pub last_plan: Option<Plan>,
}

/// What every pass of one frame shares.
#[derive(Clone, Copy)]
struct Shared<'a, 't> {
    ctx: &'a GpuContext,
    dof: &'a DepthOfField,
    timer: &'a RefCell<&'t mut PassTimer>,
    /// The frame's size.
    size: (u32, u32),
}

impl<'a> Shared<'a, '_> {
    /// A transient [`DOF_FORMAT`] image of the frame's size.
    fn image(self, g: &mut FrameGraph<'a>, name: &str) -> TextureId {
        g.transient(name, TextureDesc::d2(self.size.0, self.size.1, DOF_FORMAT))
    }

    /// [`Self::pass`] from `source` into a new image called `name`, reading
    /// the depth and the colour-and-coc image `(depth, coc)`.
    fn filter(
        self,
        g: &mut FrameGraph<'a>,
        named: (&'static str, DofPass, DofUniforms),
        source: TextureId,
        (depth, coc): (TextureId, TextureId),
        name: &str,
    ) -> TextureId {
        let into = self.image(g, name);
        self.pass(g, named, (source, depth, coc), into);
        into
    }

    /// Declares `pass` (timed as `name`, with `uniforms`) reading `source`,
    /// `depth` and `sharp` (its bindings, [`DofInputs`]) and drawing `into`.
    fn pass(
        self,
        g: &mut FrameGraph<'a>,
        (name, pass, uniforms): (&'static str, DofPass, DofUniforms),
        (source, depth, sharp): (TextureId, TextureId, TextureId),
        into: TextureId,
    ) {
        g.pass(name)
            .read(source, Sub::All, Access::Sampled)
            .read(depth, Sub::All, Access::Sampled)
            .read(sharp, Sub::All, Access::Sampled)
            .write(into, Sub::All, Access::Color)
            .record(move |pc| {
                let view = |id| pc.view(id, Sub::All).cloned();
                let (source, depth, sharp, target) = (view(source)?, view(depth)?, view(sharp)?, view(into)?);
                let inputs = DofInputs { source: &source, depth: &depth, sharp: &sharp };
                let mut timer = self.timer.borrow_mut();
                self.dof.encode(self.ctx, pc.encoder, pass, &uniforms, &inputs, &target, true, timer.pass(name));
                Ok(())
            });
    }

    /// Declares the scene pass `name` drawing `view` into `color` and
    /// `depth`: timed as `timer_name` when `timed`, otherwise counted to it
    /// (an accumulation's later frames).
    fn scene(
        self,
        g: &mut FrameGraph<'a>,
        (name, timer_name, timed): (&str, &'static str, bool),
        (renderer, view): (&'a ForwardRenderer, PreparedView),
        (color, depth): (TextureId, TextureId),
    ) {
        g.pass(name).write(color, Sub::All, Access::Color).write(depth, Sub::All, Access::Depth).record(move |pc| {
            let (color, depth) = (pc.view(color, Sub::All)?.clone(), pc.view(depth, Sub::All)?.clone());
            let mut timer = self.timer.borrow_mut();
            let writes = if timed {
                timer.pass(timer_name)
            } else {
                timer.attribute(timer_name);
                None
            };
            renderer.encode(&view, pc.encoder, &color, &depth, writes)?;
            Ok(())
        });
    }

    /// One frame's scene (pass `name`, timed as "scene" when `timed`) into
    /// `color`: straight into it and `depth` at one sample a pixel, or into
    /// `msaa`'s attachments, resolved into `color` (its depth is for the
    /// depth test alone: a pass of its own draws `depth`).
    fn frame(
        self,
        g: &mut FrameGraph<'a>,
        (name, timed): (&str, bool),
        drawn: (&'a ForwardRenderer, PreparedView),
        (color, depth): (TextureId, TextureId),
        msaa: Option<Multisampled>,
    ) {
        match msaa {
            None => self.scene(g, (name, "scene", timed), drawn, (color, depth)),
            Some(m) => {
                self.scene(g, (name, "scene", timed), drawn, (m.color, m.depth));
                m.resolve_as(g, (&format!("{name} resolve"), RESOLVE_PASS, timed), color, Sub::All, self.timer);
            }
        }
    }
}

impl DofFrame {
    /// Pipelines presenting to `screen_format`; the images come from the
    /// graph's pool with the first frame.
    pub fn new(ctx: &GpuContext, screen_format: wgpu::TextureFormat) -> Result<Self, MultipassError> {
        let mut renderer = ForwardRenderer::new(ctx, DOF_FORMAT);
        renderer.keep_depth = true;
        let (dof, accumulator) = (DepthOfField::new(ctx, screen_format)?, DofAccumulator::new(ctx)?);
        let executor = Executor::new();
        Ok(Self { renderer, dof, accumulator, screen_format, samples: 1, executor, last_plan: None })
    }

    /// Frames from now on draw the scene at `samples` samples a pixel (a
    /// count `GpuContext::check_samples` allows for [`DOF_FORMAT`]; 1, the
    /// default, draws it straight into the image the passes read): the
    /// colour is resolved before the blur, the depth the blur reads is the
    /// pixel centres' (the module's documentation says why).
    pub fn set_samples(&mut self, samples: u32) {
        self.samples = samples.max(1);
    }

    /// Samples a pixel of the scene pass.
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// How many textures the graph's pool holds: what the frames so far
    /// needed at once, reused by every later frame of the same size.
    pub fn pooled(&self) -> usize {
        self.executor.pooled()
    }

    /// How many buffers the graph's pool holds (the accumulation's sum).
    pub fn pooled_buffers(&self) -> usize {
        self.executor.pooled_buffers()
    }

    /// Records one frame of `scene` seen by `camera` (the lens's field of
    /// view already set) into `target` (`size` pixels) by `method`;
    /// `uniforms` are the lens's ([`DofUniforms::for_lens`]). The scene's
    /// camera is left at the last view drawn. An accumulation through no
    /// aperture point is refused.
    #[allow(clippy::too_many_arguments)]
    pub fn encode(
        &mut self,
        ctx: &GpuContext,
        encoder: &mut wgpu::CommandEncoder,
        scene: &mut Scene,
        camera: Camera,
        method: &DofMethod,
        uniforms: &DofUniforms,
        (target, size): (&wgpu::TextureView, (u32, u32)),
        timer: &mut PassTimer,
    ) -> Result<(), MultipassError> {
        let prepared = std::time::Instant::now();
        let (w, h) = (size.0.max(1), size.1.max(1));
        let samples = ctx.check_samples(DOF_FORMAT, self.samples)?;
        self.renderer.set_samples(samples);
        // Every pinhole frame is a view of its own (its own uniforms), so
        // the whole accumulation goes into one submission.
        let views = match method {
            DofMethod::Accumulation { aperture, .. } if aperture.is_empty() => {
                return Err(MultipassError::EmptyAperture);
            }
            DofMethod::Accumulation { aperture, focus } => {
                let mut views = Vec::with_capacity(aperture.len());
                for (k, &offset) in aperture.iter().enumerate() {
                    scene.camera = camera.through_lens(offset, *focus);
                    views.push(self.renderer.prepare_view_at(ctx, scene, k, DOF_FORMAT, Some(h))?);
                }
                views
            }
            _ => {
                scene.camera = camera;
                vec![self.renderer.prepare_view_at(ctx, scene, 0, DOF_FORMAT, Some(h))?]
            }
        };
        // At several samples, the last view again at one, for the depth.
        let centre = if samples > 1 {
            self.renderer.set_samples(1);
            let view = self.renderer.prepare_view_at(ctx, scene, views.len(), DOF_FORMAT, Some(h));
            self.renderer.set_samples(samples);
            Some(view?)
        } else {
            None
        };
        let u = *uniforms;
        let timer = RefCell::new(timer);
        let accumulator = RefCell::new(&mut self.accumulator);
        let shared = Shared { ctx, dof: &self.dof, timer: &timer, size: (w, h) };
        let renderer = &self.renderer;
        let mut g = FrameGraph::new();
        let screen = g.external("screen", TextureDesc::d2(w, h, self.screen_format), target.clone());
        let depth = g.transient("depth", TextureDesc::d2(w, h, DEPTH_FORMAT));
        let msaa = Multisampled::declare(&mut g, "scene", (w, h), DOF_FORMAT, samples);
        if let Some(view) = centre {
            let unused = shared.image(&mut g, "centre colour");
            shared.scene(&mut g, ("scene depth", "scene depth", true), (renderer, view), (unused, depth));
        }
        let result = if let DofMethod::Accumulation { .. } = method {
            let sum = g.transient_buffer("sum", BufferDesc::bytes(DofAccumulator::sum_size((w, h))));
            let weight = 1.0 / views.len() as f32;
            let accumulator = &accumulator;
            for (k, view) in views.iter().enumerate() {
                let pinhole = shared.image(&mut g, &format!("pinhole {k}"));
                shared.frame(&mut g, (&format!("scene {k}"), k == 0), (renderer, *view), (pinhole, depth), msaa);
                g.pass(&format!("accumulate {k}"))
                    .read(pinhole, Sub::All, Access::Sampled)
                    .write_buffer(sum, BufferAccess::Storage)
                    .record(move |pc| {
                        let (frame, sum) = (pc.view(pinhole, Sub::All)?.clone(), pc.buffer(sum)?.clone());
                        // Later frames are timed with the first but counted to their pass.
                        let mut timer = shared.timer.borrow_mut();
                        let writes = if k == 0 {
                            timer.compute_pass("accumulate")
                        } else {
                            timer.attribute("accumulate");
                            None
                        };
                        let into = (&frame, &sum);
                        accumulator.borrow_mut().add(ctx, pc.encoder, into, (w, h), weight, k == 0, writes);
                        Ok(())
                    });
            }
            let accumulated = shared.image(&mut g, "accumulated");
            g.pass("resolve sum")
                .read_buffer(sum, BufferAccess::Storage)
                .write(accumulated, Sub::All, Access::Storage)
                .record(move |pc| {
                    let (sum, into) = (pc.buffer(sum)?.clone(), pc.view(accumulated, Sub::All)?.clone());
                    accumulator.borrow_mut().resolve(ctx, pc.encoder, (&sum, &into), (w, h));
                    Ok(())
                });
            // The present pass shows the sum; its debug views (not asked
            // of an accumulation) would read the last frame's depth.
            (accumulated, accumulated)
        } else {
            let scene_image = shared.image(&mut g, "scene");
            shared.frame(&mut g, ("scene", true), (renderer, views[0]), (scene_image, depth), msaa);
            // The coc pass draws the image the others read as `sharp`: it reads the scene there instead.
            let coc = shared.image(&mut g, "colour and coc");
            shared.pass(&mut g, ("coc", DofPass::Coc, u), (scene_image, depth, scene_image), coc);
            let images = (depth, coc);
            let result = match method {
                DofMethod::CocOnly | DofMethod::Accumulation { .. } => coc,
                DofMethod::Original => {
                    let x = DofUniforms { axis: [1.0, 0.0, 1.0, 1.0], ..u };
                    let y = DofUniforms { axis: [0.0, 1.0, 1.0, 1.0], ..u };
                    let blurred_x =
                        shared.filter(&mut g, ("blur x", DofPass::BlurX, x), coc, images, "blurred along x");
                    let blurred = shared.filter(&mut g, ("blur y", DofPass::BlurY, y), blurred_x, images, "blurred");
                    shared.filter(&mut g, ("composite", DofPass::Composite, u), blurred, images, "composite")
                }
                DofMethod::Gather { half: true } => {
                    let g2 = DofUniforms { axis: [0.0, 0.0, 2.0, 2.0], ..u };
                    let half = g.transient("gathered half", TextureDesc::d2(w.div_ceil(2), h.div_ceil(2), DOF_FORMAT));
                    shared.pass(&mut g, ("gather", DofPass::Gather, g2), (coc, depth, coc), half);
                    shared.filter(&mut g, ("upsample", DofPass::Upsample, u), half, images, "upsampled")
                }
                DofMethod::Gather { half: false } => {
                    shared.filter(&mut g, ("gather", DofPass::Gather, u), coc, images, "gathered")
                }
            };
            (result, coc)
        };
        shared.pass(&mut g, ("present", DofPass::Present, u), (result.0, depth, result.1), screen);
        let plan = run_graph(&mut self.executor, g, ctx, encoder, (&timer, &Apart::default()), prepared)?;
        self.last_plan = Some(plan);
        Ok(())
    }
}

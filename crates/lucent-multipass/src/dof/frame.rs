//! A whole depth-of-field frame: the scene drawn into the images the
//! passes hand on, then one of the methods, then the present pass. What a
//! renderer with a thin lens records each frame, so a caller chooses the
//! method and the lens and this picks the passes.

use super::{DOF_FORMAT, DepthOfField, DofAccumulator, DofInputs, DofPass, DofUniforms, dof_depth, dof_target};
use glam::Vec2;
use lucent_gpu::{ForwardRenderer, GpuContext, GpuError, PassTimer, wgpu};
use lucent_scene::{Camera, Scene};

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
}

/// The images the passes hand on, remade when the target's size changes.
struct Images {
    size: (u32, u32),
    scene: wgpu::TextureView,
    depth: wgpu::TextureView,
    coc: wgpu::TextureView,
    a: wgpu::TextureView,
    b: wgpu::TextureView,
    half: wgpu::TextureView,
}

impl Images {
    fn new(ctx: &GpuContext, (w, h): (u32, u32)) -> Self {
        let view = |t: wgpu::Texture| t.create_view(&Default::default());
        Self {
            size: (w, h),
            scene: view(dof_target(ctx, "dof scene", w, h)),
            depth: view(dof_depth(ctx, w, h)),
            coc: view(dof_target(ctx, "dof colour and coc", w, h)),
            a: view(dof_target(ctx, "dof a", w, h)),
            b: view(dof_target(ctx, "dof b", w, h)),
            half: view(dof_target(ctx, "dof half", w.div_ceil(2), h.div_ceil(2))),
        }
    }
}

/// The depth-of-field passes, their accumulator and their images.
pub struct DofFrame {
    /// Draws the scene into the frame's images ([`DOF_FORMAT`], its depth
    /// kept for the passes that read it); its background is the frame's.
    pub renderer: ForwardRenderer,
    dof: DepthOfField,
    accumulator: DofAccumulator,
    images: Option<Images>,
}

impl DofFrame {
    /// Pipelines presenting to `screen_format`; the images come with the
    /// first frame.
    pub fn new(ctx: &GpuContext, screen_format: wgpu::TextureFormat) -> Result<Self, GpuError> {
        let mut renderer = ForwardRenderer::new(ctx, DOF_FORMAT);
        renderer.keep_depth = true;
        let (dof, accumulator) = (DepthOfField::new(ctx, screen_format)?, DofAccumulator::new(ctx)?);
        Ok(Self { renderer, dof, accumulator, images: None })
    }

    /// Records one frame of `scene` seen by `camera` (the lens's field of
    /// view already set) into `target` (`size` pixels) by `method`;
    /// `uniforms` are the lens's ([`DofUniforms::for_lens`]). The scene's
    /// camera is left at the last view drawn.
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
    ) -> Result<(), GpuError> {
        if self.images.as_ref().is_none_or(|i| i.size != size) {
            self.images = Some(Images::new(ctx, size));
        }
        let images = self.images.as_ref().expect("made above");
        let u = *uniforms;
        let (dof, accumulator, renderer) = (&self.dof, &mut self.accumulator, &mut self.renderer);
        let inputs = |source| DofInputs { source, depth: &images.depth, sharp: &images.coc };
        if let DofMethod::Accumulation { aperture, focus } = method {
            let weight = 1.0 / aperture.len().max(1) as f32;
            for (k, &offset) in aperture.iter().enumerate() {
                scene.camera = camera.through_lens(offset, *focus);
                // Each pinhole frame is a view of its own (its own uniforms),
                // so the whole accumulation goes into one submission.
                let view = renderer.prepare_view_at(ctx, scene, k, DOF_FORMAT, Some(images.size.1))?;
                // Later frames are timed with the first but counted to their pass.
                let scene_time = if k == 0 {
                    timer.pass("scene")
                } else {
                    timer.attribute("scene");
                    None
                };
                renderer.encode(&view, encoder, &images.scene, &images.depth, scene_time)?;
                let accumulate_time = if k == 0 {
                    timer.compute_pass("accumulate")
                } else {
                    timer.attribute("accumulate");
                    None
                };
                accumulator.add(ctx, encoder, &images.scene, images.size, weight, k == 0, accumulate_time);
            }
            accumulator.resolve(ctx, encoder, &images.a, images.size);
            dof.encode(ctx, encoder, DofPass::Present, &u, &inputs(&images.a), target, true, timer.pass("present"));
            return Ok(());
        }
        scene.camera = camera;
        let view = renderer.prepare_view_at(ctx, scene, 0, DOF_FORMAT, Some(images.size.1))?;
        renderer.encode(&view, encoder, &images.scene, &images.depth, timer.pass("scene"))?;
        // The coc pass draws the image the others read as `sharp`: it reads the scene there instead.
        let coc_inputs = DofInputs { source: &images.scene, depth: &images.depth, sharp: &images.scene };
        dof.encode(ctx, encoder, DofPass::Coc, &u, &coc_inputs, &images.coc, true, timer.pass("coc"));
        let mut pass = |pass, uniforms: &DofUniforms, source, into, name| {
            dof.encode(ctx, encoder, pass, uniforms, &inputs(source), into, true, timer.pass(name));
        };
        let result = match method {
            DofMethod::CocOnly | DofMethod::Accumulation { .. } => &images.coc,
            DofMethod::Original => {
                let x = DofUniforms { axis: [1.0, 0.0, 1.0, 1.0], ..u };
                let y = DofUniforms { axis: [0.0, 1.0, 1.0, 1.0], ..u };
                pass(DofPass::BlurX, &x, &images.coc, &images.a, "blur x");
                pass(DofPass::BlurY, &y, &images.a, &images.b, "blur y");
                pass(DofPass::Composite, &u, &images.b, &images.a, "composite");
                &images.a
            }
            DofMethod::Gather { half: true } => {
                let g = DofUniforms { axis: [0.0, 0.0, 2.0, 2.0], ..u };
                pass(DofPass::Gather, &g, &images.coc, &images.half, "gather");
                pass(DofPass::Upsample, &u, &images.half, &images.a, "upsample");
                &images.a
            }
            DofMethod::Gather { half: false } => {
                pass(DofPass::Gather, &u, &images.coc, &images.a, "gather");
                &images.a
            }
        };
        pass(DofPass::Present, &u, result, target, "present");
        Ok(())
    }
}

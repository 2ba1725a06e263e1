//! A whole ambient-occlusion frame: the geometry pass, one of the AO
//! methods, and the present pass that lights the image by it.
//!
//! The disc elements are rebuilt into lucent-ao's tree and uploaded only in
//! a frame whose geometry changed (an object moved, or a mesh was cut
//! again), so a still scene pays for its tree once.

use super::{AoGeometry, AoImages, AoScreen, DiscAo, ScreenAo, ScreenPass};
use lucent_ao::{DiscParams, DiscTree};
use lucent_gpu::{FrameTarget, GpuContext, GpuError, PassTimer, wgpu};
use lucent_scene::Scene;

/// How a frame's AO is computed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AoMethod {
    /// No occlusion (AO 1 everywhere): the baseline.
    None,
    /// Bunnell's method (GPU Gems 2, chapter 14): every vertex is a disc
    /// element, the elements in lucent-ao's tree (rebuilt when the geometry
    /// moves). Each element pass computes every element's AO from the
    /// others (the tree takes distant groups as one disc; an opening of 0
    /// walks them all), the next weighting each occluder by its own AO to
    /// undo the first pass's double shadowing; a last gather per pixel makes
    /// the image, or the vertices' AO is interpolated over the triangles
    /// (`per_vertex`, the chapter's cheap final step).
    Disc {
        /// Evaluations: 1 plain, 2 weighted by the first, 3 (the last is
        /// the per-pixel gather unless `per_vertex`).
        passes: u32,
        /// The last evaluation per vertex, interpolated over the triangles,
        /// instead of a gather per pixel.
        per_vertex: bool,
    },
    /// What engines ship instead: horizon-based screen-space AO in the style
    /// of XeGTAO (slices and steps per side, a 4x4 denoise). It sees only
    /// what is on screen.
    Gtao {
        /// Screen directions per pixel.
        slices: u32,
        /// Depth samples per direction and side.
        steps: u32,
        /// Average the 4x4 noise pattern (edge-aware).
        denoise: bool,
    },
}

/// What a frame shows and how far occluders reach.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AoSettings {
    /// The method.
    pub method: AoMethod,
    /// The disc walk's opening and every method's occluder distance.
    pub params: DiscParams,
    /// The AO alone instead of the ambient-lit image.
    pub ao_only: bool,
    /// The background colour, linear.
    pub background: [f32; 3],
}

impl AoMethod {
    /// The passes a frame records with this method, in order.
    pub fn passes(&self) -> Vec<&'static str> {
        match *self {
            Self::Gtao { denoise: true, .. } => vec!["geometry", "gtao", "denoise", "present"],
            Self::Gtao { .. } => vec!["geometry", "gtao", "present"],
            Self::None => vec!["geometry", "present"],
            Self::Disc { per_vertex: true, .. } => vec!["elements", "geometry", "vertex ao", "present"],
            Self::Disc { passes, .. } if passes > 1 => vec!["geometry", "elements", "disc pixels", "present"],
            Self::Disc { .. } => vec!["geometry", "disc pixels", "present"],
        }
    }
}

/// The AO passes and what they keep between frames.
pub struct AoFrameRecorder {
    geometry: AoGeometry,
    screen: ScreenAo,
    disc: DiscAo,
    images: Option<AoImages>,
    /// The geometry the uploaded tree was built for.
    built: Option<u64>,
    /// How many times the elements were rebuilt and uploaded.
    pub rebuilds: u64,
    /// The number of disc elements of the last tree built.
    pub elements: usize,
    /// Whether the last frame built and uploaded the tree (its geometry
    /// moved) rather than keeping the one uploaded before.
    pub rebuilt_last: bool,
}

impl AoFrameRecorder {
    /// The passes' pipelines for a screen of `format`.
    pub fn new(ctx: &GpuContext, format: wgpu::TextureFormat) -> Result<Self, GpuError> {
        Ok(Self {
            geometry: AoGeometry::new(ctx)?,
            screen: ScreenAo::new(ctx, format)?,
            disc: DiscAo::new(ctx)?,
            images: None,
            built: None,
            rebuilds: 0,
            elements: 0,
            rebuilt_last: false,
        })
    }

    /// The images of the last frame: its AO is `ao`, or `raw` for GTAO
    /// without its denoise ([`AoFrameRecorder::shows_raw`]).
    pub fn images(&self) -> Option<&AoImages> {
        self.images.as_ref()
    }

    /// Whether a frame of `method` presents the raw AO image.
    pub fn shows_raw(method: &AoMethod) -> bool {
        matches!(method, AoMethod::Gtao { denoise: false, .. })
    }

    /// What became of each of `method`'s passes in the last frame: every
    /// pass runs, and the disc tree (built on the CPU and uploaded, first
    /// in the list) is kept while the geometry stands still.
    pub fn pass_states(&self, method: &AoMethod) -> Vec<lucent_graph::PlannedPass> {
        use lucent_graph::{PassStatus, PlannedPass};
        let run = |name: &str| PlannedPass { name: name.to_string(), status: PassStatus::Run };
        let mut states: Vec<PlannedPass> = method.passes().into_iter().map(run).collect();
        if matches!(method, AoMethod::Disc { .. }) {
            let status = if self.rebuilt_last { PassStatus::Run } else { PassStatus::UpToDate };
            states.insert(0, PlannedPass { name: "disc tree (CPU)".into(), status });
        }
        states
    }

    /// How many disc elements the last tree had and how often it was built.
    pub fn report(&self) -> String {
        format!("disc elements: {}, tree rebuilt and uploaded {} times", self.elements, self.rebuilds)
    }

    /// Records one frame of `scene`, seen by its camera, into `target`.
    pub fn encode(
        &mut self,
        ctx: &GpuContext,
        scene: &Scene,
        settings: &AoSettings,
        target: &FrameTarget<'_>,
        encoder: &mut wgpu::CommandEncoder,
        timer: &mut PassTimer,
    ) -> Result<(), GpuError> {
        if self.images.as_ref().is_none_or(|i| i.size != target.size) {
            self.images = Some(AoImages::new(ctx, target.size.0, target.size.1));
        }
        let images = self.images.as_ref().expect("made above");
        let params = &settings.params;
        let (passes, per_vertex) = match settings.method {
            AoMethod::Disc { passes, per_vertex } => (passes, per_vertex),
            _ => (1, false),
        };
        let disc = matches!(settings.method, AoMethod::Disc { .. });
        let key = lucent_gpu::geometry_key(scene);
        self.rebuilt_last = disc && self.built != Some(key);
        if self.rebuilt_last {
            let elements = super::scene_elements(scene)?;
            let tree = DiscTree::build(&elements).map_err(|e| GpuError::Scene(format!("the AO elements: {e}")))?;
            self.disc.upload(ctx, &tree)?;
            (self.elements, self.built, self.rebuilds) = (elements.len(), Some(key), self.rebuilds + 1);
        }
        if per_vertex {
            // The vertices' AO first: the geometry pass interpolates it.
            self.disc.encode_vertex_ao(ctx, encoder, passes, params, timer.compute_pass("elements"))?;
        }
        self.geometry.prepare(ctx, scene)?;
        let vertex_ao = if per_vertex { self.disc.vertex_ao() } else { None };
        self.geometry.encode(scene, encoder, images, vertex_ao, timer.pass("geometry"));
        let (slices, steps) = match settings.method {
            AoMethod::Gtao { slices, steps, .. } => (slices, steps),
            _ => (4, 8),
        };
        let gtao = [slices as f32, steps as f32, 0.25 * target.size.1 as f32];
        let uniforms =
            AoScreen::new(scene, target.size, params, passes > 1, gtao, settings.ao_only, settings.background)?;
        self.screen.write(ctx, &uniforms);
        let color = target.color;
        match settings.method {
            AoMethod::None => super::clear_ao(encoder, images),
            AoMethod::Disc { per_vertex: true, .. } => {
                let t = timer.pass("vertex ao");
                self.screen.encode(ctx, encoder, ScreenPass::VertexAo, images, false, color, t);
            }
            AoMethod::Disc { .. } => {
                if passes > 1 {
                    self.disc.encode_passes(ctx, encoder, passes, params, timer.compute_pass("elements"))?;
                }
                self.disc.encode_pixels(ctx, encoder, &self.screen, passes, images, timer.pass("disc pixels"))?;
            }
            AoMethod::Gtao { denoise, .. } => {
                self.screen.encode(ctx, encoder, ScreenPass::Gtao, images, false, color, timer.pass("gtao"));
                if denoise {
                    let t = timer.pass("denoise");
                    self.screen.encode(ctx, encoder, ScreenPass::Denoise, images, false, color, t);
                }
            }
        }
        let raw = Self::shows_raw(&settings.method);
        self.screen.encode(ctx, encoder, ScreenPass::Present, images, raw, color, timer.pass("present"));
        Ok(())
    }
}

//! Anti-aliasing against the ground truth: the `msaa` chart's and tests'
//! demos traced at many samples a pixel (converged at silhouettes) and at
//! one (through the pixel centres, as the GPU samples without
//! multisampling), and the edge and interior pixels that tell aliasing
//! apart from the technique's own error.

use crate::{Demo, Orbit};
use crate::{
    DemoError, Diffuse, HwShadowMap, HwShadowMapKnobs, Reflection, ReflectionKnobs, SHADOW_TARGET, knobs_for,
    render_image,
};
use image::RgbaImage;
use lucent_gpu::GpuContext;
use lucent_reference::glam::DVec3;
use lucent_reference::{DiscLight, RenderSettings, Uniform};

/// Samples a pixel of the converged reference: enough that a silhouette
/// pixel's coverage is within 1/64 of its area.
pub const EDGE_REFERENCE_SAMPLES: u32 = 64;

/// A demo the `msaa` chart measures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MsaaDemo {
    /// `diffuse`: two lit objects on the clear colour.
    Diffuse,
    /// `reflection`: the mirror and the room's objects.
    Reflection,
    /// `hwshadowmap` in its visibility view (what its truth traces).
    HwShadowMap,
}

impl MsaaDemo {
    /// The three, in the chart's order.
    pub const ALL: [Self; 3] = [Self::Diffuse, Self::Reflection, Self::HwShadowMap];

    /// The demo's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Diffuse => Diffuse::NAME,
            Self::Reflection => Reflection::NAME,
            Self::HwShadowMap => HwShadowMap::NAME,
        }
    }

    /// The knob assignments the GPU image is drawn with, before `msaa`.
    pub fn sets(self) -> Vec<String> {
        match self {
            Self::HwShadowMap => vec!["view=visibility".into()],
            _ => Vec::new(),
        }
    }

    /// The GPU's first frame at `size` with `sets` after [`Self::sets`].
    pub fn render(self, ctx: &GpuContext, sets: &[String], size: u32) -> Result<RgbaImage, DemoError> {
        let sets: Vec<String> = self.sets().into_iter().chain(sets.iter().cloned()).collect();
        let size = (size, size);
        Ok(match self {
            Self::Diffuse => render_image::<Diffuse>(ctx, &knobs_for::<Diffuse>(&sets)?, size, 1)?.0,
            Self::Reflection => render_image::<Reflection>(ctx, &knobs_for::<Reflection>(&sets)?, size, 1)?.0,
            Self::HwShadowMap => render_image::<HwShadowMap>(ctx, &knobs_for::<HwShadowMap>(&sets)?, size, 1)?.0,
        })
    }

    /// The demo's first frame at its defaults, `size` square, traced by
    /// lucent-reference at `spp` samples a pixel (1: the pixel centres).
    pub fn traced(self, size: u32, spp: u32) -> Result<RgbaImage, DemoError> {
        let settings = RenderSettings { samples_per_pixel: spp, ..RenderSettings::new(size, size) };
        let camera = |view: Orbit| view.camera(1.0);
        let image = match self {
            Self::Diffuse => {
                let mut scene = Diffuse::scene(&knobs_for::<Diffuse>(&[])?.typed())?;
                scene.camera = camera(Diffuse::initial_view());
                let settings = RenderSettings { shadows: false, ..settings };
                lucent_reference::render(&scene, &settings, &Uniform(DVec3::ZERO))?
            }
            Self::Reflection => {
                let knobs: ReflectionKnobs = knobs_for::<Reflection>(&[])?.typed();
                let at = Reflection::mirror_at(&knobs);
                let mut scene = Reflection::scene(0.0, at, false);
                scene.camera = camera(Reflection::initial_view());
                scene.camera.frame.origin += at;
                let settings = RenderSettings { shadows: false, max_depth: 2, ..settings };
                lucent_reference::render(&scene, &settings, &Uniform(DVec3::ZERO))?
            }
            Self::HwShadowMap => {
                let knobs: HwShadowMapKnobs = knobs_for::<HwShadowMap>(&[])?.typed();
                let mut scene = HwShadowMap::scene(&knobs)?;
                scene.camera = camera(HwShadowMap::initial_view());
                let center = HwShadowMap::light_position(&knobs).as_dvec3();
                let light = DiscLight { center, axis: SHADOW_TARGET.as_dvec3() - center, radius: 0.0, samples: 1 };
                let mut image = lucent_reference::light_visibility(&scene, &settings, &light)?;
                // As the window's truth of the view: red the visibility,
                // green the object seen plus one, 0 where every sample missed.
                let sky = [0.02, 0.02, 0.03];
                image.linear.iter_mut().for_each(|p| *p = if p[1] == 0.0 { sky } else { [p[0]; 3] });
                image
            }
        };
        Ok(image.to_srgb8())
    }
}

/// Edge pixels: where the centre sample and the converged pixel differ by
/// more than 8 of 255 in a channel, so the pixel straddles a silhouette (or
/// another discontinuity smaller than a pixel). Interior: more than two
/// pixels from any edge pixel. Both images are of one size.
pub fn edge_masks(centre: &RgbaImage, converged: &RgbaImage) -> (Vec<bool>, Vec<bool>) {
    let (w, h) = (i64::from(centre.width()), i64::from(centre.height()));
    let edge: Vec<bool> = centre
        .pixels()
        .zip(converged.pixels())
        .map(|(a, b)| a.0.iter().zip(b.0).any(|(x, y)| (i32::from(*x) - i32::from(y)).abs() > 8))
        .collect();
    let near_edge = |i: i64| {
        let (x, y) = (i % w, i / w);
        (-2..=2).any(|dy| {
            (-2..=2).any(|dx| {
                let (u, v) = (x + dx, y + dy);
                (0..w).contains(&u) && (0..h).contains(&v) && edge[(v * w + u) as usize]
            })
        })
    };
    let interior = (0..w * h).map(|i| !near_edge(i)).collect();
    (edge, interior)
}

/// The GPU's FLIP against the converged picture at the edge and interior
/// pixels of [`edge_masks`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeErrors {
    /// FLIP mean over the edge pixels.
    pub edge: f64,
    /// FLIP mean over the interior pixels.
    pub interior: f64,
    /// FLIP mean over the whole image (what the demo's truth reports).
    pub whole: f64,
    /// How many pixels are edge pixels.
    pub edge_pixels: usize,
}

/// The traced pictures of one demo, for [`EdgeTruth::errors`] of any
/// number of GPU images.
pub struct EdgeTruth {
    /// The picture at [`EDGE_REFERENCE_SAMPLES`] samples a pixel.
    pub converged: RgbaImage,
    edge: Vec<bool>,
    interior: Vec<bool>,
}

impl EdgeTruth {
    /// `demo` traced at `size` through the pixel centres and converged.
    pub fn new(demo: MsaaDemo, size: u32) -> Result<Self, DemoError> {
        let (centre, converged) = (demo.traced(size, 1)?, demo.traced(size, EDGE_REFERENCE_SAMPLES)?);
        let (edge, interior) = edge_masks(&centre, &converged);
        Ok(Self { converged, edge, interior })
    }

    /// `gpu`'s errors at the edges and inside: the means of the whole
    /// image's FLIP map over each set of pixels.
    pub fn errors(&self, gpu: &RgbaImage) -> Result<EdgeErrors, DemoError> {
        let map = lucent_eval::flip_per_pixel(&self.converged, gpu)?;
        let mean = |mask: &[bool]| {
            let (sum, n) = map
                .iter()
                .zip(mask)
                .filter(|(_, m)| **m)
                .fold((0.0, 0usize), |(s, n), (e, _)| (s + f64::from(*e), n + 1));
            sum / n.max(1) as f64
        };
        Ok(EdgeErrors {
            edge: mean(&self.edge),
            interior: mean(&self.interior),
            whole: mean(&vec![true; map.len()]),
            edge_pixels: self.edge.iter().filter(|&&e| e).count(),
        })
    }

    /// How many pixels are interior pixels.
    pub fn interior_pixels(&self) -> usize {
        self.interior.iter().filter(|&&i| i).count()
    }
}

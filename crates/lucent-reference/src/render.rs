//! Settings, the integrator, and the image it produces.

use crate::camera::{CameraRay, CameraRays, Lens};
use crate::geometry::{Geometry, ObjectData, SurfacePoint};
use crate::ray::Rays4;
use crate::sampling::{Rng, concentric_disk, cosine_hemisphere, orthonormal_basis};
use crate::{Environment, EnvironmentCube, LaneWidth, Ray, ReferenceError, Textures};
use glam::{DVec2, DVec3};
use image::{Rgb, Rgb32FImage, Rgba, RgbaImage};
use indicatif::{ProgressBar, ProgressStyle};
use lucent_light::{
    Light, Lights, TextureSampler, bounce,
    lanes::{LANES, Lanes},
    optics::{fresnel_dielectric, refract_dir},
    safe_normalize,
};
use lucent_scene::{Scene, Surface};
use rayon::prelude::*;
use std::borrow::Cow;
use std::io::IsTerminal;
use std::path::Path;

/// Largest image accepted, in pixels: 2^28 (16384 x 16384), 3 GiB of linear RGB.
pub const MAX_PIXELS: u64 = 1 << 28;

/// Largest [`RenderSettings::max_depth`]: glass splits a path in two at every
/// hit, so the work can double with each level.
pub const MAX_DEPTH: u32 = 64;

/// Branches of a glass path tree that would contribute less than this
/// (relative to the pixel) are not traced: 1e-5 is thirty times below the
/// smallest step of an 8-bit sRGB image, so pruning them never shows, and it
/// keeps the tree from growing as 2^depth inside a glass object.
const MIN_WEIGHT: f64 = 1e-5;

/// Renders expected to trace fewer rays than this finish in well under a
/// second, before a progress bar would be worth reading.
const LONG_RENDER_RAYS: u64 = 1 << 20;

/// What a primary ray that hits nothing shows.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Background {
    /// A constant linear colour, as the GPU's clear colour.
    Color(DVec3),
    /// The environment, as secondary rays see it.
    Environment,
}

/// Ambient occlusion: the fraction of a cosine-weighted hemisphere that is
/// open within a distance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AoSettings {
    /// Rays per hit point, >= 1.
    pub samples: u32,
    /// Occluders farther than this do not count, > 0 (may be infinite).
    pub max_distance: f64,
}

/// Everything a render needs besides the scene and the environment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderSettings {
    /// Image width in pixels, >= 1.
    pub width: u32,
    /// Image height in pixels, >= 1.
    pub height: u32,
    /// What primary rays that miss show.
    pub background: Background,
    /// Whether lit surfaces test each light for occlusion (hard shadows).
    pub shadows: bool,
    /// Mirror and glass bounces traced against the scene; a ray beyond it
    /// sees the environment. 0 makes mirrors reflect the environment alone.
    pub max_depth: u32,
    /// When set, the ambient term of lit surfaces is scaled by their
    /// ambient occlusion (the lecture's ambient becomes "ambient that can
    /// reach the point").
    pub ao: Option<AoSettings>,
    /// A thin lens for depth of field; `None` is a pinhole, as the GPU.
    pub lens: Option<Lens>,
    /// Samples per pixel, >= 1. With 1 the ray goes through the pixel
    /// centre, exactly as the GPU samples; with more, each sample is at a
    /// random point of the pixel (antialiasing) and of the lens.
    pub samples_per_pixel: u32,
    /// Seed of every random choice; the same seed gives the same image, bit
    /// for bit, on any number of threads.
    pub seed: u64,
}

impl Default for RenderSettings {
    /// 256x256, the GPU's clear colour, shadows on, depth 8, no AO, pinhole,
    /// one sample per pixel, seed 0.
    fn default() -> Self {
        Self {
            width: 256,
            height: 256,
            background: Background::Color(DVec3::new(0.02, 0.02, 0.03)),
            shadows: true,
            max_depth: 8,
            ao: None,
            lens: None,
            samples_per_pixel: 1,
            seed: 0,
        }
    }
}

impl RenderSettings {
    /// The defaults at another size.
    pub fn new(width: u32, height: u32) -> Self {
        Self { width, height, ..Self::default() }
    }

    /// Checks every setting, naming the first that is unusable.
    pub fn validate(&self) -> Result<(), ReferenceError> {
        let pixels = u64::from(self.width) * u64::from(self.height);
        if pixels == 0 || pixels > MAX_PIXELS {
            return Err(ReferenceError::ImageSize { width: self.width, height: self.height, max: MAX_PIXELS });
        }
        if self.samples_per_pixel == 0 {
            return Err(ReferenceError::ZeroSamples { what: "samples_per_pixel" });
        }
        if let Some(ao) = self.ao {
            if ao.samples == 0 {
                return Err(ReferenceError::ZeroSamples { what: "ao.samples" });
            }
            if ao.max_distance.is_nan() || ao.max_distance <= 0.0 {
                return Err(ReferenceError::AoDistance(ao.max_distance));
            }
        }
        if let Some(lens) = self.lens {
            lens.validate()?;
        }
        if let Background::Color(c) = self.background
            && !c.is_finite()
        {
            return Err(ReferenceError::Background(c.to_array()));
        }
        if self.max_depth > MAX_DEPTH {
            return Err(ReferenceError::MaxDepth { depth: self.max_depth, max: MAX_DEPTH });
        }
        Ok(())
    }
}

/// How many rays of each kind a render traced.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RenderStats {
    /// Camera rays.
    pub primary: u64,
    /// Rays towards lights.
    pub shadow: u64,
    /// Mirror and glass rays.
    pub secondary: u64,
    /// Ambient-occlusion rays.
    pub ao: u64,
}

impl RenderStats {
    /// All rays.
    pub fn rays(&self) -> u64 {
        self.primary + self.shadow + self.secondary + self.ao
    }

    fn sum(a: Self, b: Self) -> Self {
        Self {
            primary: a.primary + b.primary,
            shadow: a.shadow + b.shadow,
            secondary: a.secondary + b.secondary,
            ao: a.ao + b.ao,
        }
    }
}

/// A rendered image: linear RGB in f32, row after row from the top.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Linear RGB, `width * height` pixels, row-major from the top-left.
    pub linear: Vec<[f32; 3]>,
    /// What the render traced.
    pub stats: RenderStats,
}

/// The sRGB encoding of a linear value as an 8-bit sRGB render target
/// (`Rgba8UnormSrgb`) stores it: clamped to [0, 1], the standard piecewise
/// transfer function, rounded to nearest. NaN encodes as 0.
pub fn srgb_encode(linear: f32) -> u8 {
    let c = if linear.is_nan() { 0.0 } else { f64::from(linear).clamp(0.0, 1.0) };
    let s = if c <= 0.0031308 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 };
    (s * 255.0).round() as u8
}

impl Image {
    /// The linear RGB of pixel `(x, y)`, y down.
    ///
    /// # Panics
    ///
    /// When `(x, y)` is outside the image, like slice indexing (without the
    /// check, `x == width` would quietly read the next row's first pixel);
    /// [`Self::get`] returns `None` instead.
    pub fn pixel(&self, x: u32, y: u32) -> [f32; 3] {
        self.get(x, y).unwrap_or_else(|| panic!("pixel ({x}, {y}) is outside the {}x{} image", self.width, self.height))
    }

    /// The linear RGB of pixel `(x, y)`, or `None` outside the image.
    pub fn get(&self, x: u32, y: u32) -> Option<[f32; 3]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        self.linear.get((y as usize) * (self.width as usize) + x as usize).copied()
    }

    /// The image as an 8-bit sRGB target would hold it, with alpha 255.
    pub fn to_srgb8(&self) -> RgbaImage {
        RgbaImage::from_fn(self.width, self.height, |x, y| {
            let [r, g, b] = self.pixel(x, y);
            Rgba([srgb_encode(r), srgb_encode(g), srgb_encode(b), 255])
        })
    }

    /// The linear values as an `image` buffer (for OpenEXR or HDR writers).
    pub fn to_rgb32f(&self) -> Rgb32FImage {
        Rgb32FImage::from_fn(self.width, self.height, |x, y| Rgb(self.pixel(x, y)))
    }

    /// Writes [`Self::to_srgb8`] as a PNG.
    pub fn save_png(&self, path: impl AsRef<Path>) -> Result<(), ReferenceError> {
        let path = path.as_ref();
        self.to_srgb8()
            .save_with_format(path, image::ImageFormat::Png)
            .map_err(|source| ReferenceError::Png { path: path.to_owned(), source })
    }
}

/// Renders `scene` as the GPU forward pass would shade it, plus what a
/// rasteriser cannot do: hard shadows, mirrors, glass, ambient occlusion and
/// depth of field, as `settings` asks.
///
/// Lit surfaces are shaded by their object's `lucent_light` model with the
/// lights that reach them; mirrors and glass trace further rays, which see
/// `env` when they leave the scene. Shadow rays treat every surface as
/// opaque, glass included: caustics are beyond a hard-shadow reference.
/// Both sides of a triangle are visible (the GPU culls back faces, which
/// only shows where a mesh is open or the camera is inside it).
pub fn render(scene: &Scene, settings: &RenderSettings, env: &dyn Environment) -> Result<Image, ReferenceError> {
    run(scene, settings, env, Textures::NONE, Mode::Shade, |objects| Ok(vec![Pass::rgb(objects)]))
}

/// [`render`] with `albedo` as every object's texture, as the forward pass
/// binds one texture to every object of a demo (the slide of the `Projected`
/// model, an albedo); without it the models read white.
pub fn render_textured(
    scene: &Scene,
    settings: &RenderSettings,
    env: &dyn Environment,
    albedo: &(dyn TextureSampler + Sync),
) -> Result<Image, ReferenceError> {
    run(scene, settings, env, Textures::albedo(albedo), Mode::Shade, |objects| Ok(vec![Pass::rgb(objects)]))
}

/// The ambient occlusion of what each pixel sees, as a grey image: 1 where
/// the hemisphere above the first hit is open within
/// `settings.ao.max_distance`, 0 where it is closed, and 1 where the pixel
/// sees nothing. Needs `settings.ao`.
pub fn ambient_occlusion(scene: &Scene, settings: &RenderSettings) -> Result<Image, ReferenceError> {
    let ao = settings.ao.ok_or(ReferenceError::AoMissing)?;
    let env = crate::Uniform(DVec3::ZERO);
    run(scene, settings, &env, Textures::NONE, Mode::Ao(ao), |objects| Ok(vec![Pass::rgb(objects)]))
}

#[derive(Clone, Copy)]
pub(crate) enum Mode {
    Shade,
    Ao(AoSettings),
    /// The light's visibility, with the light in eye space.
    Visibility(crate::DiscLight),
}

/// One full trace of every pixel, weighted into the result: one for an RGB
/// render, one per wavelength for a spectral one.
pub(crate) struct Pass {
    /// The wavelength this pass traces, for surfaces whose reflectance
    /// depends on it.
    pub wavelength_nm: Option<f64>,
    /// Index of refraction of each object (1 where it is not a dielectric).
    pub iors: Vec<f64>,
    /// What the pass's radiance contributes to the pixel's RGB.
    pub weight: DVec3,
}

impl Pass {
    pub(crate) fn rgb(objects: &[ObjectData]) -> Self {
        let iors = objects
            .iter()
            .map(|o| match o.surface {
                Surface::Dielectric { ior } => f64::from(ior),
                _ => 1.0,
            })
            .collect();
        Self { wavelength_nm: None, iors, weight: DVec3::ONE }
    }
}

/// A scene with its world-space triangles and BVH built once, to render
/// it many times: with other settings, samples or environments, as the
/// charts and tests do, without paying the build each time (for a million
/// triangles it costs more than a small render). The scene's camera and
/// lights are read at each render; its meshes and transforms only here.
pub struct Prepared<'a> {
    scene: std::borrow::Cow<'a, Scene>,
    geometry: Geometry,
}

impl<'a> Prepared<'a> {
    /// Builds the geometry of `scene`.
    pub fn new(scene: &'a Scene) -> Result<Self, ReferenceError> {
        Self::from_cow(std::borrow::Cow::Borrowed(scene))
    }

    fn from_cow(scene: std::borrow::Cow<'a, Scene>) -> Result<Self, ReferenceError> {
        // As in `run`: a broken camera is named before the geometry built in its space.
        CameraRays::new(&scene.camera, 1, 1, None)?;
        let geometry = Geometry::new(&scene)?;
        Ok(Self { scene, geometry })
    }

    /// A [`Prepared`] that owns its scene: what a caller keeps to trace the
    /// same scene pass after pass (a window's live ground truth, sixteen
    /// passes of a soft shadow), where building the BVH again for each
    /// pass would cost more than the pass at a million triangles.
    pub fn owned(scene: Scene) -> Result<Prepared<'static>, ReferenceError> {
        Prepared::from_cow(std::borrow::Cow::Owned(scene))
    }

    /// The scene it was prepared from.
    pub fn scene(&self) -> &Scene {
        &self.scene
    }

    /// This prepared scene walking its coherent rays `width` lanes at a
    /// time (by default eight where the CPU has AVX2, four elsewhere or
    /// with `LUCENT_LANES=4`): the same image, bit for bit, at either width.
    pub fn with_lanes(mut self, width: LaneWidth) -> Self {
        self.geometry.bvh = self.geometry.bvh.with_lanes(width);
        self
    }

    /// The lane width its walks run at.
    pub fn lanes(&self) -> LaneWidth {
        self.geometry.bvh.lanes()
    }

    /// This prepared scene shading its lit points four at a time from a
    /// beam's columns through `lucent_light::Model::shade_columns` (`true`,
    /// the default) or one at a time, each hit resolved as a row, through
    /// `Model::shade` (`false`): the same image, bit for bit; the rays
    /// bench measures one against the other.
    pub fn with_batch_shading(mut self, on: bool) -> Self {
        self.geometry.batch_shading = on;
        self
    }

    /// This prepared scene making the camera rays of a pinhole and the
    /// shadow rays to a point light four at a time in lanes (`true`, the
    /// default: their divisions and square roots in one instruction for
    /// four rays, `CameraRays::pinhole_rays`, `Rays4::new`, and a
    /// directional light's shadow rays moved in lanes, `Rays4::moved`) or
    /// one at a time (`false`): the same image, bit for bit; the rays bench
    /// measures one against the other.
    pub fn with_lane_setup(mut self, on: bool) -> Self {
        self.geometry.lane_setup = on;
        self
    }

    /// This prepared scene interpolating a hit's tangent and texture
    /// coordinates only where the object's model reads them (`true`, the
    /// default; `lucent_light::Model::reads_surface`) or at every hit
    /// resolved one at a time (`false`): the same image, bit for bit.
    /// Points shaded in batches are resolved in columns and never read
    /// either, so on scenes of such models (the rays bench's) the two do
    /// the same work; `tests/lanes.rs` checks a textured scene both ways.
    pub fn with_lazy_hits(mut self, on: bool) -> Self {
        self.geometry.lazy_hits = on;
        self
    }

    /// [`render`] of the prepared scene.
    pub fn render(&self, settings: &RenderSettings, env: &dyn Environment) -> Result<Image, ReferenceError> {
        self.run(settings, env, Textures::NONE, Mode::Shade)
    }

    /// [`render_textured`] of the prepared scene.
    pub fn render_textured(
        &self,
        settings: &RenderSettings,
        env: &dyn Environment,
        albedo: &(dyn TextureSampler + Sync),
    ) -> Result<Image, ReferenceError> {
        self.run(settings, env, Textures::albedo(albedo), Mode::Shade)
    }

    /// [`Self::render`] with `textures` as every object's textures: the
    /// albedo and the normal map a demo binds to all its objects.
    pub fn render_with(
        &self,
        settings: &RenderSettings,
        env: &dyn Environment,
        textures: Textures<'_>,
    ) -> Result<Image, ReferenceError> {
        self.run(settings, env, textures, Mode::Shade)
    }

    /// One pass of `mode`, in the colours of its objects.
    pub(crate) fn run(
        &self,
        settings: &RenderSettings,
        env: &dyn Environment,
        textures: Textures<'_>,
        mode: Mode,
    ) -> Result<Image, ReferenceError> {
        run_with(&self.scene, &self.geometry, settings, env, textures, mode, Walk::Packets, |objects| {
            Ok(vec![Pass::rgb(objects)])
        })
    }

    /// [`ambient_occlusion`] of the prepared scene.
    pub fn ambient_occlusion(&self, settings: &RenderSettings) -> Result<Image, ReferenceError> {
        let ao = settings.ao.ok_or(ReferenceError::AoMissing)?;
        let env = crate::Uniform(DVec3::ZERO);
        run_with(&self.scene, &self.geometry, settings, &env, Textures::NONE, Mode::Ao(ao), Walk::Packets, |objects| {
            Ok(vec![Pass::rgb(objects)])
        })
    }
}

/// Validates, prepares the scene, and traces every pass of every pixel in
/// parallel over rows.
pub(crate) fn run(
    scene: &Scene,
    settings: &RenderSettings,
    env: &dyn Environment,
    textures: Textures<'_>,
    mode: Mode,
    passes: impl FnOnce(&[ObjectData]) -> Result<Vec<Pass>, ReferenceError>,
) -> Result<Image, ReferenceError> {
    settings.validate()?;
    // The camera is checked before the geometry, which is built in its
    // eye space, so that a broken camera is named as such.
    CameraRays::new(&scene.camera, settings.width, settings.height, settings.lens)?;
    let geometry = Geometry::new(scene)?;
    run_with(scene, &geometry, settings, env, textures, mode, Walk::Packets, passes)
}

/// How camera rays are walked: four together where that gives the same
/// numbers (the renders), or one at a time (what tests compare them with).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Walk {
    Packets,
    #[cfg_attr(not(test), allow(dead_code))]
    OneRay,
}

/// [`run`] on geometry built before.
#[allow(clippy::too_many_arguments)]
fn run_with(
    scene: &Scene,
    geometry: &Geometry,
    settings: &RenderSettings,
    env: &dyn Environment,
    textures: Textures<'_>,
    mode: Mode,
    walk: Walk,
    passes: impl FnOnce(&[ObjectData]) -> Result<Vec<Pass>, ReferenceError>,
) -> Result<Image, ReferenceError> {
    settings.validate()?;
    let camera = CameraRays::new(&scene.camera, settings.width, settings.height, settings.lens)?;
    let eye_lights = scene.eye_lights()?;
    let passes = passes(&geometry.objects)?;
    let items = eye_lights.items();
    // Every subset of the lights, by bit mask, so that shading a pixel with
    // the lights its shadow rays reached allocates nothing. A light that
    // does not reach the point stays in its place with no colour, rather
    // than leaving the list: models that treat a light by its place (the
    // `shadowed` model's spot is the first) must see the same light there
    // whatever else is occluded. Its terms are +0 (a colour of 0 times a
    // finite, non-negative term), which leaves every sum's bits as they were.
    let light_sets = (0..1usize << items.len())
        .map(|mask| {
            let visible = items
                .iter()
                .enumerate()
                .map(|(i, l)| if mask >> i & 1 == 1 { *l } else { Light { color: DVec3::ZERO, ..*l } })
                .collect();
            Lights::new(eye_lights.ambient(), visible).map(|mut l| {
                l.environment = eye_lights.environment;
                l.projector = eye_lights.projector;
                // The shadow light's cone (and slide) still shape its light;
                // visibility comes from the shadow rays, so the shadow
                // model's depth map is the far plane everywhere.
                l.shadow = eye_lights.shadow;
                l
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let shadow_targets: Vec<ShadowTarget> = items.iter().map(ShadowTarget::of).collect();
    let tracers: Vec<Tracer> = passes
        .iter()
        .map(|pass| Tracer {
            geometry,
            env,
            textures,
            settings,
            camera: &camera,
            lights: items,
            shadow_targets: &shadow_targets,
            ambient: eye_lights.ambient(),
            light_sets: &light_sets,
            pass,
        })
        .collect();

    let per_hit =
        1 + if settings.shadows { items.len() as u64 } else { 0 } + settings.ao.map_or(0, |ao| u64::from(ao.samples));
    // Only a progress estimate: saturating, so absurd settings cannot overflow it.
    let expected = [u64::from(settings.height), u64::from(settings.samples_per_pixel), tracers.len() as u64, per_hit]
        .into_iter()
        .fold(u64::from(settings.width), u64::saturating_mul);
    let progress = Progress::start(settings.height, expected);
    let width = settings.width as usize;
    let mut linear = vec![[0f32; 3]; width * settings.height as usize];
    let stats = linear
        .par_chunks_mut(width)
        .enumerate()
        .map(|(y, row)| {
            let mut stats = RenderStats::default();
            // The beams' arrays, made once a row rather than once a beam.
            let mut scratch = Box::new(Scratch::new());
            let store = |out: &mut [f32; 3], v: DVec3| {
                let v = v.as_vec3();
                *out = if v.is_finite() { v.to_array() } else { [0.0; 3] };
            };
            // At one sample a pixel (AO or not) and at a few without AO
            // (2 to 16), neighbours of the row are traced together
            // (`pixels`); else a pixel's samples are (`primary_beam`).
            // Not the few where the scene has over `DENSE` triangles a
            // pixel: there a beam some pixels wide meets many more leaves
            // than one pixel's (on the reference-speed chart's scene at 8
            // samples, 10^4 and 10^5 triangles ran 1.5 and 1.25 times as
            // fast with it, 10^6 0.8 times).
            let packets = walk == Walk::Packets;
            let spp = settings.samples_per_pixel as usize;
            let pixels_in_image = settings.width as usize * settings.height as usize;
            let sparse = geometry.bvh.triangles().len() <= DENSE * pixels_in_image;
            let few = spp == 1 || sparse && settings.ao.is_none() && (2..=PIXELS).contains(&spp);
            let rows = packets && matches!(mode, Mode::Shade) && few;
            let mut x = 0;
            while x < row.len() {
                if rows && x + 1 < row.len() {
                    let n = (SAMPLE_BEAM / spp).min(PIXELS).min(row.len() - x);
                    let mut values = [DVec3::ZERO; PIXELS];
                    pixels(&tracers, settings, (x as u32, y as u32), &mut values[..n], &mut scratch, &mut stats);
                    for (k, v) in values[..n].iter().enumerate() {
                        store(&mut row[x + k], *v);
                    }
                    x += n;
                    continue;
                }
                let at = (x as u32, y as u32);
                store(&mut row[x], pixel(&tracers, mode, settings, packets, at, &mut scratch, &mut stats));
                x += 1;
            }
            progress.inc();
            stats
        })
        .reduce(RenderStats::default, RenderStats::sum);
    progress.finish();
    Ok(Image { width: settings.width, height: settings.height, linear, stats })
}

/// The pixel's value: each pass restarts the pixel's random sequence, so
/// passes that differ only in a wavelength-dependent quantity see the same
/// samples (and a spectral render of a grey scene equals the RGB render).
fn pixel(
    tracers: &[Tracer],
    mode: Mode,
    settings: &RenderSettings,
    packets: bool,
    (x, y): (u32, u32),
    scratch: &mut Scratch,
    stats: &mut RenderStats,
) -> DVec3 {
    let spp = settings.samples_per_pixel;
    let mut total = DVec3::ZERO;
    for tracer in tracers {
        let mut rng = Rng::for_pixel(settings.seed, x, y);
        let mut sum = DVec3::ZERO;
        tracer.samples(mode, packets, (x, y), 0, &mut rng, &mut sum, scratch, stats);
        total += tracer.pass.weight * (sum / f64::from(spp));
    }
    total
}

/// [`pixel`] of `out.len()` neighbours of a row from `(x, y)`, each of a
/// few samples (at most half a beam, and one where AO draws), their
/// samples traced together as one beam ([`Tracer::pixels_beam`]): a beam
/// of one pixel's few samples would share the walk's fixed costs among
/// that few rays. Each pixel draws from its own generator, in its own
/// order, so this is the one-pixel path exactly.
fn pixels(
    tracers: &[Tracer],
    settings: &RenderSettings,
    (x, y): (u32, u32),
    out: &mut [DVec3],
    scratch: &mut Scratch,
    stats: &mut RenderStats,
) {
    let spp = settings.samples_per_pixel;
    out.fill(DVec3::ZERO);
    for tracer in tracers {
        let mut rngs: [Rng; PIXELS] = std::array::from_fn(|k| Rng::for_pixel(settings.seed, x + k as u32, y));
        let mut sums = [DVec3::ZERO; PIXELS];
        let m = out.len();
        let done = tracer.pixels_beam((x, y), &mut rngs[..m], &mut sums[..m], scratch, stats);
        for (p, total) in out.iter_mut().enumerate() {
            // A pixel whose shading drew numbers finishes as `pixel` would.
            if done[p] < spp {
                let at = (x + p as u32, y);
                tracer.samples(Mode::Shade, true, at, done[p], &mut rngs[p], &mut sums[p], scratch, stats);
            }
            *total += tracer.pass.weight * (sums[p] / f64::from(spp));
        }
    }
}

/// Pixels a beam of several pixels' samples holds, at most.
const PIXELS: usize = SAMPLE_BEAM / 2;
/// Triangles a pixel above which a few samples a pixel are traced a pixel
/// to a beam rather than several (see `run_with`).
const DENSE: usize = 4;

/// A pixel's samples traced together, at most.
const SAMPLE_BEAM: usize = 32;
/// Rays a beam of camera rays holds.
const BEAM: usize = SAMPLE_BEAM;

/// What a beam of camera rays needs: the rays, their hits, and for lit
/// points the lights that reach them (a [`Tracer::lit`] mask) and the
/// shadow rays that took. Kept between beams, so that tracing one fills
/// arrays instead of building and moving them.
struct Scratch {
    /// Each sample's image point (pixel units) and lens draw, from which
    /// its camera ray is made.
    image: [DVec2; BEAM],
    lens: [DVec2; BEAM],
    camera: [CameraRay; BEAM],
    /// The generator after each sample's draws.
    after: [Rng; BEAM],
    /// The camera rays the walks take, in fours (ray `k` is lane `k % 4`
    /// of `rays[k / 4]`).
    rays: [Rays4; BEAM / 4],
    t_min: [f32; BEAM],
    t_max: [f32; BEAM],
    hits: [Option<crate::bvh::Hit>; BEAM],
    /// The walks' beam, kept from one walk to the next.
    walks: crate::bvh::WalkScratch,
    /// The hits resolved for shading, in columns.
    at: BeamPoints,
    masks: [usize; BEAM],
    shadow_rays: [u64; BEAM],
    /// One light's shadow rays, ray `k` off lane `k`'s point (those of
    /// points that do not face the light not valid), and their lengths.
    shadow: [Rays4; BEAM / 4],
    shadow_t: [f32; BEAM],
    blocked: [bool; BEAM],
    /// Each lit point's radiance, where it was shaded in a batch
    /// ([`Tracer::shade_lit`]) before its lane's turn.
    shaded: [Option<DVec3>; BEAM],
}

impl Scratch {
    fn new() -> Self {
        let camera = CameraRay { origin: DVec3::ZERO, dir: DVec3::Z, t_min: 0.0, t_max: 0.0 };
        Self {
            image: [DVec2::ZERO; BEAM],
            lens: [DVec2::ZERO; BEAM],
            camera: [camera; BEAM],
            after: std::array::from_fn(|_| Rng::new(0)),
            rays: [Rays4::NONE; BEAM / 4],
            t_min: [0.0; BEAM],
            t_max: [0.0; BEAM],
            hits: [None; BEAM],
            walks: crate::bvh::WalkScratch::default(),
            at: BeamPoints::new(),
            masks: [0; BEAM],
            shadow_rays: [0; BEAM],
            shadow: [Rays4::NONE; BEAM / 4],
            shadow_t: [0.0; BEAM],
            blocked: [false; BEAM],
            shaded: [None; BEAM],
        }
    }
}

/// A beam's hits resolved for shading, a lane a hit and a column an axis
/// (lane `k`'s point on axis `c` is `p[c][k]`): [`Geometry::surfaces`]
/// four lanes at a time, so that the shadow rays and the batch shading
/// load four lanes where they lie. Lanes without a hit are zero.
struct BeamPoints {
    p: [[f64; BEAM]; 3],
    ng: [[f64; BEAM]; 3],
    ns: [[f64; BEAM]; 3],
    /// Where the lit points' shadow rays leave ([`SurfacePoint::origin`]
    /// towards the normal).
    origin: [[f64; BEAM]; 3],
    /// Each hit's object.
    object: [u32; BEAM],
    /// The lanes whose hit is on a lit surface ([`Surface::Lit`]).
    lit: u32,
}

impl BeamPoints {
    fn new() -> Self {
        let zero = [[0.0; BEAM]; 3];
        Self { p: zero, ng: zero, ns: zero, origin: zero, object: [0; BEAM], lit: 0 }
    }

    /// Lane `k` of the columns `c`.
    #[inline(always)]
    fn lane(c: &[[f64; BEAM]; 3], k: usize) -> DVec3 {
        DVec3::new(c[0][k], c[1][k], c[2][k])
    }

    /// What a model reads of lanes `k..k + 4` seen from the eye: their
    /// points (`p - 0`, which is `p` bit for bit) and shading normals, as
    /// they lie.
    #[inline(always)]
    fn seen_from_eye(&self, k: usize) -> lucent_light::lanes::PointColumns {
        let (p, ns) = (&self.p, &self.ns);
        lucent_light::lanes::PointColumns {
            position: [four_of(&p[0], k), four_of(&p[1], k), four_of(&p[2], k)],
            normal: [four_of(&ns[0], k), four_of(&ns[1], k), four_of(&ns[2], k)],
        }
    }

    /// [`Self::seen_from_eye`] of the lanes `ks`, gathered.
    #[inline(always)]
    fn gathered_from_eye(&self, ks: [usize; LANES]) -> lucent_light::lanes::PointColumns {
        let mut at = lucent_light::lanes::PointColumns { position: [[0.0; LANES]; 3], normal: [[0.0; LANES]; 3] };
        for (i, &k) in ks.iter().enumerate() {
            for c in 0..3 {
                (at.position[c][i], at.normal[c][i]) = (self.p[c][k], self.ns[c][k]);
            }
        }
        at
    }

    /// Four lanes from `start` of the columns `c`, as `L`.
    #[inline(always)]
    fn four<L: Lanes>(t: L::Token, c: &[[f64; BEAM]; 3], start: usize) -> [L; 3] {
        // No closure: one may be compiled without the caller's CPU features.
        let (x, y, z) = (four_of(&c[0], start), four_of(&c[1], start), four_of(&c[2], start));
        [L::from_array(t, x), L::from_array(t, y), L::from_array(t, z)]
    }
}

/// Lanes `k..k + 4` of a column.
#[inline(always)]
fn four_of(c: &[f64; BEAM], k: usize) -> [f64; LANES] {
    c[k..k + LANES].try_into().expect("four lanes")
}

/// The lanes of `bits` below 32, lowest first.
#[inline(always)]
fn lanes_of(mut bits: u32) -> impl Iterator<Item = usize> {
    std::iter::from_fn(move || {
        (bits != 0).then(|| {
            let k = bits.trailing_zeros() as usize;
            bits &= bits - 1;
            k
        })
    })
}

struct Tracer<'a> {
    geometry: &'a Geometry,
    env: &'a dyn Environment,
    textures: Textures<'a>,
    settings: &'a RenderSettings,
    camera: &'a CameraRays,
    /// Eye-space lights.
    lights: &'a [Light],
    /// What the shadow rays to each light share, worked out once a render.
    shadow_targets: &'a [ShadowTarget],
    ambient: DVec3,
    /// `light_sets[mask]`: every light seen from the eye, those whose bit
    /// is not set in `mask` with no colour.
    light_sets: &'a [Lights],
    pass: &'a Pass,
}

/// The shadow ray from `sp` to `light` and its length, or `None` where the
/// light is below the surface's plane (the surface shadows itself).
fn shadow_ray(sp: &SurfacePoint, light: &Light) -> Option<(Ray, f32)> {
    ShadowTarget::of(light).ray_from(sp)
}

/// What every shadow ray to one light shares, worked out once a render
/// (`Tracer::shadow_targets`): the point light's position, or the directional light's unit
/// direction. The rays are the ones [`shadow_ray`] makes, bit for bit.
struct ShadowTarget {
    position: glam::DVec4,
    /// A point light's position, `position.xyz / w`.
    point: DVec3,
    /// A directional light's shadow ray from the origin, where its
    /// direction is the same from every point (`Light::fixed_direction`):
    /// every shadow ray to it is this ray moved, so its normalisation and
    /// divisions are done once.
    parallel: Option<Ray>,
}

impl ShadowTarget {
    fn of(light: &Light) -> Self {
        let (position, w) = (light.position, light.position.w);
        let xyz = position.truncate();
        let point = if w == 0.0 { DVec3::ZERO } else { xyz / w };
        let parallel = light.fixed_direction().map(|d| ray(DVec3::ZERO, d));
        Self { position, point, parallel }
    }

    /// The shadow ray from `sp` and its length, or `None` where the light
    /// is below the surface's plane.
    #[inline(always)]
    fn ray_from(&self, sp: &SurfacePoint) -> Option<(Ray, f32)> {
        self.faces(sp.p, sp.ng).then(|| self.ray_at(sp.p, sp.origin(true)))
    }

    /// Whether the light is above the plane through `p` of normal `ng`
    /// (NaN counts as above, as it always has: its ray hits nothing).
    #[inline(always)]
    fn faces(&self, p: DVec3, ng: DVec3) -> bool {
        let along = (self.position.truncate() - p * self.position.w).dot(ng);
        along > 0.0 || along.is_nan()
    }

    /// The shadow ray from `origin`, off the surface point `p`, and its length.
    #[inline(always)]
    fn ray_at(&self, p: DVec3, origin: DVec3) -> (Ray, f32) {
        let w = self.position.w;
        if let Some(parallel) = &self.parallel {
            return (parallel.moved_to(origin.as_vec3()), f32::INFINITY);
        }
        let (dir, t_max) = if w == 0.0 {
            (safe_normalize(self.position.truncate() - p * w), f64::INFINITY)
        } else {
            let v = self.point - origin;
            let d = v.length();
            (v / d, d)
        };
        (ray(origin, dir), t_max as f32)
    }
}

/// The shadow rays to a point light from the origins of a beam's lanes
/// `facing` (`BeamPoints::origin`), four at a time: [`ShadowTarget::ray_at`]'s
/// operations in lanes (glam's `length` is the square root of the dot
/// product; `v / d` divides each component), so the same rays. Fours
/// without a lane in `facing` are left as they are.
struct PointShadows<'s> {
    point: DVec3,
    facing: u32,
    s: &'s mut Scratch,
}

impl InLanes for PointShadows<'_> {
    type Output = ();

    #[inline(always)]
    fn run<L: RayLanes>(self, token: L::Token) {
        let s = self.s;
        // One or two fours, made into rays together.
        let fours = <L::Rays as crate::bvh::Lanes>::N / LANES;
        for first in (0..BEAM / LANES).step_by(fours) {
            if self.facing >> (LANES * first) & ((1 << (LANES * fours)) - 1) == 0 {
                continue;
            }
            let (mut origin, mut dir) = ([[glam::Vec4::ZERO; 2]; 3], [[glam::Vec4::ZERO; 2]; 3]);
            for j in 0..fours {
                let f = first + j;
                let [ox, oy, oz] = BeamPoints::four::<L>(token, &s.at.origin, LANES * f);
                let (p, o) = (self.point, [ox, oy, oz]);
                let (x, y, z) = (L::splat(token, p.x) - o[0], L::splat(token, p.y) - o[1], L::splat(token, p.z) - o[2]);
                let d = (x * x + y * y + z * z).sqrt();
                (dir[0][j], dir[1][j], dir[2][j]) =
                    (f32s((x / d).to_array()), f32s((y / d).to_array()), f32s((z / d).to_array()));
                (origin[0][j], origin[1][j], origin[2][j]) =
                    (f32s(ox.to_array()), f32s(oy.to_array()), f32s(oz.to_array()));
                s.shadow_t[LANES * f..LANES * (f + 1)].copy_from_slice(&f32s(d.to_array()).to_array());
            }
            let (origin, dir) = (rays_columns::<L::Rays>(token, &origin), rays_columns::<L::Rays>(token, &dir));
            Rays4::made::<L::Rays>(token, origin, dir, &mut s.shadow[first..]);
        }
    }
}

/// The lanes of a beam's first `n` whose points face a light
/// ([`ShadowTarget::faces`]), four at a time in lanes: the same
/// operations, so the same answers.
struct Facing<'s> {
    position: glam::DVec4,
    n: usize,
    at: &'s BeamPoints,
}

impl InLanes for Facing<'_> {
    type Output = u32;

    #[inline(always)]
    fn run<L: RayLanes>(self, token: L::Token) -> u32 {
        let (q, w) = (self.position, L::splat(token, self.position.w));
        let mut facing = 0;
        for f in 0..self.n.div_ceil(LANES) {
            let [px, py, pz] = BeamPoints::four::<L>(token, &self.at.p, LANES * f);
            let [nx, ny, nz] = BeamPoints::four::<L>(token, &self.at.ng, LANES * f);
            let (x, y, z) =
                (L::splat(token, q.x) - px * w, L::splat(token, q.y) - py * w, L::splat(token, q.z) - pz * w);
            let along = (x * nx + y * ny + z * nz).to_array();
            for (i, a) in along.into_iter().enumerate() {
                facing |= u32::from(a > 0.0 || a.is_nan()) << (LANES * f + i);
            }
        }
        facing
    }
}

/// Work on four f64 lanes at a time, for [`in_lanes`] to run.
trait InLanes {
    type Output;
    /// The work in `L`'s lanes; inlined everywhere it goes, so that at
    /// eight lanes all of it is compiled for AVX2.
    fn run<L: RayLanes>(self, token: L::Token) -> Self::Output;
}

/// The f32 lanes rays are made in beside the f64 lanes `Self`, under the
/// same token: four (glam's `Vec4`) beside lucent-light's arrays, eight
/// (the walks' AVX lanes) beside AVX registers, so that `Rays4::made`
/// makes two fours in one pass there.
trait RayLanes: Lanes {
    type Rays: crate::bvh::Lanes<Token = Self::Token>;
}

impl RayLanes for lucent_light::lanes::F64x4 {
    type Rays = glam::Vec4;
}

#[cfg(target_arch = "x86_64")]
impl RayLanes for crate::shade_lanes::Avx {
    type Rays = crate::bvh::Eight;
}

/// `job` in the lanes that go with the walks' width: lucent-light's plain
/// arrays (`F64x4`) at four, AVX registers (`shade_lanes::Avx`, under
/// `pulp`'s token) at eight. Both do each lane's IEEE operations as the
/// scalar code does, so they give the same bits.
#[inline(always)]
fn in_lanes<J: InLanes>(simd: crate::bvh::Simd, job: J) -> J::Output {
    match simd {
        crate::bvh::Simd::Four => job.run::<lucent_light::lanes::F64x4>(()),
        #[cfg(target_arch = "x86_64")]
        crate::bvh::Simd::Eight(v3) => v3.vectorize(Avx2(job, v3)),
    }
}

/// An [`InLanes`] job as a function `pulp` runs compiled for AVX2.
#[cfg(target_arch = "x86_64")]
struct Avx2<J>(J, pulp::x86::V3);

#[cfg(target_arch = "x86_64")]
impl<J: InLanes> pulp::NullaryFnOnce for Avx2<J> {
    type Output = J::Output;

    #[inline(always)]
    fn call(self) -> J::Output {
        self.0.run::<crate::shade_lanes::Avx>(self.1)
    }
}

/// A step of a beam's work in lanes: its first `n` hits resolved
/// ([`Tracer::resolve_lanes`]), or its lit points shaded ([`Tracer::shade_lit`]).
struct BeamStep<'t, 's> {
    tracer: &'t Tracer<'t>,
    n: usize,
    s: &'s mut Scratch,
    shade: bool,
}

impl InLanes for BeamStep<'_, '_> {
    type Output = ();

    #[inline(always)]
    fn run<L: RayLanes>(self, token: L::Token) {
        if self.shade {
            self.tracer.shade_lit_lanes::<L>(token, self.n, self.s);
        } else {
            self.tracer.resolve_lanes::<L>(token, self.n, self.s);
        }
    }
}

/// A pinhole camera's rays of a beam's first `n` image points
/// (`Scratch::image`), four at a time ([`CameraRays::pinhole_rays`]).
struct PinholeRays<'t, 's> {
    camera: &'t CameraRays,
    n: usize,
    s: &'s mut Scratch,
}

impl InLanes for PinholeRays<'_, '_> {
    type Output = ();

    #[inline(always)]
    fn run<L: RayLanes>(self, token: L::Token) {
        let s = self.s;
        // The directions of one or two fours, made into rays together.
        let fours = <L::Rays as crate::bvh::Lanes>::N / LANES;
        for start in (0..self.n).step_by(LANES * fours) {
            let mut dir = [[glam::Vec4::ZERO; 2]; 3];
            for (j, at) in (start..).step_by(LANES).take(fours).enumerate() {
                // A short last batch repeats its first point; the copies are not kept.
                let (mut px, mut py) = ([0.0; LANES], [0.0; LANES]);
                for i in 0..LANES {
                    let point = s.image[if at + i < self.n { at + i } else { start }];
                    (px[i], py[i]) = (point.x, point.y);
                }
                let end = self.n.clamp(at, at + LANES);
                let [x, y, z, near, far] = self.camera.pinhole_rays::<L>(token, (px, py), &mut s.camera[at..end]);
                (dir[0][j], dir[1][j], dir[2][j]) = (f32s(x), f32s(y), f32s(z));
                let (near, far) = (f32s(near).to_array(), f32s(far).to_array());
                if end - at == LANES {
                    // A whole four, as all but a beam's last are: four stores each.
                    s.t_min[at..at + LANES].copy_from_slice(&near);
                    s.t_max[at..at + LANES].copy_from_slice(&far);
                } else {
                    for k in at..end {
                        (s.t_min[k], s.t_max[k]) = (near[k - at], far[k - at]);
                    }
                }
            }
            // The rays `ray` makes of these camera rays, from the lanes as they are.
            let columns = rays_columns::<L::Rays>(token, &dir);
            let zero = <L::Rays as crate::bvh::Lanes>::splat(token, 0.0);
            Rays4::made::<L::Rays>(token, [zero; 3], columns, &mut s.rays[start / LANES..]);
        }
    }
}

/// Shadow rays gathered four at a time and traced together
/// (`Bvh::occluded4`), counting those that reach their end.
#[derive(Default)]
struct ShadowBatch {
    rays: [Option<(Ray, f32)>; 4],
    len: usize,
    open: u32,
}

impl ShadowBatch {
    fn push(&mut self, bvh: &crate::bvh::Bvh, ray: Ray, t_max: f32) {
        self.rays[self.len] = Some((ray, t_max));
        self.len += 1;
        if self.len == 4 {
            self.flush(bvh);
        }
    }

    fn flush(&mut self, bvh: &crate::bvh::Bvh) {
        if self.len == 0 {
            return;
        }
        // Unused lanes carry a ray that hits nothing and are not counted.
        let none = Ray::new(glam::Vec3::ZERO, glam::Vec3::ZERO);
        let (mut rays, mut t_max) = ([none; 4], [0f32; 4]);
        for (k, r) in self.rays.iter().enumerate() {
            if let Some((ray, t)) = r {
                (rays[k], t_max[k]) = (*ray, *t);
            }
        }
        let hit = bvh.occluded4(&rays, [0.0; 4], t_max);
        self.open += (0..self.len).filter(|&i| !hit[i]).count() as u32;
        self.rays = [None; 4];
        self.len = 0;
    }

    fn finish(mut self, bvh: &crate::bvh::Bvh) -> u32 {
        self.flush(bvh);
        self.open
    }
}

/// The first `n` rays of `rays` (in fours), ray `k` from `(origin, dir) =
/// from(k)`, made four at a time (`Rays4::new`): the rays [`ray`] makes.
#[inline(always)]
fn rays4(n: usize, rays: &mut [Rays4], from: impl Fn(usize) -> (DVec3, DVec3)) {
    for start in (0..n).step_by(4) {
        // A short last batch repeats its first ray; the walks read only `n`.
        let (mut origin, mut dir) = ([DVec3::ZERO; 4], [DVec3::ZERO; 4]);
        for i in 0..4 {
            (origin[i], dir[i]) = from(if start + i < n { start + i } else { start });
        }
        rays[start / 4] = Rays4::new(f32_columns(&origin), f32_columns(&dir));
    }
}

/// Columns of `R`'s lanes from one or two fours' (`parts[c][j]` is four
/// `j` of column `c`).
#[inline(always)]
fn rays_columns<R: crate::bvh::Lanes>(t: R::Token, parts: &[[glam::Vec4; 2]; 3]) -> [R; 3] {
    [R::fours(t, &parts[0]), R::fours(t, &parts[1]), R::fours(t, &parts[2])]
}

/// Lanes of f64 rounded to f32, as `as_vec3` rounds each component.
#[inline(always)]
fn f32s(a: [f64; 4]) -> glam::Vec4 {
    glam::Vec4::new(a[0] as f32, a[1] as f32, a[2] as f32, a[3] as f32)
}

/// Four f64 vectors as f32 columns, each component rounded as `as_vec3` does.
#[inline(always)]
fn f32_columns(v: &[DVec3; 4]) -> [glam::Vec4; 3] {
    [f32s(v.map(|v| v.x)), f32s(v.map(|v| v.y)), f32s(v.map(|v| v.z))]
}

#[inline(always)]
fn ray(origin: DVec3, dir: DVec3) -> Ray {
    Ray::new(origin.as_vec3(), dir.as_vec3())
}

/// What a lighting model is given of `sp` seen from `origin`. The models
/// put the viewer at the origin, so it is in a frame translated to the
/// ray's origin (the identity for a pinhole camera ray).
#[inline(always)]
fn shading_point(sp: &SurfacePoint, origin: DVec3) -> lucent_light::SurfacePoint {
    lucent_light::SurfacePoint {
        position: sp.p - origin,
        normal: sp.ns,
        tangent: sp.tangent,
        uv: sp.uv,
        uv_grad: glam::DVec4::ZERO,
    }
}

/// The unit shading normal, or the geometric one where the interpolated
/// normal vanishes (opposite vertex normals meeting).
fn shading_normal(sp: &SurfacePoint) -> DVec3 {
    let n = safe_normalize(sp.ns);
    if n == DVec3::ZERO { sp.ng } else { n }
}

/// The mirror direction of `dir` about `n`; about the geometric normal
/// instead where a smooth normal would send it into the surface.
fn mirror(dir: DVec3, n: DVec3, ng: DVec3) -> DVec3 {
    let r = bounce(-dir, n);
    let r = if r.dot(ng) > 0.0 { r } else { bounce(-dir, ng) };
    safe_normalize(r)
}

impl Tracer<'_> {
    fn environment(&self, dir_eye: DVec3) -> DVec3 {
        let l = self.env.radiance(safe_normalize(self.camera.to_world(dir_eye)));
        // A user environment that returns NaN must not poison the image.
        if l.is_finite() { l } else { DVec3::ZERO }
    }

    /// The camera ray of a sample of pixel `(x, y)`, from the sample's
    /// two draws.
    fn camera_ray(&self, x: u32, y: u32, rng: &mut Rng) -> CameraRay {
        let (image, lens) = self.camera_sample(x, y, rng);
        self.camera.eye_ray(image.x, image.y, lens)
    }

    /// The image point (in pixels) and lens sample of a sample of pixel
    /// `(x, y)`, from the sample's two draws.
    #[inline(always)]
    fn camera_sample(&self, x: u32, y: u32, rng: &mut Rng) -> (DVec2, DVec2) {
        // Drawn whether used or not, so that the numbers the rest of the
        // path draws do not depend on the lens or the sample count.
        let jitter = rng.next_2d();
        // A pinhole ignores its lens sample: the generator steps past it.
        let lens = if self.camera.is_pinhole() {
            rng.skip(2);
            DVec2::ZERO
        } else {
            rng.next_2d()
        };
        let at = if self.settings.samples_per_pixel == 1 { DVec2::splat(0.5) } else { jitter };
        (DVec2::new(f64::from(x) + at.x, f64::from(y) + at.y), lens)
    }

    /// The camera rays of the first `n` samples of `s` (`s.image`,
    /// `s.lens`) and the rays the walks take of them (`s.rays`, `s.t_min`,
    /// `s.t_max`): a pinhole's four at a time, in lanes.
    fn camera_rays(&self, n: usize, s: &mut Scratch) {
        if self.camera.is_pinhole() && self.geometry.lane_setup {
            in_lanes(self.geometry.bvh.simd(), PinholeRays { camera: self.camera, n, s });
            return;
        }
        for k in 0..n {
            let r = self.camera.eye_ray(s.image[k].x, s.image[k].y, s.lens[k]);
            (s.t_min[k], s.t_max[k]) = (r.t_min as f32, r.t_max as f32);
            s.camera[k] = r;
        }
        if self.geometry.lane_setup {
            rays4(n, &mut s.rays, |k| (s.camera[k].origin, s.camera[k].dir));
        } else {
            for k in 0..n {
                s.rays[k / 4].set(k % 4, &ray(s.camera[k].origin, s.camera[k].dir));
            }
        }
    }

    /// Samples `done..` of pixel `(x, y)` added to `sum`, drawn from `rng`:
    /// up to a beam of them at a time where their rays can be walked
    /// together (see `primary_beam`), which says how many it finished;
    /// once shading draws numbers (which wastes the rest of a beam), four.
    #[allow(clippy::too_many_arguments)]
    fn samples(
        &self,
        mode: Mode,
        packets: bool,
        (x, y): (u32, u32),
        mut done: u32,
        rng: &mut Rng,
        sum: &mut DVec3,
        scratch: &mut Scratch,
        stats: &mut RenderStats,
    ) {
        let spp = self.settings.samples_per_pixel;
        let packets = packets && matches!(mode, Mode::Shade) && self.settings.ao.is_none();
        let mut beam = if done == 0 { SAMPLE_BEAM } else { 4 };
        while done < spp {
            if packets && spp - done >= 4 {
                let n = beam.min((spp - done) as usize);
                let finished = self.primary_beam((x, y), n, rng, sum, scratch, stats);
                if (finished as usize) < n {
                    beam = 4;
                }
                done += finished;
                continue;
            }
            let ray = self.camera_ray(x, y, rng);
            *sum += match mode {
                Mode::Shade => self.primary(&ray, rng, stats),
                Mode::Ao(ao) => DVec3::splat(self.primary_ao(&ray, &ao, rng, stats)),
                Mode::Visibility(light) => self.primary_visibility(&ray, &light, rng, stats),
            };
            done += 1;
        }
    }

    /// All the samples of `rngs.len()` pixels of a row from `(x, y)` (each
    /// drawing from its own generator, `rngs`) traced as one beam, each
    /// pixel's added to its `sums`, as [`Self::primary_beam`] traces one
    /// pixel's: after each sample its pixel's generator must be where the
    /// next sample's draws began. Returns how many samples of each pixel
    /// were finished; where shading drew, the rest are the caller's.
    fn pixels_beam(
        &self,
        (x, y): (u32, u32),
        rngs: &mut [Rng],
        sums: &mut [DVec3],
        scratch: &mut Scratch,
        stats: &mut RenderStats,
    ) -> [u32; PIXELS] {
        let spp = self.settings.samples_per_pixel as usize;
        let n = rngs.len() * spp;
        debug_assert!(n <= SAMPLE_BEAM && (spp == 1 || self.settings.ao.is_none()));
        for (p, rng) in rngs.iter().enumerate() {
            let mut draws = rng.clone();
            for k in spp * p..spp * (p + 1) {
                (scratch.image[k], scratch.lens[k]) = self.camera_sample(x + p as u32, y, &mut draws);
                scratch.after[k].clone_from(&draws);
            }
        }
        self.camera_rays(n, scratch);
        self.trace(n, scratch);
        // Without AO, lit points draw nothing: they are shaded four at a
        // time first. With it (at one sample a pixel), each is shaded in
        // its turn, after its AO.
        if self.settings.ao.is_none() {
            self.shade_lit(n, scratch);
        }
        let mut done = [0; PIXELS];
        for (p, (rng, sum)) in rngs.iter_mut().zip(sums).enumerate() {
            for k in spp * p..spp * (p + 1) {
                if k > spp * p && *rng != scratch.after[k - 1] {
                    break;
                }
                rng.clone_from(&scratch.after[k]);
                *sum += self.shade_lane(scratch, k, rng, stats);
                done[p] += 1;
            }
        }
        done
    }

    /// `n` samples of pixel `(x, y)` (4 to a beam) added to `sum`, their
    /// camera rays and then their shadow rays to each light walked together
    /// (`Bvh::intersect_fours`, `Bvh::occluded_fours`), with the
    /// numbers and the sum of the one-sample path, bit for bit.
    ///
    /// The rays are drawn before any is shaded, which is what the
    /// one-sample path draws only if shading draws nothing (a lit surface
    /// without AO does not; a glass may): after each sample the generator
    /// must be where the next sample's draws began, and where it is not,
    /// the samples after it are dropped and redrawn one at a time.
    /// Returns how many samples were finished (1 to `n`).
    fn primary_beam(
        &self,
        (x, y): (u32, u32),
        n: usize,
        rng: &mut Rng,
        sum: &mut DVec3,
        scratch: &mut Scratch,
        stats: &mut RenderStats,
    ) -> u32 {
        let mut draws = rng.clone();
        for k in 0..n {
            (scratch.image[k], scratch.lens[k]) = self.camera_sample(x, y, &mut draws);
            scratch.after[k].clone_from(&draws);
        }
        self.camera_rays(n, scratch);
        self.trace(n, scratch);
        // Lit points draw nothing without AO (and the beams run only
        // without it): they are shaded four at a time before the loop.
        if self.settings.ao.is_none() {
            self.shade_lit(n, scratch);
        }
        for k in 0..n {
            if k > 0 && *rng != scratch.after[k - 1] {
                // Sample k - 1 drew numbers: sample k starts from here.
                return k as u32;
            }
            rng.clone_from(&scratch.after[k]);
            *sum += self.shade_lane(scratch, k, rng, stats);
        }
        n as u32
    }

    /// The hits of the first `n` camera rays of `s` ([`Self::camera_rays`]
    /// made them), and for the lit ones the lights their shadow rays reach
    /// and how many rays that took.
    fn trace(&self, n: usize, s: &mut Scratch) {
        if self.settings.lens.is_some() {
            // A pixel's samples through a lens leave from across the
            // aperture and cross at the focal plane: the box bounding them
            // is the aperture wide along the whole ray, so a beam walk
            // visits every node in that cylinder, which grows with the
            // triangles (7.8 s a pass at 10^6 on the scale chart, against
            // 0.5 s at 6x10^4). Each ray alone walks log n nodes; the hits
            // are the same bits either way.
            for k in 0..n {
                s.hits[k] = self.geometry.bvh.intersect(&s.rays[k / 4].ray(k % 4), s.t_min[k], s.t_max[k]);
            }
        } else {
            let rays = &s.rays[..n.div_ceil(4)];
            let ranges = (&s.t_min[..n], &s.t_max[..n]);
            self.geometry.bvh.intersect_fours_kept(Some(&mut s.walks), rays, ranges, &mut s.hits[..n]);
        }
        in_lanes(self.geometry.bvh.simd(), BeamStep { tracer: self, n, s, shade: false });
        s.shaded[..n].fill(None);
        self.light_masks(n, s);
    }

    /// What camera ray `r`, lane `lane` of `traced`, brings back: as
    /// [`Self::primary`] with its shadow rays already traced.
    ///
    /// Inlined for the lanes shaded in a batch (most of them), whose value
    /// is ready; the others call [`Self::shade_alone`].
    #[inline(always)]
    fn shade_lane(&self, traced: &Scratch, lane: usize, rng: &mut Rng, stats: &mut RenderStats) -> DVec3 {
        if let Some(v) = traced.shaded[lane] {
            stats.primary += 1;
            stats.shadow += traced.shadow_rays[lane];
            return v;
        }
        self.shade_alone(traced, lane, rng, stats)
    }

    /// [`Self::shade_lane`] of a lane not shaded in a batch.
    fn shade_alone(&self, traced: &Scratch, lane: usize, rng: &mut Rng, stats: &mut RenderStats) -> DVec3 {
        let r = &traced.camera[lane];
        stats.primary += 1;
        let Some(hit) = &traced.hits[lane] else { return self.miss(r) };
        let object = &self.geometry.objects[traced.at.object[lane] as usize];
        match object.surface {
            // The hit as a row only here, where it is shaded alone.
            Surface::Lit => {
                let sp = self.geometry.surface(hit, r.dir);
                stats.shadow += traced.shadow_rays[lane];
                let open = self.settings.ao.map_or(1.0, |ao| self.ao_visibility(&sp, &ao, rng, stats));
                self.lit_with(&sp, object, r.origin, traced.masks[lane], open)
            }
            _ => self.shade(&self.geometry.surface(hit, r.dir), r.origin, r.dir, 0, 1.0, rng, stats),
        }
    }

    /// The radiance of the lit points of the first `n` lanes of `s` whose
    /// model shades in lanes (`Model::shades_in_lanes`), into `s.shaded`:
    /// the points of one object four at a time from the beam's columns
    /// through `Model::shade_columns`, each with its lane's lights
    /// (`s.masks`) and the whole ambient (no AO), the bits
    /// [`Self::lit_with`] gives each alone.
    ///
    /// Where the walks run eight lanes, this runs compiled for the same
    /// CPU features, with the four points' f64 arithmetic in one AVX
    /// register a component (`shade_lanes::Avx`): the same operations,
    /// and so the same bits.
    fn shade_lit(&self, n: usize, s: &mut Scratch) {
        if !self.geometry.batch_shading {
            return;
        }
        in_lanes(self.geometry.bvh.simd(), BeamStep { tracer: self, n, s, shade: true });
    }

    /// The first `n` hits of `s` resolved in columns (`s.at`):
    /// [`Geometry::surfaces`] four at a time, with the shadow rays' origins
    /// off them and each hit's object, under whatever CPU features its
    /// caller has.
    #[inline(always)]
    fn resolve_lanes<L: Lanes>(&self, token: L::Token, n: usize, s: &mut Scratch) {
        let geometry = self.geometry;
        let mut lit = 0;
        for f in 0..n.div_ceil(LANES) {
            let start = LANES * f;
            let end = n.min(start + LANES);
            let mut dirs = [DVec3::ZERO; LANES];
            for k in start..end {
                dirs[k - start] = s.camera[k].dir;
            }
            let sl = geometry.surfaces::<L>(token, &s.hits[start..end], &dirs);
            s.at.object[start..start + LANES].copy_from_slice(&sl.object);
            lit |= sl.lit << start;
            for c in 0..3 {
                // `SurfacePoint::origin(true)`: p + offset ng.
                let origin = sl.p[c] + sl.offset * sl.ng[c];
                for (column, v) in [(&mut s.at.p, sl.p[c]), (&mut s.at.ng, sl.ng[c]), (&mut s.at.ns, sl.ns[c])] {
                    column[c][start..start + LANES].copy_from_slice(&v.to_array());
                }
                s.at.origin[c][start..start + LANES].copy_from_slice(&origin.to_array());
            }
        }
        s.at.lit = lit;
    }

    /// [`Self::shade_lit`] under whatever CPU features its caller has.
    #[inline(always)]
    fn shade_lit_lanes<L: Lanes>(&self, token: L::Token, n: usize, s: &mut Scratch) {
        let mut rest = s.at.lit & if n < 32 { (1 << n) - 1 } else { u32::MAX };
        // Whole fours of one object's points seen from the eye, as most
        // are: their columns loaded as they lie.
        if self.camera.is_pinhole() {
            for f in 0..n / LANES {
                let (k, object) = (LANES * f, s.at.object[LANES * f]);
                let same = s.at.object[k..k + LANES].iter().all(|&o| o == object);
                if rest >> k & 0b1111 != 0b1111 || !same {
                    continue;
                }
                let object = &self.geometry.objects[object as usize];
                let ks = [k, k + 1, k + 2, k + 3];
                if let Some(values) = self.shade_from_eye::<L>(token, s, &s.at.seen_from_eye(k), ks, object) {
                    for (i, v) in values.into_iter().enumerate() {
                        s.shaded[k + i] = Some(v);
                    }
                    rest &= !(0b1111 << k);
                }
            }
        }
        // The rest by object (stable: in lane order within one).
        let mut lanes = [(0u32, 0usize); BEAM];
        let (mut m, mut sorted) = (0, true);
        for k in lanes_of(rest) {
            let object = s.at.object[k];
            if self.geometry.objects[object as usize].model.shades_in_lanes() {
                // In lane order, so sorted where the objects are.
                sorted &= m == 0 || lanes[m - 1].0 <= object;
                lanes[m] = (object, k);
                m += 1;
            }
        }
        let lanes = &mut lanes[..m];
        // Mostly one object's already (a beam's rays are a pixel's).
        if !sorted {
            lanes.sort_unstable();
        }
        for run in lanes.chunk_by(|a, b| a.0 == b.0) {
            let object = &self.geometry.objects[run[0].0 as usize];
            for four in run.chunks(LANES) {
                if four.len() == 1 {
                    let k = four[0].1;
                    let sp = self.row(s, k);
                    s.shaded[k] = Some(self.lit_with(&sp, object, s.camera[k].origin, s.masks[k], 1.0));
                    continue;
                }
                // A short batch repeats its first lane; the copies are not kept.
                let ks: [usize; LANES] = std::array::from_fn(|i| four.get(i).unwrap_or(&four[0]).1);
                let values = self.lit4::<L>(token, s, ks, object);
                for (&(_, k), v) in four.iter().zip(values) {
                    s.shaded[k] = Some(v);
                }
            }
        }
    }

    /// Lane `k`'s hit (there must be one) as a row, for what shades it alone.
    fn row(&self, s: &Scratch, k: usize) -> SurfacePoint {
        self.geometry.surface(s.hits[k].as_ref().expect("a lane with a hit"), s.camera[k].dir)
    }

    /// For each lit point of the first `n` of `s`, the lights its shadow
    /// rays reach (as [`Self::lit`]'s mask) and how many rays that took,
    /// each light's rays walked together.
    fn light_masks(&self, n: usize, s: &mut Scratch) {
        s.masks[..n].fill(0);
        s.shadow_rays[..n].fill(0);
        if !self.settings.shadows {
            s.masks[..n].fill((1usize << self.lights.len()) - 1);
            return;
        }
        let lit = s.at.lit & if n < 32 { (1 << n) - 1 } else { u32::MAX };
        if lit == 0 {
            return;
        }
        // Ray `k` leaves lane `k`'s point: the lanes stay where they are,
        // and those that do not face the light hold rays that are not valid.
        let fours = n.div_ceil(4);
        for (i, target) in self.shadow_targets.iter().enumerate() {
            let at = Facing { position: target.position, n, at: &s.at };
            let facing = in_lanes(self.geometry.bvh.simd(), at) & lit;
            if facing == 0 {
                continue;
            }
            match &target.parallel {
                _ if !self.geometry.lane_setup => self.shadow_rays_one_by_one(target, facing, s),
                Some(parallel) => {
                    for f in (0..fours).filter(|f| facing >> (4 * f) & 0b1111 != 0) {
                        let o = s.at.origin.each_ref().map(|c| f32s(four_of(c, 4 * f)));
                        s.shadow[f] = Rays4::moved(parallel, o);
                    }
                    s.shadow_t[..n].fill(f32::INFINITY);
                }
                None if target.position.w != 0.0 => {
                    in_lanes(self.geometry.bvh.simd(), PointShadows { point: target.point, facing, s });
                }
                None => self.shadow_rays_one_by_one(target, facing, s),
            }
            for (f, four) in s.shadow[..fours].iter_mut().enumerate() {
                four.valid &= facing >> (4 * f) & 0b1111;
            }
            let bvh = &self.geometry.bvh;
            let ranges = (&[0.0; BEAM][..n], &s.shadow_t[..n]);
            bvh.occluded_fours_kept(Some(&mut s.walks), &s.shadow[..fours], ranges, &mut s.blocked[..n]);
            for k in lanes_of(facing) {
                s.shadow_rays[k] += 1;
                if !s.blocked[k] {
                    s.masks[k] |= 1 << i;
                }
            }
        }
    }

    /// The shadow rays to `target` from the points of lanes `facing` of
    /// `s` (`s.at.origin`, off `s.at.p`), one at a time.
    fn shadow_rays_one_by_one(&self, target: &ShadowTarget, facing: u32, s: &mut Scratch) {
        for k in lanes_of(facing) {
            let (ray, t) = target.ray_at(BeamPoints::lane(&s.at.p, k), BeamPoints::lane(&s.at.origin, k));
            s.shadow[k / 4].set(k % 4, &ray);
            s.shadow_t[k] = t;
        }
    }

    fn miss(&self, r: &CameraRay) -> DVec3 {
        match self.settings.background {
            Background::Color(c) => c,
            Background::Environment => self.environment(r.dir),
        }
    }

    fn primary(&self, r: &CameraRay, rng: &mut Rng, stats: &mut RenderStats) -> DVec3 {
        stats.primary += 1;
        match self.geometry.bvh.intersect(&ray(r.origin, r.dir), r.t_min as f32, r.t_max as f32) {
            None => self.miss(r),
            Some(hit) => {
                let sp = self.geometry.surface(&hit, r.dir);
                self.shade(&sp, r.origin, r.dir, 0, 1.0, rng, stats)
            }
        }
    }

    fn primary_ao(&self, r: &CameraRay, ao: &AoSettings, rng: &mut Rng, stats: &mut RenderStats) -> f64 {
        stats.primary += 1;
        match self.geometry.bvh.intersect(&ray(r.origin, r.dir), r.t_min as f32, r.t_max as f32) {
            None => 1.0,
            Some(hit) => self.ao_visibility(&self.geometry.surface(&hit, r.dir), ao, rng, stats),
        }
    }

    /// (visible fraction, object + 1, faces the centre) of what the ray sees.
    fn primary_visibility(
        &self,
        r: &CameraRay,
        light: &crate::DiscLight,
        rng: &mut Rng,
        stats: &mut RenderStats,
    ) -> DVec3 {
        stats.primary += 1;
        let Some(hit) = self.geometry.bvh.intersect(&ray(r.origin, r.dir), r.t_min as f32, r.t_max as f32) else {
            return DVec3::new(1.0, 0.0, 0.0);
        };
        let sp = self.geometry.surface(&hit, r.dir);
        // A receiver: facing the light, and inside the scene's spot cone
        // where it has one (outside it the spot gives no light to shadow).
        let in_cone = self.light_sets[0].shadow.is_none_or(|s| lucent_light::shadow::shadow_in_cone(&s, sp.p));
        let facing = (light.center - sp.p).dot(sp.ng) > 0.0 && in_cone;
        let (t, b) = orthonormal_basis(light.axis);
        // A jittered grid over the unit square, mapped onto the disc.
        let side = (f64::from(light.samples)).sqrt().ceil() as u32;
        // The shadow rays to the disc's samples share their origin and
        // nearly their direction: traced four at a time.
        let mut batch = ShadowBatch::default();
        for k in 0..light.samples {
            let u = rng.next_2d();
            let cell = DVec2::new(f64::from(k % side), f64::from(k / side));
            let on_disc = if light.radius > 0.0 {
                let d = concentric_disk((cell + u) / f64::from(side));
                light.center + (t * d.x + b * d.y) * light.radius
            } else {
                light.center
            };
            if let Some((ray, t_max)) = shadow_ray(&sp, &Light::point(on_disc, DVec3::ONE)) {
                stats.shadow += 1;
                batch.push(&self.geometry.bvh, ray, t_max);
            }
        }
        let visible = batch.finish(&self.geometry.bvh);
        let object = sp.object as f64 + 1.0;
        DVec3::new(f64::from(visible) / f64::from(light.samples), object, if facing { 1.0 } else { 0.0 })
    }

    /// Radiance arriving at `origin` from `dir`, for a ray `depth` bounces
    /// from the camera carrying `weight` of the pixel.
    fn secondary(
        &self,
        origin: DVec3,
        dir: DVec3,
        depth: u32,
        weight: f64,
        rng: &mut Rng,
        s: &mut RenderStats,
    ) -> DVec3 {
        if depth > self.settings.max_depth {
            return self.environment(dir);
        }
        s.secondary += 1;
        match self.geometry.bvh.intersect(&ray(origin, dir), 0.0, f32::INFINITY) {
            None => self.environment(dir),
            Some(hit) => self.shade(&self.geometry.surface(&hit, dir), origin, dir, depth, weight, rng, s),
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn shade(
        &self,
        sp: &SurfacePoint,
        origin: DVec3,
        dir: DVec3,
        depth: u32,
        weight: f64,
        rng: &mut Rng,
        stats: &mut RenderStats,
    ) -> DVec3 {
        let object = &self.geometry.objects[sp.object];
        match object.surface {
            Surface::Lit => self.lit(sp, object, origin, rng, stats),
            // A mirror reflects its material's colour of what it sees, as
            // lucent-light's mirror model tints the cube map.
            Surface::Mirror => {
                let r = mirror(dir, shading_normal(sp), sp.ng);
                object.material.color * self.secondary(sp.origin(true), r, depth + 1, weight, rng, stats)
            }
            Surface::Dielectric { .. } => self.dielectric(sp, dir, depth, weight, rng, stats),
        }
    }

    /// The object's lighting model with the lights that reach the point,
    /// evaluated with the view from `origin`: for a camera ray from the eye
    /// that is exactly what the GPU computes.
    fn lit(&self, sp: &SurfacePoint, object: &ObjectData, origin: DVec3, rng: &mut Rng, s: &mut RenderStats) -> DVec3 {
        let mut mask = 0usize;
        for (i, light) in self.lights.iter().enumerate() {
            if !self.settings.shadows || self.unshadowed(sp, light, s) {
                mask |= 1 << i;
            }
        }
        let open = self.settings.ao.map_or(1.0, |ao| self.ao_visibility(sp, &ao, rng, s));
        self.lit_with(sp, object, origin, mask, open)
    }

    /// [`Self::lit`] with the lights of `mask` reaching the point and the
    /// ambient scaled by `open`.
    fn lit_with(&self, sp: &SurfacePoint, object: &ObjectData, origin: DVec3, mask: usize, open: f64) -> DVec3 {
        let lights = self.lights_from(origin, mask, open);
        let point = shading_point(sp, origin);
        // Environment-mapped models look up the same surroundings that
        // escaping rays see.
        let environment = EnvironmentCube(self.env);
        let textures = lucent_light::ModelTextures {
            albedo: self.textures.albedo,
            normal: self.textures.normal,
            environment: &environment,
            ..Default::default()
        };
        match self.pass.wavelength_nm {
            // A film in a spectral pass: its exact reflectance at this
            // wavelength, whatever colour method the material names.
            Some(lambda) if object.model == lucent_light::Model::THIN_FILM => {
                let p: lucent_light::ThinFilmParams = object.material.params();
                let (d, film, substrate) = (p.thickness_nm, p.film_index, p.substrate_index);
                lucent_light::thin_film_surface_with(point.normal, point.position, &object.material, &lights, |c| {
                    DVec3::splat(lucent_light::optics::thin_film_reflectance(c, d, film, substrate, lambda))
                })
            }
            _ => object.model.shade(&point, &object.material, &lights, &textures),
        }
    }

    /// [`Self::lit_with`] of the points of lanes `ks` of `s`, of `object`,
    /// with their ambient whole, each seen from its camera ray's origin
    /// with its lane's lights (`s.masks`): the same bits. A pinhole's
    /// points (seen from the eye, `CameraRays::eye_ray`) take their
    /// lights from the presets and are shaded together, their columns
    /// gathered from the beam's (`Model::shade_columns`); others one at a
    /// time (their lights are made for each, and moving four of those
    /// costs more than the batch gains).
    #[inline(always)]
    fn lit4<L: Lanes>(&self, token: L::Token, s: &Scratch, ks: [usize; LANES], object: &ObjectData) -> [DVec3; LANES] {
        let alone = |k: usize| self.lit_with(&self.row(s, k), object, s.camera[k].origin, s.masks[k], 1.0);
        if !self.camera.is_pinhole() {
            return ks.map(alone);
        }
        self.shade_from_eye::<L>(token, s, &s.at.gathered_from_eye(ks), ks, object).unwrap_or_else(|| ks.map(alone))
    }

    /// The points `at` of lanes `ks` of `s`, of `object`, seen from the eye
    /// with their lanes' lights (`s.masks`, the presets), shaded together
    /// where the model runs in lanes (`Model::shade_columns`).
    #[inline(always)]
    fn shade_from_eye<L: Lanes>(
        &self,
        token: L::Token,
        s: &Scratch,
        at: &lucent_light::lanes::PointColumns,
        ks: [usize; LANES],
        object: &ObjectData,
    ) -> Option<[DVec3; LANES]> {
        let lights = ks.map(|k| &self.light_sets[s.masks[k]]);
        object.model.shade_columns::<L>(token, at, &object.material, lights)
    }

    /// The lights of `mask` seen from `origin`, with the ambient term scaled by `open`.
    fn lights_from(&self, origin: DVec3, mask: usize, open: f64) -> Cow<'_, Lights> {
        let preset = &self.light_sets[mask];
        if origin == DVec3::ZERO && open == 1.0 {
            return Cow::Borrowed(preset);
        }
        let moved = preset
            .items()
            .iter()
            .map(|l| {
                let p = l.position;
                Light { position: (p.truncate() - origin * p.w).extend(p.w), color: l.color }
            })
            .collect();
        // Translation keeps finite inputs finite; should it not, keep the eye's view.
        Lights::new(self.ambient * open, moved).map_or(Cow::Borrowed(preset), |mut l| {
            l.environment = preset.environment;
            // The shading frame is the eye's moved to `origin`: the
            // projector's eye-space matrix must follow it.
            l.projector = preset.projector.map(|mut p| {
                p.eye_to_texture *= glam::DMat4::from_translation(origin);
                p
            });
            l.shadow = preset.shadow.map(|mut s| {
                s.eye_to_shadow *= glam::DMat4::from_translation(origin);
                s.shadow_to_eye = s.eye_to_shadow.inverse();
                s
            });
            Cow::Owned(l)
        })
    }

    /// Whether `light` reaches the point: it must be above the surface's
    /// plane (else the surface shadows itself) and nothing may lie between.
    fn unshadowed(&self, sp: &SurfacePoint, light: &Light, stats: &mut RenderStats) -> bool {
        let Some((ray, t_max)) = shadow_ray(sp, light) else { return false };
        stats.shadow += 1;
        !self.geometry.bvh.occluded(&ray, 0.0, t_max)
    }

    /// The fraction of cosine-weighted rays over the geometric normal's
    /// hemisphere that travel `max_distance` without hitting anything.
    fn ao_visibility(&self, sp: &SurfacePoint, ao: &AoSettings, rng: &mut Rng, stats: &mut RenderStats) -> f64 {
        let (t, b) = orthonormal_basis(sp.ng);
        let origin = sp.origin(true).as_vec3();
        let t_max = ao.max_distance as f32;
        // All leave one point: traced four at a time (the directions are
        // drawn in the same order either way, so the image is the same).
        let mut batch = ShadowBatch::default();
        for _ in 0..ao.samples {
            let l = cosine_hemisphere(rng.next_2d());
            let d = t * l.x + b * l.y + sp.ng * l.z;
            batch.push(&self.geometry.bvh, Ray::new(origin, d.as_vec3()), t_max);
        }
        let open = batch.finish(&self.geometry.bvh);
        stats.ao += u64::from(ao.samples);
        f64::from(open) / f64::from(ao.samples)
    }

    /// Fresnel-weighted reflection plus refraction; the side the ray comes
    /// from (the geometric normal's) decides whether it enters or leaves.
    fn dielectric(
        &self,
        sp: &SurfacePoint,
        dir: DVec3,
        depth: u32,
        weight: f64,
        rng: &mut Rng,
        s: &mut RenderStats,
    ) -> DVec3 {
        let eta = self.pass.iors[sp.object];
        let (eta_i, eta_t) = if sp.front { (1.0, eta) } else { (eta, 1.0) };
        let n = shading_normal(sp);
        // A smooth normal facing away from the ray has no incidence angle to use.
        let n = if -dir.dot(n) > 0.0 { n } else { sp.ng };
        // lucent-light's Fresnel and refraction: the formulas exist once.
        // Its cosine is oriented (negative counts as grazing); the
        // reference takes the angle whichever side the normal faces.
        let f = fresnel_dielectric(dir.dot(n).abs(), eta_i, eta_t);
        let mut l = DVec3::ZERO;
        if f * weight > MIN_WEIGHT {
            l += f * self.secondary(sp.origin(true), mirror(dir, n, sp.ng), depth + 1, weight * f, rng, s);
        }
        let eta = eta_i / eta_t;
        let through = refract_dir(dir, n, eta)
            .and_then(|t| if t.dot(sp.ng) < 0.0 { Some(t) } else { refract_dir(dir, sp.ng, eta) });
        if let Some(t) = through
            && (1.0 - f) * weight > MIN_WEIGHT
        {
            l += (1.0 - f) * self.secondary(sp.origin(false), safe_normalize(t), depth + 1, weight * (1.0 - f), rng, s);
        }
        l
    }
}

/// An indicatif bar on stderr for long renders on a terminal; nothing otherwise.
struct Progress(Option<ProgressBar>);

impl Progress {
    fn start(rows: u32, expected_rays: u64) -> Self {
        if expected_rays < LONG_RENDER_RAYS || !std::io::stderr().is_terminal() {
            return Self(None);
        }
        let bar = ProgressBar::new(u64::from(rows));
        if let Ok(style) = ProgressStyle::with_template("{prefix} {wide_bar} {pos}/{len} rows, {elapsed} ({eta} left)")
        {
            bar.set_style(style);
        }
        bar.set_prefix("lucent-reference");
        Self(Some(bar))
    }

    fn inc(&self) {
        if let Some(bar) = &self.0 {
            bar.inc(1);
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.0 {
            bar.finish_and_clear();
        }
    }
}

#[cfg(test)]
mod shadow_lanes {
    use super::*;

    /// `PointShadows` makes `ShadowTarget::ray_at`'s rays to a point light
    /// and their lengths bit for bit, in lucent-light's arrays and in AVX
    /// registers (where the CPU has them, two fours at a time), for the
    /// lanes asked for, and leaves alone the fours of a step (one four, or
    /// two) it is not asked for.
    #[test]
    fn point_shadow_rays_in_lanes_are_one_at_a_time_bit_for_bit() {
        let light = Light::point(DVec3::new(2.0, 4.0, -3.0), DVec3::ONE);
        let target = ShadowTarget::of(&light);
        let mut rng = Rng::new(9);
        let ray_bits = |r: &Ray| [r.origin, r.dir, r.inv_dir, r.shear].map(|v| v.to_array().map(f32::to_bits));
        for facing in [1u32, 0b1011, 0xF0F0_000F, 0x0000_FFF0, u32::MAX] {
            let mut s = Box::new(Scratch::new());
            for c in &mut s.at.origin {
                for o in c.iter_mut() {
                    *o = rng.next_f64() * 6.0 - 3.0;
                }
            }
            let check = |s: &Scratch, how: &str, step: usize| {
                for k in 0..BEAM {
                    let got = s.shadow[k / 4].ray(k % 4);
                    let first = k / (4 * step) * 4 * step;
                    if facing >> first & ((1 << (4 * step)) - 1) == 0 {
                        assert!(!got.valid, "{how}: four {} of {facing:#x} was made", k / 4);
                        continue;
                    }
                    let (ray, t) = target.ray_at(DVec3::ZERO, BeamPoints::lane(&s.at.origin, k));
                    assert_eq!(ray_bits(&got), ray_bits(&ray), "{how}: ray {k} of {facing:#x}");
                    assert_eq!((got.k, got.valid), (ray.k, ray.valid), "{how}: ray {k} of {facing:#x}");
                    assert_eq!(s.shadow_t[k].to_bits(), t.to_bits(), "{how}: length {k} of {facing:#x}");
                }
            };
            PointShadows { point: target.point, facing, s: &mut s }.run::<lucent_light::lanes::F64x4>(());
            check(&s, "arrays", 1);
            #[cfg(target_arch = "x86_64")]
            if let Some(v3) = pulp::x86::V3::try_new() {
                s.shadow = [Rays4::NONE; BEAM / 4];
                in_lanes(crate::bvh::Simd::Eight(v3), PointShadows { point: target.point, facing, s: &mut s });
                check(&s, "AVX", 2);
            }
        }
    }
    /// `Facing` answers `ShadowTarget::faces` for every lane, in
    /// lucent-light's arrays and in AVX registers (where the CPU has
    /// them): random points and normals, points on the light's plane
    /// through them (0, which does not face), NaN (which does), and beams
    /// that are not a whole number of fours.
    #[test]
    fn points_facing_a_light_in_lanes_are_each_alone() {
        let mut rng = Rng::new(12);
        let lights = [Light::point(DVec3::new(2.0, 4.0, -3.0), DVec3::ONE), Light::directional(DVec3::Y, DVec3::ONE)];
        for light in &lights {
            let target = ShadowTarget::of(light);
            for n in [1, 6, BEAM] {
                let mut at = BeamPoints::new();
                for k in 0..n {
                    let mut v = || DVec3::new(rng.next_f64(), rng.next_f64(), rng.next_f64()) * 2.0 - 1.0;
                    let (p, ng) = match k % 5 {
                        1 => (DVec3::ZERO, DVec3::ZERO),
                        2 => (DVec3::new(f64::NAN, 0.0, 0.0), v()),
                        // Points about the light, so that each coordinate decides.
                        _ => (v() * 5.0, v()),
                    };
                    for c in 0..3 {
                        (at.p[c][k], at.ng[c][k]) = (p[c], ng[c]);
                    }
                }
                let want: u32 = (0..n)
                    .map(|k| u32::from(target.faces(BeamPoints::lane(&at.p, k), BeamPoints::lane(&at.ng, k))) << k)
                    .sum();
                let arrays = Facing { position: target.position, n, at: &at }.run::<lucent_light::lanes::F64x4>(());
                assert_eq!(arrays, want, "arrays, {n} lanes");
                assert!(want != 0 && want.count_ones() < n as u32 || n == 1, "{want:#b}: both answers");
                #[cfg(target_arch = "x86_64")]
                if let Some(v3) = pulp::x86::V3::try_new() {
                    let avx = in_lanes(crate::bvh::Simd::Eight(v3), Facing { position: target.position, n, at: &at });
                    assert_eq!(avx, want, "AVX, {n} lanes");
                }
            }
        }
    }
}

#[cfg(test)]
mod walks {
    use super::*;
    use crate::{Background, FaceColors};
    use lucent_scene::glam::{Mat4, Vec3};
    use lucent_scene::{Mesh, Object};

    fn both(scene: &Scene, settings: &RenderSettings, env: &dyn Environment) -> (Image, Image) {
        let geometry = Geometry::new(scene).unwrap();
        let run = |walk| {
            run_with(scene, &geometry, settings, env, Textures::NONE, Mode::Shade, walk, |objects| {
                Ok(vec![Pass::rgb(objects)])
            })
            .unwrap()
        };
        (run(Walk::Packets), run(Walk::OneRay))
    }

    /// Pixels of a row, or samples of a pixel, walked together give the
    /// image and the ray counts of one ray at a time, bit for bit: lit
    /// surfaces with shadows, AO (whose rays draw random numbers), a mirror
    /// and a glass (whose paths draw them too), a lens, a row that is not a
    /// whole number of beams, one sample, a few, and more than a beam holds.
    #[test]
    fn packets_render_what_one_ray_at_a_time_renders() {
        let mut scene = crate::benchmark::scene(2_000);
        let ball = scene.add_mesh(Mesh::sphere(0.5, 24, 12));
        // A shiny ball, which shades in lanes, and a textured one, which
        // shades a point at a time inside a batch.
        let lit = [(Surface::Lit, lucent_light::Model::SHINY), (Surface::Lit, lucent_light::Model::TEXTURED)];
        let others = [
            (Surface::Mirror, lucent_light::Model::DIFFUSE),
            (Surface::Dielectric { ior: 1.5 }, lucent_light::Model::DIFFUSE),
        ];
        for (x, (surface, model)) in [-1.3, 1.3, -0.4, 0.4].into_iter().zip(others.into_iter().chain(lit)) {
            let mut o = Object::new(ball);
            o.transform =
                Mat4::from_translation(Vec3::new(x, 0.5, 0.5 + 0.8 * f32::from(model != lucent_light::Model::DIFFUSE)));
            o.surface = surface;
            o.model = model;
            scene.objects.push(o);
        }
        let env = FaceColors::default();
        let base = RenderSettings { background: Background::Environment, ..RenderSettings::new(31, 23) };
        let cases = [
            base,
            RenderSettings { samples_per_pixel: 6, ..base },
            RenderSettings { samples_per_pixel: 37, ..base },
            RenderSettings { ao: Some(AoSettings { samples: 4, max_distance: 1.0 }), ..base },
            RenderSettings {
                lens: Some(crate::Lens { aperture_radius: 0.1, focus_distance: 4.0 }),
                samples_per_pixel: 9,
                ..base
            },
        ];
        for (i, settings) in cases.iter().enumerate() {
            let (packets, one) = both(&scene, settings, &env);
            let bits = |img: &Image| img.linear.iter().flatten().map(|c| c.to_bits()).collect::<Vec<_>>();
            assert!(bits(&packets) == bits(&one), "case {i}: the images differ");
            assert_eq!(packets.stats, one.stats, "case {i}");
            assert!(one.stats.secondary > 0 && one.stats.shadow > 0, "case {i}: {:?}", one.stats);
        }
    }
}
